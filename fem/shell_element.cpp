// Shell element entry points: stiffness dispatch to the element formulations,
// mass, pressure load and the translational interpolation (shared by both
// elements: bilinear / linear translations of the projected mid-surface).
#include "fem/shell_element.hpp"

#include <Eigen/Dense>

#include "fem/check.hpp"
#include "fem/shell_common.hpp"

namespace fmbd::fem {

namespace {

// Parent-domain shape function values at (xi, eta).
Eigen::VectorXd shape_values(int n, double xi, double eta) {
  if (n == 4) return shell::quad_shape(xi, eta);
  return Eigen::Vector3d(1 - xi - eta, xi, eta);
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
      }
  } else {
    // Interior 3-point rule, degree 2: (L2, L3) = (1/6,1/6), (2/3,1/6), (1/6,2/3).
    for (const auto& pt : {std::array<double, 2>{1.0 / 6, 1.0 / 6}, std::array<double, 2>{2.0 / 3, 1.0 / 6},
                           std::array<double, 2>{1.0 / 6, 2.0 / 3}}) {
      q.points.push_back(pt);
      q.weights.push_back(f.area / 3);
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
                             MassFormulation form, long tag) {
  shell::check_shell_material(mat, thickness, tag);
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
  const shell::ShellFrame f = shell::shell_frame(x, tag);
  const Vec3 e3 = f.R.row(2).transpose();
  const ShellQuadrature q = quadrature(f);
  Eigen::VectorXd load = Eigen::VectorXd::Zero(6 * f.n);
  for (size_t k = 0; k < q.weights.size(); ++k)
    load += (p * q.weights[k]) * translation_shape(f, q.points[k][0], q.points[k][1]).transpose() * e3;
  return load;
}

Eigen::MatrixXd shell_translation_shape(const std::vector<Vec3>& x, double xi, double eta) {
  return translation_shape(shell::shell_frame(x, 0), xi, eta);
}

ShellQuadrature shell_mass_quadrature(const std::vector<Vec3>& x) {
  return quadrature(shell::shell_frame(x, 0));
}

}  // namespace fmbd::fem
