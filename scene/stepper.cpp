// A scene advanced step by step with its loads as inputs (stepper.hpp).
#include "scene/stepper.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace fmbd::multibody {

Stepper::Stepper(const Scene& scene) : scene_(scene) {
  // Each load's profile reads its held value when the caller has set one.
  auto wrap = [&](const std::string& name, Profile& profile) {
    auto held = std::make_shared<std::optional<double>>();
    held_[name] = held;
    input_names_.push_back(name);
    Profile original = profile;
    profile = [held, original](double t) { return *held ? **held : original ? original(t) : 0.0; };
  };
  for (auto& l : scene_.spec.joint_loads) wrap(l.name, l.profile);
  for (auto& l : scene_.spec.node_loads) wrap(l.name, l.profile);
  sys_ = std::make_unique<System>(build_scene_system(scene_));
  x_ = initial_state(*sys_, 0.0);
}

void Stepper::set_state(double t, const VectorXd& q, const VectorXd& u) {
  if (!std::isfinite(t)) throw InputError(msg("simulator: t: expected a finite time, found ", t));
  if (q.size() != sys_->nq())
    throw InputError(msg("simulator: q: expected ", sys_->nq(), " coordinates, found ", q.size()));
  if (u.size() != sys_->nv())
    throw InputError(msg("simulator: u: expected ", sys_->nv(), " velocities, found ", u.size()));
  if (!q.allFinite() || !u.allFinite()) throw InputError("simulator: q, u: expected finite values");
  x_.t = t;
  x_.q = q;
  x_.u = u;
}

std::shared_ptr<std::optional<double>>& Stepper::cell(const std::string& name) {
  auto it = held_.find(name);
  if (it == held_.end())
    throw InputError(msg("simulator: inputs: no load '", name, "' in ", scene_.path,
                         input_names_.empty() ? " (the scene has no loads; add one with a unit direction)"
                                              : " (loads: " + join_names(input_names_) + ")"));
  return it->second;
}

void Stepper::set_input(const std::string& name, double value) {
  if (!std::isfinite(value)) throw InputError(msg("simulator: inputs: load '", name, "': expected a finite value, found ", value));
  *cell(name) = value;
}

void Stepper::release_input(const std::string& name) { cell(name)->reset(); }

const RunResult& Stepper::step(double dt) {
  if (!(dt > 0 && std::isfinite(dt))) throw InputError(msg("simulator: step: expected dt > 0, found ", dt));
  const double t0 = x_.t;
  last_ = integrate(*sys_, x_, t0 + dt, scene_.integrator);
  x_ = last_.final_state;
  ++steps_taken_;
  const IntegratorStats& s = last_.stats;
  total_.steps += s.steps;
  total_.rejected_steps += s.rejected_steps;
  total_.rhs_evaluations += s.rhs_evaluations;
  total_.jacobian_evaluations += s.jacobian_evaluations;
  total_.jacobian_rhs_evaluations += s.jacobian_rhs_evaluations;
  total_.nonlinear_iterations += s.nonlinear_iterations;
  total_.nonlinear_failures += s.nonlinear_failures;
  total_.last_step = s.last_step;
  if (!last_.complete) throw NumericalError(msg("simulator: step from t = ", t0, " to ", t0 + dt, ": ", last_.message));
  return last_;
}

}  // namespace fmbd::multibody
