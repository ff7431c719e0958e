#pragma once
// A basis of normal and static shapes made into a mode set (Craig-Bampton and
// residual-flexibility sets, modes/craig_bampton.hpp,
// modes/residual_flexibility.hpp). The shapes of B (num_dofs x n) are first
// scaled to unit modal mass over M_aug (their units differ: mass-normalised
// modes, unit displacements, flexibilities), then either
//
// orthogonalised: the reduced eigenproblem  K_r v = omega^2 M_r v  with
//   K_r = B^T K B, M_r = B^T M_aug B  (dense, n is small) gives shapes B v that
//   are M_aug-normalised and K- and M_aug-orthogonal, each with a frequency.
//   As a Rayleigh-Ritz solution its omega_k lie above the full model's and fall
//   as the basis grows. The first `rigid` eigenvalues belong to rigid motions
//   the basis spans (the constraint modes at a free body's interface span
//   them); they are checked to be ~0 and dropped, because the multibody body
//   carries its rigid motion in its own frame coordinates;
//
// or kept raw: B itself, the shapes ordered by their Rayleigh quotients
//   B_j^T K B_j (ascending, as the modal file requires), with the full
//   modal_stiffness and modal_mass that the modal file then carries.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/static_solver.hpp"

namespace fmbd::modes {

/// Eigenvalue of the basis mass M_r (unit diagonal) below which the basis is
/// taken as dependent.
inline constexpr double kRitzDependence = 1e-10;
/// |omega^2| of a dropped rigid motion relative to the first kept one.
inline constexpr double kRitzRigidTolerance = 1e-6;

struct RitzModes {
  Eigen::MatrixXd Phi;     ///< num_dofs x nm, each column of unit modal mass over M_aug
  Eigen::VectorXd omega2;  ///< nm: eigenvalues (orthogonal) or Rayleigh quotients (raw), ascending [rad^2/s^2]
  std::vector<int> column; ///< raw: the column of B each shape is; orthogonal: empty
  Eigen::MatrixXd Kr, Mr;  ///< nm x nm: Phi^T K Phi and Phi^T M_aug Phi (diag(omega2) and I when orthogonal)
};

/// `KM`: products with K and M_aug (modes/basis_operators.hpp). The reduced
/// matrices are n x n and dense: they are formed and solved where the caller
/// runs (rank 0 of the distributed backend, which holds B as it holds the
/// normal modes), never distributed.
///
/// Orthogonalised set. Throws NumericalError starting with `where` when B is
/// (nearly) dependent or the `rigid` lowest eigenvalues are not ~0.
RitzModes orthogonalise_basis(fem::MatrixProducts& KM, const Eigen::MatrixXd& B, int rigid, const std::string& where);

/// Raw set (no rigid motion may be in span(B)). Throws NumericalError as above.
RitzModes raw_basis(fem::MatrixProducts& KM, const Eigen::MatrixXd& B, const std::string& where);

/// Modal damping for ratios zeta (one, or one per shape) in the shapes'
/// coordinates: D = M_r W diag(2 zeta_j omega_j) W^T M_r, with (omega_j^2, W)
/// the eigenpairs of (K_r, M_r), W^T M_r W = I; diag(2 zeta omega) for an
/// orthogonal set. zeta has 1 or nm entries.
Eigen::MatrixXd ritz_damping(const RitzModes& r, const std::vector<double>& zeta);

}  // namespace fmbd::modes
