#pragma once
// Sparse symmetric assembly of the global stiffness and mass matrices over all
// DOFs of the model (6 per node), before constraints.
#include <Eigen/SparseCore>
#include <functional>

#include "fem/model.hpp"

namespace fmbd::fem {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct SystemMatrices {
  SparseMatrix K;  ///< stiffness, full (both triangles stored)
  SparseMatrix M;  ///< mass, including concentrated masses, full
};

/// Loops over beams, shells and concentrated masses, scatters their element
/// matrices. Element errors (zero length, bad section, degenerate shells)
/// propagate as InputError naming the element.
SystemMatrices assemble(const Model& model, MassFormulation form = MassFormulation::Consistent);

/// Element items: beams, then shells, then concentrated masses (the order of
/// visit_elements' indices).
int num_element_items(const Model& model);

/// One item's matrices over its nodes' 6-DOF blocks: K is null for a
/// concentrated mass. The matrices live only during the call.
using ElementVisitor = std::function<void(const int* nodes, int num_nodes, const Eigen::MatrixXd* K,
                                          const Eigen::MatrixXd& M)>;

/// Calls `visit` for the items with index in [first, last): the assembly's loop,
/// shared by the serial assembly and a rank's share of the distributed one
/// (fem/slepc/petsc_assembly.hpp). Element errors as for assemble().
void visit_elements(const Model& model, MassFormulation form, int first, int last, const ElementVisitor& visit);

/// T^T A T for a constraint map T with few entries per row (fem/constraints:
/// identity rows for free nodes, six for a rigid link's dependent), the
/// reduction of K and M. Column by column with a dense accumulator: one pass
/// over A, where Eigen's two sparse products convert and sort the matrices
/// three times (4 s against 0.3 s for the 85k-DOF tube of tools/bench).
SparseMatrix congruence(const SparseMatrix& T, const SparseMatrix& A);

/// Mass matrix of the concentrated masses alone (used for augmentation).
SparseMatrix assemble_point_masses(const Model& model, const std::vector<PointMass>& masses);

}  // namespace fmbd::fem
