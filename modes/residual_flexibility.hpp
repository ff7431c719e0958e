#pragma once
// Residual-flexibility (attachment) shapes of free-interface mode sets
// (R. H. MacNeal, "A hybrid method of component mode synthesis", Computers &
// Structures 1, 1971; S. Rubin, "Improved component-mode representation for
// structural dynamic analysis", AIAA Journal 13(8), 1975). For unit loads F
// (num_dofs x 6 per interface: forces and moments at the node, model axes)
// the static flexibility that the kept modes Phi (Phi^T M_aug Phi = I,
// eigenvalues Lambda) do not carry,
//
//   Psi_r = G_e F - Phi Lambda^{-1} Phi^T F,
//
// so that the set [Phi, Psi_r] reproduces the static flexibility F^T G_e F at
// the interfaces exactly, for any number of kept modes; Psi_r is K- and
// M_aug-orthogonal to Phi (both follow from G_e = sum over all elastic modes
// phi phi^T / omega^2).
//
// G_e is the flexibility under the set's boundary conditions. When they leave
// k rigid motions R free (a free body), K is singular and G_e is the elastic
// flexibility with inertia relief,
//
//   G_e = P^T G_c P,   P = I - M_aug R (R^T M_aug R)^{-1} R^T,
//
// G_c the flexibility with the inboard node q fixed as well (any statically
// determinate support gives the same G_e): the load is balanced by the rigid
// body's inertia, and the response is made M_aug-orthogonal to the rigid
// motions, as the elastic modes are. One factor of the supported stiffness
// (CHOLMOD, or MUMPS across the ranks: modes/basis_operators.hpp) serves all
// the loads.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/model.hpp"
#include "modes/basis_operators.hpp"

namespace fmbd::modes {

/// Unit loads at the nodes: 6 columns per node (force x, y, z, moment x, y, z).
Eigen::MatrixXd interface_unit_loads(const fem::Model& model, const std::vector<int>& nodes);

/// Psi_r (num_dofs x F.cols()). `ops`: the body's K and M_aug. `conditions`/`red`: the set's boundary
/// conditions and their reduction; `Phi` (num_dofs x nm) and `omega2` the kept
/// elastic modes. Throws NumericalError (starting with `where`) when the
/// supported stiffness is singular (a mechanism).
Eigen::MatrixXd residual_flexibility_shapes(const fem::Model& model, const BasisOperators& ops,
                                            const std::vector<fem::NodeCondition>& conditions,
                                            const fem::Reduction& red, int q_node, const Eigen::MatrixXd& F,
                                            const Eigen::MatrixXd& Phi, const Eigen::VectorXd& omega2,
                                            const std::string& where);

}  // namespace fmbd::modes
