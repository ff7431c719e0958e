#pragma once
// The eta-dependent inertia of one flexible body, in one place (paper Eqs. 12,
// 15, 22): the equations of motion, the energy, the momentum and the
// diagnostics all call these functions.
//
// Kinetic energy of body b (Eq. 22 with integrals of phi itself about q), with
// x = (v, w, eta_dot) = (v_WBo_B, w_WB_B, eta_dot):
//   T = 1/2 m v.v + v.(w x s) + v.A eta_dot + 1/2 w.I w + w.H eta_dot + 1/2 eta_dot.mu eta_dot
//   s(eta) = m r_qc + alpha^T eta + ds(eta)          first moment about q, A = ds/deta
//   I(eta) = I_qR + sum (M_i + M_i^T) eta_i          [first order, Eqs. 12, 14-15]
//               + sum P_ik eta_i eta_k               [second order, Eq. 16]
//               + dI(eta)                            [geometric stiffening]
//   H(eta) = h^T + [sum_i Y_ik eta_i]_k              [first order, Eq. 21]
//               + dH(eta)                            [geometric stiffening]
//
// Geometric stiffening (paper Sec. IV.C, its refs. 6 and 17; Banerjee and
// Dickens 1990 for the load cases). The modal file holds K_c = Phi^T K_G(sigma_c)
// Phi for unit load cases c (modes/modal_file.hpp): the stress field of the
// body's own inertial loads for unit angular-velocity products w_a w_b, angular
// accelerations wdot_a and frame accelerations a_a, and of unit forces and
// moments at its interface nodes. Rather than adding sum_c lambda_c K_c eta to
// the modal equations with load factors lambda_c estimated from the motion
// (accelerations and joint reactions would then have to be guessed, lagged or
// iterated), the same terms are derived from a Lagrangian: each load case is
// given the second-order displacement field whose work against the unit load
// is -1/2 eta^T K_c eta (the foreshortening of the body under its deformation;
// for a beam exactly -1/2 int (u')^2 ds along the axis). Its contributions are
//   ds_a(eta)  = +1/2 eta^T K_accel_a eta            (frame accelerations)
//   dH[a, k]   = (K_alpha_a eta)_k                   (angular accelerations)
//   dI         = -sum_{a<=b} c_ab (eta^T K_omega_ab eta) (e_a e_b^T + e_b e_a^T) / 2,
//                c_aa = 1, c_ab = 1/2 (a != b)       (angular-velocity products)
// and, at each interface node p, the node's translation and rotation gain
//   u_p += -1/2 sum_a e_a eta^T K_force_a eta,  theta_p += -1/2 sum_a e_a eta^T K_moment_a eta
// (kinematics.hpp), so the force and moment an outboard joint transmits, or a
// node load applies, do work through them. Lagrange's equations then put into
// the modal equations exactly
//   [K + sum_ab w_a w_b K_omega_ab + sum_a wdot_a K_alpha_a + sum_a (a_q - g)_a K_accel_a
//      + sum_p sum_a (F_p,a K_force_p,a + T_p,a K_moment_p,a)] eta,
// with w, wdot, a_q the body frame's actual motion and F_p, T_p the actual
// force and moment on the body at node p (joint reactions included): every
// load factor comes from the solution, accelerations included, because the
// accelerations enter through the mass matrix (symmetric, as before) and the
// reactions through the kinematics of the outboard bodies. The same
// Lagrangian puts the matching terms into the rigid-body equations, so energy
// and momentum stay exactly conserved. The terms neglected are those of higher
// order in eta (e.g. 1/2 int |d/dt ds|^2 dm), as in any linear-elastic model
// with geometric stiffening.
#include "multibody/system.hpp"

namespace fmbd::multibody {

/// Index of the angular-velocity product (a, b), a <= b, in BodyModel::KG_omega:
/// xx, yy, zz, xy, yz, xz.
int omega_pair_index(int a, int b);

/// Stacks the kept integrals of b for matrix-vector evaluation (BodyModel::
/// M_stack, Y_axis, P_stack, KG_stack): build_system calls it once the terms are
/// chosen. P_ik is stored symmetrised, 1/4 (P_ik + P_ik^T + P_ki + P_ki^T): the
/// part that enters I(eta) = sym(sum P_ik eta_i eta_k) and dT/deta, so that
/// one stack serves the inertia, its rate and the gradient.
void prepare_inertia_terms(BodyModel& b);

/// Scratch of the in-place evaluations below, sized once per body (no heap
/// allocation per call).
struct InertiaScratch {
  VectorXd Pe, Ped;    ///< [9 NM] P_stack eta, P_stack eta_dot
  VectorXd KGe, KGed;  ///< [12 NM] KG_stack eta, KG_stack eta_dot
  VectorXd t;          ///< [NM]
  void resize(int nm);
};

/// The body's inertia at eta with its kept terms.
struct BodyInertia {
  Vec3 s = Vec3::Zero();  ///< first moment about q
  Mat3 I = Mat3::Zero();  ///< inertia dyadic about q, symmetric
  MatrixXd A;             ///< [3, NM] ds/deta, the translational-modal coupling (alpha^T at first)
  MatrixXd H;             ///< [3, NM] the rotational-modal coupling
};
BodyInertia body_inertia(const BodyModel& b, const VectorXd& eta);

/// Time derivatives along eta_dot (s_dot = A eta_dot).
struct BodyInertiaRate {
  Vec3 s = Vec3::Zero();
  Mat3 I = Mat3::Zero();
  MatrixXd A, H;
};

/// The inertia, its rate and dT/deta [NM] at x = (v, w, eta_dot) in one pass,
/// in place (out.A, out.H, rate.A, rate.H and dT sized by the caller, or
/// resized here once): what the right-hand side calls.
using ConstVecRef = Eigen::Ref<const VectorXd>;
void body_inertia_terms(const BodyModel& b, const ConstVecRef& eta, const ConstVecRef& eta_dot, const Vec3& v,
                        const Vec3& w, BodyInertia& out, BodyInertiaRate& rate, Eigen::Ref<VectorXd> dT,
                        InertiaScratch& s);

}  // namespace fmbd::multibody
