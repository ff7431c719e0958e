#pragma once
// Equations of motion M(q) u_dot = f(q, u, t) (see system.hpp for the
// formulation). Per body, with p = M_b x the momenta (p_v, p_w, p_eta):
//   E_v   = d/dt p_v + w x p_v
//   E_w   = d/dt p_w + w x p_w + v x p_v
//   E_eta = d/dt p_eta - dT/deta + K eta + D eta_dot
// (Boltzmann-Hamel), and  sum_b J_b^T (E_b - F_b) = 0  (Kane), with F_b the
// applied generalized forces (gravity, node loads) in body coordinates and
// joint loads added directly. Hence
//   M = sum_b J_b^T M_b J_b,
//   f = sum_b J_b^T (F_b - M_b Jdot_u - Mdot_b x - gyro_b + dT/deta - K eta - D eta_dot) + Q_joint.
#include <string>

#include "multibody/workspace.hpp"

namespace fmbd::multibody {

/// The body inertia matrix M_b(eta) [6+NM] with the body's kept terms.
MatrixXd body_mass_matrix(const BodyModel& body, const VectorXd& eta);

/// System mass matrix [nv, nv] at q (all velocity DOFs, prescribed included).
void mass_matrix(const System& sys, Workspace& ws, double t, const VectorXd& q, MatrixXd& M);

/// Fills ws.M and ws.f so that M u_dot = f at (t, q, u).
void equations_of_motion(const System& sys, Workspace& ws, double t, const VectorXd& q,
                         const VectorXd& u);

/// F = f - M(q) u_dot_p [nv]: the generalized force left for the free DOFs once
/// the prescribed joints take their accelerations u_dot_p at t (what
/// forward_dynamics solves with; linearize and the effective stiffness
/// differentiate it). With the articulated algorithm (the default) by its O(n)
/// inverse dynamics (articulated_body.hpp); with the composite one from ws.M and
/// ws.f, which it fills like equations_of_motion.
VectorXd free_dof_force(const System& sys, Workspace& ws, double t, const VectorXd& q, const VectorXd& u);

/// u_dot [nv]: solves the free DOFs (Cholesky), prescribed DOFs take their
/// accelerations. Throws NumericalError naming the time and the likely cause
/// when M is not positive definite or the condition of diag(M)^-1/2 M diag(M)^-1/2
/// exceeds kMaxMassCondition,
/// and when any number is NaN/Inf.
void forward_dynamics(const System& sys, Workspace& ws, double t, const VectorXd& q,
                      const VectorXd& u, VectorXd& u_dot);

/// Generalized force [nv] of the named load (joint or node load) with its
/// profile replaced by 1: the input matrix column B for linearize().
VectorXd load_generalized_force(const System& sys, Workspace& ws, const VectorXd& q,
                                const std::string& load_name);

constexpr double kMaxMassCondition = 1e12;

/// The likely cause of a singular mass matrix at q, per flexible body: how much
/// of the rigid inertia and mass its modes span along the worst axis (text
/// starting "; body '...'"), for the messages of both algorithms.
std::string likely_singularity_cause(const System& sys, const VectorXd& q);

}  // namespace fmbd::multibody
