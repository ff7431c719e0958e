#include "fem/shell_common.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "core/errors.hpp"
#include "fem/shell_element.hpp"

namespace fmbd::fem::shell {


Eigen::Vector4d quad_shape(double xi, double eta) {
  return 0.25 * Eigen::Vector4d((1 - xi) * (1 - eta), (1 + xi) * (1 - eta), (1 + xi) * (1 + eta),
                                (1 - xi) * (1 + eta));
}

Eigen::Matrix<double, 2, 4> quad_shape_derivatives(double xi, double eta) {
  Eigen::Matrix<double, 2, 4> d;
  d << -(1 - eta), (1 - eta), (1 + eta), -(1 + eta),  //
      -(1 - xi), -(1 + xi), (1 + xi), (1 - xi);
  return 0.25 * d;
}

void check_shell_material(const Material& mat, double thickness, long tag) {
  if (!(thickness > 0) || !std::isfinite(thickness))
    throw InputError(msg("shell element ", tag, ": expected thickness > 0, got ", thickness));
  if (!(mat.E > 0) || !std::isfinite(mat.E))
    throw InputError(msg("shell element ", tag, " (material '", mat.name, "'): expected E > 0, got ", mat.E));
  if (!(mat.rho > 0) || !std::isfinite(mat.rho))
    throw InputError(
        msg("shell element ", tag, " (material '", mat.name, "'): expected density > 0, got ", mat.rho));
  if (!(mat.nu > -1.0 && mat.nu < 0.5))
    throw InputError(msg("shell element ", tag, " (material '", mat.name,
                         "'): expected Poisson's ratio in (-1, 0.5), got ", mat.nu));
}

Eigen::Matrix3d plane_stress(const Material& mat) {
  const double c = mat.E / (1.0 - mat.nu * mat.nu);
  Eigen::Matrix3d C;
  C << c, c * mat.nu, 0, c * mat.nu, c, 0, 0, 0, c * (1.0 - mat.nu) / 2.0;
  return C;
}

namespace {
constexpr int kMembrane[3] = {0, 1, 5};  // u, v, rz within a node's 6
constexpr int kBending[3] = {2, 3, 4};   // w, rx, ry
}  // namespace

Eigen::MatrixXd membrane_plus_bending(const Eigen::MatrixXd& Km, const Eigen::MatrixXd& Kb) {
  const int n = static_cast<int>(Km.rows());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      K(6 * (a / 3) + kMembrane[a % 3], 6 * (b / 3) + kMembrane[b % 3]) += Km(a, b);
      K(6 * (a / 3) + kBending[a % 3], 6 * (b / 3) + kBending[b % 3]) += Kb(a, b);
    }
  return K;
}

Eigen::VectorXd membrane_dofs(const Eigen::VectorXd& d_local) {
  Eigen::VectorXd d(d_local.size() / 2);
  for (int a = 0; a < d.size(); ++a) d(a) = d_local(6 * (a / 3) + kMembrane[a % 3]);
  return d;
}

ShellFrame shell_frame(const std::vector<Vec3>& x, long tag) {
  const int n = static_cast<int>(x.size());
  if (n != 3 && n != 4)
    throw InputError(msg("shell element ", tag, ": expected 3 or 4 nodes, got ", n));
  ShellFrame f;
  f.n = n;
  double max_edge2 = 0;
  for (int i = 0; i < n; ++i) max_edge2 = std::max(max_edge2, (x[(i + 1) % n] - x[i]).squaredNorm());
  if (!(max_edge2 > 0) || !std::isfinite(max_edge2))
    throw InputError(msg("shell element ", tag, ": degenerate element (all nodes coincide)"));

  // Normal from the node ordering; |normal| = 2 * projected area for both shapes.
  const Vec3 normal = n == 3 ? Vec3((x[1] - x[0]).cross(x[2] - x[0])) : Vec3((x[2] - x[0]).cross(x[3] - x[1]));
  f.area = 0.5 * normal.norm();
  if (!(f.area > 1e-10 * max_edge2))
    throw InputError(msg("shell element ", tag, ": degenerate element (zero area; area ", f.area,
                         ", longest edge ", std::sqrt(max_edge2), ")"));
  const Vec3 e3 = normal.normalized();

  f.origin = Vec3::Zero();
  for (const auto& xi : x) f.origin += xi / n;
  Vec3 dir1 = n == 3 ? Vec3(x[1] - x[0]) : Vec3(x[1] + x[2] - x[0] - x[3]);
  dir1 -= dir1.dot(e3) * e3;
  const Vec3 e1 = dir1.normalized();
  const Vec3 e2 = e3.cross(e1);
  f.R.row(0) = e1.transpose();
  f.R.row(1) = e2.transpose();
  f.R.row(2) = e3.transpose();

  double h = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3 r = x[i] - f.origin;
    const double hi = r.dot(e3);
    h = std::max(h, std::abs(hi));
    f.offset[i] = -hi * e3;
    f.p[i] = Vec2(r.dot(e1), r.dot(e2));
  }
  if (n == 4) {
    f.warp = h / std::sqrt(f.area);
    if (f.warp > kShellMaxWarp)
      throw InputError(msg("shell element ", tag, ": quadrilateral warped beyond the limit (warp h/sqrt(A) = ",
                           f.warp, ", accepted <= ", kShellMaxWarp,
                           "); refine the mesh or split it into triangles"));
    // Convex and counter-clockwise: every corner turns left.
    for (int i = 0; i < 4; ++i) {
      const Vec2 a = f.p[(i + 1) % 4] - f.p[i];
      const Vec2 b = f.p[(i + 3) % 4] - f.p[i];
      const double corner = a.x() * b.y() - a.y() * b.x();
      if (!(corner > 1e-8 * f.area))
        throw InputError(msg("shell element ", tag, ": inverted or non-convex quadrilateral (corner at node ",
                             i + 1, " of the element has signed area ", 0.5 * corner, " of ", f.area,
                             "); check the node ordering"));
    }
  }
  return f;
}

Eigen::MatrixXd local_from_model(const ShellFrame& f) {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6 * f.n, 6 * f.n);
  for (int i = 0; i < f.n; ++i) {
    // u_p = u + r x offset = u - skew(offset) r; then rotate to element axes.
    A.block<3, 3>(6 * i, 6 * i) = f.R;
    A.block<3, 3>(6 * i, 6 * i + 3) = -f.R * skew(f.offset[i]);
    A.block<3, 3>(6 * i + 3, 6 * i + 3) = f.R;
  }
  return A;
}

}  // namespace fmbd::fem::shell
