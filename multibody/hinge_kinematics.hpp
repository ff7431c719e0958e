#pragma once
// Order-n kinematics for the articulated-body recursion (articulated_body.hpp):
// per body its pose, its velocity x_c, its velocity-product acceleration
// Jdot_u_c, and the two blocks of its hinge map
//   x_c = Phi_c x_p + H_c z_c,   Phi_c = [X_c; 0],   H_c = [Hr_c; 0 I]
// (x = (v_WBo_B, w_WB_B, eta_dot), z_c = (joint rates, eta_dot_c); body_scratch.hpp),
// each from the body's own joint and the two nodes it spans, so that the cost
// is linear in the number of bodies (update_kinematics forms each body's full
// Jacobian J_c [6+NM, nv] instead; the two agree: J_c = Phi_c J_p + H_c E_c).
//
// With F' the joint frame on the deformed node p of the parent (R_PF' =
// exp([theta_p]) R_PF, r_p = position + u_p; kinematics.hpp), M' the joint's
// child frame on the deformed node q of body c (R_BM' = exp([theta_q]) R_BM),
// and the joint transform (R_FM, p_FM, motion subspace S = [S_w; S_v]):
//   v_F = R_PF'^T (v_p - [r_p]x w_p + du_p eta_dot_p),  w_F = R_PF'^T (w_p + J_l(theta_p) dtheta_p eta_dot_p)
//   R_BF = R_BM' R_FM^T
//   X_c  = [R_BF, -R_BF [p_FM]x + [u_q]x R_BF; 0, R_BF] G_F    (G_F: x_p -> (v_F, w_F))
//   Hr_c = joint columns [R_BF S_v + [u_q]x R_BF S_w; R_BF S_w],
//          modal columns [-[u_q]x J_l(theta_q) dtheta_q - du_q; -J_l(theta_q) dtheta_q]
// The velocity products follow from the same map over dual numbers: with q ->
// q + eps q_dot and x_p -> x_p + eps Jdot_u_p at fixed z_c, the eps part of x_c is
//   Jdot_u_c = Phi_c Jdot_u_p + Phi_dot_c x_p + H_dot_c z_c,
// exact and in O(1) per body (fixed-size duals; the nodes enter through their
// deflection, rate and, with stiffening, the second derivative at eta_ddot = 0).
#include "multibody/workspace.hpp"

namespace fmbd::multibody {

/// Fills ws.q, ws.u (prescribed joints applied at t), ws.q_dot, ws.frames,
/// ws.x, ws.Jdot_u and ws.hinges at (t, q, u). Allocates nothing once ws is made
/// (prescribed motions are user functions and may).
void hinge_kinematics(const System& sys, Workspace& ws, double t, const VectorXd& q, const VectorXd& u);

}  // namespace fmbd::multibody
