#pragma once
// Mutable per-evaluation caches for one System (Pinocchio's Data, Drake's
// cache): body frames, velocity Jacobians and bias accelerations. Make one per
// thread; every algorithm takes it by non-const reference.
#include <Eigen/Core>
#include <vector>

#include "multibody/body_scratch.hpp"
#include "multibody/state.hpp"

namespace fmbd::multibody {

struct Workspace {
  explicit Workspace(const System& sys);
  std::vector<BodyFrame> frames;   ///< per body, after update_kinematics
  /// Per body: J [6+NM, nv] maps u to x = (v_WBo_B, w_WB_B, eta_dot) exactly;
  /// Jdot_u [6+NM] = (dJ/dt) u, the velocity-product part of x_dot.
  std::vector<MatrixXd> J;
  std::vector<VectorXd> Jdot_u;
  std::vector<VectorXd> x;         ///< J u
  VectorXd q_dot;                  ///< [nq]
  VectorXd q, u;                   ///< [nq], [nv]: the state with the prescribed joints applied
  VectorXd state_q, state_u, state_u_dot;  ///< state_derivative's split of x = (q, u) and its u_dot
  std::vector<HingeKinematics> hinges;   ///< per body, after hinge_kinematics
  std::vector<ArticulatedBlock> blocks;  ///< per body, the order-n recursion's scratch
  // scratch for dynamics
  MatrixXd M;                      ///< [nv, nv]
  VectorXd f;                      ///< [nv]
  long rhs_evaluations = 0;
  double last_condition = 0;       ///< 1-norm condition estimate of the last mass matrix, diagonally scaled
};

}  // namespace fmbd::multibody
