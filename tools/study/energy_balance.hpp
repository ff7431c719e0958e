#pragma once
// The work-energy balance of a run (issue 6 item 5, formerly in
// first_order_study): undamped and without gravity the model is exactly
// Lagrangian whatever modal terms it keeps, so
//   E(t) - E(0) = W(t) = int_0^t sum_loads tau(s) . u_joint(s) ds,
// tau(t) = profile(t) * direction the joint load's generalised force. W is the
// trapezoidal rule on the output samples: its error, about h^2/12 of the
// power's second derivative, is what the balance measures at coarse sampling
// (a finer output interval refines it; Simpson's rule is worse here, the power
// carries modal oscillations close to the sampling's Nyquist frequency).
// Reported: max_t |E - E0 - W| / max_t |E - E0| (the absolute value when E
// never changes).
#include <vector>

#include "scene/output.hpp"
#include "scene/scene.hpp"

namespace fmbd::tools::study {

/// The balance of energy samples E against the power P at the times t (all nt long).
double energy_balance(const std::vector<double>& t, const std::vector<double>& E, const std::vector<double>& P);

/// The power sum_loads tau . u of the scene's joint loads at the history's
/// samples; throws InputError when the run did not sample a loaded joint's "J.u".
std::vector<double> joint_load_power(const multibody::Scene& scene, const multibody::TimeHistory& h);

/// energy_balance of a run: E the total of "energy" (column 3), P the joint loads' power.
double run_energy_balance(const multibody::Scene& scene, const multibody::TimeHistory& h);

}  // namespace fmbd::tools::study
