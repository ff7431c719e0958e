#pragma once
// Changes to a read scene: the one way a command line (mbrun's flags), a
// sweep variant (mbsweep), a study or a script alters what a scene file says.
// Every override is checked as the scene file's own value would be, and a
// changed modal cut carries the body's per-mode data (damping ratios, eta0,
// eta_dot0) to the new mode count, so no per-mode vector is left at the old one.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "modes/mode_cut.hpp"
#include "scene/scene.hpp"

namespace fmbd::multibody {

/// One body's changes.
struct BodyOverride {
  /// Another modal file (relative names from the scene's modal folder); its
  /// modes replace the body's, all of them unless `cut` says otherwise.
  std::optional<std::string> modal_file;
  std::optional<modes::CutRequest> cut;  ///< modes kept (whole multiplets, modes/mode_cut.hpp)
  std::optional<TermChoice> first_order, second_order, geometric_stiffness;
};

struct SceneOverrides {
  std::optional<double> t_end, output_interval;
  std::optional<Method> method;
  std::optional<Jacobian> jacobian;
  std::optional<double> rtol, atol;
  double tolerance_scale = 1;  ///< rtol and atol multiplied by it (after rtol, atol)
  std::optional<long> max_steps;
  /// System-wide term choices; each one set clears the bodies' own choice of that term.
  std::optional<TermChoice> first_order, second_order, geometric_stiffness;
  /// Every flexible body's cut, and named bodies' changes (which win over it).
  std::optional<modes::CutRequest> cut_all;
  std::map<std::string, BodyOverride> bodies;
  /// Folder of relative modal-file names ("" = the scene file's folder).
  std::string modal_dir;
};

/// Applies `o` to `scene`; throws InputError naming the override ("--rtol",
/// "body 'arm': modes") for a value out of range, an unknown body, a rigid body
/// given a cut, or a mode count beyond the modal file. Per-mode data: cut to
/// the kept modes; kept modes beyond them are an error unless the vector is
/// one value repeated (a scalar damping ratio), which is extended. Notes on
/// extended cuts go to scene.notes. The scene limits are checked again.
void apply_overrides(Scene& scene, const SceneOverrides& o);

}  // namespace fmbd::multibody
