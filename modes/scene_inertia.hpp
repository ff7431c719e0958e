#pragma once
// What resolving a component spec needs from a scene and modes cannot compute
// (issue 16 item 2): the 6x6 inertia outboard of an interface node in a scene
// (`from_scene` augmentations). modes has no scene reader, so the resolve step
// (modes/augmentation.hpp) asks this interface, and multibody implements it
// (scene/outboard_inertia.hpp). Header-only and free of fem/, so that
// multibody can see it.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace fmbd::modes {

struct SceneInertia {
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();  ///< about the node, DOFs ux..rz
  std::string description;           ///< one line: what the 6x6 is made of
  std::vector<std::string> sources;  ///< files read (hashed into the modal file's source hash)
};

class SceneInertiaSource {
 public:
  virtual ~SceneInertiaSource() = default;
  /// The inertia outboard of `body`.`interface` in the scene `scene_path`.
  /// Throws InputError naming the scene for what it cannot find.
  virtual SceneInertia outboard(const std::string& scene_path, const std::string& body,
                                const std::string& interface) const = 0;
};

}  // namespace fmbd::modes
