// Two-node 3D beam: element matrices in element axes, rotated to model axes.
//
// Local DOF order (per node): u (axial), v (along y), w (along z), theta_x,
// theta_y, theta_z. Bending in x-y uses (v, theta_z) with theta_z = +dv/dx in
// the Euler-Bernoulli limit; bending in x-z uses (w, theta_y) with
// theta_y = -dw/dx, so its coupling terms change sign. The x-z plane is handled
// as the x-y plane in the "slope" variable phi = -theta_y.
//
// Timoshenko: the interpolation is the exact static solution of the Timoshenko
// beam (Przemieniecki, Theory of Matrix Structural Analysis, 1968, Sec. 5.6 and
// 11.5; Archer 1965), so stiffness, consistent mass and
// beam_translation_shape() all use the same shape functions. Phi = 0 gives the
// Hermite cubic of Euler-Bernoulli.
#include "fem/beam_element.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace fmbd::fem {
namespace {

using Mat4 = Eigen::Matrix4d;

// Positions (0-based) of a plane's four DOFs in the local 12-vector.
constexpr int kPlaneXY[4] = {1, 5, 7, 11};   // v1, theta_z1, v2, theta_z2
constexpr int kPlaneXZ[4] = {2, 4, 8, 10};   // w1, theta_y1, w2, theta_y2
// Sign that maps a plane's DOFs to (v, slope, v, slope): +1 for x-y, -1 on theta_y.
constexpr double kSignXY[4] = {1, 1, 1, 1};
constexpr double kSignXZ[4] = {1, -1, 1, -1};

struct Geometry {
  double L = 0;
  Mat3 R;  // rows e_x, e_y, e_z
};

Geometry geometry(const Vec3& x1, const Vec3& x2, const Vec3& v) {
  return {(x2 - x1).norm(), beam_axes(x1, x2, v)};
}

void check_positive(const char* what, double value) {
  if (!(value > 0) || !std::isfinite(value))
    throw InputError(msg("beam: expected ", what, " > 0, got ", value));
}

void check_stiffness_input(const Material& mat, const BeamSection& sec) {
  check_positive("Young's modulus E", mat.E);
  if (!(mat.nu > -1.0 && mat.nu < 0.5 + 1e-12))
    throw InputError(msg("beam: expected Poisson's ratio nu in (-1, 0.5], got ", mat.nu));
  check_positive("section area A", sec.A);
  check_positive("second moment Iy", sec.Iy);
  check_positive("second moment Iz", sec.Iz);
  check_positive("torsion constant J", sec.J);
  if (sec.theory == BeamTheory::Timoshenko) {
    check_positive("shear correction factor ky (Timoshenko)", sec.ky);
    check_positive("shear correction factor kz (Timoshenko)", sec.kz);
  }
}

// Shear parameters: Phi_y for the x-y plane (shear along y, bending stiffness
// E Iz), Phi_z for the x-z plane (shear along z, E Iy).
double phi_xy(double L, const Material& mat, const BeamSection& sec) {
  if (sec.theory != BeamTheory::Timoshenko) return 0.0;
  return 12.0 * mat.E * sec.Iz / (sec.ky * mat.G() * sec.A * L * L);
}
double phi_xz(double L, const Material& mat, const BeamSection& sec) {
  if (sec.theory != BeamTheory::Timoshenko) return 0.0;
  return 12.0 * mat.E * sec.Iy / (sec.kz * mat.G() * sec.A * L * L);
}

// Bending stiffness in (v1, s1, v2, s2), s the slope-like rotation.
Mat4 bending_stiffness(double EI, double L, double Phi) {
  const double L2 = L * L;
  Mat4 k;
  k << 12, 6 * L, -12, 6 * L,
       6 * L, (4 + Phi) * L2, -6 * L, (2 - Phi) * L2,
       -12, -6 * L, 12, -6 * L,
       6 * L, (2 - Phi) * L2, -6 * L, (4 + Phi) * L2;
  return EI / ((1 + Phi) * L2 * L) * k;
}

// Consistent translational mass rho A int N^T N dx (Przemieniecki eq. 11.41).
Mat4 bending_translational_mass(double rhoA, double L, double P) {
  const double P2 = P * P, L2 = L * L;
  const double a = 13.0 / 35 + 7.0 / 10 * P + P2 / 3;
  const double b = (11.0 / 210 + 11.0 / 120 * P + P2 / 24) * L;
  const double c = 9.0 / 70 + 3.0 / 10 * P + P2 / 6;
  const double d = (13.0 / 420 + 3.0 / 40 * P + P2 / 24) * L;
  const double e = (1.0 / 105 + P / 60 + P2 / 120) * L2;
  const double f = (1.0 / 140 + P / 60 + P2 / 120) * L2;
  Mat4 m;
  m << a, b, c, -d,
       b, e, d, -f,
       c, d, a, -b,
       -d, -f, -b, e;
  return rhoA * L / ((1 + P) * (1 + P)) * m;
}

// Rotary inertia rho I int Ns^T Ns dx of the bending rotation (Przemieniecki eq. 11.42).
Mat4 bending_rotary_mass(double rhoI, double L, double P) {
  const double P2 = P * P, L2 = L * L;
  const double a = 6.0 / 5;
  const double b = (1.0 / 10 - P / 2) * L;
  const double e = (2.0 / 15 + P / 6 + P2 / 3) * L2;
  const double f = (-1.0 / 30 - P / 6 + P2 / 6) * L2;
  Mat4 m;
  m << a, b, -a, b,
       b, e, -b, f,
       -a, -b, a, -b,
       b, f, -b, e;
  return rhoI / (L * (1 + P) * (1 + P)) * m;
}

void scatter_plane(Mat12& K, const Mat4& k, const int (&idx)[4], const double (&sign)[4]) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) K(idx[i], idx[j]) += sign[i] * sign[j] * k(i, j);
}

