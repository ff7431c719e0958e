#pragma once
// The mutable state and the frame quantities computed from it.
//
// Names follow Drake's monogram notation: R_WB is the rotation of frame B in
// W (columns = B's axes in W), p_WB the position of B's origin from W's
// origin in W, w_WB_B the angular velocity of B in W expressed in B,
// v_WBo_B the velocity of B's origin in W expressed in B.
//
// State: t, q (size System::nq()), u (size System::nv()), laid out per body
// as in Layout (joint coordinates, then modal coordinates eta). Quaternion
// joints have nq = nv + 1; everything else nq = nv.
#include <Eigen/Core>

#include "multibody/system.hpp"

namespace fmbd::multibody {

struct State {
  double t = 0;
  VectorXd q;  ///< [nq] joint coordinates and eta
  VectorXd u;  ///< [nv] joint velocities and eta_dot
};

/// The initial state of the description: joint q0/u0 (identity quaternions
/// where not given), eta0/eta_dot0, prescribed joints at their t0 values.
State initial_state(const System& sys, double t0 = 0.0);

/// Offset of the unit quaternion within a joint's coordinates (spherical: 0,
/// free: 3 after the translation), -1 when the joint has none.
inline int quaternion_offset(const JointModel& j) {
  if (j.type == JointType::Spherical) return 0;
  if (j.type == JointType::Free) return 3;
  return -1;
}

/// Views of one body's modal coordinates and one joint's coordinates.
inline Eigen::Ref<const VectorXd> eta(const System& s, const VectorXd& q, int b) {
  return q.segment(s.layout.q_eta[b], s.bodies[b].nm);
}
inline Eigen::Ref<const VectorXd> eta_dot(const System& s, const VectorXd& u, int b) {
  return u.segment(s.layout.u_eta[b], s.bodies[b].nm);
}
inline Eigen::Ref<const VectorXd> joint_q(const System& s, const VectorXd& q, int j) {
  return q.segment(s.layout.q_joint[j], s.joints[j].nq);
}
inline Eigen::Ref<const VectorXd> joint_u(const System& s, const VectorXd& u, int j) {
  return u.segment(s.layout.u_joint[j], s.joints[j].nv);
}

/// Pose and velocity of a body frame B (at its undeformed inboard node q).
struct BodyFrame {
  Mat3 R_WB = Mat3::Identity();
  Vec3 p_WB = Vec3::Zero();
  Vec3 w_WB_B = Vec3::Zero();
  Vec3 v_WBo_B = Vec3::Zero();
};

/// Pose and velocity of a deformed interface node frame N (axes = body axes
/// rotated by the node's small rotation exp([phi_rot^T eta])).
struct NodeFrame {
  Mat3 R_WN = Mat3::Identity();
  Vec3 p_WN = Vec3::Zero();
  Vec3 w_WN_W = Vec3::Zero();
  Vec3 v_WN_W = Vec3::Zero();
  Vec3 deflection_B = Vec3::Zero();  ///< phi^T eta: elastic translation in body axes
  Vec3 rotation_B = Vec3::Zero();    ///< phi_rot^T eta: elastic small rotation in body axes
};

/// q_dot from u: identity except for quaternions, q_dot = 1/2 q (x) (0, w_M).
void q_dot_from_u(const System& sys, const VectorXd& q, const VectorXd& u, VectorXd& q_dot);

/// Overwrites the coordinates of prescribed joints with their values at t.
void apply_prescribed(const System& sys, double t, VectorXd& q, VectorXd& u);

/// Normalises every quaternion in q (the kinematics does so anyway; this keeps
/// the integrator's copy tidy after a step).
void normalize_quaternions(const System& sys, VectorXd& q);

}  // namespace fmbd::multibody
