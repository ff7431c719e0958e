#pragma once
// The shell element tests' shared harness (MITC4/DKT and MITC9): a patch of
// elements with inner nodes, an exact field imposed on its boundary nodes and
// the inner nodes' error after a static solve; rigid-body modes of a node set;
// a frame tilted against the model axes.
#include <Eigen/Dense>
#include <algorithm>
#include <functional>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/model.hpp"

namespace fmbd::fem::test {

inline Eigen::Matrix3d skew3(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

// Rigid-body modes of nodes x_i about the origin: u = v + w x x_i, theta = w.
inline Eigen::MatrixXd rigid_modes(const std::vector<Eigen::Vector3d>& x) {
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(6 * x.size(), 6);
  for (size_t i = 0; i < x.size(); ++i) {
    R.block<3, 3>(6 * i, 0) = Eigen::Matrix3d::Identity();
    R.block<3, 3>(6 * i, 3) = -skew3(x[i]);
    R.block<3, 3>(6 * i + 3, 3) = Eigen::Matrix3d::Identity();
  }
  return R;
}

// An orthonormal frame tilted against the model axes.
inline Eigen::Matrix3d tilted_axes() {
  return (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()))
      .toRotationMatrix();
}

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
