// Recursive kinematics over a scalar T (double, or Dual for the bias terms).
#include "multibody/kinematics.hpp"

#include "core/errors.hpp"
#include "multibody/kinematics_math.hpp"

namespace fmbd::multibody {
namespace {

using namespace kin;

// The stiffening's second-order node displacement (body_inertia.hpp):
// x_a += -1/2 e^T K_a e and its rate xd_a += -(K_a e)^T ed.
template <class T>
void add_node_quadratic(const std::vector<MatrixXd>& Ks, const VX<T>& e, const MX<T>& ed, V3<T>& x, MX<T>& xd) {
  for (int a = 0; a < static_cast<int>(Ks.size()); ++a) {
    const VX<T> Ke = Ks[a].template cast<T>() * e;
    T q = T(0);
    for (int k = 0; k < e.size(); ++k) q += e(k) * Ke(k);
    x(a) -= T(0.5) * q;
    xd.row(a) -= Ke.transpose() * ed;
  }
}

// The elastic small rotation th and displacement u of interface itf of body b
// at q, with their rates per column of U (zero for a rigid body).
template <class T>
void interface_motion(const System& sys, int body, const InterfaceModel& itf, const VX<T>& q, const MX<T>& U,
                      V3<T>& th, V3<T>& u, MX<T>& thd, MX<T>& ud) {
  const BodyModel& b = sys.bodies[body];
  const int K = static_cast<int>(U.cols());
  th = V3<T>::Zero();
  u = V3<T>::Zero();
  thd = MX<T>::Zero(3, K);
  ud = MX<T>::Zero(3, K);
  if (b.nm == 0) return;
  const VX<T> e = q.segment(sys.layout.q_eta[body], b.nm);
  const MX<T> ed = U.middleRows(sys.layout.u_eta[body], b.nm);
  const MX<T> phr = itf.phi_rot.template cast<T>().transpose();
  const MX<T> ph = itf.phi.template cast<T>().transpose();
  th = phr * e;
  u = ph * e;
  thd = phr * ed;
  ud = ph * ed;
  if (b.geometric_stiffness && itf.has_stiffening()) {
    add_node_quadratic<T>(itf.KG_force, e, ed, u, ud);
    add_node_quadratic<T>(itf.KG_moment, e, ed, th, thd);
  }
}

template <class T>
struct Propagated {
  std::vector<M3<T>> R_WB;
  std::vector<V3<T>> p_WB;
  std::vector<MX<T>> W, V;  // [3, K] w_WB_B and v_WBo_B per column of U
};

// Poses at q and body velocities for each column of U ([nv, K]).
template <class T>
Propagated<T> propagate(const System& sys, const VX<T>& q, const MX<T>& U) {
  const int nb = static_cast<int>(sys.bodies.size());
  const int K = static_cast<int>(U.cols());
  const Layout& L = sys.layout;
  Propagated<T> out;
  out.R_WB.resize(nb);
  out.p_WB.resize(nb);
  out.W.resize(nb);
  out.V.resize(nb);
  for (int i = 0; i < nb; ++i) {
    const BodyModel& b = sys.bodies[i];
    const JointModel& j = sys.joints[i];
    M3<T> R_WF;
    V3<T> p_WF;
    MX<T> wF = MX<T>::Zero(3, K), vF = MX<T>::Zero(3, K);  // F' velocity in F' axes
    if (j.parent < 0) {
      R_WF = j.R_PF.template cast<T>();
      p_WF = j.p_WF.template cast<T>();
    } else {
      const int P = j.parent;
      const InterfaceModel& itf = sys.bodies[P].interfaces[j.parent_interface];
      V3<T> th, u;
      MX<T> thd, ud;
      interface_motion<T>(sys, P, itf, q, U, th, u, thd, ud);
      const M3<T> R_PF = exp_so3(th) * j.R_PF.template cast<T>();
      const V3<T> p_PF = itf.position.template cast<T>() + u;
      R_WF = out.R_WB[P] * R_PF;
      p_WF = out.p_WB[P] + out.R_WB[P] * p_PF;
      wF = R_PF.transpose() * (out.W[P] + jl_so3(th) * thd);
      vF = R_PF.transpose() * (out.V[P] - skew(p_PF) * out.W[P] + ud);
    }
    M3<T> R_FM;
    V3<T> p_FM;
    S6<T> S;
    const VX<T> qj = q.segment(L.q_joint[i], j.nq);
    joint_transform<T>(j, qj.data(), R_FM, p_FM, S);
    const MX<T> Uj = U.middleRows(L.u_joint[i], j.nv);
    const M3<T> R_WM = R_WF * R_FM;
    const V3<T> p_WM = p_WF + R_WF * p_FM;
    MX<T> wM, vM;
    if (j.nv > 0) {
      wM = R_FM.transpose() * (wF + S.topRows(3) * Uj);
      vM = R_FM.transpose() * (vF - skew(p_FM) * wF + S.bottomRows(3) * Uj);
    } else {
      wM = R_FM.transpose() * wF;
      vM = R_FM.transpose() * (vF - skew(p_FM) * wF);
    }
    V3<T> th, uq;
    MX<T> thd, uqd;
    interface_motion<T>(sys, i, b.interfaces[b.inboard], q, U, th, uq, thd, uqd);
    const M3<T> R_BM = exp_so3(th) * j.R_BM.template cast<T>();
    out.R_WB[i] = R_WM * R_BM.transpose();
    out.p_WB[i] = p_WM - out.R_WB[i] * uq;
    out.W[i] = R_BM * wM - jl_so3(th) * thd;
    out.V[i] = R_BM * vM + skew(uq) * out.W[i] - uqd;
  }
  return out;
}

}  // namespace

Mat3 rotation_exp(const Vec3& theta) { return kin::exp_so3<double>(theta); }
Mat3 left_jacobian(const Vec3& theta) { return kin::jl_so3<double>(theta); }
Mat3 quaternion_to_rotation(const Eigen::Vector4d& q) {
  return kin::quat_rotation<double>(q(0), q(1), q(2), q(3));
}

void update_kinematics(const System& sys, Workspace& ws, double t, const VectorXd& q_in,
                       const VectorXd& u_in, bool with_bias) {
  const int nb = static_cast<int>(sys.bodies.size());
  const int nv = sys.nv();
  FMBD_CHECK(q_in.size() == sys.nq() && u_in.size() == nv, "state size");
  VectorXd q = q_in, u = u_in;
  apply_prescribed(sys, t, q, u);
  q_dot_from_u(sys, q, u, ws.q_dot);
  ws.frames.resize(nb);
  ws.J.resize(nb);
  ws.Jdot_u.resize(nb);
  ws.x.resize(nb);
  auto fill = [&](int i, const Mat3& R, const Vec3& p, const MatrixXd& W, const MatrixXd& V) {
    const BodyModel& b = sys.bodies[i];
    MatrixXd& J = ws.J[i];
    J.setZero(6 + b.nm, nv);
    J.topRows(3) = V;
    J.middleRows(3, 3) = W;
    for (int k = 0; k < b.nm; ++k) J(6 + k, sys.layout.u_eta[i] + k) = 1.0;
    ws.x[i] = J * u;
    ws.frames[i].R_WB = R;
    ws.frames[i].p_WB = p;
    ws.frames[i].v_WBo_B = ws.x[i].head<3>();
    ws.frames[i].w_WB_B = ws.x[i].segment<3>(3);
  };
  if (!with_bias) {
    const auto pr = propagate<double>(sys, q, MatrixXd::Identity(nv, nv));
    for (int i = 0; i < nb; ++i) {
      fill(i, pr.R_WB[i], pr.p_WB[i], pr.W[i], pr.V[i]);
      ws.Jdot_u[i].setZero(6 + sys.bodies[i].nm);
    }
    return;
  }
  // J from a double pass over the unit velocities; Jdot u from a dual pass
  // with q + eps q_dot and the single column u (the eps part of J u at fixed u).
  const auto pr = propagate<double>(sys, q, MatrixXd::Identity(nv, nv));
  Eigen::Matrix<Dual, Eigen::Dynamic, 1> qd(q.size());
  for (int k = 0; k < q.size(); ++k) qd(k) = Dual(q(k), ws.q_dot(k));
  const Eigen::Matrix<Dual, Eigen::Dynamic, Eigen::Dynamic> ud = u.cast<Dual>();
  const auto pd = propagate<Dual>(sys, qd, ud);
  for (int i = 0; i < nb; ++i) {
    fill(i, pr.R_WB[i], pr.p_WB[i], pr.W[i], pr.V[i]);
    VectorXd& b = ws.Jdot_u[i];
    b.setZero(6 + sys.bodies[i].nm);
    for (int r = 0; r < 3; ++r) {
      b(r) = pd.V[i](r, 0).b;
      b(3 + r) = pd.W[i](r, 0).b;
    }
  }
}

namespace {
// x^T K x without a temporary.
double quadratic_form(const MatrixXd& K, const Eigen::Ref<const VectorXd>& x) {
  double q = 0;
  for (int l = 0; l < x.size(); ++l) q += x(l) * K.col(l).dot(x);
  return q;
}
}  // namespace

void node_deflection(const BodyModel& b, int iface, const Eigen::Ref<const VectorXd>& e, NodeDeflection& d) {
  FMBD_CHECK(iface >= 0 && iface < static_cast<int>(b.interfaces.size()), "interface index");
  const InterfaceModel& itf = b.interfaces[iface];
  d.du = itf.phi.transpose();
  d.dtheta = itf.phi_rot.transpose();
  d.u.setZero();
  d.theta.setZero();
  if (b.nm == 0 || !itf.moves) return;
  d.u.noalias() = d.du * e;
  d.theta.noalias() = d.dtheta * e;
  if (b.geometric_stiffness && itf.has_stiffening())
    for (int a = 0; a < 3; ++a) {
      // u_a -= 1/2 e^T K_a e, du_a -= (K_a e)^T: the second-order node displacement (body_inertia.hpp)
      d.du.row(a).noalias() -= (itf.KG_force[a] * e).transpose();
      d.dtheta.row(a).noalias() -= (itf.KG_moment[a] * e).transpose();
      d.u(a) -= 0.5 * quadratic_form(itf.KG_force[a], e);
      d.theta(a) -= 0.5 * quadratic_form(itf.KG_moment[a], e);
    }
}

NodeDeflection node_deflection(const BodyModel& b, int iface, const VectorXd& e) {
  NodeDeflection d;
  node_deflection(b, iface, e, d);
  return d;
}

void node_motion(const BodyModel& b, int iface, const Eigen::Ref<const VectorXd>& e,
                 const Eigen::Ref<const VectorXd>& ed, NodeMotion& m) {
  node_deflection(b, iface, e, m.d);
  m.u_dot.setZero();
  m.theta_dot.setZero();
  m.u_ddot0.setZero();
  m.theta_ddot0.setZero();
  if (b.nm == 0 || !b.interfaces[iface].moves) return;
  m.u_dot.noalias() = m.d.du * ed;
  m.theta_dot.noalias() = m.d.dtheta * ed;
  const InterfaceModel& itf = b.interfaces[iface];
  if (b.geometric_stiffness && itf.has_stiffening())
    for (int a = 0; a < 3; ++a) {  // d/dt (du eta_dot) at eta_ddot = 0: -(K_a eta_dot)^T eta_dot
      m.u_ddot0(a) = -quadratic_form(itf.KG_force[a], ed);
      m.theta_ddot0(a) = -quadratic_form(itf.KG_moment[a], ed);
    }
}

NodeFrame interface_frame(const System& sys, const Workspace& ws, const VectorXd& q,
                          const VectorXd& u, int body, int iface) {
  const BodyModel& b = sys.bodies[body];
  FMBD_CHECK(iface >= 0 && iface < static_cast<int>(b.interfaces.size()), "interface index");
  const InterfaceModel& itf = b.interfaces[iface];
  const BodyFrame& f = ws.frames[body];
  NodeFrame n;
  Vec3 thd = Vec3::Zero(), ud = Vec3::Zero();
  if (b.nm > 0) {
    const NodeDeflection d = node_deflection(b, iface, eta(sys, q, body));
    n.deflection_B = d.u;
    n.rotation_B = d.theta;
    ud = d.du * eta_dot(sys, u, body);
    thd = d.dtheta * eta_dot(sys, u, body);
  }
  const Vec3 r = itf.position + n.deflection_B;
  n.R_WN = f.R_WB * rotation_exp(n.rotation_B);
  n.p_WN = f.p_WB + f.R_WB * r;
  n.w_WN_W = f.R_WB * (f.w_WB_B + left_jacobian(n.rotation_B) * thd);
  n.v_WN_W = f.R_WB * (f.v_WBo_B + f.w_WB_B.cross(r) + ud);
  return n;
}

}  // namespace fmbd::multibody
