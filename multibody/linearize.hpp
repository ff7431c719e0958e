#pragma once
// Linearisation about a state (issue 5 item 5; paper Eq. 32):
//   M du_dot + C du + K dq = B w
// over the free velocity DOFs, dq in the tangent space of q (quaternions by
// a small rotation vector in M axes). M is exact (mass_matrix); K = -dF/dq
// and C = -dF/du by central finite differences of the generalized forces
// F = f - M(q) u_dot_p left for the free DOFs once prescribed joints take
// their accelerations u_dot_p (their values and rates held at the state's t)
// (step kFiniteDifferenceStep scaled by max(1, |q_i|)), stated in `method`.
// Frequencies from K phi = omega^2 M phi (K symmetrised; its asymmetry is
// reported), modes mass-normalised (Phi^T M Phi = I), influence = Phi^T B.
#include <string>
#include <vector>

#include "multibody/state.hpp"

namespace fmbd::multibody {

constexpr double kFiniteDifferenceStep = 1e-6;
/// omega^2 below -kUnstableTolerance * max|omega^2| is an unstable mode (above: rounding of a rigid mode).
constexpr double kUnstableTolerance = 1e-6;

struct Linearization {
  std::vector<int> dofs;                 ///< velocity indices (free DOFs)
  std::vector<std::string> dof_names;    ///< "joint:k" or "body:eta_k"
  MatrixXd M, K, C;                      ///< [n, n]
  VectorXd omega2;                       ///< ascending eigenvalues (may be slightly negative)
  VectorXd frequencies_hz;               ///< sqrt(max(omega2,0)) / 2 pi (0 for an unstable mode: see `unstable`)
  /// Modes with omega^2 < -kUnstableTolerance * max|omega^2|: unstable about
  /// the state (divergence, growth rate sqrt(-omega^2)); never silently 0 Hz.
  std::vector<int> unstable;
  MatrixXd modes;                        ///< [n, n] columns mass-normalised
  std::vector<std::string> input_names;
  MatrixXd B;                            ///< [n, inputs]
  MatrixXd influence;                    ///< Phi^T B [n, inputs]
  double mass_condition = 0;             ///< 2-norm condition number of M
  double stiffness_asymmetry = 0;        ///< ||K - K^T|| / ||K||
  std::string method;
};

/// Inputs: names of joint or node loads (empty = every load of the system).
Linearization linearize(const System& sys, const State& x, const std::vector<std::string>& inputs = {});

}  // namespace fmbd::multibody
