// Articulated-body forward dynamics of the flexible tree: one backward and one
// forward flat loop over the bodies (the equations are in articulated_body.hpp).
#include "multibody/articulated_body.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "fem/check.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/kinematics.hpp"

namespace fmbd::multibody {
namespace {


// Per-body quantities of the recursion (articulated_body.hpp's symbols).
struct Block {
  MatrixXd I;                  // I_c [6+NM, 6+NM], articulated inertia before the projection on z_F
  VectorXd p;                  // p_c [6+NM]
  MatrixXd Phi;                // Phi_c [6+NM, 6+NM_p] (empty at a root)
  int z0 = 0, nP = 0, nF = 0;  // z_c starts at u[z0]: nP prescribed rates, then nF free rates
  VectorXd zdot_P, Q_F;
  MatrixXd U;                // I_c H_F
  VectorXd s;                // diagonal scaling of D
  Eigen::LLT<MatrixXd> llt;  // of diag(s) D diag(s)
  VectorXd y;                // J_c u_dot
};

// D^-1 X through the scaled factorisation.
MatrixXd solve_D(const Block& B, const MatrixXd& X) { return B.s.asDiagonal() * B.llt.solve(B.s.asDiagonal() * X); }

// Phi_c: the parent's body velocity x_p -> the child's rigid velocity at z_c = 0.
MatrixXd parent_map(const System& sys, const Workspace& ws, const VectorXd& q, int c) {
  const JointModel& j = sys.joints[c];
  const int P = j.parent;
  const BodyModel& pb = sys.bodies[P];
  const BodyFrame& fp = ws.frames[P];
  const BodyFrame& fc = ws.frames[c];
  const NodeDeflection d = node_deflection(pb, j.parent_interface, eta(sys, q, P));
  const Mat3 R_PF = rotation_exp(d.theta) * j.R_PF;
  const Vec3 r = pb.interfaces[j.parent_interface].position + d.u;
  MatrixXd G = MatrixXd::Zero(6, 6 + pb.nm);  // rows: v_F, w_F in F' axes
  G.block<3, 3>(0, 0) = R_PF.transpose();
  G.block<3, 3>(0, 3) = -R_PF.transpose() * skew(r);
  G.block<3, 3>(3, 3) = R_PF.transpose();
  if (pb.nm > 0) {
    G.block(0, 6, 3, pb.nm) = R_PF.transpose() * d.du;
    G.block(3, 6, 3, pb.nm) = R_PF.transpose() * left_jacobian(d.theta) * d.dtheta;
  }
  const Mat3 R_WF = fp.R_WB * R_PF;
  const Vec3 p_WF = fp.p_WB + fp.R_WB * r;
  const Mat3 R_FB = R_WF.transpose() * fc.R_WB;
  const Vec3 p_FB = R_WF.transpose() * (fc.p_WB - p_WF);
  MatrixXd Phi = MatrixXd::Zero(6 + sys.bodies[c].nm, 6 + pb.nm);
  Phi.topRows(3) = R_FB.transpose() * (G.topRows(3) - skew(p_FB) * G.bottomRows(3));
  Phi.middleRows(3, 3) = R_FB.transpose() * G.bottomRows(3);
  return Phi;
}

}  // namespace

void articulated_forward_dynamics(const System& sys, Workspace& ws, double t, const VectorXd& q_in,
                                  const VectorXd& u_in, VectorXd& u_dot) {
  if (!q_in.allFinite() || !u_in.allFinite())
    throw NumericalError(msg("t = ", t, ": the state holds NaN or Inf (the integration diverged)"));
  update_kinematics(sys, ws, t, q_in, u_in, true);
  VectorXd q = q_in, u = u_in;
  apply_prescribed(sys, t, q, u);
  const int nb = static_cast<int>(sys.bodies.size());
  const Layout& L = sys.layout;
  u_dot.setZero(sys.nv());
  std::vector<Block> blk(nb);
  for (int c = 0; c < nb; ++c) {
    const BodyModel& b = sys.bodies[c];
    const JointModel& j = sys.joints[c];
    Block& B = blk[c];
    FMBD_CHECK(L.u_eta[c] == L.u_joint[c] + j.nv, "joint and modal rates of a body are contiguous in u");
    B.I = body_mass_matrix(b, eta(sys, q, c));
    B.p = -body_residual(sys, ws, t, q, c, B.I);
    if (j.parent >= 0) B.Phi = parent_map(sys, ws, q, c);
    B.z0 = L.u_joint[c];
    B.nP = j.prescribed ? j.nv : 0;
    B.nF = j.nv + b.nm - B.nP;
    if (B.nP > 0) B.zdot_P = j.prescribed(t).vdot;
    B.Q_F = VectorXd::Zero(B.nF);
  }
  for (const JointLoadModel& l : sys.joint_loads) {
    Block& B = blk[l.joint];
    if (B.nP == 0) B.Q_F.head(sys.joints[l.joint].nv) += l.profile(t) * l.direction;
  }
  for (int c = 0; c < nb; ++c) {
    const Block& B = blk[c];
    if (!B.I.allFinite() || !B.p.allFinite() || !B.Q_F.allFinite() || (B.nP > 0 && !B.zdot_P.allFinite()))
      throw NumericalError(msg("t = ", t, ": the equations of motion of body '", sys.bodies[c].name,
                               "' hold NaN or Inf (state diverged)"));
  }
  ws.last_condition = 1;
  // backward pass: articulated inertias and biases, leaves to root
  for (int c = nb - 1; c >= 0; --c) {
    Block& B = blk[c];
    const auto H = ws.J[c].middleCols(B.z0, B.nP + B.nF);
    const auto H_P = H.leftCols(B.nP);
    const auto H_F = H.rightCols(B.nF);
    MatrixXd Ia = B.I;
    VectorXd pa = B.p;
    if (B.nP > 0) pa.noalias() += B.I * (H_P * B.zdot_P);
    if (B.nF > 0) {
      B.U.noalias() = B.I * H_F;
      const MatrixXd D = H_F.transpose() * B.U;
      // the scaling of forward_dynamics: condition independent of the units of z
      B.s.resize(B.nF);
      for (int a = 0; a < B.nF; ++a) B.s(a) = D(a, a) > 0 ? 1.0 / std::sqrt(D(a, a)) : 1.0;
      B.llt.compute(B.s.asDiagonal() * D * B.s.asDiagonal());
      const double rc = B.llt.info() == Eigen::Success ? B.llt.rcond() : 0.0;
      const double cond = rc > 0 ? 1.0 / rc : INFINITY;
      ws.last_condition = std::max(ws.last_condition, cond);
      if (B.llt.info() != Eigen::Success || rc < 1.0 / kMaxMassCondition) {
        const BodyModel& b = sys.bodies[c];
        throw NumericalError(
            msg("t = ", t, ": the articulated inertia of body '", b.name, "' on its ", B.nF, " free rates (joint '",
                sys.joints[c].name, "' and its ", b.nm, " modes) is ",
                B.llt.info() != Eigen::Success ? "not positive definite" : "singular", " (scaled condition ~ ", cond,
                " > ", kMaxMassCondition, "): likely no inertia about or along a joint axis (a massless or point-mass ",
                "body and subtree), or modes clamped at the joint that nearly span the rigid motion the joint allows "
                "(use modes consistent with the joint, or fewer)"));
      }
      const VectorXd g = solve_D(B, B.Q_F - H_F.transpose() * B.p);  // D^-1 (Q_F - H_F^T p_c)
      pa.noalias() += B.U * g;
      if (sys.joints[c].parent >= 0) {
        const MatrixXd DiUt = solve_D(B, B.U.transpose());
        Ia.noalias() -= B.U * DiUt;
        if (B.nP > 0)
          pa.noalias() -= B.U * (DiUt * (H_P * B.zdot_P));  // Ia H_P z_dot_P = I H_P z_dot_P - U D^-1 U^T (.)
      }
    }
    const int P = sys.joints[c].parent;
    if (P >= 0) {
      blk[P].I.noalias() += B.Phi.transpose() * Ia * B.Phi;
      blk[P].p.noalias() += B.Phi.transpose() * pa;
    }
  }
  // forward pass: hinge accelerations and body accelerations y_c = J_c u_dot, root to leaves
  for (int c = 0; c < nb; ++c) {
    Block& B = blk[c];
    const auto H = ws.J[c].middleCols(B.z0, B.nP + B.nF);
    const int P = sys.joints[c].parent;
    VectorXd cc = P >= 0 ? VectorXd(B.Phi * blk[P].y) : VectorXd::Zero(B.I.rows());
    if (B.nP > 0) {
      cc.noalias() += H.leftCols(B.nP) * B.zdot_P;
      u_dot.segment(B.z0, B.nP) = B.zdot_P;
    }
    B.y = cc;
    if (B.nF > 0) {
      const auto H_F = H.rightCols(B.nF);
      const VectorXd rhs = B.Q_F - B.U.transpose() * cc - H_F.transpose() * B.p;
      const VectorXd zF = solve_D(B, rhs);
      u_dot.segment(B.z0 + B.nP, B.nF) = zF;
      B.y.noalias() += H_F * zF;
    }
  }
  if (!u_dot.allFinite()) throw NumericalError(msg("t = ", t, ": accelerations are NaN or Inf"));
  ++ws.rhs_evaluations;
}

}  // namespace fmbd::multibody
