#pragma once
// Watches a run for results that the linear-elastic modal model cannot be
// trusted for (issue 7 item 2), so that such numbers are never reported as if
// they were fine. Three checks at the run's samples:
//
// 1. Linear validity: the elastic deflection |phi(r_I)^T eta| at every
//    interface I of a flexible body, against kDeflectionLimit times the body's
//    characteristic length L_b (largest interface/centre distance from q), and
//    the elastic small rotation |phi_rot(r_I)^T eta| against kRotationLimit.
//    Beyond them the neglected geometric nonlinearity (foreshortening, the
//    geometric stiffening of Sec. IV.B-C of the paper) is no longer small.
// 2. Static stability of the modal equations: K_eff = -d f_eta / d eta of
//    every flexible body (effective_stiffness.hpp), with the kept terms and,
//    where the modal file has geometric stiffness, with the stiffening
//    toggled. A negative eigenvalue means the inertial (centrifugal) softening
//    of the second-order terms and of the outboard bodies riding the deformed
//    nodes exceeds the elastic stiffness plus any stiffening: the model then
//    diverges exponentially (Kane, Ryan and Banerjee 1987), unless gyroscopic
//    coupling holds it. The warning names the body, the mode dominating the
//    unstable direction and the first sample where it held, and says whether
//    stiffening would (or does) hold it.
// 3. Conditioning: the 2-norm condition number kappa_s of the free-DOF mass
//    matrix after diagonal scaling, D^-1/2 M D^-1/2 (D = diag M). The Cholesky
//    solve of M u_dot = f loses at most about kappa_s * eps (eps = DBL_EPSILON)
//    relative accuracy in u_dot (van der Sluis: scaling is free, so a mere
//    disparity of masses does not count); the warning fires when that bound
//    reaches a tenth of the integrator's rtol, or kappa_s > kMassConditionLimit
//    (half the digits gone) whatever the tolerance. The unscaled kappa is reported too.
// Each kind of warning is raised once per body (conditioning: once per run)
// at the first sample where it holds; the maxima over the run are kept too.
// Checks 2 and 3 cost O(NM) evaluations of the equations of motion and one
// symmetric eigenproblem; they run at no more than `max_checks` samples.
#include <string>
#include <vector>

#include "multibody/integrate.hpp"
#include "multibody/workspace.hpp"

namespace fmbd::multibody {

constexpr double kDeflectionLimit = 0.1;       ///< fraction of the body's characteristic length
constexpr double kRotationLimit = 0.1;         ///< rad, elastic small rotation at an interface
/// Scaled cond(M) above this makes the results not valid: rounding in the
/// accelerations reaches about 2e-8 relative, whatever the tolerance.
constexpr double kMassConditionLimit = 1e8;
/// Below that, a warning (results still valid) when cond(M) eps exceeds this
/// fraction of rtol: tighter tolerances would not buy accuracy.
constexpr double kConditionRtolFraction = 1.0;
constexpr double kSofteningTolerance = 1e-8;   ///< negative eigenvalue relative to the first modal stiffness

enum class ValidityKind { Deflection, Rotation, Softening, Conditioning };
const char* validity_kind_name(ValidityKind k);  ///< "deflection", "rotation", "softening", "conditioning"

struct ValidityWarning {
  ValidityKind kind = ValidityKind::Deflection;
  std::string body;       ///< "" for conditioning (the whole system)
  std::string interface;  ///< deflection and rotation
  double t = 0;           ///< first sample where it held
  double value = 0;       ///< deflection / L_b, rotation [rad], min eig(K_eff) / min eig(K), or scaled cond(M)
  double limit = 0;
  std::string text;       ///< one line, saying what it means and what to do
  bool invalidates = true; ///< false: an accuracy warning, the results stand
  int mode = -1;           ///< softening: the mode (0-based) dominating the unstable direction
};

struct ValidityReport {
  std::vector<ValidityWarning> warnings;
  double max_deflection_ratio = 0;  ///< over bodies, interfaces and samples
  std::string max_deflection_body;
  double max_deflection_time = 0;
  double max_mass_condition = 0;    ///< over the checks
  double max_scaled_condition = 0;  ///< of D^-1/2 M D^-1/2, over the checks
  double condition_limit = 0;       ///< the limit used
  int checks = 0;                   ///< samples where checks 2 and 3 ran
  double min_stiffness_ratio = 1;   ///< smallest min eig(K_eff) / min eig(K) over bodies and checks
  bool valid() const {
    for (const auto& w : warnings)
      if (w.invalidates) return false;
    return true;
  }
  /// The first warning that makes the results not valid, or nullptr.
  const ValidityWarning* first_invalidating() const {
    for (const auto& w : warnings)
      if (w.invalidates) return &w;
    return nullptr;
  }
  /// Whether any warning of the kind was raised.
  bool has(ValidityKind k) const;
  /// The first warning of the kind for the body ("" = any body), or nullptr.
  const ValidityWarning* first(ValidityKind k, const std::string& body = "") const;
};

class ValidityMonitor {
 public:
  /// `expected_samples` spreads the `max_checks` costly checks over the run.
  ValidityMonitor(const System& sys, const IntegratorOptions& opt, int expected_samples, int max_checks = 100);
  /// At one sample (any finite state).
  void check(const State& x);
  const ValidityReport& report() const { return rep_; }

 private:
  void check_deflection(const State& x);
  void check_softening(const State& x);
  void check_conditioning(const State& x);
  const System& sys_;
  Workspace ws_;
  System alt_;        ///< sys_ with the geometric stiffening toggled where the data allow
  Workspace ws_alt_;
  int every_ = 1, count_ = 0;
  ValidityReport rep_;
};

/// The minimum eigenvalue of the symmetrised K_eff = -d f_eta/d eta of body b
/// at (t, q, u) divided by max_i |K_ii| (check 2; exposed for tests).
double softening_measure(const System& sys, Workspace& ws, int body, double t, const VectorXd& q, const VectorXd& u);

}  // namespace fmbd::multibody
