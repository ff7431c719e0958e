#pragma once
// A scene advanced step by step, for control loops driven from outside (the
// Python module's Simulator): between steps the caller reads and sets the
// state and sets the values of the scene's loads.
//
// Inputs: every load of the scene (joint or node load) is an input by its
// name. Its applied value is  value * (direction | force, torque), where value
// is the scene's profile(t) until the caller sets one, then the caller's
// number held constant (zero-order hold) until set again or released. So a
// controller's torque is a load of the scene with a unit direction, e.g.
//   loads: [{name: tau, joint: pin, profile: {type: constant, amplitude: 0}}]
//
// Each step(dt) runs integrate() from the current state to t + dt with the
// scene's integrator options: the integrator starts afresh at every step.
// Fixed-step methods (fixed-erk, fixed-dirk, generalized-alpha) with dt a
// multiple of their step take the same steps as one run over the whole span,
// so stepping reproduces run_scene to rounding; adaptive methods (cvode-bdf,
// arkode-erk) restart their step-size and order selection each step and agree
// with a full run to within their tolerances.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "multibody/integrate.hpp"
#include "scene/scene.hpp"

namespace fmbd::multibody {

class Stepper {
 public:
  /// Builds the scene's system with its loads made inputs; the state starts
  /// at the scene's initial state at t = 0.
  explicit Stepper(const Scene& scene);

  const System& system() const { return *sys_; }
  const Scene& scene() const { return scene_; }
  const State& state() const { return x_; }
  /// Sets the state; sizes checked (InputError naming the vector and sizes).
  void set_state(double t, const VectorXd& q, const VectorXd& u);

  /// Holds `value` on the load `name` from now on (InputError for an unknown name, listing the loads).
  void set_input(const std::string& name, double value);
  /// The load follows its scene profile again.
  void release_input(const std::string& name);
  /// The loads' names in scene order (joint loads, then node loads).
  const std::vector<std::string>& input_names() const { return input_names_; }

  /// Advances by dt > 0. Throws NumericalError with the integrator's message
  /// when the step fails; the state is then the last good one.
  const RunResult& step(double dt);
  /// The statistics of the last step.
  const RunResult& last() const { return last_; }
  /// Steps taken and summed integrator statistics since construction.
  long steps_taken() const { return steps_taken_; }
  const IntegratorStats& total_stats() const { return total_; }

 private:
  std::shared_ptr<std::optional<double>>& cell(const std::string& name);
  Scene scene_;
  std::map<std::string, std::shared_ptr<std::optional<double>>> held_;
  std::vector<std::string> input_names_;
  std::unique_ptr<System> sys_;
  State x_;
  RunResult last_;
  long steps_taken_ = 0;
  IntegratorStats total_;
};

}  // namespace fmbd::multibody
