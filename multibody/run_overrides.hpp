#pragma once
// Overrides of a parsed scene's run options and per-body mode cuts, in one
// typed structure shared by mbrun's flags and the Python module's keyword
// arguments, so that both check them alike and say the same thing.
//
// Each field left unset keeps the scene's value. Messages name the option as
// the caller spells it (`OverrideNames`: "--t-end" for mbrun, "t_end" for
// Python), then what was expected and what was found.
#include <map>
#include <optional>
#include <string>

#include "multibody/scene.hpp"

namespace fmbd::multibody {

/// A per-body cut, as the scene's `modes` or `cutoff_hz` would give it (whole
/// degenerate multiplets kept, modes/mode_cut.hpp).
struct BodyCut {
  std::optional<int> modes;          ///< keep the first N modes of the file
  std::optional<double> cutoff_hz;   ///< keep the modes at or below this frequency
};

struct RunOverrides {
  std::optional<double> t_end;
  std::optional<std::string> integrator;  ///< a method name (integrate.hpp)
  std::optional<std::string> jacobian;    ///< modal | difference-quotient
  std::optional<double> rtol, atol;
  std::optional<double> max_steps;        ///< a number, so that an overflow is refused, not wrapped
  std::optional<double> output_interval;
  std::optional<std::string> first_order, second_order;  ///< on | off | auto, for every body
  std::map<std::string, BodyCut> cuts;    ///< by body name
};

/// How the options are named in messages.
struct OverrideNames {
  std::string t_end = "--t-end", integrator = "--integrator", jacobian = "--jacobian", rtol = "--rtol",
              atol = "--atol", max_steps = "--max-steps", output_interval = "output interval",
              first_order = "first_order", second_order = "second_order", cuts = "cut";
};

/// Applies `o` to `scene` and re-checks the scene's limits. Throws InputError
/// for a bad value, an unknown body, a body that is rigid, a cut that leaves
/// per-mode damping ratios or initial modal values of another length.
void apply_run_overrides(Scene& scene, const RunOverrides& o, const OverrideNames& names = {});

}  // namespace fmbd::multibody
