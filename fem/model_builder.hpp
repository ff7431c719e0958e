#pragma once
// Turns a mesh (fem/mesh.hpp) and a recipe naming what each Physical group is
// into a fem::Model: beam and shell element sets with their material and
// section, concentrated masses, rigid links, and one node set per Physical
// group (every group's nodes, by the group's name).
//
// Node indices and tags of the model are the mesh's. Every Physical group of
// line or surface elements must be accounted for: given a section, or used as
// a node set by a mass or rigid link, or listed in `node_set_groups`.
#include <string>
#include <vector>

#include "fem/mesh.hpp"
#include "fem/model.hpp"

namespace fmbd::fem {

/// The line elements of `group` become beams.
struct BeamSetRecipe {
  std::string group;
  Material material;
  BeamSection section;
};

/// The triangles and quadrilaterals of `group` become shells: 3- and 4-node
/// elements for Mitc4, 9-node quadrilaterals for Mitc9.
struct ShellSetRecipe {
  std::string group;
  Material material;
  double thickness = 0;
  ShellFormulation formulation = ShellFormulation::Mitc4;
};

/// Where a single node is: the only node of a Physical group (typically a
/// Physical Point), or a mesh node id (gmsh node tag) when `group` is empty.
struct NodeRef {
  std::string group;
  long node_id = -1;
};

/// A rigid body at a node: mass m, inertia I_c about its own centre (model
/// axes), the centre at `offset` from the node. Becomes a PointMass through
/// point_mass_matrix().
struct ConcentratedMassRecipe {
  std::string name;
  NodeRef node;
  double mass = 0;
  Mat3 inertia = Mat3::Zero();
  Vec3 offset = Vec3::Zero();
};

/// Every node of `dependents_group` follows the reference node rigidly (RBE2).
struct RigidLinkRecipe {
  std::string name;
  NodeRef reference;
  std::string dependents_group;
};

struct ModelRecipe {
  std::vector<BeamSetRecipe> beams;
  std::vector<ShellSetRecipe> shells;
  std::vector<ConcentratedMassRecipe> masses;
  std::vector<RigidLinkRecipe> rigid_links;
  /// Groups of line/surface elements wanted only as node sets (e.g. an edge
  /// for boundary conditions); their elements carry no stiffness or mass.
  std::vector<std::string> node_set_groups;
};

/// Throws InputError naming the mesh file and the group for: a recipe group the
/// mesh lacks (listing the mesh's groups), a beam group that is not lines, a
/// shell group that is not triangles/quadrilaterals or whose element node
/// counts do not match the set's formulation, a beam group of 3-node lines,
/// a group given two sections,
/// a node reference that is not exactly one node, an empty rigid-link set or
/// one holding its own reference node, and a mesh group of elements the recipe
/// does not account for ("unknown group").
Model build_model(const Mesh& mesh, const ModelRecipe& recipe);

}  // namespace fmbd::fem
