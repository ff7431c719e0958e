#pragma once
// The effective modal stiffness of a flexible body at a state, one home for
// the auto rule of geometric stiffening (system.cpp), the validity monitor and
// the reports:
//   K_eff = -d F_eta / d eta   (F = f - M u_dot_p, dynamics.hpp's free_dof_force:
//                               velocities and prescribed accelerations held, free u_dot = 0)
// by central differences in the body's own eta, symmetrised. It holds the
// elastic stiffness K, the softening of the second-order terms, that of the
// outboard bodies riding the body's deformed nodes (their centrifugal and
// inertial loads follow the nodes), gravity, and, when kept, the geometric
// stiffening. With free joints it also holds rigid coupling (a payload's
// centrifugal load changes with the node position), which gyroscopic and
// joint motion can hold: a negative eigenvalue is a static instability of the
// modal equations with the rigid motion held, the condition under which a
// model without stiffening diverges (Kane, Ryan and Banerjee 1987).
#include "multibody/workspace.hpp"

namespace fmbd::multibody {

/// K_eff [NM,NM] of body `body` at (t, q, u). Costs 2 NM evaluations of f.
MatrixXd effective_modal_stiffness(const System& sys, Workspace& ws, int body, double t, const VectorXd& q,
                                   const VectorXd& u);

/// The smallest eigenvalue of K_eff relative to the body's smallest modal
/// stiffness (the smallest eigenvalue of K), and the mode that dominates its
/// eigenvector (0-based index of the largest |component|).
struct StiffnessMargin {
  double ratio = 1;  ///< lambda_min(K_eff) / lambda_min(K)
  int mode = 0;
};
StiffnessMargin stiffness_margin(const BodyModel& b, const MatrixXd& K_eff);

/// ||A||_2 / lambda_min(K) of the body: the size of a stiffness change A
/// against its first modal stiffness.
double relative_to_first_stiffness(const BodyModel& b, const MatrixXd& A);

}  // namespace fmbd::multibody
