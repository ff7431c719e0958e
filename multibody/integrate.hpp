#pragma once
// Time integration of x = (q, u), x_dot = (q_dot(q, u), u_dot) with SUNDIALS:
//   CvodeBdf   CVODE variable-order BDF, Newton with a dense direct solver:
//              for stiff sets (cantilever modes)
//   ArkodeErk  ARKODE explicit Runge-Kutta, adaptive (default order 4, `order` 2..8)
//   FixedErk   ARKODE explicit Runge-Kutta with a fixed step (`step`, `order`)
//   FixedDirk  ARKODE diagonally implicit Runge-Kutta, fixed step (`order` 2..5,
//              default 2), Newton with the dense solver: the fixed-step implicit option
//   GeneralizedAlpha  generalized-alpha (Chung-Hulbert; Arnold-Bruls form for
//              q_dot = G(q) u), fixed `step`, second order and A-stable for every
//              `rho_inf` in [0, 1] (default 0.9), the spectral radius at h omega -> inf:
//              1 = no numerical damping (the trapezoidal rule), 0 = the highest
//              frequencies annihilated in one step; at h omega << 1 the loss per
//              step is O((h omega)^4) (numerical damping ratio O((h omega)^3)).
//              Quaternions are advanced on the manifold.
//              Modified Newton with the same Jacobian choice, kept over steps;
//              its test uses rtol and atol. Scheme and iteration: generalized_alpha.hpp.
// Newton Jacobian of the implicit methods (`jacobian`):
//   Modal               (default) differences over the joint columns only and
//                       -M^-1 K, -M^-1 D analytic over the modal columns
//                       (rhs_jacobian.hpp): one F per joint DOF plus one mass
//                       matrix per Jacobian, whatever the number of modes
//   DifferenceQuotient  SUNDIALS' dense difference quotient: one F per state
//                       component (n = nq + nv), exact to rounding
// The Jacobian only sets how fast Newton converges, not what it converges to.
// The counts in IntegratorStats include the Jacobian's own F evaluations.
// For stiff undamped sets (many cantilever modes, paper Sec. IV) give CvodeBdf
// `order: 2`: BDF orders 3-5 are not A-stable, so at the default maximum order
// the step shrinks with the highest modal frequency (pinned beam, NM 1 -> 20
// cantilever modes: 921 -> 32344 steps), at order 2 it does not (2774 -> 4010;
// modal Jacobian; the difference quotient's, in stiff-report.md, are within 3%;
// tests/multibody/stiff_cantilever_modes_test.cpp).
// Error control on rtol and atol (adaptive ones; generalized-alpha's Newton test). Quaternions are normalised
// at every output. A numerical failure (singular mass matrix, NaN) stops the
// run: the result says when, why and holds the last good state.
#include <functional>
#include <string>
#include <vector>

#include "multibody/state.hpp"

namespace fmbd::multibody {

enum class Method { CvodeBdf, ArkodeErk, FixedErk, FixedDirk, GeneralizedAlpha };
enum class Jacobian { Modal, DifferenceQuotient };

struct IntegratorOptions {
  Method method = Method::CvodeBdf;
  double rtol = 1e-8;
  double atol = 1e-10;
  double step = 0;        ///< fixed methods: step; adaptive: initial step (0 = automatic)
  double max_step = 0;    ///< 0 = unlimited
  int order = 0;          ///< 0 = method default
  long max_steps = 10000000;
  Jacobian jacobian = Jacobian::Modal;  ///< implicit methods' Newton matrix (ignored by explicit ones)
  /// Step exactly to every sample time (the outputs carry the integrator's
  /// accuracy); false = interpolate (cheaper for dense sampling, lower order).
  bool land_on_outputs = true;
  double rho_inf = 0.9;  ///< GeneralizedAlpha: spectral radius at infinite step, in [0, 1]
};

struct IntegratorStats {
  long steps = 0, rejected_steps = 0, rhs_evaluations = 0, jacobian_evaluations = 0;
  long jacobian_rhs_evaluations = 0;  ///< of rhs_evaluations, those spent forming Jacobians
  long nonlinear_iterations = 0, nonlinear_failures = 0;
  double mean_step = 0, last_step = 0;
  double omega_max = 0;          ///< highest linearised frequency at t0 [rad/s] (explicit methods)
  bool stiff = false;            ///< explicit method whose step is set by stability
  std::string note;              ///< the stiffness diagnostic, when any
};

struct RunResult {
  State final_state;
  IntegratorStats stats;
  bool complete = true;
  std::string message;           ///< why the run stopped early (time and cause)
};

/// Called at every sample time (and at t0) with the state there.
using SampleCallback = std::function<void(const State&)>;

RunResult integrate(const System& sys, const State& x0, double t_end, const IntegratorOptions& opt,
                    const std::vector<double>& sample_times = {}, const SampleCallback& on_sample = {});

const char* method_name(Method m);
/// "cvode-bdf", "arkode-erk", "fixed-erk", "fixed-dirk", "generalized-alpha"; throws InputError otherwise.
Method method_from_name(const std::string& name);
const char* jacobian_name(Jacobian j);
/// "modal", "difference-quotient"; throws InputError otherwise.
Jacobian jacobian_from_name(const std::string& name);

}  // namespace fmbd::multibody
