// Linearisation: exact M, finite-difference K and C, generalized eigenproblem.
#include "multibody/linearize.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/errors.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/kinematics.hpp"

namespace fmbd::multibody {
namespace {

// q perturbed by eps along velocity DOF `dof` (a tangent direction).
VectorXd perturb(const System& sys, const VectorXd& q, int dof, double eps) {
  VectorXd p = q;
  const Layout& L = sys.layout;
  for (size_t i = 0; i < sys.bodies.size(); ++i) {
    const JointModel& j = sys.joints[i];
    const int k = dof - L.u_joint[i];
    if (k >= 0 && k < j.nv) {
      const int qo = L.q_joint[i];
      int qq = -1, rot = -1;
      if (j.type == JointType::Spherical) { qq = qo; rot = k; }
      if (j.type == JointType::Free) {
        if (k < 3) p(qo + k) += eps; else { qq = qo + 3; rot = k - 3; }
      }
      if (j.type == JointType::Axes) p(qo + k) += eps;
      if (qq >= 0) {
        // q (x) (cos(eps/2), sin(eps/2) e_rot): a rotation by eps about M's axis
        const Eigen::Quaterniond a(p(qq), p(qq + 1), p(qq + 2), p(qq + 3));
        const Eigen::Quaterniond b(Eigen::AngleAxisd(eps, Vec3::Unit(rot)));
        const Eigen::Quaterniond c = a * b;
        p(qq) = c.w(); p(qq + 1) = c.x(); p(qq + 2) = c.y(); p(qq + 3) = c.z();
      }
      return p;
    }
    const int m = dof - L.u_eta[i];
    if (m >= 0 && m < sys.bodies[i].nm) {
      p(L.q_eta[i] + m) += eps;
      return p;
    }
  }
  FMBD_CHECK(false, "dof out of range");
  return p;
}

}  // namespace

Linearization linearize(const System& sys, const State& x_in, const std::vector<std::string>& inputs) {
  Linearization lin;
  State x = x_in;
  apply_prescribed(sys, x.t, x.q, x.u);
  Workspace ws(sys);
  lin.dofs = sys.layout.free_dofs;
  const int n = static_cast<int>(lin.dofs.size());
  for (size_t i = 0; i < sys.bodies.size(); ++i) {
    for (int k = 0; k < sys.joints[i].nv; ++k)
      if (!sys.joints[i].prescribed) lin.dof_names.push_back(msg(sys.joints[i].name, ":", k));
    for (int k = 0; k < sys.bodies[i].nm; ++k) lin.dof_names.push_back(msg(sys.bodies[i].name, ":eta_", k + 1));
  }
  MatrixXd Mfull;
  mass_matrix(sys, ws, x.t, x.q, Mfull);
  lin.M.resize(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) lin.M(a, b) = Mfull(lin.dofs[a], lin.dofs[b]);
  // K = -dF/dq and C = -dF/du, central differences, F = f - M(q) u_dot_p
  // (dynamics.hpp): a prescribed acceleration of a frame loads the bodies it
  // carries, and its dM/dq part stiffens or softens them.
  auto force = [&](const VectorXd& q, const VectorXd& u) { return free_dof_force(sys, ws, x.t, q, u); };
  lin.K.resize(n, n);
  lin.C.resize(n, n);
  for (int b = 0; b < n; ++b) {
    const int d = lin.dofs[b];
    const double hq = kFiniteDifferenceStep;
    const VectorXd fp = force(perturb(sys, x.q, d, hq), x.u);
    const VectorXd fm = force(perturb(sys, x.q, d, -hq), x.u);
    const double hu = kFiniteDifferenceStep * std::max(1.0, std::abs(x.u(d)));
    VectorXd up = x.u, um = x.u;
    up(d) += hu;
    um(d) -= hu;
    const VectorXd gp = force(x.q, up);
    const VectorXd gm = force(x.q, um);
    for (int a = 0; a < n; ++a) {
      lin.K(a, b) = -(fp(lin.dofs[a]) - fm(lin.dofs[a])) / (2 * hq);
      lin.C(a, b) = -(gp(lin.dofs[a]) - gm(lin.dofs[a])) / (2 * hu);
    }
  }
  lin.method = msg("M exact; K = -df/dq and C = -df/du by central differences (step ", kFiniteDifferenceStep,
                   ", q in its tangent space), at the given state with prescribed joints at their values and rates there, held ",
                   "(a steady spin: rotating-body frequencies directly) and their accelerations applied; the free DOFs' M(q) u_dot "
                   "terms neglected (u_dot = 0 assumed)");
  const double kn = lin.K.norm();
  lin.stiffness_asymmetry = kn > 0 ? (lin.K - lin.K.transpose()).norm() / kn : 0.0;
  if (n > 0) {
    Eigen::SelfAdjointEigenSolver<MatrixXd> me(lin.M, Eigen::EigenvaluesOnly);
    const double lmin = me.eigenvalues()(0), lmax = me.eigenvalues()(n - 1);
    lin.mass_condition = lmin > 0 ? lmax / lmin : INFINITY;
    if (!(lmin > 0))
      throw NumericalError(msg("linearize at t = ", x.t, ": the mass matrix is not positive definite (smallest eigenvalue ",
                               lmin, ")"));
    const MatrixXd Ks = 0.5 * (lin.K + lin.K.transpose());
    Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> ge(Ks, lin.M);
    if (ge.info() != Eigen::Success) throw NumericalError(msg("linearize at t = ", x.t, ": eigen solution failed"));
    lin.omega2 = ge.eigenvalues();
    lin.modes = ge.eigenvectors();
    lin.frequencies_hz = lin.omega2.cwiseMax(0.0).cwiseSqrt() / (2 * M_PI);
    const double scale = lin.omega2.cwiseAbs().maxCoeff();
    for (int i = 0; i < n; ++i)
      if (lin.omega2(i) < -kUnstableTolerance * scale) lin.unstable.push_back(i);
  }
  std::vector<std::string> names = inputs;
  if (names.empty()) {
    for (const auto& l : sys.joint_loads) names.push_back(l.name);
    for (const auto& l : sys.node_loads) names.push_back(l.name);
  }
  lin.input_names = names;
  lin.B.setZero(n, names.size());
  for (size_t c = 0; c < names.size(); ++c) {
    const VectorXd Q = load_generalized_force(sys, ws, x.q, names[c]);
    for (int a = 0; a < n; ++a) lin.B(a, c) = Q(lin.dofs[a]);
  }
  lin.influence = n > 0 ? MatrixXd(lin.modes.transpose() * lin.B) : MatrixXd();
  return lin;
}

}  // namespace fmbd::multibody
