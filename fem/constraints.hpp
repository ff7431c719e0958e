#pragma once
// Boundary conditions and rigid links by elimination: u_full = T u_reduced.
// Rigid links (RBE2) make dependent nodes follow their reference node's rigid
// motion: u_d = u_r + theta_r x (x_d - x_r), theta_d = theta_r. Interface
// conditions keep only the free translation and rotation directions at a node:
// fixed keeps none, pinned keeps rotation about the given axes, free keeps all.
#include <string>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/model.hpp"
#include "fem/rod_element.hpp"

namespace fmbd::fem {

struct NodeCondition {
  int node = -1;                         ///< node index
  std::string name;                      ///< interface name (for messages)
  std::vector<Vec3> free_translations;   ///< directions the node may translate along
  std::vector<Vec3> free_rotations;      ///< axes the node may rotate about

  static NodeCondition fixed(int node, std::string name = "");
  static NodeCondition pinned(int node, std::vector<Vec3> axes, std::string name = "");
  static NodeCondition free(int node, std::string name = "");
};

struct Reduction {
  SparseMatrix T;                 ///< num_dofs x num_reduced
  int num_reduced = 0;
  int expected_rigid_modes = 0;   ///< rigid-body motions the conditions leave free (0..6)
  std::vector<int> reduced_to_full;  ///< a representative full DOF per reduced DOF (labels)
  /// Rotations eliminated because no element resists them (nodes only rods
  /// connect; fem::unresisted_rotations), beyond those the conditions fix.
  std::vector<UnresistedRotation> eliminated_rotations;
};

/// Builds T. Rotation axes no element resists (fem::unresisted_rotations) are
/// eliminated at their nodes as if fixed, so that no factorisation meets a
/// DOF without stiffness; they are listed in eliminated_rotations. Throws InputError for an empty rigid link, a link containing its own
/// reference node, a node dependent in two links, a link cycle, or a condition
/// on a dependent node.
Reduction build_reduction(const Model& model, const std::vector<NodeCondition>& conditions);

/// Rigid-body modes of the unconstrained model about the origin `o`: 6 columns
/// (translations x, y, z, rotations about x, y, z through o).
Eigen::MatrixXd rigid_body_modes(const Model& model, const Vec3& o);

}  // namespace fmbd::fem
