#pragma once
// The shell patch test's harness, shared by the MITC4/DKT and MITC9 tests: a
// patch of elements with inner nodes, an exact field imposed on its boundary
// nodes, and the inner nodes' error after a static solve.
#include <Eigen/Dense>
#include <algorithm>
#include <functional>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/model.hpp"

namespace fmbd::fem::test {

struct Patch {
  Model model;
  std::vector<int> inner;
  Eigen::Matrix3d axes;
  Eigen::Vector3d origin;
};

// Exact nodal DOFs from a field given in patch axes: (u, v, w, rX, rY, rZ)(X, Y).
inline Eigen::VectorXd nodal_field(const Patch& p,
                                   const std::function<Eigen::Matrix<double, 6, 1>(double, double)>& field) {
  Eigen::VectorXd d(p.model.num_dofs());
  for (int n = 0; n < p.model.num_nodes(); ++n) {
    const Eigen::Vector3d r = p.axes.transpose() * (p.model.nodes[n] - p.origin);
    const Eigen::Matrix<double, 6, 1> loc = field(r.x(), r.y());
    d.segment<3>(6 * n) = p.axes * loc.head<3>();
    d.segment<3>(6 * n + 3) = p.axes * loc.tail<3>();
  }
  return d;
}

// Relative error of the inner nodes' DOFs solved with the boundary ones exact.
inline double patch_error(const Patch& p, const Eigen::VectorXd& exact) {
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  const MatrixXd K = MatrixXd(assemble(p.model).K);
  std::vector<int> in, bd;
  for (int n = 0; n < p.model.num_nodes(); ++n) {
    const bool inner = std::find(p.inner.begin(), p.inner.end(), n) != p.inner.end();
    for (int k = 0; k < 6; ++k) (inner ? in : bd).push_back(6 * n + k);
  }
  MatrixXd Kii(in.size(), in.size()), Kib(in.size(), bd.size());
  VectorXd ub(bd.size()), ui_exact(in.size());
  for (size_t a = 0; a < in.size(); ++a) {
    ui_exact(a) = exact(in[a]);
    for (size_t b = 0; b < in.size(); ++b) Kii(a, b) = K(in[a], in[b]);
    for (size_t b = 0; b < bd.size(); ++b) Kib(a, b) = K(in[a], bd[b]);
  }
  for (size_t b = 0; b < bd.size(); ++b) ub(b) = exact(bd[b]);
  const VectorXd ui = Kii.ldlt().solve(-Kib * ub);
  return (ui - ui_exact).norm() / exact.norm();
}

}  // namespace fmbd::fem::test
