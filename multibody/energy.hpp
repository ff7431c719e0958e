#pragma once
// Conserved quantities of the model (exactly those of the kept terms):
// kinetic energy sum 1/2 x^T M_b x, strain energy sum 1/2 eta^T K eta,
// gravity potential -g . (sum m p_WB + R_WB s), linear momentum
// sum R_WB p_v and angular momentum about W's origin
// sum (p_WB x R_WB p_v + R_WB p_w), with (p_v, p_w) = rows of M_b x.
#include "multibody/workspace.hpp"

namespace fmbd::multibody {

struct Energy {
  double kinetic = 0, strain = 0, gravity = 0;
  double total() const { return kinetic + strain + gravity; }
};
struct Momentum {
  Vec3 linear_W = Vec3::Zero();
  Vec3 angular_W = Vec3::Zero();  ///< about W's origin
};

Energy energy(const System& sys, Workspace& ws, double t, const VectorXd& q, const VectorXd& u);
Momentum momentum(const System& sys, Workspace& ws, double t, const VectorXd& q, const VectorXd& u);

}  // namespace fmbd::multibody
