#pragma once
// Augmentation from other components, so that no user computes a 6x6 by hand
// (issue 4 item 4, issue 6 item 1 for a locked joint): the rigid mass of a
// named component's FE model about one of its interface nodes,
//
//   M_P = R_P^T (M + M_aug) R_P        (6x6, DOF order ux uy uz rx ry rz)
//
// where R_P = fem::rigid_body_modes(model, x_P) are the six rigid motions of
// the model about the point P, M its assembled mass matrix (elements and
// concentrated masses; rigid links need no treatment, a rigid motion satisfies
// them) and M_aug, optionally, the augmentation of one of its own mode sets
// (everything outboard of it). This is the composite rigid inertia of the
// component across a locked joint at P.
//
// In a component spec (modes/component_spec.hpp):
//   augmentation:
//     E:
//       rigid_of: [lower_arm_beam.yaml]                                  # the model alone, or
//       rigid_of: [{spec: lower_arm_beam.yaml, mode_set: fixed-augmented, about: E}]
//       masses: [{mass: 100, inertia: [100, 100, 100], offset: [1.5, 0, 0]}]  # about this node
// `about` names the other component's interface at which the 6x6 is taken;
// by default the interface with the same name as ours (E), else its inboard one.
// `mode_set` adds that set's augmentation (e.g. the payload at W) to the model.
#include <string>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/model.hpp"
#include "modes/component_spec.hpp"
#include "modes/scene_inertia.hpp"

namespace fmbd::modes {

struct RigidMass {
  fem::Mat6 M = fem::Mat6::Zero();  ///< about `point`, model axes
  fem::Vec3 point = fem::Vec3::Zero();  ///< the node P, in the other component's model axes
  std::string interface;            ///< the interface P is (in the other component)
  std::string description;          ///< one line: spec, body, mass, centre, set used
  std::vector<std::string> sources; ///< files read (spec, its mesh, their own sources)
};

/// 6x6 rigid mass of the given (full-DOF) mass matrix about `point`: R^T M R.
fem::Mat6 rigid_mass_about(const fem::Model& model, const fem::SparseMatrix& M, const fem::Vec3& point);

/// Mass, centre of mass (from P) and inertia about the centre of a 6x6 rigid
/// mass about P (the inverse of fem::point_mass_matrix).
struct RigidProperties {
  double mass = 0;
  fem::Vec3 centre = fem::Vec3::Zero();
  fem::Mat3 inertia_centre = fem::Mat3::Zero();
};
RigidProperties rigid_properties(const fem::Mat6& M);

/// Reads the spec of `src`, meshes and builds its model, assembles the mass
/// (the spec's mass formulation), adds the augmentation of `src.mode_set` when
/// given (resolved first, with `scene` for its from_scene parts), and returns
/// the 6x6 about the interface `src.about`, else the one named
/// `interface_name`, else its inboard interface. Throws InputError naming the
/// spec for an unknown set or interface, and for a cycle (a spec that needs its
/// own rigid mass through rigid_of).
RigidMass rigid_mass_of(const RigidSource& src, const std::string& interface_name,
                        const SceneInertiaSource* scene = nullptr);

/// The resolve step after read_component_spec (parsing does no FE work and
/// reads no other component or scene): completes every augmentation of the
/// mode sets (only the set `set_name` when given) with the rigid masses of its
/// `rigid_of` components and, for `from_scene`, what `scene` returns (null:
/// refused, naming the set and line). The files read join spec.sources.
/// Throws InputError "SPEC:LINE: ..." naming the set and interface.
void resolve_augmentations(ComponentSpec& spec, const SceneInertiaSource* scene = nullptr,
                           const std::string& set_name = "");

}  // namespace fmbd::modes
