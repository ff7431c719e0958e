#pragma once
// Driving a scene: integrate, sample the signals, summarise (issue 5 items 4-6).
//
// The summary holds the integrator statistics, the wall time, what the auto
// term selection left out and why, and the drift of the conserved quantities
// where they are conserved:
//   energy (kinetic + strain + gravity) when there are no loads, no damping and
//   no prescribed joints; linear momentum when moreover there is no gravity and
//   every root joint is free; angular momentum about W's origin when there is
//   no gravity and every root joint is free, or spherical at W's origin.
// Drifts are max_t |X(t) - X(0)| / scale, scale = max_t |X(t)| (energy: the
// largest of kinetic, strain and |gravity| over the run).
// Every run also carries the validity monitor's report (validity_monitor.hpp):
// deflection beyond the linear model, modal softening instability, mass-matrix
// conditioning. The summaries state its warnings first, with the time and
// body, so that such results are never shown as if they were fine.
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "multibody/integrate.hpp"
#include "multibody/linearize.hpp"
#include "scene/output.hpp"
#include "scene/scene.hpp"
#include "multibody/validity_monitor.hpp"

namespace fmbd::multibody {

struct Drift {
  bool meaningful = false;
  double value = 0;
  std::string why;  ///< why it is (not) meaningful
};

struct RunReport {
  RunResult result;
  TimeHistory history;
  double wall_seconds = 0;
  double cpu_seconds = 0;   ///< the process's CPU time over the run (robust to a loaded machine)
  Drift energy, linear_momentum, angular_momentum;
  std::string terms;  ///< System::terms.text()
  ValidityReport validity;
};

/// Called with (t, t_end) at most about once a second of wall time.
using ProgressCallback = std::function<void(double t, double t_end)>;

/// Runs the scene's integration from its initial state to scene.t_end,
/// sampling every output.interval (0: t_end / 1000). A run stopped early
/// (RunResult::complete false) keeps what it sampled plus its last good state.
RunReport run_scene(const System& sys, const Scene& scene, const ProgressCallback& progress = {});

/// The resolved options as strings (stored in the outputs, printed at start).
std::map<std::string, std::string> resolved_options(const Scene& scene, const std::string& output_path);

/// The integrator statistics as JSON (steps, rejected_steps, rhs_evaluations,
/// jacobian_evaluations, jacobian_rhs_evaluations, nonlinear_iterations,
/// nonlinear_failures, mean_step, last_step, stiff, note).
nlohmann::json integrator_stats_json(const IntegratorStats& s);

/// The one-screen summary.
std::string summary_text(const Scene& scene, const RunReport& r);
/// The same as JSON: integrator statistics, run time, terms, drifts, complete, message,
/// valid (no validity warning), warnings [{kind, body, interface, t, value, limit, text}],
/// validity {max_deflection_ratio, max_deflection_body, max_deflection_time,
/// max_mass_condition, max_scaled_mass_condition, condition_limit, checks}.
nlohmann::json summary_json(const Scene& scene, const RunReport& r);

/// --linearize: frequencies_hz, influence {input: [Phi^T B per mode]},
/// mass_matrix_condition, mass_matrix, stiffness_matrix, damping_matrix,
/// dof_names, modes (columns), stiffness_asymmetry, method, terms.
nlohmann::json linearization_json(const System& sys, const Linearization& lin);
std::string linearization_text(const System& sys, const Linearization& lin);

}  // namespace fmbd::multibody
