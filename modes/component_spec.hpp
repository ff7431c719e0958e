#pragma once
// The component spec: a YAML file beside a mesh that says what the mesh's
// Physical groups are (materials, sections, masses, rigid links), which nodes
// are the body's interfaces (one inboard q, any number outboard), and which
// mode sets to generate (boundary condition at every interface, augmentation
// at outboard interfaces, modes by count or cutoff, damping).
//
// Example (meshes/beams/cantilever.yaml is a complete one):
//   body: beam
//   units: SI
//   mesh: cantilever.geo
//   materials: {steel: {E: 2.1e11, nu: 0.3, density: 7850}}
//   sets: {beam: {material: steel, beam: {theory: timoshenko,
//                 circular_tube: {outer_diameter: 0.1, wall: 0.005}, orientation: [0,0,1]}}}
//   interfaces:
//     - {name: root, node: root, role: inboard, joint: {type: revolute, axis: [0,0,1]}}
//     - {name: tip, node: tip, role: outboard}
//   mode_sets:
//     - {name: pinned, boundary: {root: {pinned: [[0,0,1]]}}, modes: 10, damping: 0.01}
//     - {name: pinned-augmented, boundary: {root: {pinned: [[0,0,1]]}},
//        augmentation: {tip: {mass: 5, inertia: [1,1,1], offset: [0.2,0,0]}}, cutoff_hz: 500}
//
// FE models from other tools (docs/fe-import.md, fem/fe_deck.hpp): `mesh:` a
// NASTRAN bulk data deck (.bdf, .dat, .nas, .blk, .bulk) or an Abaqus/CalculiX
// .inp, or `mesh: {file: F, format: gmsh|nastran|abaqus}`. The deck brings
// materials, sections, masses, rigid links and sets (the spec then gives no
// materials, sets, mesh_options, node_sets); interfaces name deck node ids or
// one-node deck sets; a mode set's `spc: NAME` also fixes the deck's
// constraint set NAME (NASTRAN SPC/SPC1 SID, Abaqus NSET).
//
// Shell sets: `shell: {thickness: T, element: mitc4|mitc9}`. mitc4 (the
// default) takes the first-order mesh's 4-node quadrilaterals (MITC4) and
// 3-node triangles (DKT); mitc9 the 9-node quadrilaterals of a complete
// second-order mesh (the curved MITC9 shell, fem/shell_element.hpp). A .geo
// mesh is meshed at second order when its shell sets say mitc9 (all of them:
// gmsh meshes one model at one order; beams cannot be in such a mesh).
//
// `geometric_stiffness: true|false` in a mode set (default true): write the
// modal geometric stiffness matrices of the unit inertial and interface load
// cases (/geometric_stiffness, modes/geometric_stiffness_cases.hpp); false
// skips them (one static solve with ~18 + 6 per loaded interface right-hand
// sides and as many K_G assemblies, which matters for large shell meshes).
//
// `eigen_backend: cholmod|slepc` (top level, default cholmod): the eigen
// solver; slepc is the distributed PETSc/SLEPc one, run under mpirun
// (fem/slepc/slepc_eigensolver.hpp); genmodes --backend overrides it.
//
// Shared numbers: `definitions:` is a top-level map the parser ignores; it holds
// YAML anchors (&name) that the rest of the spec uses as aliases (*name), so a
// number is written once. `include: FILE` (a top-level line `include: FILE`,
// resolved against the spec's folder) reads FILE first, as if its text stood
// before the spec's, so its anchors are usable here; FILE may hold only
// `definitions:` (and comments) and no include of its own. Messages name the
// file and line the node came from. meshes/srms/srms_common.yaml is one.
//
// Component-mode sets beside normal modes (modes/craig_bampton.hpp,
// modes/residual_flexibility.hpp):
//   craig_bampton: {W: all}                 # or {W: [ux, uy, uz, rx, ry, rz]}
//   residual_flexibility: [W]               # on a set whose W is free
//   basis: orthogonal | raw                 # default orthogonal
// craig_bampton fixes the listed DOFs for the normal modes and adds one static
// constraint mode per DOF; residual_flexibility adds the six attachment shapes
// of each listed interface with the kept modes' part removed. The cut (modes,
// cutoff_hz) applies to the normal modes; the static shapes come on top.
//
// Augmentation from other components (modes/augmentation.hpp), instead of
// numbers computed by hand: at an interface, {rigid_of: [SPEC | {spec: SPEC,
// mode_set: SET, about: INTERFACE}], masses: [{mass, inertia, offset}, ...]}
// sums the rigid 6x6 mass of each named component's FE model about its
// interface of the same name (or `about`, else its inboard one), with SET's own
// augmentation added, and rigid masses whose centre is at `offset` from this
// node. SPEC paths are resolved against the spec's folder.
#include <optional>
#include <string>
#include <vector>

#include "fem/fe_deck.hpp"
#include "fem/mesh.hpp"
#include "fem/model_builder.hpp"

