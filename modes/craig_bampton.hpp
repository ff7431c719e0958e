#pragma once
// Craig-Bampton component modes (R. R. Craig and M. C. C. Bampton, "Coupling
// of substructures for dynamic analyses", AIAA Journal 6(7), 1968).
// Boundary DOFs b are chosen DOFs of interface nodes; interior DOFs i are all
// the others the set's own boundary conditions leave free. The basis
//
//   [u_b]   [ I       0     ] [u_b]
//   [u_i] = [ Psi_ib  Phi_ik] [eta],    Psi_ib = -K_ii^{-1} K_ib,
//
// holds the static constraint modes (a unit displacement of one boundary DOF,
// the other boundary DOFs held, no load on the interior) and the
// fixed-interface normal modes (K_ii - omega^2 M_ii) phi_k = 0, k below the
// set's cut. The constraint modes are the exact static response to loads at
// the boundary DOFs, so the set reproduces the static flexibility there for
// any number of normal modes; as a Rayleigh-Ritz basis its frequencies lie
// above the full model's and fall as fixed-interface modes are added.
// The set is then orthogonalised or kept raw (modes/ritz_basis.hpp).
//
// Free bodies: when the set's own conditions leave rigid motions free (a body
// on a free joint), K_ii is regular as long as the boundary DOFs fix every
// rigid motion, and the constraint modes then span the rigid motions; the
// orthogonalisation drops them at zero frequency (the body frame carries them).
//
// K_ii is factorised once (CHOLMOD, or MUMPS across the ranks of the
// distributed backend: modes/basis_operators.hpp); the unit
// boundary displacement is the column of the set's reduction T_set for that
// DOF, so nodes that follow the interface through rigid links follow it.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/model.hpp"
#include "modes/basis_operators.hpp"

namespace fmbd::modes {

/// One boundary DOF: node index, DOF 0..5 (ux uy uz rx ry rz, model axes) and a label ("W ux").
struct BoundaryDof {
  int node = -1;
  int dof = 0;
  std::string label;
};

/// The condition that fixes `dofs` of `node` (the others stay free), for the
/// fixed-interface normal modes.
fem::NodeCondition fixed_dofs_condition(int node, const std::vector<int>& dofs, const std::string& name);

/// Constraint modes, num_dofs x nb (one per boundary DOF, in order). `ops`:
/// the body's K (products and factors; M_aug unused). `red_set`:
/// the set's own reduction, in which the boundary DOFs are free; `red_fixed`:
/// the same with the boundary DOFs fixed. Throws InputError (starting with
/// `where`) for a boundary DOF that is not an independent DOF of red_set (a
/// node that is the dependent of a rigid link) and NumericalError when K_ii is
/// singular (the boundary DOFs leave a mechanism or a rigid motion free).
Eigen::MatrixXd constraint_modes(const fem::Model& model, const BasisOperators& ops, const fem::Reduction& red_set,
                                 const fem::Reduction& red_fixed, const std::vector<BoundaryDof>& boundary,
                                 const std::string& where);

}  // namespace fmbd::modes
