#pragma once
// Recursive kinematics of the tree (paper Eqs. 2-6) with exact node rotations.
//
// For body b with parent P and joint frames F (on P's deformed node p) and M
// (on b's deformed inboard node q):
//   R_PF' = exp([phi_rot_p^T eta_P]) R_PF,  p_PF' = r_p + phi_p^T eta_P
//   (with geometric stiffening each node also carries its second-order part
//   -1/2 eta^T K eta per axis, body_inertia.hpp; node_deflection below)
//   X_FM(q_j) from the joint (translations, then the rotation sequence)
//   R_BM' = exp([phi_rot_q^T eta_b]) R_BM,  p_BM' = phi_q^T eta_b
//   X_WB = X_WP X_PF' X_FM X_BM'^{-1}
// Velocities follow by exact differentiation (the angular velocity of
// exp([theta]) is J_l(theta) theta_dot, J_l the left Jacobian of SO(3)).
// The bias Jdot u is obtained by forward-mode differentiation of the same
// code along q_dot (a dual number), so it is exact and consistent with J.
#include "core/so3.hpp"
#include "multibody/workspace.hpp"

namespace fmbd::multibody {

/// Fills ws.frames, ws.J, ws.x, ws.q_dot and (when with_bias) ws.Jdot_u at
/// (t, q, u). Prescribed joints take their values at t (q, u are not changed).
void update_kinematics(const System& sys, Workspace& ws, double t, const VectorXd& q,
                       const VectorXd& u, bool with_bias = true);

/// Deflection of interface `iface` of body b at eta (NodeDeflection,
/// body_scratch.hpp).
NodeDeflection node_deflection(const BodyModel& b, int iface, const VectorXd& eta);
/// The same in place (d.du, d.dtheta keep their storage: no allocation once sized).
void node_deflection(const BodyModel& b, int iface, const Eigen::Ref<const VectorXd>& eta, NodeDeflection& d);
/// The deflection and its motion along eta_dot (NodeMotion) in place.
void node_motion(const BodyModel& b, int iface, const Eigen::Ref<const VectorXd>& eta,
                 const Eigen::Ref<const VectorXd>& eta_dot, NodeMotion& m);

/// Pose and velocity of the deformed interface node `iface` of `body`; needs
/// update_kinematics at the same q, u.
NodeFrame interface_frame(const System& sys, const Workspace& ws, const VectorXd& q,
                          const VectorXd& u, int body, int iface);

using core::skew;  // skew(a) b = a x b

/// exp([theta]) (Rodrigues) and the left Jacobian J_l(theta); series near 0.
Mat3 rotation_exp(const Vec3& theta);
Mat3 left_jacobian(const Vec3& theta);

/// Rotation matrix of a quaternion (w, x, y, z), normalised first.
Mat3 quaternion_to_rotation(const Eigen::Vector4d& q);

}  // namespace fmbd::multibody
