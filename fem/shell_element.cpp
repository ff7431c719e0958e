// Shell element entry points: stiffness dispatch to the element formulations,
// mass, pressure load and the translational interpolation (bilinear / linear
// translations of the projected mid-surface for the flat elements,
// biquadratic on the curved mid-surface for the 9-node one), and the nodal
// directors of the 9-node shells.
#include "fem/shell_element.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "fem/shell_common.hpp"

namespace fmbd::fem {

namespace {

// Parent-domain shape function values at (xi, eta).
Eigen::VectorXd shape_values(int n, double xi, double eta) {
  if (n == 4) return shell::quad_shape(xi, eta);
  return Eigen::Vector3d(1 - xi - eta, xi, eta);
}

constexpr double kGauss3x[3] = {-0.77459666924148337704, 0.0, 0.77459666924148337704};
constexpr double kGauss3w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};

// ---- 9-node: curved mid-surface ----
ShellQuadrature quadrature9(const std::vector<Vec3>& x) {
  ShellQuadrature q;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const shell::SurfacePoint p = shell::quad9_surface_point(x, kGauss3x[i], kGauss3x[j]);
      q.points.push_back({kGauss3x[i], kGauss3x[j]});
      q.weights.push_back(kGauss3w[i] * kGauss3w[j] * p.dA);
      q.normals.push_back(p.R.row(2).transpose());
    }
  return q;
}

Eigen::MatrixXd translation_shape9(double xi, double eta) {
  const Eigen::Matrix<double, 9, 1> N = shell::quad9_shape(xi, eta);
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(3, 54);
  for (int i = 0; i < 9; ++i) S.block<3, 3>(0, 6 * i) = N(i) * Mat3::Identity();
  return S;
}

ShellMatrices shell_matrices9(const std::vector<Vec3>& x, const Material& mat, double thickness,
                              MassFormulation form, long tag, const std::array<Vec3, 9>* directors) {
  shell::check_quad9(x, tag);
  ShellMatrices out;
  out.K = shell::mitc9_stiffness(x, directors ? *directors : shell::quad9_node_normals(x), mat, thickness);
  out.K = 0.5 * (out.K + out.K.transpose()).eval();
  const double rho_t = mat.rho * thickness;
  const double rotary = thickness * thickness / 12.0;
  const ShellQuadrature q = quadrature9(x);
  out.M = Eigen::MatrixXd::Zero(54, 54);
  if (form == MassFormulation::Consistent) {
    for (size_t k = 0; k < q.weights.size(); ++k) {
      const Eigen::Matrix<double, 9, 1> N = shell::quad9_shape(q.points[k][0], q.points[k][1]);
      const Mat3 P = Mat3::Identity() - q.normals[k] * q.normals[k].transpose();
      for (int i = 0; i < 9; ++i)
        for (int j = 0; j < 9; ++j) {
          const double m = rho_t * q.weights[k] * N(i) * N(j);
          out.M.block<3, 3>(6 * i, 6 * j).diagonal().array() += m;
          out.M.block<3, 3>(6 * i + 3, 6 * j + 3) += (m * rotary) * P;
        }
    }
  } else {
    // Row sums (all positive for the 9-node Lagrange element); the rotary
    // inertia about the node's own tangent plane, so each block is PSD.
    Eigen::Matrix<double, 9, 1> m = Eigen::Matrix<double, 9, 1>::Zero();
    for (size_t k = 0; k < q.weights.size(); ++k)
      m += (rho_t * q.weights[k]) * shell::quad9_shape(q.points[k][0], q.points[k][1]);
    const std::array<Vec3, 9> n = shell::quad9_node_normals(x);
    for (int i = 0; i < 9; ++i) {
      out.M.block<3, 3>(6 * i, 6 * i) = m(i) * Mat3::Identity();
      out.M.block<3, 3>(6 * i + 3, 6 * i + 3) = (m(i) * rotary) * (Mat3::Identity() - n[i] * n[i].transpose());
    }
  }
  return out;
}

