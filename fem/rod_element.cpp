// Two-node rod: element matrices (fem/rod_element.hpp) and the rotations
// that nodes only rods connect leave without stiffness.
#include "fem/rod_element.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace fmbd::fem {
namespace {

void check_rod(const Material& mat, const RodSection& sec) {
  if (!(mat.E > 0) || !std::isfinite(mat.E)) throw InputError(msg("rod: expected Young's modulus E > 0, got ", mat.E));
  if (!(mat.nu > -1.0 && mat.nu < 0.5 + 1e-12))
    throw InputError(msg("rod: expected Poisson's ratio nu in (-1, 0.5], got ", mat.nu));
  if (!(sec.A > 0) || !std::isfinite(sec.A)) throw InputError(msg("rod: expected section area A > 0, got ", sec.A));
  if (!(sec.J >= 0) || !std::isfinite(sec.J)) throw InputError(msg("rod: expected torsion constant J >= 0, got ", sec.J));
}

// [a, b; b, a] on DOF i of node 1 and node 2 along direction e (model axes).
void add_pair(Mat12& K, int offset, const Vec3& e, double a, double b) {
  const Mat3 P = e * e.transpose();
  K.block<3, 3>(offset, offset) += a * P;
  K.block<3, 3>(6 + offset, 6 + offset) += a * P;
  K.block<3, 3>(offset, 6 + offset) += b * P;
  K.block<3, 3>(6 + offset, offset) += b * P;
}

// The same pair on all three translations (identity in place of e e^T).
void add_translation_pair(Mat12& M, double a, double b) {
  for (int i = 0; i < 3; ++i) {
    M(i, i) += a;
    M(6 + i, 6 + i) += a;
    M(i, 6 + i) += b;
    M(6 + i, i) += b;
  }
}

}  // namespace

Vec3 rod_axis(const Vec3& x1, const Vec3& x2) {
  const Vec3 d = x2 - x1;
  const double L = d.norm();
  const double scale = std::max({x1.norm(), x2.norm(), 1e-300});
  if (!(L > 1e-12 * scale))
    throw InputError(msg("rod: zero length (both nodes at (", x1.transpose(), "), length ", L, ")"));
  return d / L;
}

double rod_mass_per_length(const Material& mat, const RodSection& sec) { return mat.rho * sec.A + sec.nsm; }

Mat12 rod_stiffness(const Vec3& x1, const Vec3& x2, const Material& mat, const RodSection& sec) {
  const Vec3 e = rod_axis(x1, x2);
  check_rod(mat, sec);
  const double L = (x2 - x1).norm();
  Mat12 K = Mat12::Zero();
  const double ka = mat.E * sec.A / L, kt = mat.G() * sec.J / L;
  add_pair(K, 0, e, ka, -ka);
  add_pair(K, 3, e, kt, -kt);
  return K;
}

Mat12 rod_mass(const Vec3& x1, const Vec3& x2, const Material& mat, const RodSection& sec, MassFormulation form) {
  const Vec3 e = rod_axis(x1, x2);
  check_rod(mat, sec);
  if (!(mat.rho >= 0) || !(sec.nsm >= 0) || !(rod_mass_per_length(mat, sec) > 0))
    throw InputError(msg("rod: expected density rho >= 0 and non-structural mass nsm >= 0, not both 0; got rho = ",
                         mat.rho, ", nsm = ", sec.nsm));
  const double L = (x2 - x1).norm();
  const double m = rod_mass_per_length(mat, sec) * L, jp = mat.rho * sec.J * L;
  Mat12 M = Mat12::Zero();
  if (form == MassFormulation::Lumped) {
    add_translation_pair(M, m / 2, 0.0);
    add_pair(M, 3, e, jp / 2, 0.0);
  } else {
    add_translation_pair(M, m / 3, m / 6);
    add_pair(M, 3, e, jp / 3, jp / 6);
  }
  return M;
}

Shape3x12 rod_translation_shape(double xi) {
  Shape3x12 N = Shape3x12::Zero();
  N.block<3, 3>(0, 0) = (1 - xi) * Mat3::Identity();
  N.block<3, 3>(0, 6) = xi * Mat3::Identity();
  return N;
}

Shape3x12 rod_rotation_shape(const Vec3& x1, const Vec3& x2, double xi) {
  const Vec3 e = rod_axis(x1, x2);
  const Mat3 P = e * e.transpose();
  Shape3x12 N = Shape3x12::Zero();
  N.block<3, 3>(0, 3) = (1 - xi) * P;
  N.block<3, 3>(0, 9) = xi * P;
  return N;
}

double rod_axial_force(const Vec3& x1, const Vec3& x2, const Material& mat, const RodSection& sec,
                       const Eigen::Matrix<double, 12, 1>& d_e) {
  const Vec3 e = rod_axis(x1, x2);
  check_rod(mat, sec);
  return mat.E * sec.A * e.dot(d_e.segment<3>(6) - d_e.segment<3>(0)) / (x2 - x1).norm();
}

Mat12 rod_geometric_stiffness(const Vec3& x1, const Vec3& x2, double N) {
  rod_axis(x1, x2);
  Mat12 K = Mat12::Zero();
  add_translation_pair(K, N / (x2 - x1).norm(), -N / (x2 - x1).norm());
  return K;
}

std::vector<UnresistedRotation> unresisted_rotations(const Model& model) {
  const int nn = model.num_nodes();
  std::vector<char> rod(nn, 0), other(nn, 0);
  std::vector<Mat3> axes(nn, Mat3::Zero());  // sum of e e^T over the node's rods with J > 0
  for (const auto& b : model.beams) {
    const ElementSet& set = model.sets[b.set];
    const bool is_rod = set.kind == SetKind::Rod;
    for (int n : b.nodes) (is_rod ? rod : other)[n] = 1;
    if (is_rod && set.rod.J > 0) {
      const Vec3 e = rod_axis(model.nodes[b.nodes[0]], model.nodes[b.nodes[1]]);
      for (int n : b.nodes) axes[n] += e * e.transpose();
    }
  }
  for (const auto& s : model.shells)
    for (int a = 0; a < s.num_nodes; ++a) other[s.nodes[a]] = 1;
  for (const auto& l : model.rigid_links) {
    other[l.reference] = 1;
    for (int d : l.dependents) other[d] = 1;
  }
  std::vector<UnresistedRotation> out;
  for (int n = 0; n < nn; ++n) {
    if (!rod[n] || other[n]) continue;
    // Eigenvalues of sum e e^T lie in [0, count]; an axis is unresisted when
    // its eigenvalue is zero to rounding (rods at an angle give sin^2 > 1e-12).
    Eigen::SelfAdjointEigenSolver<Mat3> es(axes[n]);
    const double top = std::max(es.eigenvalues().maxCoeff(), 1.0);
    for (int k = 0; k < 3; ++k)
      if (es.eigenvalues()(k) <= 1e-12 * top) out.push_back({n, es.eigenvectors().col(k).normalized()});
  }
  return out;
}

}  // namespace fmbd::fem