void scatter_bar(Mat12& K, double k11, double k12, int i1, int i2) {
  K(i1, i1) += k11;
  K(i2, i2) += k11;
  K(i1, i2) += k12;
  K(i2, i1) += k12;
}

// Local-to-model rotation of the 12 DOFs: d_local = T d_model.
Mat12 transformation(const Mat3& R) {
  Mat12 T = Mat12::Zero();
  for (int b = 0; b < 4; ++b) T.block<3, 3>(3 * b, 3 * b) = R;
  return T;
}

Mat12 to_model_axes(const Mat12& A_local, const Mat3& R) {
  const Mat12 T = transformation(R);
  Mat12 A = T.transpose() * A_local * T;
  return 0.5 * (A + A.transpose());  // exact symmetry despite rounding
}

// Timoshenko transverse shape functions of (v1, s1, v2, s2) at xi in [0, 1].
Eigen::RowVector4d transverse_shape(double L, double P, double xi) {
  const double x2 = xi * xi, x3 = x2 * xi;
  Eigen::RowVector4d N;
  N << 1 - 3 * x2 + 2 * x3 + P * (1 - xi),
       L * (xi - 2 * x2 + x3 + 0.5 * P * (xi - x2)),
       3 * x2 - 2 * x3 + P * xi,
       L * (-x2 + x3 + 0.5 * P * (x2 - xi));
  return N / (1 + P);
}

// d/dxi of transverse_shape.
Eigen::RowVector4d transverse_shape_dxi(double L, double P, double xi) {
  const double x2 = xi * xi;
  Eigen::RowVector4d dN;
  dN << -6 * xi + 6 * x2 - P,
        L * (1 - 4 * xi + 3 * x2 + 0.5 * P * (1 - 2 * xi)),
        6 * xi - 6 * x2 + P,
        L * (-2 * xi + 3 * x2 + 0.5 * P * (2 * xi - 1));
  return dN / (1 + P);
}

}  // namespace

