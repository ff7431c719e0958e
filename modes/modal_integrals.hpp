#pragma once
// Modal integrals of a mode set about the inboard node q (paper Eqs. 13-21,
// with phi_i itself as ../shared/spec/modal-file.md defines them).
//
// Zeroth order from the body's FE mass matrix M (so they agree exactly with the
// eigen solution): with T_a the rigid translation along a and R_a the rigid
// rotation about a through q, m = T^T M T, m r_qc from T^T M R, I_q = R^T M R,
// alpha = Phi^T M T, h = Phi^T M R, modal mass Phi^T M Phi, stiffness Phi^T K Phi.
// Rotary inertia of sections, shells and concentrated masses enters through M.
//
// First and second order by element quadrature of the fields the mass matrix
// interpolates (4-point Gauss per beam, the shell's own rule; concentrated
// masses at their centres; lumped masses at nodes), as two parts.
//
// Translational part, of the field u = sum phi_i eta_i (Eq. 9):
//   M_i  = int [ (rho . phi_i) U - rho phi_i ] dm        (14)
//   Y_ik = int phi_i x phi_k dm                          (21)
//   P_ik = int [ (phi_i . phi_k) U - phi_i phi_k ] dm    (16)
// The centre of a concentrated mass is a point of this field: it moves with
// u_n + theta_n x d (d its offset from node n), as in fem::point_mass_matrix.
//
// Rotary part. A material element with inertia J about its own centre (3x3,
// body axes) turns by the small rotation theta(r) = sum theta_i(r) eta_i of the
// element's own rotation interpolation (theta_i = phi_rot,i): beam sections
// J = R_e^T rho diag(Iy + Iz, Iy, Iz) R_e per length with the rotations the
// consistent beam mass interpolates (linear torsion, the Timoshenko/Hermite
// bending rotations of Przemieniecki eq. 11.42); shell fibres
// J = rho t^3/12 (U - e3 e3^T) per area with the nodal rotations bilinear
// (linear) as in the shell mass; concentrated masses J = I_c with theta_n;
// lumped: the nodal inertias of the lumped mass with the nodal rotations. So
// int theta_i^T J theta_k is exactly the rotary part of Phi^T M Phi.
// With R = exp([theta]), [theta] = A, its inertia in body axes is
//   R J R^T = J + (A J - J A) + 1/2 (A^2 J + J A^2) - A J A + O(eta^3),
// and its angular velocity in body axes is w + J_l(theta) theta_dot with the
// left Jacobian J_l = U + A/2 + O(eta^2). Its kinetic energy
//   1/2 (w + J_l theta_dot) . R J R^T (w + J_l theta_dot)
// holds three kinds of terms:
//  * 1/2 w . R J R^T w adds to I_q(eta) (12). First order: (M_i + M_i^T) must
//    gain [theta_i] J - J [theta_i] (symmetric); second order, summed over i, k:
//      P_ik += int { 1/2 ([theta_i][theta_k] J + J [theta_k][theta_i]) - [theta_i] J [theta_k] }
//    (so P_ik^T = P_ki, as for the translational part, and tr P_ik gains 0:
//    tr P_ik / 2 stays the translational int phi_i . phi_k dm).
//    The skew part of M_i never enters I_q; it is chosen so that, as for the
//    translational part, vee(M_i - M_i^T) is the whole h_i (20):
//      M_i += int { 1/2 ([theta_i] J - J [theta_i]) + 1/2 [J theta_i]x }.
//  * w . R J R^T J_l theta_dot adds to H(eta) (Eq. 22's h and Y). Zeroth order
//    int J theta_k is in h_k through M; first order, (J + A J - J A/2) theta_dot:
//      Y_ik += int { theta_i x (J theta_k) - 1/2 J (theta_i x theta_k) }.
//  * 1/2 theta_dot . J_l^T R J R^T J_l theta_dot = 1/2 theta_dot . (J + (A J - J A)/2
//    + O(eta^2)) theta_dot: the modal mass depends on eta at first order. It is
//    neglected, consistent with the format's constant mu (17): that term is
//    cubic in the elastic coordinates alone (eta eta_dot eta_dot) and does not
//    involve the body's rotation w, the same order as the cubic strain energy
//    (geometric nonlinearity) that the linear modal stiffness already leaves
//    out; keeping one without the other would not raise the order of the
//    elastic equations.
// Also neglected: O(eta^3) in I_q and O(eta^2) in H (the format stops at P and
// Y), and the second-order displacement 1/2 theta_n x (theta_n x d) of a
// concentrated mass's centre on a rigid attachment, which is the
// foreshortening every point of the linear field (9) leaves out (it would
// need an eta-dependent alpha and first moment, which Eq. 22 does not have).
// Exactness: with these, I_q(eta) equals int [(p.p) U - p p^T] dm + sum R J R^T
// (p = rho + u, u linear in eta) to O(eta^3), and H(eta) eta_dot its angular
// momentum coupling to O(eta^2 eta_dot) (tests/modes/rotary_integrals_test.cpp).
#include <Eigen/Core>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/model.hpp"
#include "modes/modal_file.hpp"

