#pragma once
// Sparse symmetric assembly of the global stiffness and mass matrices over all
// DOFs of the model (6 per node), before constraints.
#include <Eigen/SparseCore>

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

/// Mass matrix of the concentrated masses alone (used for augmentation).
SparseMatrix assemble_point_masses(const Model& model, const std::vector<PointMass>& masses);

}  // namespace fmbd::fem