Mat3 beam_axes(const Vec3& x1, const Vec3& x2, const Vec3& v) {
  const Vec3 d = x2 - x1;
  const double L = d.norm();
  const double scale = std::max({x1.norm(), x2.norm(), 1e-300});
  if (!(L > 1e-12 * scale))
    throw InputError(msg("beam: zero length (both nodes at (", x1.transpose(), "), length ", L, ")"));
  const Vec3 ex = d / L;
  const double vn = v.norm();
  if (!(vn > 0) || !std::isfinite(vn))
    throw InputError(msg("beam: orientation vector v = (", v.transpose(), ") is zero or not finite"));
  const Vec3 z = ex.cross(v / vn);
  // sin of the angle between v and the axis; below 1e-8 the y axis is noise.
  if (!(z.norm() > 1e-8))
    throw InputError(msg("beam: orientation vector v = (", v.transpose(),
                         ") is parallel to the element axis (", ex.transpose(),
                         "); choose v with a component normal to the element"));
  const Vec3 ez = z.normalized();
  const Vec3 ey = ez.cross(ex);
  Mat3 R;
  R.row(0) = ex;
  R.row(1) = ey;
  R.row(2) = ez;
  return R;
}

Mat12 beam_stiffness(const Vec3& x1, const Vec3& x2, const Material& mat, const BeamSection& sec) {
  const Geometry g = geometry(x1, x2, sec.orientation);
  check_stiffness_input(mat, sec);
  const double L = g.L;
  Mat12 K = Mat12::Zero();
  const double ka = mat.E * sec.A / L;
  const double kt = mat.G() * sec.J / L;
  scatter_bar(K, ka, -ka, 0, 6);
  scatter_bar(K, kt, -kt, 3, 9);
  scatter_plane(K, bending_stiffness(mat.E * sec.Iz, L, phi_xy(L, mat, sec)), kPlaneXY, kSignXY);
  scatter_plane(K, bending_stiffness(mat.E * sec.Iy, L, phi_xz(L, mat, sec)), kPlaneXZ, kSignXZ);
  return to_model_axes(K, g.R);
}

Mat12 beam_mass(const Vec3& x1, const Vec3& x2, const Material& mat, const BeamSection& sec,
                MassFormulation form) {
  const Geometry g = geometry(x1, x2, sec.orientation);
  check_stiffness_input(mat, sec);
  check_positive("density rho", mat.rho);
  const double L = g.L;
  const double rhoA = mat.rho * sec.A;
  const double rhoIp = mat.rho * (sec.Iy + sec.Iz);  // polar, for torsion
  Mat12 M = Mat12::Zero();
  if (form == MassFormulation::Lumped) {
    // Half the element at each node: the mass, its centre and the section's
    // rotary inertia rho*I*L are exact. The transverse inertia about the centre
    // is rho*A*L^3/4 instead of /12: the end lumps alone already exceed it, and
    // the negative nodal inertia needed to correct it would make M indefinite.
    const double m = 0.5 * rhoA * L;
    for (int n = 0; n < 2; ++n) {
      for (int i = 0; i < 3; ++i) M(6 * n + i, 6 * n + i) = m;
      M(6 * n + 3, 6 * n + 3) = 0.5 * rhoIp * L;
      M(6 * n + 4, 6 * n + 4) = 0.5 * mat.rho * sec.Iy * L;
      M(6 * n + 5, 6 * n + 5) = 0.5 * mat.rho * sec.Iz * L;
    }
    return to_model_axes(M, g.R);
  }
  const double ma = rhoA * L;
  scatter_bar(M, ma / 3, ma / 6, 0, 6);
  scatter_bar(M, rhoIp * L / 3, rhoIp * L / 6, 3, 9);
  const double Py = phi_xy(L, mat, sec), Pz = phi_xz(L, mat, sec);
  scatter_plane(M, bending_translational_mass(rhoA, L, Py), kPlaneXY, kSignXY);
  scatter_plane(M, bending_rotary_mass(mat.rho * sec.Iz, L, Py), kPlaneXY, kSignXY);
  scatter_plane(M, bending_translational_mass(rhoA, L, Pz), kPlaneXZ, kSignXZ);
  scatter_plane(M, bending_rotary_mass(mat.rho * sec.Iy, L, Pz), kPlaneXZ, kSignXZ);
  return to_model_axes(M, g.R);
}

