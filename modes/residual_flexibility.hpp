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
// phi phi^T / omega^2). It is computed as the response to the load with the
// kept modes' inertia taken out, which is the same in exact arithmetic
// (G_e M_aug Phi = Phi Lambda^{-1}):
//
//   Psi_r = G_e (F - M_aug Phi Phi^T F).
//
// Why not subtract after the solve: when the kept modes carry nearly all the
// interface flexibility (an augmentation mass at the interface), Psi_r is a
// small part of G_e F (2e-6 to 8e-5 of it, M_aug-norm, on the clamped shell
// link of tests/tools/data/slepc/shell_link_ritz.yaml), so the direction of
// G_e F - Phi Lambda^{-1} Phi^T F carries the kept modes' own error E_i
// (kept mode i's components along dropped modes j), weighted by 1/omega_i^2,
// magnified by that ratio: the Ritz basis [Phi, Psi_r] moved its highest
// frequencies by 7e-4 between the CHOLMOD and the SLEPc modes of that set.
// In G_e (F - M_aug Phi Phi^T F) the error enters as G_e M_aug E_i, weighted
// by 1/omega_j^2 instead: damped by (omega_i / omega_j)^2. What that leaves
// along Phi is removed (Psi_r -= Phi Phi^T M_aug Psi_r; span[Phi, Psi_r]
// does not change), so that the Ritz basis is not nearly dependent.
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
/// conditions and their reduction; `Phi` (num_dofs x nm) the kept elastic
/// modes (Phi^T M_aug Phi = I). Throws NumericalError (starting with `where`) when the
/// supported stiffness is singular (a mechanism).
Eigen::MatrixXd residual_flexibility_shapes(const fem::Model& model, const BasisOperators& ops,
                                            const std::vector<fem::NodeCondition>& conditions,
                                            const fem::Reduction& red, int q_node, const Eigen::MatrixXd& F,
                                            const Eigen::MatrixXd& Phi, const std::string& where);

}  // namespace fmbd::modes
