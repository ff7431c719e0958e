// Energy and momentum of the model with its kept terms (see energy.hpp).
#include "multibody/energy.hpp"

#include "multibody/body_inertia.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/hinge_kinematics.hpp"
#include "multibody/kinematics.hpp"

namespace fmbd::multibody {

Energy energy(const System& sys, Workspace& ws, double t, const VectorXd& q_in, const VectorXd& u_in) {
  hinge_kinematics(sys, ws, t, q_in, u_in);  // poses and x, O(n); ws.q has the prescribed joints applied
  const VectorXd& q = ws.q;
  Energy E;
  for (size_t ib = 0; ib < sys.bodies.size(); ++ib) {
    const int i = static_cast<int>(ib);
    const BodyModel& b = sys.bodies[i];
    const VectorXd e = eta(sys, q, i);
    const VectorXd& x = ws.x[i];
    E.kinetic += 0.5 * x.dot(body_mass_matrix(b, e) * x);
    if (b.nm > 0) E.strain += 0.5 * e.dot(b.K * e);
    const Vec3 s = body_inertia(b, e).s;  // first moment with its kept terms
    E.gravity -= sys.gravity_W.dot(b.mass * ws.frames[i].p_WB + ws.frames[i].R_WB * s);
  }
  return E;
}

Momentum momentum(const System& sys, Workspace& ws, double t, const VectorXd& q_in, const VectorXd& u_in) {
  hinge_kinematics(sys, ws, t, q_in, u_in);
  const VectorXd& q = ws.q;
  Momentum P;
  for (size_t ib = 0; ib < sys.bodies.size(); ++ib) {
    const int i = static_cast<int>(ib);
    const VectorXd p = body_mass_matrix(sys.bodies[i], eta(sys, q, i)) * ws.x[i];
    const Mat3& R = ws.frames[i].R_WB;
    const Vec3 L = R * p.head<3>();
    P.linear_W += L;
    P.angular_W += ws.frames[i].p_WB.cross(L) + R * p.segment<3>(3);
  }
  return P;
}

}  // namespace fmbd::multibody
