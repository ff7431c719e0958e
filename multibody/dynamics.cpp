// Mass matrix and generalized forces by Boltzmann-Hamel body equations
// projected with the exact partial velocities (see dynamics.hpp).
#include "multibody/dynamics.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "fem/check.hpp"
#include "multibody/articulated_body.hpp"
#include "multibody/body_inertia.hpp"
#include "multibody/kinematics.hpp"

namespace fmbd::multibody {
namespace {


// Applied generalized force of one node load on its body, in body coordinates.
void add_node_load(const System& sys, const Workspace& ws, const VectorXd& q, const NodeLoadModel& l,
                   double scale, VectorXd& F) {
  const BodyModel& b = sys.bodies[l.body];
  const InterfaceModel& itf = b.interfaces[l.interface];
  const Mat3& R = ws.frames[l.body].R_WB;
  Vec3 f = scale * l.force, tau = scale * l.torque;
  if (l.frame == LoadFrame::World) {
    f = R.transpose() * f;
    tau = R.transpose() * tau;
  }
  Vec3 r = itf.position;
  if (b.nm > 0) {
    const NodeDeflection d = node_deflection(b, l.interface, eta(sys, q, l.body));
    r += d.u;
    F.segment(6, b.nm) += d.du.transpose() * f + d.dtheta.transpose() * (left_jacobian(d.theta).transpose() * tau);
  }
  F.head<3>() += f;
  F.segment<3>(3) += r.cross(f) + tau;
}

std::string likely_singularity_cause(const System& sys, const VectorXd& q) {
  std::string cause;
  for (size_t i = 0; i < sys.bodies.size(); ++i) {
    const BodyModel& b = sys.bodies[i];
    if (b.nm == 0) continue;
    // The rotational-modal coupling H mu^-1 H^T against the rigid inertia
    // (paper Sec. III.A: with cantilever modes H H^T -> I_0 as NM grows),
    // about the worst axis: the largest eigenvalue of (H mu^-1 H^T, I_q), the
    // fraction of the rigid inertia about that axis the modes span (a norm
    // ratio of the full 3x3 matrices would dilute one axis, e.g. a pin's, by
    // the others). Likewise alpha mu^-1 alpha^T against m.
    const MatrixXd Hmu = b.h.transpose() * b.mu.ldlt().solve(b.h);
    double ratio = Hmu.norm() / std::max(b.I_qR.norm(), 1e-300);
    if (Eigen::LLT<Mat3>(b.I_qR).info() == Eigen::Success)
      ratio = Eigen::GeneralizedSelfAdjointEigenSolver<Mat3>(Mat3(Hmu), b.I_qR, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
    const MatrixXd Amu = b.alpha.transpose() * b.mu.ldlt().solve(b.alpha);
    const double ratio_t = Eigen::SelfAdjointEigenSolver<Mat3>(Mat3(Amu), Eigen::EigenvaluesOnly).eigenvalues().maxCoeff() / b.mass;
    const double emax = eta(sys, q, static_cast<int>(i)).cwiseAbs().maxCoeff();
    cause += msg("; body '", b.name, "': ", b.nm, " modes span ", ratio, " of the rigid inertia and ", ratio_t,
                 " of the mass along the worst axis (h mu^-1 h^T against I_q, alpha mu^-1 alpha^T against m), max|eta| = ",
                 emax);
    if (ratio > 0.99 || ratio_t > 0.99)
      cause += " (modes clamped at the joint, e.g. many cantilever modes, nearly span the rigid motion "
               "the joint allows: use modes consistent with the joint, or fewer)";
  }
  return cause;
}

}  // namespace

MatrixXd body_mass_matrix(const BodyModel& b, const VectorXd& e) {
  const int n = 6 + b.nm;
  const BodyInertia in = body_inertia(b, e);
  MatrixXd Mb = MatrixXd::Zero(n, n);
  Mb.topLeftCorner<3, 3>() = b.mass * Mat3::Identity();
  Mb.block<3, 3>(0, 3) = -skew(in.s);
  Mb.block<3, 3>(3, 0) = skew(in.s);
  Mb.block<3, 3>(3, 3) = in.I;
  if (b.nm > 0) {
    Mb.block(0, 6, 3, b.nm) = in.A;
    Mb.block(6, 0, b.nm, 3) = in.A.transpose();
    Mb.block(3, 6, 3, b.nm) = in.H;
    Mb.block(6, 3, b.nm, 3) = in.H.transpose();
    Mb.bottomRightCorner(b.nm, b.nm) = b.mu;
  }
  return Mb;
}

void mass_matrix(const System& sys, Workspace& ws, double t, const VectorXd& q, MatrixXd& M) {
  update_kinematics(sys, ws, t, q, VectorXd::Zero(sys.nv()), false);
  VectorXd qe = q, ue = VectorXd::Zero(sys.nv());
  apply_prescribed(sys, t, qe, ue);
  M.setZero(sys.nv(), sys.nv());
  for (size_t i = 0; i < sys.bodies.size(); ++i) {
    const MatrixXd Mb = body_mass_matrix(sys.bodies[i], eta(sys, qe, static_cast<int>(i)));
    M.noalias() += ws.J[i].transpose() * Mb * ws.J[i];
  }
}

// r_b of dynamics.hpp, declared in articulated_body.hpp: the one formula both algorithms use.
VectorXd body_residual(const System& sys, const Workspace& ws, double t, const VectorXd& q, int i,
                       const MatrixXd& Mb) {
  const BodyModel& b = sys.bodies[i];
  const int nm = b.nm;
  const VectorXd e = eta(sys, q, i);
  const VectorXd& x = ws.x[i];
  const Vec3 v = x.head<3>(), w = x.segment<3>(3);
  const VectorXd ed = x.tail(nm);
  const VectorXd p = Mb * x;
  const Vec3 pv = p.head<3>(), pw = p.segment<3>(3);
  VectorXd r = VectorXd::Zero(6 + nm);  // F_b - (E_b without M_b x_dot's J u_dot part)
  // Mdot_b x (body_inertia.hpp: s_dot = A eta_dot)
  const BodyInertiaRate rate = body_inertia_rate(b, e, ed);
  VectorXd Mdx = VectorXd::Zero(6 + nm);
  Mdx.head<3>() = w.cross(rate.s) + rate.A * ed;
  Mdx.segment<3>(3) = rate.s.cross(v) + rate.I * w + rate.H * ed;
  if (nm > 0) Mdx.tail(nm) = rate.A.transpose() * v + rate.H.transpose() * w;
  r -= Mb * ws.Jdot_u[i] + Mdx;
  // gyroscopic (Hamel) terms
  r.head<3>() -= w.cross(pv);
  r.segment<3>(3) -= w.cross(pw) + v.cross(pv);
  // dT/deta, elastic and damping forces
  if (nm > 0) r.tail(nm) += kinetic_energy_gradient(b, e, v, w, ed) - b.K * e - b.D * ed;
  // gravity: the gradient of -g.(m p_WB + R_WB s(eta)), ds/deta = A
  if (sys.gravity_W.squaredNorm() > 0) {
    const Vec3 gB = ws.frames[i].R_WB.transpose() * sys.gravity_W;
    r.head<3>() += b.mass * gB;
    r.segment<3>(3) += Vec3(Mb.block<3, 3>(3, 0) * gB);  // the first-moment block [s]x: s x gB
    if (nm > 0) r.tail(nm) += Mb.block(6, 0, nm, 3) * gB;  // the block A^T = (ds/deta)^T
  }
  for (const NodeLoadModel& l : sys.node_loads)
    if (l.body == i) add_node_load(sys, ws, q, l, l.profile(t), r);
  return r;
}

void equations_of_motion(const System& sys, Workspace& ws, double t, const VectorXd& q_in,
                         const VectorXd& u_in) {
  update_kinematics(sys, ws, t, q_in, u_in, true);
  VectorXd q = q_in, u = u_in;
  apply_prescribed(sys, t, q, u);
  const int nv = sys.nv();
  ws.M.setZero(nv, nv);
  ws.f.setZero(nv);
  for (size_t ib = 0; ib < sys.bodies.size(); ++ib) {
    const int i = static_cast<int>(ib);
    const MatrixXd Mb = body_mass_matrix(sys.bodies[i], eta(sys, q, i));
    const VectorXd r = body_residual(sys, ws, t, q, i, Mb);
    ws.M.noalias() += ws.J[i].transpose() * Mb * ws.J[i];
    ws.f.noalias() += ws.J[i].transpose() * r;
  }
  for (const JointLoadModel& l : sys.joint_loads)
    ws.f.segment(sys.layout.u_joint[l.joint], sys.joints[l.joint].nv) += l.profile(t) * l.direction;
  ++ws.rhs_evaluations;
}

VectorXd free_dof_force(const System& sys, Workspace& ws, double t, const VectorXd& q, const VectorXd& u) {
  equations_of_motion(sys, ws, t, q, u);
  VectorXd F = ws.f;
  for (size_t j = 0; j < sys.joints.size(); ++j)
    if (sys.joints[j].prescribed)
      F.noalias() -= ws.M.middleCols(sys.layout.u_joint[j], sys.joints[j].nv) * sys.joints[j].prescribed(t).vdot;
  return F;
}

void forward_dynamics(const System& sys, Workspace& ws, double t, const VectorXd& q, const VectorXd& u,
                      VectorXd& u_dot) {
  // the order-n recursion solves the same equations (articulated_body.hpp); this one stays the reference
  if (sys.dynamics == DynamicsAlgorithm::Articulated) return articulated_forward_dynamics(sys, ws, t, q, u, u_dot);
  if (!q.allFinite() || !u.allFinite())
    throw NumericalError(msg("t = ", t, ": the state holds NaN or Inf (the integration diverged)"));
  equations_of_motion(sys, ws, t, q, u);
  const int nv = sys.nv();
  u_dot.setZero(nv);
  for (size_t j = 0; j < sys.joints.size(); ++j)
    if (sys.joints[j].prescribed)
      u_dot.segment(sys.layout.u_joint[j], sys.joints[j].nv) = sys.joints[j].prescribed(t).vdot;
  const std::vector<int>& F = sys.layout.free_dofs;
  const int nf = static_cast<int>(F.size());
  VectorXd rhs = ws.f - ws.M * u_dot;  // prescribed accelerations moved to the right
  MatrixXd Mff(nf, nf);
  VectorXd bf(nf);
  for (int a = 0; a < nf; ++a) {
    bf(a) = rhs(F[a]);
    for (int c = 0; c < nf; ++c) Mff(a, c) = ws.M(F[a], F[c]);
  }
  if (!Mff.allFinite() || !bf.allFinite())
    throw NumericalError(msg("t = ", t, ": the equations of motion hold NaN or Inf (state diverged)"));
  // Singularity is judged on the diagonally scaled matrix S M S, S = diag(M_ii)^-1/2:
  // its condition is independent of the units of the coordinates (a 100 slug
  // payload against modal masses of 1), and it is what Cholesky's accuracy
  // follows (van der Sluis); the raw condition would flag well-posed systems.
  VectorXd s(nf);
  for (int a = 0; a < nf; ++a) s(a) = Mff(a, a) > 0 ? 1.0 / std::sqrt(Mff(a, a)) : 1.0;
  const MatrixXd Ms = s.asDiagonal() * Mff * s.asDiagonal();
  Eigen::LLT<MatrixXd> llt(Ms);
  const double rc = llt.info() == Eigen::Success ? llt.rcond() : 0.0;
  ws.last_condition = rc > 0 ? 1.0 / rc : INFINITY;
  if (llt.info() != Eigen::Success || rc < 1.0 / kMaxMassCondition)
    throw NumericalError(msg("t = ", t, ": the mass matrix is ",
                             llt.info() != Eigen::Success ? "not positive definite" : "singular",
                             " (scaled condition ~ ", ws.last_condition, " > ", kMaxMassCondition, ")",
                             likely_singularity_cause(sys, q)));
  const VectorXd af = s.asDiagonal() * llt.solve(s.asDiagonal() * bf);
  for (int a = 0; a < nf; ++a) u_dot(F[a]) = af(a);
  if (!u_dot.allFinite()) throw NumericalError(msg("t = ", t, ": accelerations are NaN or Inf"));
}

VectorXd load_generalized_force(const System& sys, Workspace& ws, const VectorXd& q_in,
                                const std::string& name) {
  const int nv = sys.nv();
  VectorXd Q = VectorXd::Zero(nv);
  for (const JointLoadModel& l : sys.joint_loads)
    if (l.name == name) {
      Q.segment(sys.layout.u_joint[l.joint], sys.joints[l.joint].nv) = l.direction;
      return Q;
    }
  for (const NodeLoadModel& l : sys.node_loads)
    if (l.name == name) {
      update_kinematics(sys, ws, 0.0, q_in, VectorXd::Zero(nv), false);
      VectorXd F = VectorXd::Zero(6 + sys.bodies[l.body].nm);
      add_node_load(sys, ws, q_in, l, 1.0, F);
      return ws.J[l.body].transpose() * F;
    }
  throw InputError(msg("input '", name, "': no joint or node load has that name"));
}

}  // namespace fmbd::multibody
