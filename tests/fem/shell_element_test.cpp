// Element-level checks of the flat shells (fem/shell_element.hpp): rigid-body
// null space, symmetry, rigid mass and inertia, membrane and bending patch
// tests (MacNeal & Harder 1985 patch), pressure load resultants, the
// translational interpolation and quadrature, and the bad-input messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "fem/assembly.hpp"
#include "core/errors.hpp"
#include "fem/shell_element.hpp"
#include "tests/fem/shell_patch.hpp"
#include "tests/fem/shell_test_meshes.hpp"

namespace fmbd::fem {
namespace {

using ::testing::HasSubstr;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using test::nodal_field;
using test::rigid_modes;
using test::skew3;
using test::tilted_axes;
using test::Patch;
using test::patch_error;

constexpr double kTol = 1e-10;          // round-off level checks, relative to the matrix/field size
constexpr double kZeroEigenRatio = 1e-9;  // eigenvalue / largest below this counts as zero

Material steel() { return Material{"steel", 2.1e11, 0.3, 7800}; }

std::vector<Vec3> place(const std::vector<Eigen::Vector2d>& pts, const Mat3& axes, const Vec3& origin,
                        const std::vector<double>& out_of_plane = {}) {
  std::vector<Vec3> x;
  for (size_t i = 0; i < pts.size(); ++i)
    x.push_back(origin + axes.col(0) * pts[i].x() + axes.col(1) * pts[i].y() +
                axes.col(2) * (out_of_plane.empty() ? 0.0 : out_of_plane[i]));
  return x;
}

const std::vector<Eigen::Vector2d> kQuad = {{0, 0}, {2.0, 0.3}, {2.4, 1.7}, {-0.2, 1.2}};
const std::vector<Eigen::Vector2d> kTri = {{0, 0}, {2.0, 0.3}, {0.6, 1.7}};

struct Case {
  const char* name;
  std::vector<Vec3> x;
};

std::vector<Case> cases() {
  const Mat3 Q = tilted_axes();
  const Vec3 o(1.0, -2.0, 0.5);
  return {{"flat quad", place(kQuad, Q, o)},
          {"warped quad", place(kQuad, Q, o, {0.04, -0.04, 0.04, -0.04})},
          {"triangle", place(kTri, Q, o)}};
}

TEST(ShellElement, SixRigidBodyModesExactlyInNullSpace) {
  for (const auto& c : cases()) {
    SCOPED_TRACE(c.name);
    const ShellMatrices sm = shell_matrices(c.x, steel(), 0.05, MassFormulation::Consistent, 1);
    const MatrixXd R = rigid_modes(c.x);
    EXPECT_LT((sm.K * R).norm(), kTol * sm.K.norm() * R.norm());
    Eigen::SelfAdjointEigenSolver<MatrixXd> es(sm.K);
    const VectorXd lam = es.eigenvalues();
    int zeros = 0;
    for (int k = 0; k < lam.size(); ++k) zeros += std::abs(lam(k)) < kZeroEigenRatio * lam.maxCoeff();
    EXPECT_EQ(zeros, 6) << "eigenvalues/max: " << (lam / lam.maxCoeff()).head(8).transpose();
    EXPECT_GT(lam(6), 0.0);
  }
}

TEST(ShellElement, StiffnessAndMassSymmetric) {
  for (const auto& c : cases())
    for (auto form : {MassFormulation::Consistent, MassFormulation::Lumped}) {
      SCOPED_TRACE(c.name);
      const ShellMatrices sm = shell_matrices(c.x, steel(), 0.05, form, 1);
      EXPECT_LT((sm.K - sm.K.transpose()).norm(), kTol * sm.K.norm());
      EXPECT_LT((sm.M - sm.M.transpose()).norm(), kTol * sm.M.norm());
      Eigen::SelfAdjointEigenSolver<MatrixXd> es(sm.M);
      EXPECT_GT(es.eigenvalues().minCoeff(), -kTol * sm.M.norm());
    }
}

// Rigid 6x6 mass about the origin of a flat polygon plate (fan of triangles
// from node 1, exact triangle moments), thickness t, through-thickness
// inertia rho t^3/12 about in-plane axes.
Mat6 exact_rigid_mass(const std::vector<Vec3>& x, double rho, double t) {
  double A = 0;
  Vec3 S1 = Vec3::Zero();
  Mat3 S2 = Mat3::Zero();
  Vec3 n = Vec3::Zero();
  for (size_t k = 1; k + 1 < x.size(); ++k) {
    const Vec3 &a = x[0], &b = x[k], &c = x[k + 1];
    const Vec3 nk = (b - a).cross(c - a);
    const double Ak = 0.5 * nk.norm();
    n += nk;
    A += Ak;
    S1 += Ak * (a + b + c) / 3;
    const Vec3 s = a + b + c;
    S2 += Ak / 12 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  n.normalize();
  const double m = rho * t * A;
  const Mat3 S = rho * t * S2 + rho * t * t * t / 12 * A * n * n.transpose();  // int rho r r^T dV
  Mat6 M;
  M.block<3, 3>(0, 0) = m * Mat3::Identity();
  M.block<3, 3>(0, 3) = -skew3(rho * t * S1);
  M.block<3, 3>(3, 0) = skew3(rho * t * S1);
  M.block<3, 3>(3, 3) = S.trace() * Mat3::Identity() - S;
  return M;
}

TEST(ShellElement, ConsistentMassReproducesRigidMassAndInertia) {
  const Material mat = steel();
  const double t = 0.05;
  for (const auto& c : cases()) {
    if (std::string(c.name) == "warped quad") continue;  // its mass is that of the projected plate
    SCOPED_TRACE(c.name);
    const ShellMatrices sm = shell_matrices(c.x, mat, t, MassFormulation::Consistent, 1);
    const MatrixXd R = rigid_modes(c.x);
    const Mat6 expected = exact_rigid_mass(c.x, mat.rho, t);
    EXPECT_LT((R.transpose() * sm.M * R - expected).norm(), kTol * expected.norm());
  }
}

TEST(ShellElement, LumpedMassKeepsTotalMassAndCentre) {
  const Material mat = steel();
  const double t = 0.05;
  for (const auto& c : cases()) {
    if (std::string(c.name) == "warped quad") continue;
    SCOPED_TRACE(c.name);
    const ShellMatrices sm = shell_matrices(c.x, mat, t, MassFormulation::Lumped, 1);
    const MatrixXd R = rigid_modes(c.x);
    const Mat6 expected = exact_rigid_mass(c.x, mat.rho, t);
    const Mat6 got = R.transpose() * sm.M * R;
    EXPECT_LT((got.topRows<3>() - expected.topRows<3>()).norm(), kTol * expected.norm());
    // Diagonal in the translations: the lumped matrix has no translation coupling.
    for (size_t i = 0; i < c.x.size(); ++i) {
      for (size_t j = 0; j < c.x.size(); ++j) {
        if (i != j) {
          EXPECT_EQ((sm.M.block<6, 6>(6 * i, 6 * j).norm()), 0.0);
        }
      }
    }
  }
}

TEST(ShellElement, PressureLoadResultants) {
  const double p = 3.5;
  for (const auto& c : cases()) {
    if (std::string(c.name) == "warped quad") continue;
    SCOPED_TRACE(c.name);
    const VectorXd f = shell_pressure_load(c.x, p, 1);
    const Mat6 rigid = exact_rigid_mass(c.x, 1.0, 1e-30);  // area and first moment of area
    const double A = rigid(0, 0) / 1e-30;
    const Vec3 centroid = Vec3(rigid(5, 1), rigid(3, 2), rigid(4, 0)) / rigid(0, 0);  // from skew(S1)
    const Vec3 n = (c.x[1] - c.x[0]).cross(c.x[2] - c.x[0]).normalized();
    const MatrixXd R = rigid_modes(c.x);
    const VectorXd resultant = R.transpose() * f;  // force and moment about the origin
    EXPECT_LT((resultant.head<3>() - p * A * n).norm(), kTol * p * A);
    EXPECT_LT((resultant.tail<3>() - centroid.cross(p * A * n)).norm(), kTol * p * A * centroid.norm());
  }
}

TEST(ShellElement, TranslationShapeInterpolatesNodesAndQuadratureIntegratesArea) {
  const std::vector<std::array<double, 2>> quad_nodes = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const std::vector<std::array<double, 2>> tri_nodes = {{0, 0}, {1, 0}, {0, 1}};
  for (const auto& c : cases()) {
    if (std::string(c.name) == "warped quad") continue;
    SCOPED_TRACE(c.name);
    const auto& nat = c.x.size() == 4 ? quad_nodes : tri_nodes;
    const MatrixXd R = rigid_modes(c.x);
    for (size_t i = 0; i < c.x.size(); ++i) {
      const MatrixXd N = shell_translation_shape(c.x, nat[i][0], nat[i][1]);
      ASSERT_EQ(N.rows(), 3);
      ASSERT_EQ(N.cols(), static_cast<int>(6 * c.x.size()));
      MatrixXd expected = MatrixXd::Zero(3, N.cols());
      expected.block<3, 3>(0, 6 * i) = Mat3::Identity();
      EXPECT_LT((N - expected).norm(), kTol);
    }
    // Quadrature: area and first moment of the rigid translation field.
    const ShellQuadrature q = shell_mass_quadrature(c.x);
    const Mat6 rigid = exact_rigid_mass(c.x, 1.0, 1.0);
    double area = 0;
    Vec3 first = Vec3::Zero();
    for (size_t k = 0; k < q.weights.size(); ++k) {
      area += q.weights[k];
      // position of the quadrature point: N applied to the nodal positions
      const MatrixXd N = shell_translation_shape(c.x, q.points[k][0], q.points[k][1]);
      VectorXd pos(N.cols());
      pos.setZero();
      for (size_t i = 0; i < c.x.size(); ++i) pos.segment<3>(6 * i) = c.x[i];
      first += q.weights[k] * N * pos;
    }
    EXPECT_NEAR(area, rigid(0, 0), kTol * rigid(0, 0));
    EXPECT_LT((first - Vec3(rigid(5, 1), rigid(3, 2), rigid(4, 0))).norm(), kTol * first.norm());
    (void)R;
  }
}

// MacNeal & Harder (1985), Fig. 2: the 0.24 x 0.12 patch with five distorted
// elements (inner nodes below), E = 1e6, nu = 0.25, t = 0.001, placed in a
// tilted plane. Boundary nodes get the exact field; the inner nodes must
// reproduce it.

Patch macneal_harder_patch(bool triangles) {
  Patch p;
  p.axes = tilted_axes();
  p.origin = Vec3(0.3, 0.1, -0.2);
  const std::vector<Eigen::Vector2d> xy = {{0, 0},       {0.24, 0},    {0.24, 0.12}, {0, 0.12},
                                           {0.04, 0.02}, {0.18, 0.03}, {0.16, 0.08}, {0.08, 0.08}};
  for (const Vec3& x : place(xy, p.axes, p.origin)) p.model.add_node(x);
  ElementSet set;
  set.name = "patch";
  set.kind = SetKind::Shell;
  set.material = Material{"patch", 1e6, 0.25, 1.0};
  set.shell.thickness = 0.001;
  p.model.sets.push_back(set);
  const int quads[5][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};
  long tag = 1;
  for (const auto& q : quads) {
    if (triangles) {
      p.model.shells.push_back(ShellElement{0, 3, {q[0], q[1], q[2], 0}, tag++});
      p.model.shells.push_back(ShellElement{0, 3, {q[0], q[2], q[3], 0}, tag++});
    } else {
      p.model.shells.push_back(ShellElement{0, 4, {q[0], q[1], q[2], q[3]}, tag++});
    }
  }
  p.inner = {4, 5, 6, 7};
  return p;
}

TEST(ShellElement, MembranePatchTestExact) {
  // Constant strain with a rigid rotation: u = 1e-3 (X + Y/2), v = 1e-3 (Y + X),
  // drilling rZ = (v,X - u,Y)/2.
  auto field = [](double X, double Y) {
    Eigen::Matrix<double, 6, 1> d;
    d << 1e-3 * (X + Y / 2), 1e-3 * (Y + X), 0, 0, 0, 0.5 * (1e-3 - 0.5e-3);
    return d;
  };
  for (bool tri : {false, true}) {
    SCOPED_TRACE(tri ? "triangles" : "quadrilaterals");
    const Patch p = macneal_harder_patch(tri);
    EXPECT_LT(patch_error(p, nodal_field(p, field)), kTol);
  }
}

TEST(ShellElement, BendingPatchTestExact) {
  // Constant curvature, zero shear: w = 1e-3 (X^2 + XY + Y^2)/2, rX = w,Y, rY = -w,X
  // (the fibre at height z moves z (rY, -rX) in-plane).
  auto field = [](double X, double Y) {
    Eigen::Matrix<double, 6, 1> d;
    d << 0, 0, 1e-3 * (X * X + X * Y + Y * Y) / 2, 1e-3 * (X / 2 + Y), -1e-3 * (X + Y / 2), 0;
    return d;
  };
  for (bool tri : {false, true}) {
    SCOPED_TRACE(tri ? "triangles" : "quadrilaterals");
    const Patch p = macneal_harder_patch(tri);
    EXPECT_LT(patch_error(p, nodal_field(p, field)), kTol);
  }
}

std::string error_of(const std::vector<Vec3>& x, const Material& mat, double t, long tag) {
  try {
    shell_matrices(x, mat, t, MassFormulation::Consistent, tag);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ShellElement, BadInputNamesTheElement) {
  const Material mat = steel();
  const std::vector<Vec3> collinear = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_THAT(error_of(collinear, mat, 0.01, 17), HasSubstr("shell element 17"));
  EXPECT_THAT(error_of(collinear, mat, 0.01, 17), HasSubstr("zero area"));
  const std::vector<Vec3> repeated = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 0, 0}};
  EXPECT_THAT(error_of(repeated, mat, 0.01, 18), HasSubstr("zero area"));
  const std::vector<Vec3> bowtie = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1.5, 1.2, 0}};
  EXPECT_THAT(error_of(bowtie, mat, 0.01, 19), HasSubstr("shell element 19"));
  EXPECT_THAT(error_of(bowtie, mat, 0.01, 19), HasSubstr("inverted or non-convex"));
  const std::vector<Vec3> dart = {{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}};
  EXPECT_THAT(error_of(dart, mat, 0.01, 20), HasSubstr("inverted or non-convex"));
  const std::vector<Vec3> warped = {{0, 0, 0.1}, {1, 0, -0.1}, {1, 1, 0.1}, {0, 1, -0.1}};
  EXPECT_THAT(error_of(warped, mat, 0.01, 21), HasSubstr("shell element 21"));
  EXPECT_THAT(error_of(warped, mat, 0.01, 21), HasSubstr("warped beyond the limit"));
  const std::vector<Vec3> square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  EXPECT_THAT(error_of(square, mat, 0.0, 22), HasSubstr("expected thickness > 0, got 0"));
  Material bad = mat;
  bad.nu = 0.5;
  EXPECT_THAT(error_of(square, bad, 0.01, 23), HasSubstr("Poisson's ratio"));
  bad = mat;
  bad.rho = 0;
  EXPECT_THAT(error_of(square, bad, 0.01, 24), HasSubstr("density"));
  EXPECT_EQ(error_of(square, mat, 0.01, 25), "no error");
}

}  // namespace
}  // namespace fmbd::fem
