#pragma once
// Structured shell meshes for the tests, built programmatically (no gmsh):
// a grid of (nx+1) x (ny+1) nodes mapped from parameters (s, t) in [0,1]^2 onto
// a surface, quadrilaterals (i,j) (i+1,j) (i+1,j+1) (i,j+1) (normal along
// dx/ds x dx/dt) or each split into two triangles; plus a helper that
// intersects symmetry / support conditions per node into NodeConditions.
#include <functional>
#include <string>
#include <vector>

#include "fem/constraints.hpp"
#include "fem/model.hpp"

namespace fmbd::fem::test {

struct Grid {
  int nx = 0, ny = 0;
  int node(int i, int j) const { return j * (nx + 1) + i; }
};

using Surface = std::function<Vec3(double s, double t)>;
/// Parameters of grid node (i, j); the default is (i/nx, j/ny).
using GridParams = std::function<Eigen::Vector2d(int i, int j)>;

inline Model grid_model(const Grid& g, const Surface& surface, const Material& mat, double thickness,
                        bool triangles = false, const GridParams& params = nullptr) {
  Model m;
  m.source = "structured test mesh";
  ElementSet set;
  set.name = "shell";
  set.kind = SetKind::Shell;
  set.material = mat;
  set.shell.thickness = thickness;
  m.sets.push_back(set);
  for (int j = 0; j <= g.ny; ++j)
    for (int i = 0; i <= g.nx; ++i) {
      const Eigen::Vector2d st =
          params ? params(i, j) : Eigen::Vector2d(double(i) / g.nx, double(j) / g.ny);
      m.add_node(surface(st.x(), st.y()));
    }
  long tag = 1;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const int a = g.node(i, j), b = g.node(i + 1, j), c = g.node(i + 1, j + 1), d = g.node(i, j + 1);
      if (triangles) {
        m.shells.push_back(ShellElement{0, 3, {a, b, c, 0}, tag++});
        m.shells.push_back(ShellElement{0, 3, {a, c, d, 0}, tag++});
      } else {
        m.shells.push_back(ShellElement{0, 4, {a, b, c, d}, tag++});
      }
    }
  return m;
}

/// 9-node (MITC9) elements on nx x ny cells: the nodes are those of the
/// (2nx+1) x (2ny+1) grid Grid{2nx, 2ny} (index fine.node(i, j)), every one
/// of them, midside and centre nodes included, on the surface; `params` is
/// given fine-grid indices. Element (i, j) in gmsh "Quadrilateral 9" order.
inline Model grid_model9(const Grid& g, const Surface& surface, const Material& mat, double thickness,
                         const GridParams& params = nullptr) {
  const Grid fine{2 * g.nx, 2 * g.ny};
  Model m;
  m.source = "structured test mesh (9-node)";
  ElementSet set;
  set.name = "shell";
  set.kind = SetKind::Shell;
  set.material = mat;
  set.shell.thickness = thickness;
  set.shell.formulation = ShellFormulation::Mitc9;
  m.sets.push_back(set);
  for (int j = 0; j <= fine.ny; ++j)
    for (int i = 0; i <= fine.nx; ++i) {
      const Eigen::Vector2d st =
          params ? params(i, j) : Eigen::Vector2d(double(i) / fine.nx, double(j) / fine.ny);
      m.add_node(surface(st.x(), st.y()));
    }
  long tag = 1;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const int I = 2 * i, J = 2 * j;
      ShellElement e;
      e.set = 0;
      e.num_nodes = 9;
      e.nodes = {fine.node(I, J),         fine.node(I + 2, J),     fine.node(I + 2, J + 2),
                 fine.node(I, J + 2),     fine.node(I + 1, J),     fine.node(I + 2, J + 1),
                 fine.node(I + 1, J + 2), fine.node(I, J + 1),     fine.node(I + 1, J + 1)};
      e.tag = tag++;
      m.shells.push_back(e);
    }
  return m;
}

/// Per-node free directions along the model axes, intersected over every
/// condition applied to the node ("xyz" = all free, "" = none).
class Supports {
 public:
  explicit Supports(int num_nodes) : t_(num_nodes, 7), r_(num_nodes, 7), used_(num_nodes, false) {}
  void restrict(int node, const std::string& free_translations, const std::string& free_rotations) {
    t_[node] &= mask(free_translations);
    r_[node] &= mask(free_rotations);
    used_[node] = true;
  }
  std::vector<NodeCondition> conditions() const {
    std::vector<NodeCondition> out;
    for (size_t n = 0; n < t_.size(); ++n) {
      if (!used_[n]) continue;
      NodeCondition c;
      c.node = static_cast<int>(n);
      c.name = "support";
      for (int k = 0; k < 3; ++k) {
        if (t_[n] & (1 << k)) c.free_translations.push_back(Vec3::Unit(k));
        if (r_[n] & (1 << k)) c.free_rotations.push_back(Vec3::Unit(k));
      }
      out.push_back(c);
    }
    return out;
  }

 private:
  static int mask(const std::string& axes) {
    int m = 0;
    for (char ch : axes) m |= 1 << (ch - 'x');
    return m;
  }
  std::vector<int> t_, r_;
  std::vector<bool> used_;
};

}  // namespace fmbd::fem::test
