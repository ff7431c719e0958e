// 4-node flat shell: MITC4 bending and transverse shear (Dvorkin & Bathe 1984),
// QM6 membrane (Taylor, Beresford & Wilson 1976) and the Hughes-Brezzi (1989)
// drilling term. Element-local; see fem/shell_element.hpp for the contract.
#include <Eigen/Dense>

#include "fem/shell_common.hpp"
#include "fem/shell_element.hpp"

namespace fmbd::fem::shell {

namespace {

using Mat2 = Eigen::Matrix2d;

Mat2 jacobian(const ShellFrame& f, double xi, double eta) {
  // J = [x,xi y,xi; x,eta y,eta]
  const Eigen::Matrix<double, 2, 4> dN = quad_shape_derivatives(xi, eta);
  Mat2 J = Mat2::Zero();
  for (int i = 0; i < 4; ++i) J += dN.col(i) * f.p[i].transpose();
  return J;
}

// Membrane + drilling over (u, v, rz) of the 4 nodes (12) and the 4 QM6
// incompatible amplitudes (u: 1-xi^2, 1-eta^2; v: 1-xi^2, 1-eta^2), condensed
// to 12 x 12. Incompatible-mode derivatives use J at the centre scaled by
// det J0 / det J (the QM6 correction), so their integral vanishes and the
// patch test is passed on any parallelogram or general quadrilateral.
struct MembranePoint {
  Eigen::Matrix<double, 3, 16> B;  // [exx, eyy, 2exy] from the 12 nodal + 4 incompatible DOFs
  Eigen::Matrix<double, 1, 16> g;  // rz - omega(u)
  double det = 0;
};

MembranePoint membrane_point(const ShellFrame& f, double xi, double eta) {
  const Mat2 J0 = jacobian(f, 0, 0);
  const double det0 = J0.determinant();
  const Mat2 J0inv = J0.inverse();
  const Mat2 J = jacobian(f, xi, eta);
  MembranePoint p;
  p.det = J.determinant();
  const Eigen::Matrix<double, 2, 4> dN = J.inverse() * quad_shape_derivatives(xi, eta);
  const Eigen::Vector4d N = quad_shape(xi, eta);
  Mat2 dPnat;
  dPnat << -2 * xi, 0, 0, -2 * eta;
  const Mat2 dP = (det0 / p.det) * J0inv * dPnat;  // columns: modes 1-xi^2, 1-eta^2
  p.B.setZero();
  p.g.setZero();
  // The strains and the rotation omega = (v,x - u,y) / 2 of a field with
  // x, y derivatives (dx, dy) in DOF u (of u) and DOF v (of v).
  auto field = [&](int u, int v, double dx, double dy) {
    p.B(0, u) = dx;
    p.B(1, v) = dy;
    p.B(2, u) = dy;
    p.B(2, v) = dx;
    p.g(u) = 0.5 * dy;
    p.g(v) = -0.5 * dx;
  };
  for (int i = 0; i < 4; ++i) {
    field(3 * i, 3 * i + 1, dN(0, i), dN(1, i));
    p.g(3 * i + 2) = N(i);
  }
  for (int k = 0; k < 2; ++k) field(12 + k, 14 + k, dP(0, k), dP(1, k));
  return p;
}

// Uncondensed 16 x 16 membrane + drilling stiffness.
Eigen::Matrix<double, 16, 16> membrane_drilling_full(const ShellFrame& f, const Material& mat, double t) {
  const Eigen::Matrix3d C = plane_stress(mat) * t;
  const double gamma_t = kShellDrillingRatio * mat.G() * t;
  Eigen::Matrix<double, 16, 16> K = Eigen::Matrix<double, 16, 16>::Zero();
  for (double xi : {-kGauss2, kGauss2})
    for (double eta : {-kGauss2, kGauss2}) {
      const MembranePoint p = membrane_point(f, xi, eta);
      K += p.det * (p.B.transpose() * C * p.B + gamma_t * p.g.transpose() * p.g);
    }
  return K;
}

Eigen::Matrix<double, 12, 12> membrane_drilling(const ShellFrame& f, const Material& mat, double t) {
  const Eigen::Matrix<double, 16, 16> K = membrane_drilling_full(f, mat, t);
  const Eigen::Matrix4d Kii = K.bottomRightCorner<4, 4>();
  return K.topLeftCorner<12, 12>() -
         K.topRightCorner<12, 4>() * Kii.ldlt().solve(K.bottomLeftCorner<4, 12>());
}

// Bending and MITC4 shear over (w, rx, ry) of the 4 nodes. Kinematics: the
// in-plane displacement at height z is z (ry, -rx), so curvatures are
// (ry,x, -rx,y, ry,y - rx,x) and shears (w,x + ry, w,y - rx).
Eigen::Matrix<double, 12, 12> bending_shear(const ShellFrame& f, const Material& mat, double t) {
  const Eigen::Matrix3d Db = plane_stress(mat) * (t * t * t / 12.0);
  const double Ds = kShellShearFactor * mat.G() * t;
  using Row = Eigen::Matrix<double, 1, 12>;
  // Covariant shear e_xi = w,xi + x,xi ry - y,xi rx (and e_eta) at a point.
  auto covariant = [&](double xi, double eta, int dir) {
    const Mat2 J = jacobian(f, xi, eta);
    const Eigen::Matrix<double, 2, 4> dN = quad_shape_derivatives(xi, eta);
    const Eigen::Vector4d N = quad_shape(xi, eta);
    Row e = Row::Zero();
    for (int i = 0; i < 4; ++i) {
      e(3 * i) = dN(dir, i);
      e(3 * i + 1) = -J(dir, 1) * N(i);
      e(3 * i + 2) = J(dir, 0) * N(i);
    }
    return e;
  };
  // Tying points: A (0,1), C (0,-1) for e_xi; D (1,0), B (-1,0) for e_eta.
  const Row eA = covariant(0, 1, 0), eC = covariant(0, -1, 0);
  const Row eD = covariant(1, 0, 1), eB = covariant(-1, 0, 1);

  Eigen::Matrix<double, 12, 12> K = Eigen::Matrix<double, 12, 12>::Zero();
  for (double xi : {-kGauss2, kGauss2})
    for (double eta : {-kGauss2, kGauss2}) {
      const Mat2 J = jacobian(f, xi, eta);
      const double det = J.determinant();
      const Eigen::Matrix<double, 2, 4> dN = J.inverse() * quad_shape_derivatives(xi, eta);
      Eigen::Matrix<double, 3, 12> Bb = Eigen::Matrix<double, 3, 12>::Zero();
      for (int i = 0; i < 4; ++i) {
        const int rx = 3 * i + 1, ry = 3 * i + 2;
        Bb(0, ry) = dN(0, i);
        Bb(1, rx) = -dN(1, i);
        Bb(2, ry) = dN(1, i);
        Bb(2, rx) = -dN(0, i);
      }
      Eigen::Matrix<double, 2, 12> cov;
      cov.row(0) = 0.5 * (1 + eta) * eA + 0.5 * (1 - eta) * eC;
      cov.row(1) = 0.5 * (1 + xi) * eD + 0.5 * (1 - xi) * eB;
      const Eigen::Matrix<double, 2, 12> Bs = J.inverse() * cov;  // covariant = J * cartesian
      K += det * (Bb.transpose() * Db * Bb + Ds * Bs.transpose() * Bs);
    }
  return K;
}

}  // namespace

Eigen::MatrixXd mitc4_local_stiffness(const ShellFrame& f, const Material& mat, double thickness) {
  return membrane_plus_bending(membrane_drilling(f, mat, thickness), bending_shear(f, mat, thickness));
}

std::vector<Eigen::Vector3d> mitc4_membrane_strains(const ShellFrame& f, const Material& mat, double thickness,
                                                    const Eigen::VectorXd& d_local,
                                                    const std::vector<std::array<double, 2>>& points) {
  Eigen::Matrix<double, 16, 1> d = Eigen::Matrix<double, 16, 1>::Zero();
  d.head<12>() = membrane_dofs(d_local);
  // The condensed incompatible amplitudes: K_ii alpha = -K_ic d_c.
  const Eigen::Matrix<double, 16, 16> K = membrane_drilling_full(f, mat, thickness);
  const Eigen::Matrix4d Kii = K.bottomRightCorner<4, 4>();
  d.tail<4>() = -Kii.ldlt().solve(K.bottomLeftCorner<4, 12>() * d.head<12>());
  std::vector<Eigen::Vector3d> strains;
  strains.reserve(points.size());
  for (const auto& pt : points) strains.push_back(membrane_point(f, pt[0], pt[1]).B * d);
  return strains;
}

}  // namespace fmbd::fem::shell