ShellQuadrature quadrature(const shell::ShellFrame& f) {
  ShellQuadrature q;
  if (f.n == 4) {
    for (double eta : {-shell::kGauss2, shell::kGauss2})
      for (double xi : {-shell::kGauss2, shell::kGauss2}) {
        const Eigen::Matrix<double, 2, 4> dN = shell::quad_shape_derivatives(xi, eta);
        Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
        for (int i = 0; i < 4; ++i) J += dN.col(i) * f.p[i].transpose();
        q.points.push_back({xi, eta});
        q.weights.push_back(J.determinant());
        q.normals.push_back(f.R.row(2).transpose());
      }
  } else {
    // Interior 3-point rule, degree 2: (L2, L3) = (1/6,1/6), (2/3,1/6), (1/6,2/3).
    for (const auto& pt : {std::array<double, 2>{1.0 / 6, 1.0 / 6}, std::array<double, 2>{2.0 / 3, 1.0 / 6},
                           std::array<double, 2>{1.0 / 6, 2.0 / 3}}) {
      q.points.push_back(pt);
      q.weights.push_back(f.area / 3);
      q.normals.push_back(f.R.row(2).transpose());
    }
  }
  return q;
}

Eigen::MatrixXd translation_shape(const shell::ShellFrame& f, double xi, double eta) {
  const Eigen::VectorXd N = shape_values(f.n, xi, eta);
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(3, 6 * f.n);
  for (int i = 0; i < f.n; ++i) {
    // Projected point p_i moves as u_i + r_i x (p_i - x_i).
    S.block<3, 3>(0, 6 * i) = N(i) * Mat3::Identity();
    S.block<3, 3>(0, 6 * i + 3) = -N(i) * shell::skew(f.offset[i]);
  }
  return S;
}

}  // namespace

ShellMatrices shell_matrices(const std::vector<Vec3>& x, const Material& mat, double thickness,
                             MassFormulation form, long tag, const std::array<Vec3, 9>* directors) {
  shell::check_shell_material(mat, thickness, tag);
  if (x.size() == 9) return shell_matrices9(x, mat, thickness, form, tag, directors);
  const shell::ShellFrame f = shell::shell_frame(x, tag);
  const Eigen::MatrixXd A = shell::local_from_model(f);
  const Eigen::MatrixXd K_local = f.n == 4 ? shell::mitc4_local_stiffness(f, mat, thickness)
                                           : shell::tri3_local_stiffness(f, mat, thickness);
  ShellMatrices out;
  out.K = A.transpose() * K_local * A;
  out.K = 0.5 * (out.K + out.K.transpose()).eval();

  const int nd = 6 * f.n;
  const double rho_t = mat.rho * thickness;
  const double rotary = thickness * thickness / 12.0;  // rho t^3/12 = rho t * t^2/12
  const Vec3 e3 = f.R.row(2).transpose();
  const Mat3 P = Mat3::Identity() - e3 * e3.transpose();  // in-plane rotations only
  const ShellQuadrature q = quadrature(f);
  out.M = Eigen::MatrixXd::Zero(nd, nd);
  if (form == MassFormulation::Consistent) {
    for (size_t k = 0; k < q.weights.size(); ++k) {
      const Eigen::MatrixXd S = translation_shape(f, q.points[k][0], q.points[k][1]);
      const Eigen::VectorXd N = shape_values(f.n, q.points[k][0], q.points[k][1]);
      out.M += (rho_t * q.weights[k]) * S.transpose() * S;
      for (int i = 0; i < f.n; ++i)
        for (int j = 0; j < f.n; ++j)
          out.M.block<3, 3>(6 * i + 3, 6 * j + 3) += (rho_t * rotary * q.weights[k] * N(i) * N(j)) * P;
    }
  } else {
    Eigen::VectorXd m = Eigen::VectorXd::Zero(f.n);  // row sums: rho t int N_i dA
    for (size_t k = 0; k < q.weights.size(); ++k)
      m += (rho_t * q.weights[k]) * shape_values(f.n, q.points[k][0], q.points[k][1]);
    for (int i = 0; i < f.n; ++i) {
      out.M.block<3, 3>(6 * i, 6 * i) = m(i) * Mat3::Identity();
      out.M.block<3, 3>(6 * i + 3, 6 * i + 3) = (m(i) * rotary) * P;
    }
  }
  return out;
}

