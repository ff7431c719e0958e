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
// First and second order by element quadrature of the translational field the
// mass matrix interpolates (4-point Gauss per beam, the shell's own rule;
// concentrated masses as points at their centres; lumped masses at nodes):
//   M_i  = int [ (rho . phi_i) U - rho phi_i ] dm        (14)
//   Y_ik = int phi_i x phi_k dm                          (21)
//   P_ik = int [ (phi_i . phi_k) U - phi_i phi_k ] dm    (16)
// Rotary (section, shell and mass-inertia) terms are not in these three.
#include <Eigen/Core>

#include "fem/assembly.hpp"
#include "fem/model.hpp"
#include "modes/modal_file.hpp"

namespace fmbd::modes {

/// Fills /rigid, /modes (modal_mass, modal_stiffness), /zeroth, /first, /second
/// of `out` from full-DOF modes Phi (num_dofs x NM). K and M are the body's
/// own matrices (no augmentation). q_node is the inboard node index.
void compute_modal_integrals(const fem::Model& model, const fem::SparseMatrix& K, const fem::SparseMatrix& M,
                             fem::MassFormulation form, const Eigen::MatrixXd& Phi, int q_node, ModalData& out);

/// The interface record (phi, phi_rot, position from q) of node `node`.
Interface interface_record(const fem::Model& model, const Eigen::MatrixXd& Phi, int node, int q_node,
                           const std::string& name, const std::string& role);

/// The body's generalized mass at eta = 0 with q free in all six DOFs:
/// [[m U, S, alpha^T], [S^T, I_q, h^T], [alpha, h, mu]] with S = T^T M R.
Eigen::MatrixXd rigid_elastic_mass(const ModalData& d);

}  // namespace fmbd::modes