namespace {

// The translation field at xi (d/dxi of it with `derivative`), element axes.
Eigen::Matrix<double, 3, 12> local_translation_shape(double L, const Material& mat, const BeamSection& sec, double xi,
                                                     bool derivative) {
  Eigen::Matrix<double, 3, 12> N = Eigen::Matrix<double, 3, 12>::Zero();
  N(0, 0) = derivative ? -1.0 : 1 - xi;
  N(0, 6) = derivative ? 1.0 : xi;
  const auto shape = derivative ? transverse_shape_dxi : transverse_shape;
  const Eigen::RowVector4d Ny = shape(L, phi_xy(L, mat, sec), xi);
  const Eigen::RowVector4d Nz = shape(L, phi_xz(L, mat, sec), xi);
  for (int j = 0; j < 4; ++j) {
    N(1, kPlaneXY[j]) = kSignXY[j] * Ny(j);
    N(2, kPlaneXZ[j]) = kSignXZ[j] * Nz(j);
  }
  return N;
}

}  // namespace

Eigen::Matrix<double, 3, 12> beam_translation_shape(const Vec3& x1, const Vec3& x2, const Material& mat,
                                                    const BeamSection& sec, double xi) {
  const Geometry g = geometry(x1, x2, sec.orientation);
  check_stiffness_input(mat, sec);
  // u_model = R^T u_local, d_local = T d_model.
  return g.R.transpose() * local_translation_shape(g.L, mat, sec, xi, false) * transformation(g.R);
}

Eigen::Matrix<double, 3, 12> beam_rotation_shape(const Vec3& x1, const Vec3& x2, const Material& mat,
                                                 const BeamSection& sec, double xi) {
  const Geometry g = geometry(x1, x2, sec.orientation);
  const double L = g.L;
  auto slope = [&](double P) {  // the rotation s over (v1, s1, v2, s2)
    Eigen::RowVector4d N;
    N << 6 * (xi * xi - xi) / L, 1 - 4 * xi + 3 * xi * xi + P * (1 - xi), -6 * (xi * xi - xi) / L,
        -2 * xi + 3 * xi * xi + P * xi;
    return Eigen::RowVector4d(N / (1 + P));
  };
  const Eigen::RowVector4d Sy = slope(phi_xy(L, mat, sec)), Sz = slope(phi_xz(L, mat, sec));
  Eigen::Matrix<double, 3, 12> N = Eigen::Matrix<double, 3, 12>::Zero();  // local rotations of local DOFs
  N(0, 3) = 1 - xi;
  N(0, 9) = xi;
  for (int j = 0; j < 4; ++j) {
    N(2, kPlaneXY[j]) = Sy(j);                // theta_z = s
    N(1, kPlaneXZ[j]) = -kSignXZ[j] * Sz(j);  // theta_y = -s
  }
  return g.R.transpose() * N * transformation(g.R);
}

Eigen::Matrix<double, 3, 12> beam_translation_shape_derivative(const Vec3& x1, const Vec3& x2, const Material& mat,
                                                               const BeamSection& sec, double xi) {
  const Geometry g = geometry(x1, x2, sec.orientation);
  check_stiffness_input(mat, sec);
  const Eigen::Matrix<double, 3, 12> B = local_translation_shape(g.L, mat, sec, xi, true) / g.L;  // d/ds = d/dxi / L
  return g.R.transpose() * B * transformation(g.R);
}

}  // namespace fmbd::fem