Eigen::VectorXd shell_pressure_load(const std::vector<Vec3>& x, double p, long tag) {
  if (x.size() == 9) {
    shell::check_quad9(x, tag);
    const ShellQuadrature q = quadrature9(x);
    Eigen::VectorXd load = Eigen::VectorXd::Zero(54);
    for (size_t k = 0; k < q.weights.size(); ++k)
      load += (p * q.weights[k]) * translation_shape9(q.points[k][0], q.points[k][1]).transpose() * q.normals[k];
    return load;
  }
  const shell::ShellFrame f = shell::shell_frame(x, tag);
  const Vec3 e3 = f.R.row(2).transpose();
  const ShellQuadrature q = quadrature(f);
  Eigen::VectorXd load = Eigen::VectorXd::Zero(6 * f.n);
  for (size_t k = 0; k < q.weights.size(); ++k)
    load += (p * q.weights[k]) * translation_shape(f, q.points[k][0], q.points[k][1]).transpose() * e3;
  return load;
}

Eigen::MatrixXd shell_translation_shape(const std::vector<Vec3>& x, double xi, double eta) {
  if (x.size() == 9) return translation_shape9(xi, eta);
  return translation_shape(shell::shell_frame(x, 0), xi, eta);
}

ShellQuadrature shell_mass_quadrature(const std::vector<Vec3>& x) {
  if (x.size() == 9) return quadrature9(x);
  return quadrature(shell::shell_frame(x, 0));
}

std::vector<Vec3> shell_node_normals(const std::vector<Vec3>& x) {
  if (x.size() == 9) {
    const std::array<Vec3, 9> n = shell::quad9_node_normals(x);
    return std::vector<Vec3>(n.begin(), n.end());
  }
  return std::vector<Vec3>(x.size(), shell::shell_frame(x, 0).R.row(2).transpose());
}

std::vector<std::array<Vec3, 9>> shell_directors(const Model& model) {
  std::vector<std::array<Vec3, 9>> own(model.shells.size());
  // Per node: the (element, local node) entries of the 9-node shells there.
  std::vector<std::vector<std::pair<int, int>>> at(model.num_nodes());
  std::vector<Vec3> xs;
  for (size_t e = 0; e < model.shells.size(); ++e) {
    const ShellElement& el = model.shells[e];
    own[e].fill(Vec3::Zero());
    if (el.num_nodes != 9) continue;
    xs.clear();
    for (int a = 0; a < 9; ++a) xs.push_back(model.nodes[el.nodes[a]]);
    shell::check_quad9(xs, el.tag);
    own[e] = shell::quad9_node_normals(xs);
    for (int a = 0; a < 9; ++a) at[el.nodes[a]].emplace_back(static_cast<int>(e), a);
  }
  const double cos_limit = std::cos(kShellDirectorAngleDeg * std::numbers::pi / 180.0);
  std::vector<std::array<Vec3, 9>> out = own;
  for (const auto& entries : at)
    for (const auto& [e, a] : entries) {
      const Vec3& mine = own[e][a];
      Vec3 sum = Vec3::Zero();
      for (const auto& [f, b] : entries)
        if (own[f][b].dot(mine) >= cos_limit) sum += own[f][b];
      out[e][a] = sum.normalized();
    }
  return out;
}

}  // namespace fmbd::fem