namespace fmbd::modes {

/// Rows of full-DOF modes by node: node n's six DOFs are rows
/// 6 n..6 n+5 of Phi, or, with `node_row`, rows node_row[n].. (a rank's share
/// of the modes: only the nodes of its elements).
struct ModeRows {
  const Eigen::MatrixXd& Phi;
  const std::vector<int>* node_row = nullptr;
  int cols() const { return static_cast<int>(Phi.cols()); }
  auto at(int node, int offset, int count) const {
    return Phi.middleRows((node_row ? (*node_row)[node] : 6 * node) + offset, count);
  }
};

/// Fills /rigid, /modes (modal_mass, modal_stiffness), /zeroth, /first, /second
/// of `out` from full-DOF modes Phi (num_dofs x NM). K and M are the body's
/// own matrices (no augmentation). q_node is the inboard node index.
/// /first and /second include the rotary terms (first/second_includes_rotary).
void compute_modal_integrals(const fem::Model& model, const fem::SparseMatrix& K, const fem::SparseMatrix& M,
                             fem::MassFormulation form, const Eigen::MatrixXd& Phi, int q_node, ModalData& out);

/// What compute_modal_integrals computes, as sums over element items that
/// can be added across the ranks of a distributed run: the zeroth order from
/// the element matrices (G = R^T M R, Phi^T M R, Phi^T M Phi, Phi^T K Phi,
/// sum_e over fem::visit_elements' items, in place of the assembled K and M)
/// and /first, /second by the same quadrature as compute_modal_integrals
/// (higher.M, Y, P). Sums over a partition of the items, finished by
/// finish_modal_integrals, equal compute_modal_integrals to round-off.
struct ModalIntegralSums {
  Eigen::Matrix<double, 6, 6> G;
  Eigen::MatrixXd PhiMR, modal_mass, modal_stiffness;
  ModalData higher;  ///< M, Y, P only
  std::vector<double> pack() const;  ///< every value, for MPI_Reduce
  static ModalIntegralSums unpack(const std::vector<double>& v, int nm);
};

/// The sums over items [first, last) (beams, shells, concentrated masses).
/// Phi must hold the rows of every node of those items.
ModalIntegralSums element_modal_integral_sums(const fem::Model& model, fem::MassFormulation form, const ModeRows& Phi,
                                              int q_node, int first, int last);

/// /rigid, /modes, /zeroth, /first, /second of `out` from the sums over every item.
void finish_modal_integrals(const ModalIntegralSums& sums, ModalData& out);

/// The interface record (phi, phi_rot, position from q) of node `node`.
Interface interface_record(const fem::Model& model, const Eigen::MatrixXd& Phi, int node, int q_node,
                           const std::string& name, const std::string& role);

/// The body's generalized mass at eta = 0 with q free in all six DOFs:
/// [[m U, S, alpha^T], [S^T, I_q, h^T], [alpha, h, mu]] with S = T^T M R.
Eigen::MatrixXd rigid_elastic_mass(const ModalData& d);

}  // namespace fmbd::modes
