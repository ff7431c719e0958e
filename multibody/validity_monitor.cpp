// The validity monitor: deflection, softening and conditioning checks at samples.
#include "multibody/validity_monitor.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cfloat>
#include <cmath>

#include "fem/check.hpp"
#include "multibody/dynamics.hpp"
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
  const int nm = body.nm, qe = sys.layout.q_eta[b], ue = sys.layout.u_eta[b];
  if (nm == 0) return 0;
  MatrixXd K(nm, nm);
  VectorXd qp = q, qm = q;
  for (int k = 0; k < nm; ++k) {
    const double h = kFiniteDifferenceStep * std::max(1.0, std::abs(q(qe + k)));
    qp(qe + k) += h;
    qm(qe + k) -= h;
    equations_of_motion(sys, ws, t, qp, u);
    const VectorXd fp = ws.f.segment(ue, nm);
    equations_of_motion(sys, ws, t, qm, u);
    K.col(k) = -(fp - ws.f.segment(ue, nm)) / (2 * h);
    qp(qe + k) = qm(qe + k) = q(qe + k);
  }
  const MatrixXd Ks = 0.5 * (K + K.transpose());
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(Ks, Eigen::EigenvaluesOnly);
  const double scale = std::max(body.K.diagonal().cwiseAbs().maxCoeff(), 1e-300);
  return es.eigenvalues()(0) / scale;
}

ValidityMonitor::ValidityMonitor(const System& sys, const IntegratorOptions& opt, int expected_samples, int max_checks)
    : sys_(sys), ws_(sys) {
  every_ = std::max(1, (expected_samples + max_checks - 1) / std::max(1, max_checks));
  const bool adaptive = opt.method == Method::CvodeBdf || opt.method == Method::ArkodeErk;
  rep_.condition_limit = kMassConditionLimit;
  if (adaptive && opt.rtol > 0) rep_.condition_limit = std::min(kMassConditionLimit, kConditionRtolFraction * opt.rtol / DBL_EPSILON);
}

bool ValidityMonitor::warned(ValidityKind k, const std::string& body) const {
  for (const auto& w : rep_.warnings)
    if (w.kind == k && w.body == body) return true;
  return false;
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
      if (d > kDeflectionLimit && !warned(ValidityKind::Deflection, b.name)) {
        ValidityWarning w{ValidityKind::Deflection, b.name, itf.name, x.t, d, kDeflectionLimit, ""};
        w.text = msg("t = ", x.t, ": body '", b.name, "': elastic deflection at interface '", itf.name, "' is ", d,
                     " of the body's length ", b.characteristic_length, " (limit ", kDeflectionLimit,
                     "): beyond the linear-elastic modal model; results from here on are not valid");
        rep_.warnings.push_back(w);
      }
      if (r > kRotationLimit && !warned(ValidityKind::Rotation, b.name)) {
        ValidityWarning w{ValidityKind::Rotation, b.name, itf.name, x.t, r, kRotationLimit, ""};
        w.text = msg("t = ", x.t, ": body '", b.name, "': elastic rotation at interface '", itf.name, "' is ", r,
                     " rad (limit ", kRotationLimit, " rad): beyond the small-rotation modal model; results from here on are not valid");
        rep_.warnings.push_back(w);
      }
    }
  }
}

void ValidityMonitor::check_softening(const State& x) {
  for (size_t ib = 0; ib < sys_.bodies.size(); ++ib) {
    const BodyModel& b = sys_.bodies[ib];
    // Only the second-order terms soften a body's own modes (Kane et al.); other bodies'
    // blocks also hold the rigid coupling of free joints, which is not an instability.
    if (b.nm == 0 || !b.second_order || warned(ValidityKind::Softening, b.name)) continue;
    double s = 0;
    try {
      s = softening_measure(sys_, ws_, static_cast<int>(ib), x.t, x.q, x.u);
    } catch (const std::exception&) {
      continue;  // the integrator reports numerical failures itself
    }
    if (s < -kSofteningTolerance) {
      ValidityWarning w{ValidityKind::Softening, b.name, "", x.t, s, -kSofteningTolerance, ""};
      w.text = msg("t = ", x.t, ": body '", b.name, "': the effective modal stiffness K - d2T/deta2 has a negative eigenvalue (",
                   s, " of max K_ii): the centrifugal softening", b.second_order ? " of the second-order terms" : "",
                   " exceeds the elastic stiffness and no geometric stiffening is modelled, so the linear model is "
                   "unstable and diverges from here (unless gyroscopic coupling holds it); results are not valid. "
                   "Model geometric stiffening, or leave the second-order terms out");
      rep_.warnings.push_back(w);
    }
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
  if (kappa_s > rep_.condition_limit && !warned(ValidityKind::Conditioning, "")) {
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
