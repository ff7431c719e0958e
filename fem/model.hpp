#pragma once
// The finite-element model: nodes with 6 DOFs, element sets with material and
// section, elements, concentrated masses, rigid links and named node sets.
// Immutable once built; algorithms take it by const reference.
//
// DOF numbering: node index n owns global DOFs 6n..6n+5 = (ux, uy, uz, rx, ry, rz)
// in model axes. Rotations are small rotation vectors (right-hand rule).
#include <Eigen/Core>
#include <array>
#include <map>
#include <string>
#include <vector>

namespace fmbd::fem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;

constexpr int kDofsPerNode = 6;

/// Isotropic linear-elastic material. Units: any consistent system.
struct Material {
  std::string name;
  double E = 0;    ///< Young's modulus
  double nu = 0;   ///< Poisson's ratio
  double rho = 0;  ///< mass density (mass per volume)
  double G() const { return E / (2.0 * (1.0 + nu)); }
};

enum class BeamTheory { EulerBernoulli, Timoshenko };
enum class MassFormulation { Consistent, Lumped };

/// Beam cross-section in element axes: x along the element (node 1 -> node 2),
/// y in the plane of x and the orientation vector v (as NASTRAN's CBAR v),
/// z = x cross y. Iz resists bending in the x-y plane, Iy bending in x-z.
struct BeamSection {
  double A = 0;    ///< area
  double Iy = 0;   ///< second moment about element y
  double Iz = 0;   ///< second moment about element z
  double J = 0;    ///< torsion constant
  double ky = 0;   ///< shear correction factor for shear along y (Timoshenko only)
  double kz = 0;   ///< shear correction factor for shear along z (Timoshenko only)
  BeamTheory theory = BeamTheory::EulerBernoulli;
  Vec3 orientation{0.0, 0.0, 1.0};  ///< v: any vector not parallel to the element axis
  std::string shape = "general";    ///< "general", "circular-tube", "rectangle" (for reports)

  /// Thin or thick circular tube; shear factor by Cowper (1966) for a hollow circle.
  static BeamSection circular_tube(double outer_diameter, double wall, double nu);
  /// Solid rectangle width (along y) x height (along z); J by the series formula,
  /// shear factor 10(1+nu)/(12+11nu) (Cowper 1966).
  static BeamSection rectangle(double width_y, double height_z, double nu);
};

/// Shell formulation of a set: first order (MITC4 quadrilaterals, DKT
/// triangles) or MITC9 (9-node quadrilaterals); fem/shell_element.hpp.
enum class ShellFormulation { Mitc4, Mitc9 };

/// Shell section: constant thickness per element set.
struct ShellSection {
  double thickness = 0;
  ShellFormulation formulation = ShellFormulation::Mitc4;
};

/// Rod section (NASTRAN PROD / CONROD): axial and torsional stiffness only
/// (fem/rod_element.hpp). J may be 0 (no torsion); nsm is mass per length.
struct RodSection {
  double A = 0;    ///< area
  double J = 0;    ///< torsion constant, also the polar inertia per rho (exact for round sections)
  double nsm = 0;  ///< non-structural mass per length (translational only)
};

enum class SetKind { Beam, Shell, Rod };

/// A named element set (a Physical group of the mesh) with its material and section.
/// Every member is initialised, so that designated initialisers may omit any.
struct ElementSet {
  std::string name{};
  SetKind kind = SetKind::Beam;
  Material material{};
  BeamSection beam{};    ///< used when kind == Beam
  ShellSection shell{};  ///< used when kind == Shell
  RodSection rod{};      ///< used when kind == Rod
};

struct BeamElement {
  int set = -1;                  ///< index into Model::sets
  std::array<int, 2> nodes{};    ///< node indices
  long tag = 0;                  ///< element id in the source mesh (for messages)
};

struct ShellElement {
  int set = -1;
  int num_nodes = 4;             ///< 3 (triangle), 4 (quadrilateral) or 9 (MITC9)
  std::array<int, 9> nodes{};    ///< counter-clockwise about the shell normal (9: gmsh order)
  long tag = 0;
};

/// Concentrated mass at a node: a 6x6 nodal mass matrix in model axes, about the
/// node. Built by point_mass_matrix() from mass, inertia about its own centre and
/// the centre's offset from the node, or given directly as a 6x6 (augmentation).
struct PointMass {
  std::string name{};
  int node = -1;
  Mat6 M = Mat6::Zero();
};

/// RBE2-style rigid link: every DOF of each dependent node follows the reference
/// node's rigid motion. Eliminated exactly in the constraint reduction.
struct RigidLink {
  std::string name{};
  int reference = -1;
  std::vector<int> dependents{};
};

/// A single-point constraint of an imported deck (NASTRAN SPC/SPC1, an Abaqus
/// node set clamped): the listed components of `node` are fixed along the
/// node's displacement axes (NASTRAN GRID CD; model axes otherwise).
struct NodeSpc {
  int node = -1;
  Mat3 axes = Mat3::Identity();  ///< columns: the node's displacement axes, in model axes
  std::array<bool, 6> fixed{};   ///< components 1-6: translations then rotations along `axes`
};

struct Model {
  std::string source;                 ///< file or description, for messages
  std::vector<Vec3> nodes;            ///< undeformed node positions
  std::vector<long> node_tags;        ///< node ids of the source mesh (same order)
  std::vector<ElementSet> sets;
  /// Two-node line elements: beams, and rods when their set's kind is Rod
  /// (fem/line_element.hpp dispatches on the kind).
  std::vector<BeamElement> beams;
  std::vector<ShellElement> shells;
  std::vector<PointMass> masses;
  std::vector<RigidLink> rigid_links;
  std::map<std::string, std::vector<int>> node_sets;  ///< named node sets (node indices)
  /// Imported decks only: constraint sets a mode set may select by name
  /// (field `spc`), e.g. "100" for NASTRAN SPC/SPC1 SID 100 (fem/fe_deck.hpp).
  std::map<std::string, std::vector<NodeSpc>> spc_sets;

  int num_nodes() const { return static_cast<int>(nodes.size()); }
  int num_dofs() const { return kDofsPerNode * num_nodes(); }

  /// Index of the node with mesh id `tag`; throws InputError naming the source.
  int node_index(long tag) const;
  /// Index of the element set called `name`; throws InputError listing the sets.
  int set_index(const std::string& name) const;
  /// Node indices of the named node set; throws InputError listing the sets.
  const std::vector<int>& node_set(const std::string& name) const;
  /// Adds a node and returns its index (tag defaults to index + 1).
  int add_node(const Vec3& x, long tag = -1);
};

/// 6x6 mass matrix about the node of a rigid mass m with inertia I_c about its
/// centre, the centre at `offset` from the node (model axes). Throws InputError
/// for m <= 0 or I_c not symmetric positive semi-definite.
Mat6 point_mass_matrix(double m, const Mat3& I_c, const Vec3& offset);

/// Human label of a global DOF, e.g. "node 12 (id 13) rz".
std::string dof_label(const Model& model, int global_dof);

}  // namespace fmbd::fem
