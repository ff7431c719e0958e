// The validity monitor: deflection, softening and conditioning checks at samples.
#include "multibody/validity_monitor.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cfloat>
#include <cmath>

#include "core/errors.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/effective_stiffness.hpp"
#include "multibody/kinematics.hpp"
#include "multibody/linearize.hpp"

namespace fmbd::multibody {

const char* validity_kind_name(ValidityKind k) {
  switch (k) {
    case ValidityKind::Deflection: return "deflection";
    case ValidityKind::Rotation: return "rotation";
    case ValidityKind::Softening: return "softening";
    case ValidityKind::Conditioning: return "conditioning";
  }
  return "?";
}

bool ValidityReport::has(ValidityKind k) const { return first(k) != nullptr; }

const ValidityWarning* ValidityReport::first(ValidityKind k, const std::string& body) const {
  for (const auto& w : warnings)
    if (w.kind == k && (body.empty() || w.body == body)) return &w;
  return nullptr;
}

double softening_measure(const System& sys, Workspace& ws, int b, double t, const VectorXd& q, const VectorXd& u) {
  const BodyModel& body = sys.bodies[b];
  if (body.nm == 0) return 0;
  const MatrixXd Ks = effective_modal_stiffness(sys, ws, b, t, q, u);
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(Ks, Eigen::EigenvaluesOnly);
  const double scale = std::max(body.K.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  return es.eigenvalues()(0) / scale;
}

ValidityMonitor::ValidityMonitor(const System& sys, const IntegratorOptions& opt, int expected_samples, int max_checks)
    : sys_(sys), ws_(sys), alt_(sys), ws_alt_(alt_) {
  // The same system with each body's geometric stiffening toggled, where the
  // data allow: the stiffness margin is checked with and without it.
  for (BodyModel& b : alt_.bodies)
    if (b.has_geometric_data()) b.geometric_stiffness = !b.geometric_stiffness;
  every_ = std::max(1, (expected_samples + max_checks - 1) / std::max(1, max_checks));
  const bool adaptive = opt.method == Method::CvodeBdf || opt.method == Method::ArkodeErk;
  rep_.condition_limit = kMassConditionLimit;
  if (adaptive && opt.rtol > 0) rep_.condition_limit = std::min(kMassConditionLimit, kConditionRtolFraction * opt.rtol / DBL_EPSILON);
}

void ValidityMonitor::check(const State& x) {
  if (!x.q.allFinite() || !x.u.allFinite()) return;
  check_deflection(x);
  if (count_++ % every_ != 0) return;
  ++rep_.checks;
  check_softening(x);
  check_conditioning(x);
}

void ValidityMonitor::check_deflection(const State& x) {
  for (size_t ib = 0; ib < sys_.bodies.size(); ++ib) {
    const BodyModel& b = sys_.bodies[ib];
    if (b.nm == 0 || !(b.characteristic_length > 0)) continue;
    const auto e = eta(sys_, x.q, static_cast<int>(ib));
    for (const InterfaceModel& itf : b.interfaces) {
      const double d = (itf.phi.transpose() * e).norm() / b.characteristic_length;
      const double r = (itf.phi_rot.transpose() * e).norm();
      if (d > rep_.max_deflection_ratio) {
        rep_.max_deflection_ratio = d;
        rep_.max_deflection_body = b.name;
        rep_.max_deflection_time = x.t;
      }
      if (d > kDeflectionLimit && !rep_.first(ValidityKind::Deflection, b.name)) {
        ValidityWarning w{ValidityKind::Deflection, b.name, itf.name, x.t, d, kDeflectionLimit, ""};
        w.text = msg("t = ", x.t, ": body '", b.name, "': elastic deflection at interface '", itf.name, "' is ", d,
                     " of the body's length ", b.characteristic_length, " (limit ", kDeflectionLimit,
                     "): beyond the linear-elastic modal model; results from here on are not valid");
        rep_.warnings.push_back(w);
      }
      if (r > kRotationLimit && !rep_.first(ValidityKind::Rotation, b.name)) {
        ValidityWarning w{ValidityKind::Rotation, b.name, itf.name, x.t, r, kRotationLimit, ""};
        w.text = msg("t = ", x.t, ": body '", b.name, "': elastic rotation at interface '", itf.name, "' is ", r,
                     " rad (limit ", kRotationLimit, " rad): beyond the small-rotation modal model; results from here on are not valid");
        rep_.warnings.push_back(w);
      }
    }
  }
}

// Check 2 for every flexible body: the effective modal stiffness with the
// kept terms (softening from the second-order terms and from outboard bodies
// riding the nodes, stiffening when kept), and with the stiffening toggled.
void ValidityMonitor::check_softening(const State& x) {
  for (size_t ib = 0; ib < sys_.bodies.size(); ++ib) {
    const int i = static_cast<int>(ib);
    const BodyModel& b = sys_.bodies[ib];
    if (b.nm == 0 || rep_.first(ValidityKind::Softening, b.name)) continue;
    StiffnessMargin kept, other;
    bool have_other = false;
    try {
      kept = stiffness_margin(b, effective_modal_stiffness(sys_, ws_, i, x.t, x.q, x.u));
    } catch (const std::exception&) {
      continue;  // the integrator reports numerical failures itself
    }
    rep_.min_stiffness_ratio = std::min(rep_.min_stiffness_ratio, kept.ratio);
    if (!(kept.ratio < -kSofteningTolerance)) continue;
    // the margin with the stiffening toggled only serves the warning's advice:
    // computed when there is a warning to give (it costs as much again)
    if (b.has_geometric_data()) try {
        other = stiffness_margin(b, effective_modal_stiffness(alt_, ws_alt_, i, x.t, x.q, x.u));
        have_other = true;
      } catch (const std::exception&) {
      }
    ValidityWarning w{ValidityKind::Softening, b.name, "", x.t, kept.ratio, -kSofteningTolerance, ""};
    w.mode = kept.mode;
    const double f = b.K(kept.mode, kept.mode) > 0 && b.mu(kept.mode, kept.mode) > 0
                         ? std::sqrt(b.K(kept.mode, kept.mode) / b.mu(kept.mode, kept.mode)) / (2 * M_PI)
                         : 0.0;
    std::string fix;
    if (b.geometric_stiffness)
      fix = have_other ? msg(" even with geometric stiffening (without it: ", other.ratio, ")") : "";
    else if (have_other)
      fix = msg(other.ratio >= -kSofteningTolerance
                    ? msg("; with geometric stiffening it stays positive (", other.ratio, "): set geometric_stiffness: on")
                    : msg("; with geometric stiffening it is ", other.ratio, " as well"));
    else
      fix = "; no geometric stiffness in the modal file to pair with it: regenerate the modes with "
            "geometric_stiffness: true and set geometric_stiffness: on";
    w.text = msg("t = ", x.t, ": body '", b.name, "': the effective modal stiffness turns negative, mode ",
                 kept.mode + 1, " (", f, " Hz) dominating: smallest eigenvalue ", kept.ratio,
                 " of the first modal stiffness", fix,
                 ". The inertial softening (second-order terms, outboard bodies riding the deformed nodes) exceeds "
                 "the elastic stiffness, so the modal equations are statically unstable and the model diverges from "
                 "here unless gyroscopic coupling holds it; results are not valid");
    rep_.warnings.push_back(w);
  }
}

void ValidityMonitor::check_conditioning(const State& x) {
  const std::vector<int>& F = sys_.layout.free_dofs;
  const int n = static_cast<int>(F.size());
  if (n == 0) return;
  MatrixXd M;
  try {
    mass_matrix(sys_, ws_, x.t, x.q, M);
  } catch (const std::exception&) {
    return;
  }
  MatrixXd Mff(n, n);
  for (int a = 0; a < n; ++a)
    for (int c = 0; c < n; ++c) Mff(a, c) = M(F[a], F[c]);
  auto cond = [](const MatrixXd& A) {
    Eigen::SelfAdjointEigenSolver<MatrixXd> es(A, Eigen::EigenvaluesOnly);
    const double lo = es.eigenvalues()(0), hi = es.eigenvalues()(A.rows() - 1);
    return lo > 0 ? hi / lo : INFINITY;
  };
  const double kappa = cond(Mff);
  // Cholesky's error follows the condition of the diagonally scaled matrix (van der Sluis):
  // a disparity of scales alone (a tiny payload) costs no accuracy.
  const VectorXd d = Mff.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  const double kappa_s = cond(d.asDiagonal() * Mff * d.asDiagonal());
  rep_.max_mass_condition = std::max(rep_.max_mass_condition, kappa);
  rep_.max_scaled_condition = std::max(rep_.max_scaled_condition, kappa_s);
  if (kappa_s > rep_.condition_limit && !rep_.has(ValidityKind::Conditioning)) {
    ValidityWarning w{ValidityKind::Conditioning, "", "", x.t, kappa_s, rep_.condition_limit, ""};
    w.invalidates = kappa_s > kMassConditionLimit;
    w.text = msg("t = ", x.t, ": the mass matrix condition number is ", kappa, ", ", kappa_s,
                 " after diagonal scaling (limit ", rep_.condition_limit,
                 "): rounding in the accelerations is up to about ", kappa_s * DBL_EPSILON, " relative, ",
                 w.invalidates ? "beyond what any tolerance can deliver; expect lost accuracy"
                               : "above the tolerance asked for: tighter tolerances buy no accuracy (results stand)",
                 " (mass or inertia ratios too extreme, or modes nearly spanning a joint's motion, e.g. many "
                 "cantilever modes)");
    rep_.warnings.push_back(w);
  }
}

}  // namespace fmbd::multibody