namespace fmbd::modes {

using fem::Mat3;
using fem::Mat6;
using fem::Vec3;

/// The joint the body sits on at its inboard interface, as the multibody model
/// will have it (used to warn when a mode set's boundary condition does not match).
struct JointSpec {
  std::string type = "unspecified";   ///< free, fixed (locked), revolute, spherical, unspecified
  std::vector<Vec3> axes;             ///< revolute: one axis
};

struct InterfaceSpec {
  std::string name;
  fem::NodeRef node;
  std::string role;  ///< inboard | outboard
  JointSpec joint;
  std::string at;    ///< "FILE:LINE" where it is written (for messages)
};

struct BoundarySpec {
  std::string condition = "free";        ///< fixed | pinned | free | general
  std::vector<Vec3> free_rotations;
  std::vector<Vec3> free_translations;
};

/// One component whose rigid mass goes into an augmentation (`rigid_of`).
struct RigidSource {
  std::string spec_path;  ///< component spec (YAML), resolved against the spec's folder
  std::string mode_set;   ///< optional: add this set's own augmentation
  std::string about;      ///< optional: the interface of that spec to take the 6x6 about
  std::string at;         ///< "FILE:LINE" where it is written, for messages
};

/// Parsing fills what the spec gives itself (matrix, mass/inertia/offset,
/// masses) and records the rest; resolve_augmentations (modes/augmentation.hpp)
/// adds the rigid mass of `rigid_of` components and the `from_scene` inertia.
struct AugmentationSpec {
  std::string interface;
  Mat6 M = Mat6::Zero();  ///< 6x6 about the interface node, model axes
  std::string description;  ///< what it came from (for the file's /boundary record)
  std::vector<RigidSource> rigid_of;  ///< added to M when resolved
  /// `from_scene: {scene: FILE, body: NAME}`: the 6x6 is the inertia outboard
  /// of this interface in that scene (multibody implements it:
  /// modes/scene_inertia.hpp, scene/outboard_inertia.hpp).
  std::string scene_path;   ///< resolved against the spec's folder; empty = none
  std::string scene_body;
  std::string at;           ///< "FILE:LINE" of the augmentation, for messages
  bool resolved = true;     ///< false until rigid_of / from_scene are in M
};

/// Craig-Bampton boundary DOFs at one interface (field `craig_bampton`).
struct ConstraintModeSpec {
  std::string interface;
  std::vector<int> dofs;  ///< node DOFs 0..5 (ux uy uz rx ry rz, model axes), ascending
};

struct ModeSetSpec {
  std::string name;
  std::vector<std::pair<std::string, BoundarySpec>> boundary;  ///< by interface name
  std::vector<AugmentationSpec> augmentation;
  int num_modes = 0;
  double cutoff_hz = 0;
  std::vector<double> damping;   ///< one ratio for all, or one per mode
  bool geometric_stiffness = true;  ///< write /geometric_stiffness (field `geometric_stiffness`)
  /// Craig-Bampton set (modes/craig_bampton.hpp): normal modes with these DOFs
  /// fixed as well, plus their static constraint modes.
  std::vector<ConstraintModeSpec> craig_bampton;
  /// Residual-flexibility (attachment) shapes at these interfaces added to the
  /// set's normal modes (modes/residual_flexibility.hpp).
  std::vector<std::string> residual_flexibility;
  /// Field `basis: raw`: keep the Craig-Bampton or residual-flexibility basis
  /// as built (each shape mass-normalised) instead of orthogonalising it.
  bool raw_basis = false;
  /// Field `spc`: an imported deck's constraint set fixed in this set as well
  /// (NASTRAN SPC/SPC1 SID, or an Abaqus NSET clamped; fem/fe_deck.hpp).
  std::string spc;
  std::string at;  ///< "FILE:LINE" where it is written, for messages
};

struct ComponentSpec {
  std::string path;          ///< the spec file
  std::string body;
  std::string units;
  std::string mesh_path;     ///< resolved against the spec's folder
  /// By extension or `format:` (above); a deck's masses and rigid links get the spec's added.
  fem::MeshFormat mesh_format = fem::MeshFormat::Gmsh;
  fem::MeshOptions mesh_options;
  fem::MassFormulation mass = fem::MassFormulation::Consistent;
  std::string eigen_backend = "cholmod";  ///< "cholmod" or "slepc" (above)
  fem::ModelRecipe recipe;
  std::vector<InterfaceSpec> interfaces;
  std::vector<ModeSetSpec> mode_sets;
  /// Further files the spec depends on: after parsing its include, deck
  /// INCLUDEs, rigid_of specs and from_scene scenes; resolve_augmentations adds
  /// what those read (the other components' meshes and includes, the scene's
  /// modal files). Hashed by source_sha256 after the spec and mesh.
  std::vector<std::string> sources;

  const InterfaceSpec& inboard() const;
  const ModeSetSpec& mode_set(const std::string& name) const;  ///< throws InputError listing the sets
};

/// Parses and checks the spec; does no FE work and reads no other component
/// or scene (augmentations from them are resolved afterwards:
/// resolve_augmentations in modes/augmentation.hpp). Throws InputError "FILE:LINE: ..." for a missing,
/// unknown or mistyped field, a bad value (non-positive mass, inertia not
/// positive definite, not exactly one inboard interface, a boundary or an
/// augmentation on an interface that is not declared, neither modes nor cutoff).
ComponentSpec read_component_spec(const std::string& path);

/// SHA-256 (hex) of the spec file, the mesh file it names and its `sources` (OpenSSL).
/// Take it after resolve_augmentations (genmodes does): a spec with rigid_of or
/// from_scene hashes fewer files before.
std::string source_sha256(const ComponentSpec& spec);

}  // namespace fmbd::modes
