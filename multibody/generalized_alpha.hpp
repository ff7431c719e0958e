#pragma once
// Generalized-alpha at a fixed step (Method::GeneralizedAlpha, integrate.hpp):
// second order, A-stable, with numerical damping of the unresolved high
// frequencies set by one number, rho_inf = the spectral radius at h omega -> inf
// (Chung and Hulbert 1993, J. Appl. Mech. 60; 1 = no damping, 0 = annihilation
// of the highest frequencies in one step):
//   alpha_m = (2 rho_inf - 1) / (rho_inf + 1),  alpha_f = rho_inf / (rho_inf + 1),
//   gamma = 1/2 - alpha_m + alpha_f,            beta = (1 - alpha_m + alpha_f)^2 / 4.
//
// Form: Arnold and Bruls (2007, Multibody Syst. Dyn. 18) for q_dot = G(q) u,
// M(q) u_dot = f(q, u, t), with an acceleration-like variable a [nv]. Step n -> n+1:
//   (1 - alpha_m) a_{n+1} + alpha_m a_n = (1 - alpha_f) u_dot_{n+1} + alpha_f u_dot_n   (a)
//   u_{n+1} = u_n + h [(1 - gamma) a_n + gamma a_{n+1}]                                (u)
//   d_n     = h u_n + h^2 [(1/2 - beta) a_n + beta a_{n+1}]    (increment in u's coordinates)
//   q_{n+1} = q_n (+) d_n                                                              (q)
//   M(q_{n+1}) u_dot_{n+1} = f(q_{n+1}, u_{n+1}, t_{n+1}),  a_0 = u_dot_0.
// a_n tracks u_dot(t_n + (alpha_m - alpha_f) h) to O(h^2), not u_dot(t_n); starting from
// a_0 = u_dot_0 costs nothing in the order of q and u (Arnold and Bruls, ODE case).
// For rho_inf = 1 (alpha_m = alpha_f = 1/2) a_n = u_dot_n and the scheme is the
// trapezoidal rule.
//
// (+), the position map: q_{n+1} = q_n + d_n on every coordinate with q_dot = u
// (axes joints, the translation of a free joint, eta); for a quaternion
// (spherical and free joints, w_FM_M in M) the rotation increment is integrated
// on the manifold, q_{n+1} = q_n (x) exp(d_w / 2), d_w the 3 rotation components
// of d_n (Bruls, Cardona and Arnold 2012, Mech. Mach. Theory 48: the Lie-group
// form keeps second order). Chosen over q + G(q) d renormalised because it keeps
// |q| = 1 exactly, is the map whose increment d the scheme defines, and is
// symmetric, so rho_inf = 1 stays the (reversible) trapezoidal rule on rotations.
//
// Newton on the unknown w = u_dot_{n+1}: given w, (a), (u), (q) give a_{n+1},
// u_{n+1}, q_{n+1}, and the residual is R(w) = w - u_dot(t_{n+1}, q_{n+1}, u_{n+1})
// (forward_dynamics solves M(q_{n+1}) u_dot = f, so R is M^-1 times M w - f). With
// c = (1 - alpha_f) / (1 - alpha_m), du_{n+1}/dw = gamma c h I, dd_n/dw = beta c h^2 I,
// dq_{n+1}/dd_n ~ G(q), so the iteration matrix is
//   S = I - gamma c h J_uu - beta c h^2 J_uq G(q),
// J_uq, J_uu the u_dot rows of the Newton Jacobian d(q_dot, u_dot)/d(q, u) (the
// modal one of rhs_jacobian.hpp, which carries M(q)^-1, or a full difference
// quotient), G the q_dot_from_u map at the Jacobian's point. J and G are formed at
// the start of a step and kept over later steps (modified Newton); S is
// refactored when h changes (a step shortened onto an output). J is refreshed
// before the next step when a step converged at a rate (|delta_k| / |delta_k-1|)
// above 0.2 (kSlowRate: the rate measures J, the iteration count mostly the
// tolerance), and at once when an iteration with an old J diverges or does not
// converge in 8: the step is retried. When it fails with a J formed for that
// step, the run stops with a NumericalError naming the time and saying the step
// is too large. Predictor: u_dot_{n+1} extrapolated linearly from u_dot_{n-1}, u_dot_n.
//
// Convergence test, relative to the tolerances: with delta the Newton correction
// of u_{n+1} (= gamma c h times that of w) and its weighted RMS norm
// |delta| = rms(delta_i / (rtol |u_{n+1,i}| + atol)), converged when the estimated
// remaining error is within the tolerances: |delta_1| <= 1 on the first
// iteration, rate / (1 - rate) |delta_k| <= 1 after (rate = |delta_k| / |delta_k-1|).
// The position correction is (beta / gamma) h times the velocity's, so it is
// within the same tolerance scaled by h.
//
// Steps: h = `step`, shortened (or lengthened by at most 1e-6 h) to land on every
// output time when land_on_outputs, else outputs are cubic Hermite interpolants
// of (q, q_dot) and (u, u_dot) across the step (quaternions renormalised). On a
// change of step the offset a_n - u_dot_n (= (alpha_m - alpha_f) h u_ddot + O(h^2))
// is rescaled by h_new / h_old so that a_n stays consistent with the new step.
#include <vector>

#include "multibody/integrate.hpp"

namespace fmbd::multibody {

struct GeneralizedAlphaParameters {
  double alpha_m = 0, alpha_f = 0, gamma = 0, beta = 0;
};

/// Chung-Hulbert parameters above for rho_inf in [0, 1]; throws InputError naming
/// `integrator: rho_inf` otherwise.
GeneralizedAlphaParameters generalized_alpha_parameters(double rho_inf);

/// The run of integrate() for Method::GeneralizedAlpha with opt.step > 0, opt.rho_inf,
/// opt.rtol and opt.atol (the Newton test), opt.jacobian, opt.max_steps and
/// opt.land_on_outputs. Sampling and the result as integrate(): on_sample at t0,
/// at every sample time in (t0, t_end) and at t_end; a failure (Newton, singular
/// mass matrix, max_steps) gives complete = false, the message and the last good state.
RunResult integrate_generalized_alpha(const System& sys, const State& x0, double t_end, const IntegratorOptions& opt,
                                      const std::vector<double>& sample_times, const SampleCallback& on_sample);

}  // namespace fmbd::multibody
