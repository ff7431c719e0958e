#pragma once
// The effective inertia of everything outboard of one interface node of a
// body, from a scene at its initial configuration (issue 6 item 1): the 6x6
// that genmodes adds at that node to make mass/inertia-augmented modes
// (paper Sec. III, Example 2), so that no user computes it by hand.
//
// Across a locked joint this is the composite rigid inertia of the subtree;
// across joints with free DOFs it is the articulated-body inertia, the part
// of the subtree's inertia that the joints transmit (Featherstone). Both are
// one formula: with the node p moved by a twist a = (v_p, w_p) (node axes),
// the subtree's joints free, and the bodies rigid (undeformed),
//   T = 1/2 [a; u]^T [ M_aa  M_au ] [a; u],   M_A = M_aa - M_au M_uu^+ M_ua,
//                    [ M_ua  M_uu ]
// the Schur complement over the free joint rates u (the kinetic energy
// minimised over them: the subtree's joints carry no torque). Prescribed
// joints count as locked. The DOF order is ux uy uz rx ry rz, the order of
// fem::point_mass_matrix, about p in the parent body's axes.
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "modes/scene_inertia.hpp"

namespace fmbd::multibody {

struct OutboardInertia {
  Eigen::Matrix<double, 6, 6> M = Eigen::Matrix<double, 6, 6>::Zero();
  std::string description;          ///< one line: scene, bodies, joints, mass, centre
  std::vector<std::string> sources; ///< the scene and the modal files read
  std::vector<std::string> bodies;  ///< the outboard bodies, tree order
  int free_dofs = 0;                ///< joint DOFs eliminated (0: composite rigid inertia)
};

/// Reads the scene (only the bodies outboard of `body`.`interface` need their
/// modal files, so the body's own file may not exist yet). Throws InputError
/// naming the scene for an unknown body, an interface with nothing attached,
/// or a subtree the scene layer rejects.
/// Relative modal-file names of the scene are read from `modal_dir` when
/// given (genmodes: its output folder), else from the scene's folder.
OutboardInertia outboard_inertia(const std::string& scene_path, const std::string& body,
                                 const std::string& interface, const std::string& modal_dir = "");

/// The scene layer's side of a component spec's `from_scene` augmentation
/// (modes/scene_inertia.hpp; modes::resolve_augmentations asks it):
/// outboard_inertia with the modal files read from `modal_dir`.
class SceneOutboardInertia : public modes::SceneInertiaSource {
 public:
  explicit SceneOutboardInertia(std::string modal_dir = "") : modal_dir_(std::move(modal_dir)) {}
  modes::SceneInertia outboard(const std::string& scene_path, const std::string& body,
                               const std::string& interface) const override;

 private:
  std::string modal_dir_;
};

}  // namespace fmbd::multibody
