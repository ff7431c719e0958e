// Initial state, q_dot(q, u), prescribed joint values, quaternion hygiene.
#include "multibody/state.hpp"

#include "core/errors.hpp"

namespace fmbd::multibody {

void q_dot_from_u(const System& sys, const VectorXd& q, const VectorXd& u, VectorXd& q_dot) {
  const Layout& L = sys.layout;
  q_dot.resize(sys.nq());
  for (size_t i = 0; i < sys.bodies.size(); ++i) {
    const JointModel& j = sys.joints[i];
    const int qo = L.q_joint[i], uo = L.u_joint[i];
    const int qq = quaternion_offset(j);
    if (qq < 0) {
      q_dot.segment(qo, j.nq) = u.segment(uo, j.nv);
    } else {
      if (qq == 3) q_dot.segment<3>(qo) = u.segment<3>(uo);
      const int wo = uo + (qq == 3 ? 3 : 0);
      const double w0 = q(qo + qq);
      const Vec3 v = q.segment<3>(qo + qq + 1);
      const Vec3 w = u.segment<3>(wo);
      // q_dot = 1/2 q (x) (0, w_FM_M)
      q_dot(qo + qq) = -0.5 * v.dot(w);
      q_dot.segment<3>(qo + qq + 1) = 0.5 * (w0 * w + v.cross(w));
    }
    const int nm = sys.bodies[i].nm;
    q_dot.segment(L.q_eta[i], nm) = u.segment(L.u_eta[i], nm);
  }
}

void apply_prescribed(const System& sys, double t, VectorXd& q, VectorXd& u) {
  for (size_t i = 0; i < sys.joints.size(); ++i) {
    const JointModel& j = sys.joints[i];
    if (!j.prescribed) continue;
    const JointMotion m = j.prescribed(t);
    if (m.q.size() != j.nq || m.v.size() != j.nv || m.vdot.size() != j.nv)
      throw InputError::about("joint", j.name, msg("prescribed motion returned sizes (", m.q.size(), ", ",
                           m.v.size(), ", ", m.vdot.size(), "), expected ", j.nq, " each"));
    q.segment(sys.layout.q_joint[i], j.nq) = m.q;
    u.segment(sys.layout.u_joint[i], j.nv) = m.v;
  }
}

void normalize_quaternions(const System& sys, VectorXd& q) {
  for (size_t i = 0; i < sys.joints.size(); ++i) {
    const int qq = quaternion_offset(sys.joints[i]);
    if (qq < 0) continue;
    auto s = q.segment<4>(sys.layout.q_joint[i] + qq);
    const double n = s.norm();
    if (n > 0) s /= n;
  }
}

State initial_state(const System& sys, double t0) {
  State x{t0, sys.initial_q, sys.initial_u};
  apply_prescribed(sys, t0, x.q, x.u);
  return x;
}

}  // namespace fmbd::multibody
