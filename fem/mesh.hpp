#pragma once
// Mesh input through the gmsh API: `.msh` (format 4) files, or `.geo` files
// meshed by the API. Physical groups name element sets (curves: beams,
// surfaces: shells) and node sets (points, or the nodes of any group).
#include <map>
#include <string>
#include <vector>

#include "fem/model.hpp"

namespace fmbd::fem {

struct MeshElement {
  int num_nodes = 0;                 ///< 2 (line), 3 (triangle), 4 (quadrilateral), 1 (point)
  std::array<int, 4> nodes{};        ///< node indices
  long tag = 0;                      ///< gmsh element tag
};

struct MeshGroup {
  std::string name;
  int dim = 0;                       ///< 0 point, 1 curve, 2 surface
  std::vector<MeshElement> elements;
  std::vector<int> nodes;            ///< every node of the group, sorted, unique
};

struct Mesh {
  std::string source;
  std::vector<Vec3> nodes;
  std::vector<long> node_tags;
  std::map<std::string, MeshGroup> groups;  ///< by Physical group name
};

struct MeshOptions {
  double element_size = 0;   ///< .geo only: overrides the characteristic length when > 0
  int element_order = 1;     ///< only linear elements are supported
  bool recombine = false;    ///< .geo only: recombine triangles into quadrilaterals
};

/// Reads `path` (.msh v4, or .geo meshed in 1D/2D by gmsh). Throws InputError
/// naming the file when it cannot be read, has no Physical groups, has unnamed
/// Physical groups, or holds element types the solver does not support (naming
/// the type, the group and an element).
Mesh read_mesh(const std::string& path, const MeshOptions& options = {});

}  // namespace fmbd::fem
