// The 9-node MITC9 shell (fem/shell_element.hpp, fem/shell_mitc9.cpp), the
// same checks as the first-order shells': element identities (rigid-body null
// space, symmetry, rigid mass), the membrane and bending patch tests (exact on
// parallelograms and on straight-sided distorted elements, convergent on
// curved-edged ones), the obstacle course (Scordelis-Lo roof 0.3024, pinched
// cylinder with diaphragms 1.8248e-5, pinched hemisphere 0.094; MacNeal &
// Harder 1985, Belytschko et al. 1985), plate frequencies against Kirchhoff
// closed forms with the observed order of convergence, and bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "fem/assembly.hpp"
#include "core/errors.hpp"
#include "fem/constraints.hpp"
#include "fem/eigensolver.hpp"
#include "fem/geometric_stiffness.hpp"
#include "fem/shell_common.hpp"
#include "fem/shell_element.hpp"
#include "fem/static_solve.hpp"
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
using test::Grid;
using test::Supports;

constexpr double kTol = 1e-10;            // round-off level checks, relative
constexpr double kZeroEigenRatio = 1e-9;  // eigenvalue / largest below this counts as zero
constexpr double kBenchmarkTol = 0.01;    // obstacle course at the finest mesh (half MITC4's 2 %)
constexpr double kFrequencyTol = 1e-4;    // plate frequency at the finest mesh
constexpr double kMinOrder = 3.5;         // observed order of the frequency error (4 expected)
constexpr double kPi = std::numbers::pi;

Material steel() { return Material{"steel", 2.1e11, 0.3, 7800}; }
double deg(double d) { return d * kPi / 180.0; }

// A 9-node element from a map (r, s) -> x, nodes in gmsh order.
std::vector<Vec3> element9(const std::function<Vec3(double, double)>& map) {
  const double r[9] = {-1, 1, 1, -1, 0, 1, 0, -1, 0};
  const double s[9] = {-1, -1, 1, 1, -1, 0, 1, 0, 0};
  std::vector<Vec3> x;
  for (int k = 0; k < 9; ++k) x.push_back(map(r[k], s[k]));
  return x;
}

// Flat, bilinear map of a general quadrilateral, in a tilted plane.
std::vector<Vec3> flat_element() {
  const Mat3 Q = tilted_axes();
  const Vec3 o(1.0, -2.0, 0.5);
  const Eigen::Vector2d c[4] = {{0, 0}, {2.0, 0.3}, {2.4, 1.7}, {-0.2, 1.2}};
  return element9([&](double r, double s) {
    const Eigen::Vector2d p = 0.25 * ((1 - r) * (1 - s) * c[0] + (1 + r) * (1 - s) * c[1] +
                                      (1 + r) * (1 + s) * c[2] + (1 - r) * (1 + s) * c[3]);
    return Vec3(o + Q.col(0) * p.x() + Q.col(1) * p.y());
  });
}

// Curved: a patch of a cylinder of radius 1.5 (30 x 40 degrees), tilted.
std::vector<Vec3> curved_element() {
  const Mat3 Q = tilted_axes();
  return element9([&](double r, double s) {
    const double phi = deg(15) * r;
    return Vec3(Q * Vec3(1.5 * std::sin(phi), 0.8 * s + 0.1 * r, 1.5 * std::cos(phi)));
  });
}

TEST(Mitc9Element, SixRigidBodyModesExactlyInNullSpace) {
  for (const auto& [name, x] : {std::pair{"flat", flat_element()}, std::pair{"curved", curved_element()}}) {
    SCOPED_TRACE(name);
    const ShellMatrices sm = shell_matrices(x, steel(), 0.02, MassFormulation::Consistent, 1);
    ASSERT_EQ(sm.K.rows(), 54);
    const MatrixXd R = rigid_modes(x);
    EXPECT_LT((sm.K * R).norm(), kTol * sm.K.norm() * R.norm());
    Eigen::SelfAdjointEigenSolver<MatrixXd> es(sm.K);
    const VectorXd lam = es.eigenvalues();
    int zeros = 0;
    for (int k = 0; k < lam.size(); ++k) zeros += std::abs(lam(k)) < kZeroEigenRatio * lam.maxCoeff();
    EXPECT_EQ(zeros, 6) << "eigenvalues/max: " << (lam / lam.maxCoeff()).head(8).transpose();
    EXPECT_LT((sm.K - sm.K.transpose()).norm(), kTol * sm.K.norm());
    for (auto form : {MassFormulation::Consistent, MassFormulation::Lumped}) {
      const ShellMatrices m = shell_matrices(x, steel(), 0.02, form, 1);
      EXPECT_LT((m.M - m.M.transpose()).norm(), kTol * m.M.norm());
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(m.M).eigenvalues().minCoeff(), -kTol * m.M.norm());
    }
  }
}

TEST(Mitc9Element, ConsistentMassReproducesRigidMassOfFlatPlate) {
  // Flat bilinear element: area and moments by the corner quadrilateral's
  // exact polygon formulas (two triangles).
  const std::vector<Vec3> x = flat_element();
  const double rho = 7800, t = 0.02;
  double A = 0;
  Vec3 S1 = Vec3::Zero();
  Mat3 S2 = Mat3::Zero();
  for (int k : {1, 2}) {
    const Vec3 &a = x[0], &b = x[k], &c = x[k + 1];
    const double Ak = 0.5 * (b - a).cross(c - a).norm();
    const Vec3 s = a + b + c;
    A += Ak;
    S1 += Ak * s / 3;
    S2 += Ak / 12 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  const Vec3 n = (x[1] - x[0]).cross(x[2] - x[0]).normalized();
  const Mat3 S = rho * t * S2 + rho * t * t * t / 12 * A * n * n.transpose();
  Mat6 expected;
  expected.block<3, 3>(0, 0) = rho * t * A * Mat3::Identity();
  expected.block<3, 3>(0, 3) = -skew3(rho * t * S1);
  expected.block<3, 3>(3, 0) = skew3(rho * t * S1);
  expected.block<3, 3>(3, 3) = S.trace() * Mat3::Identity() - S;
  const MatrixXd R = rigid_modes(x);
  const ShellMatrices sm = shell_matrices(x, Material{"m", 2e11, 0.3, rho}, t, MassFormulation::Consistent, 1);
  EXPECT_LT((R.transpose() * sm.M * R - expected).norm(), kTol * expected.norm());
  const ShellMatrices lm = shell_matrices(x, Material{"m", 2e11, 0.3, rho}, t, MassFormulation::Lumped, 1);
  EXPECT_LT(((R.transpose() * lm.M * R).topRows<3>() - expected.topRows<3>()).norm(), kTol * expected.norm());
  // Pressure: resultant p A n.
  const VectorXd f = shell_pressure_load(x, 2.0, 1);
  EXPECT_LT(((R.transpose() * f).head<3>() - 2.0 * A * n).norm(), kTol * 2.0 * A);
}

// Constant membrane strain (with a rigid rotation) and constant curvature,
// in patch axes (X, Y): u = 1e-3 (X + Y/2), v = 1e-3 (Y + X), rZ = (v,X - u,Y)/2;
// w = 1e-3 (X^2 + XY + Y^2)/2, rX = w,Y, rY = -w,X.
Eigen::Matrix<double, 6, 1> membrane_field(double X, double Y) {
  Eigen::Matrix<double, 6, 1> d;
  d << 1e-3 * (X + Y / 2), 1e-3 * (Y + X), 0, 0, 0, 0.5 * (1e-3 - 0.5e-3);
  return d;
}
Eigen::Matrix<double, 6, 1> bending_field(double X, double Y) {
  Eigen::Matrix<double, 6, 1> d;
  d << 0, 0, 1e-3 * (X * X + X * Y + Y * Y) / 2, 1e-3 * (X / 2 + Y), -1e-3 * (X + Y / 2), 0;
  return d;
}

// An n x n patch of 9-node elements in a tilted plane over the map (s, t) ->
// (0.24 s + 0.06 t, 0.12 t) + amp * smooth bump: amp = 0 makes every element
// the same parallelogram (constant Jacobian), amp > 0 curved-edged general
// quadrilaterals that tend to parallelograms as n grows.
Patch grid_patch9(int n, double amp) {
  Patch p;
  p.axes = tilted_axes();
  p.origin = Vec3(0.3, 0.1, -0.2);
  const Mat3 Q = p.axes;
  const Vec3 o = p.origin;
  p.model = test::grid_model9(
      Grid{n, n},
      [&](double s, double t) {
        const double X = 0.24 * s + 0.06 * t + amp * std::sin(kPi * s) * std::sin(kPi * t);
        const double Y = 0.12 * t + 0.5 * amp * std::sin(2 * kPi * s) * std::sin(kPi * t);
        return Vec3(o + Q.col(0) * X + Q.col(1) * Y);
      },
      Material{"patch", 1e6, 0.25, 1.0}, 0.001);
  const Grid fine{2 * n, 2 * n};
  for (int j = 1; j < 2 * n; ++j)
    for (int i = 1; i < 2 * n; ++i) p.inner.push_back(fine.node(i, j));
  return p;
}

// The membrane resultants of membrane_field are the constant C t eps at every
// quadrature point of every element.
void expect_constant_resultants(const Patch& p) {
  const VectorXd u = nodal_field(p, membrane_field);
  const Material& mat = p.model.sets[0].material;
  const double t = p.model.sets[0].shell.thickness;
  const Eigen::Vector3d N_patch = shell::plane_stress(mat) * t * Eigen::Vector3d(1e-3, 1e-3, 1.5e-3);
  Eigen::Matrix2d Np;
  Np << N_patch(0), N_patch(2), N_patch(2), N_patch(1);
  for (const auto& e : p.model.shells) {
    std::vector<Vec3> x;
    VectorXd d(54);
    for (int a = 0; a < 9; ++a) {
      x.push_back(p.model.nodes[e.nodes[a]]);
      d.segment<6>(6 * a) = u.segment<6>(6 * e.nodes[a]);
    }
    const ShellQuadrature q = shell_mass_quadrature(x);
    const auto N = shell_membrane_resultants(x, mat, t, d, e.tag);
    for (size_t k = 0; k < N.size(); ++k) {
      const shell::SurfacePoint sp = shell::quad9_surface_point(x, q.points[k][0], q.points[k][1]);
      const Eigen::Matrix2d T = (sp.R * p.axes).topLeftCorner<2, 2>();  // patch axes -> point frame
      const Eigen::Matrix2d Nl = T * Np * T.transpose();
      EXPECT_LT((N[k] - Eigen::Vector3d(Nl(0, 0), Nl(1, 1), Nl(0, 1))).norm(), 1e-8 * N_patch.norm());
    }
  }
}

// Issue 13. A uniaxial stress sigma = E eps a a^T along the axis a of a
// cylindrical shell is an exact 3-D state: u = A X, A = eps (a a^T - nu (I -
// a a^T)), so the wall also thins, u = -nu eps z along each fibre. The
// shell's fibres cannot stretch; with the fibre at fixed length the hoop
// strain would be -nu eps R / (R + z) instead of -nu eps, a spurious
// through-thickness variation of relative energy nu^2 (t/R)^2 / (12 (1 -
// nu^2)) = 8.2e-5 here (t/R = 0.1), the same missing coupling between the
// membrane strains and the hoop curvature that put the tube's ovalling modes
// 1.6-4.4e-4 above 3-D elasticity. The element carries the Poisson thickness
// change into the in-plane strains (fem/shell_mitc9.cpp), so its energy of
// the nodal values of u (rotations zero) is 1/2 E eps^2 times the volume of
// its body. The element (a 5-degree patch, 0.13 x 0.16) has a mid-surface
// that is a cylinder over a parabolic arc (the biquadratic interpolation of
// the circle's nodes) with the fibres normal to the axis, so the state is
// exact for it too; its volume by a composite Gauss rule (8 x 8 cells of
// 3 x 3 points; the Jacobian is quadratic in the fibre coordinate, so 2
// points there are exact). Left: the tied membrane strains on the parabolic
// arc, independent of t and falling as the patch angle^4 (-1.6e-5 at 30
// degrees, -7.8e-7 at 10, 3e-10 at 2), and terms of order (t/R)^4 (the
// membrane trace is the mean of the two thickness levels); together below 1e-7.
TEST(Mitc9Element, UniaxialStressOfACylindricalShellHasTheExactEnergy) {
  const std::vector<Vec3> x = element9([&](double r, double s) {
    const double phi = deg(2.5) * r;
    return Vec3(tilted_axes() * Vec3(1.5 * std::sin(phi), 0.08 * s + 0.01 * r, 1.5 * std::cos(phi)));
  });
  const double t = 0.15, eps = 1e-3;  // radius 1.5
  const Material mat = steel();
  const Vec3 axis = tilted_axes().col(1);
  const Mat3 A = eps * (axis * axis.transpose() - mat.nu * (Mat3::Identity() - axis * axis.transpose()));
  VectorXd d = VectorXd::Zero(54);
  for (int k = 0; k < 9; ++k) d.segment<3>(6 * k) = A * x[k];
  const ShellMatrices sm = shell_matrices(x, mat, t, MassFormulation::Consistent, 1);
  const double energy = 0.5 * d.dot(sm.K * d);

  const std::array<Vec3, 9> V = shell::quad9_node_normals(x);
  const double g3[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, w3[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  const int cells = 8;
  double volume = 0;
  for (int ci = 0; ci < cells; ++ci)
    for (int cj = 0; cj < cells; ++cj)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (double z : {-shell::kGauss2, shell::kGauss2}) {
            const double r = -1 + (2 * ci + 1 + g3[i]) / cells, s = -1 + (2 * cj + 1 + g3[j]) / cells;
            const Eigen::Matrix<double, 9, 1> h = shell::quad9_shape(r, s);
            const Eigen::Matrix<double, 2, 9> dh = shell::quad9_shape_derivatives(r, s);
            Mat3 J = Mat3::Zero();
            for (int k = 0; k < 9; ++k) {
              const Vec3 p = x[k] + z * 0.5 * t * V[k];
              J.col(0) += dh(0, k) * p;
              J.col(1) += dh(1, k) * p;
              J.col(2) += h(k) * 0.5 * t * V[k];
            }
            volume += w3[i] * w3[j] / (cells * cells) * J.determinant();
          }
  const double exact = 0.5 * mat.E * eps * eps * volume;
  std::printf("uniaxial stress of a cylindrical shell (t/R = 0.1): energy / exact - 1 = %.2e\n", energy / exact - 1);
  EXPECT_NEAR(energy / exact, 1.0, 1e-7);
}

TEST(Mitc9Element, MembraneAndBendingPatchTestsExactOnParallelograms) {
  const Patch p = grid_patch9(3, 0.0);
  EXPECT_LT(patch_error(p, nodal_field(p, membrane_field)), kTol);
  EXPECT_LT(patch_error(p, nodal_field(p, bending_field)), kTol);
  expect_constant_resultants(p);
}

// Curved-edged elements (biquadratic maps): the area Jacobian is of degree 3
// in r and s, the tied strains' virtual work of a constant stress is not exact
// (fem/shell_mitc9.cpp), and the bending field (w quadratic in X, Y, so of
// degree 4 in r, s) is not even in the element's biquadratic space; the patch
// test holds in Irons' weak sense only:
// the error must vanish as the elements tend to parallelograms under
// refinement of a smoothly distorted mesh (at least first order).
TEST(Mitc9Element, PatchTestsConvergeOnDistortedMeshes) {
  std::vector<double> em, eb;
  for (int n : {2, 4, 8}) {
    const Patch p = grid_patch9(n, 0.03);
    em.push_back(patch_error(p, nodal_field(p, membrane_field)));
    eb.push_back(patch_error(p, nodal_field(p, bending_field)));
    std::printf("distorted patch %dx%d: membrane error %.3e, bending error %.3e\n", n, n, em.back(), eb.back());
  }
  for (size_t k = 1; k < em.size(); ++k) {
    EXPECT_LT(em[k], 0.5 * em[k - 1]);
    EXPECT_LT(eb[k], 0.5 * eb[k - 1]);
  }
}

// MacNeal & Harder (1985) Fig. 2 patch as 9-node elements: the five distorted
// straight-sided quadrilaterals with midside nodes at the edge midpoints and
// the centre node at the bilinear centre, so each element's map is bilinear.
Patch macneal_harder_patch9() {
  Patch p;
  p.axes = tilted_axes();
  p.origin = Vec3(0.3, 0.1, -0.2);
  const Eigen::Vector2d c[8] = {{0, 0},       {0.24, 0},    {0.24, 0.12}, {0, 0.12},
                                {0.04, 0.02}, {0.18, 0.03}, {0.16, 0.08}, {0.08, 0.08}};
  const int quads[5][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};
  ElementSet set{"patch", SetKind::Shell, Material{"patch", 1e6, 0.25, 1.0}, {}, {}};
  set.shell.thickness = 0.001;
  set.shell.formulation = ShellFormulation::Mitc9;
  p.model.sets.push_back(set);
  std::vector<Eigen::Vector2d> pts;
  auto node = [&](const Eigen::Vector2d& q) {
    for (size_t k = 0; k < pts.size(); ++k)
      if ((pts[k] - q).norm() < 1e-12) return static_cast<int>(k);
    pts.push_back(q);
    return p.model.add_node(Vec3(p.origin + p.axes.col(0) * q.x() + p.axes.col(1) * q.y()));
  };
  for (int k = 0; k < 4; ++k) node(c[k]);
  long tag = 1;
  for (const auto& q : quads) {
    const Eigen::Vector2d &a = c[q[0]], &b = c[q[1]], &d = c[q[2]], &e = c[q[3]];
    ShellElement el;
    el.set = 0;
    el.num_nodes = 9;
    el.tag = tag++;
    el.nodes = {node(a), node(b), node(d), node(e), node((a + b) / 2), node((b + d) / 2), node((d + e) / 2),
                node((e + a) / 2), node((a + b + d + e) / 4)};
    p.model.shells.push_back(el);
  }
  // Inner: every node off the outer rectangle's boundary.
  for (size_t k = 0; k < pts.size(); ++k) {
    const Eigen::Vector2d& q = pts[k];
    const bool on_edge = std::abs(q.x()) < 1e-12 || std::abs(q.y()) < 1e-12 || std::abs(q.x() - 0.24) < 1e-12 ||
                         std::abs(q.y() - 0.12) < 1e-12;
    if (!on_edge) p.inner.push_back(static_cast<int>(k));
  }
  return p;
}

// A 3 x 3 patch of straight-sided general quadrilaterals: the parallelogram
// grid of grid_patch9 with its inner corner nodes moved, the midside and
// centre nodes at the (bilinear) midpoints of the moved corners.
Patch skewed_grid_patch9() {
  constexpr int n = 3;
  Patch p = grid_patch9(n, 0.0);
  auto corner = [](int I, int J) {  // coarse corner (I, J) in parameters (s, t)
    Eigen::Vector2d st(double(I) / n, double(J) / n);
    if (I > 0 && I < n && J > 0 && J < n)
      st += Eigen::Vector2d(0.09 * ((I + 2 * J) % 3 - 1), 0.08 * ((2 * I + J) % 3 - 1));
    return st;
  };
  auto params = [&](int i, int j) {  // fine-grid (i, j): average of the nearest corners
    Eigen::Vector2d st = Eigen::Vector2d::Zero();
    const int i0 = i / 2, i1 = (i + 1) / 2, j0 = j / 2, j1 = (j + 1) / 2;
    for (int I : {i0, i1})
      for (int J : {j0, j1}) st += 0.25 * corner(I, J);
    return st;
  };
  const Mat3 Q = p.axes;
  const Vec3 o = p.origin;
  auto plane = [&](double s, double t) { return Vec3(o + Q.col(0) * (0.24 * s + 0.06 * t) + Q.col(1) * (0.12 * t)); };
  p.model = test::grid_model9(Grid{n, n}, plane, p.model.sets[0].material, p.model.sets[0].shell.thickness, params);
  return p;
}

// Straight-sided distorted elements (bilinear maps): exact (fem/shell_mitc9.cpp,
// "Patch test"; the plain Bucalem-Bathe tying leaves 8.7e-2 membrane and
// 5.5e-4 bending error on the MacNeal-Harder patch, 3.8e-2 and 1.5e-4 on the
// skewed grid).
TEST(Mitc9Element, MembraneAndBendingPatchTestsExactOnStraightSidedDistortedElements) {
  for (const auto& [name, p] : {std::pair{"MacNeal-Harder", macneal_harder_patch9()},
                                std::pair{"skewed 3x3 grid", skewed_grid_patch9()}}) {
    SCOPED_TRACE(name);
    const double em = patch_error(p, nodal_field(p, membrane_field));
    const double eb = patch_error(p, nodal_field(p, bending_field));
    std::printf("%s 9-node patch (%zu inner nodes): membrane error %.3e, bending error %.3e\n", name,
                p.inner.size(), em, eb);
    EXPECT_LT(em, kTol);
    EXPECT_LT(eb, kTol);
    expect_constant_resultants(p);
  }
}

// K_G from a uniform biaxial prestress: u = (ex X, ey Y) in a tilted flat
// patch of parallelogram 9-node elements gives N = C t (ex, ey, 0) exactly, and
// for the out-of-plane field w = X^2 + X Y (representable by the biquadratic
// N) w^T K_G w = int N_11 w,X^2 + N_22 w,Y^2 dA, integrated here in closed
// form over the patch's parallelogram (0.24 s + 0.06 t, 0.12 t).
TEST(Mitc9Element, GeometricStiffnessOfUniformPrestressIsExact) {
  const Patch p = grid_patch9(3, 0.0);
  const double ex = 1e-3, ey = -4e-4, t = 0.001;
  const Material& mat = p.model.sets[0].material;
  VectorXd u = nodal_field(p, [&](double X, double Y) {
    Eigen::Matrix<double, 6, 1> d;
    d << ex * X, ey * Y, 0, 0, 0, 0;
    return d;
  });
  VectorXd w = nodal_field(p, [&](double X, double Y) {
    Eigen::Matrix<double, 6, 1> d;
    d << 0, 0, X * X + X * Y, 0, 0, 0;
    return d;
  });
  const SparseMatrix KG = assemble_geometric_stiffness(p.model, u);
  const Eigen::Vector3d N = shell::plane_stress(mat) * t * Eigen::Vector3d(ex, ey, 0);
  // Over the parallelogram X = 0.24 s + 0.06 q, Y = 0.12 q (s, q in [0, 1]),
  // dA = 0.24 * 0.12 ds dq; w,X = 2X + Y, w,Y = X. Gauss 3x3 is exact (quadratic).
  double expected = 0;
  for (double gs : {-0.77459666924148337704, 0.0, 0.77459666924148337704})
    for (double gq : {-0.77459666924148337704, 0.0, 0.77459666924148337704}) {
      const double ws = gs == 0 ? 8.0 / 9 : 5.0 / 9, wq = gq == 0 ? 8.0 / 9 : 5.0 / 9;
      const double s = 0.5 * (1 + gs), q = 0.5 * (1 + gq);
      const double X = 0.24 * s + 0.06 * q, Y = 0.12 * q;
      expected += 0.25 * ws * wq * 0.24 * 0.12 * (N(0) * (2 * X + Y) * (2 * X + Y) + N(1) * X * X);
    }
  const double got = w.dot(KG * w);
  std::printf("K_G quadratic form %.10e, closed form %.10e\n", got, expected);
  EXPECT_NEAR(got, expected, 1e-9 * std::abs(expected));
}

Eigen::VectorXd solve(const Model& m, const Supports& s, const Eigen::VectorXd& f) {
  const SystemMatrices sys = assemble(m);
  const Reduction red = build_reduction(m, s.conditions());
  return solve_static(m, sys.K, red, f).u;
}

// The obstacle course on 9-node meshes of n x n elements (nodes on the exact
// surfaces), the same problems, supports and loads as shell_obstacle_test.cpp.
double scordelis_lo(int n) {
  const double R = 25, half_length = 25, t = 0.25;
  const Grid fine{2 * n, 2 * n};
  Model m = test::grid_model9(
      Grid{n, n},
      [&](double s, double q) { return Vec3(half_length * s, R * std::sin(deg(40) * q), R * std::cos(deg(40) * q)); },
      Material{"roof", 4.32e8, 0.0, 1.0}, t);
  Supports s(m.num_nodes());
  for (int k = 0; k <= 2 * n; ++k) {
    s.restrict(fine.node(0, k), "x", "yz");
    s.restrict(fine.node(2 * n, k), "yz", "x");
    s.restrict(fine.node(k, 0), "xz", "y");
  }
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.num_dofs());
  for (const auto& e : m.shells) {
    std::vector<Vec3> x;
    for (int a = 0; a < e.num_nodes; ++a) x.push_back(m.nodes[e.nodes[a]]);
    const ShellQuadrature q = shell_mass_quadrature(x);
    Eigen::VectorXd fe = Eigen::VectorXd::Zero(6 * e.num_nodes);
    for (size_t k = 0; k < q.weights.size(); ++k)
      fe += q.weights[k] * shell_translation_shape(x, q.points[k][0], q.points[k][1]).transpose() * Vec3(0, 0, -90);
    for (int a = 0; a < e.num_nodes; ++a) f.segment<6>(6 * e.nodes[a]) += fe.segment<6>(6 * a);
  }
  return -solve(m, s, f)(6 * fine.node(2 * n, 2 * n) + 2);
}

double pinched_cylinder(int n) {
  const double R = 300, half_length = 300, t = 3;
  const Grid fine{2 * n, 2 * n};
  Model m = test::grid_model9(
      Grid{n, n},
      [&](double s, double q) { return Vec3(half_length * s, R * std::sin(deg(90) * q), R * std::cos(deg(90) * q)); },
      Material{"cylinder", 3e6, 0.3, 1.0}, t);
  Supports s(m.num_nodes());
  for (int k = 0; k <= 2 * n; ++k) {
    s.restrict(fine.node(0, k), "x", "yz");
    s.restrict(fine.node(2 * n, k), "yz", "x");
    s.restrict(fine.node(k, 0), "xz", "y");
    s.restrict(fine.node(k, 2 * n), "xy", "z");
  }
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.num_dofs());
  const int loaded = fine.node(2 * n, 0);
  f(6 * loaded + 2) = -1.0 / 4;
  return -solve(m, s, f)(6 * loaded + 2);
}

double pinched_hemisphere(int n) {
  const double R = 10, t = 0.04;
  const Grid fine{2 * n, 2 * n};
  Model m = test::grid_model9(
      Grid{n, n},
      [&](double s, double q) {
        const double lon = deg(90) * s, lat = deg(72) * q;
        return Vec3(R * std::cos(lat) * std::cos(lon), R * std::cos(lat) * std::sin(lon), R * std::sin(lat));
      },
      Material{"hemisphere", 6.825e7, 0.3, 1.0}, t);
  Supports s(m.num_nodes());
  for (int k = 0; k <= 2 * n; ++k) {
    s.restrict(fine.node(0, k), "xz", "y");
    s.restrict(fine.node(2 * n, k), "yz", "x");
  }
  s.restrict(fine.node(0, 2 * n), "xy", "xyz");
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.num_dofs());
  f(6 * fine.node(0, 0) + 0) = 1.0;
  f(6 * fine.node(2 * n, 0) + 1) = -1.0;
  const Eigen::VectorXd u = solve(m, s, f);
  EXPECT_NEAR(u(6 * fine.node(0, 0)), -u(6 * fine.node(2 * n, 0) + 1), 1e-6 * std::abs(u(6 * fine.node(0, 0))));
  return u(6 * fine.node(0, 0));
}

void check_convergence(const char* name, const std::vector<int>& meshes, const std::vector<double>& values,
                       double reference) {
  for (size_t k = 0; k < meshes.size(); ++k)
    std::printf("%s %2dx%-2d  %.6g  (ratio to reference %.4f)\n", name, meshes[k], meshes[k], values[k],
                values[k] / reference);
  EXPECT_NEAR(values.back(), reference, kBenchmarkTol * reference) << name << " at the finest mesh";
}

TEST(Mitc9ObstacleCourse, ScordelisLoRoof) {
  const std::vector<int> meshes = {2, 4, 8};
  std::vector<double> w;
  for (int n : meshes) w.push_back(scordelis_lo(n));
  check_convergence("Scordelis-Lo roof (MITC9)", meshes, w, 0.3024);
}

TEST(Mitc9ObstacleCourse, PinchedCylinderWithDiaphragms) {
  const std::vector<int> meshes = {4, 8, 16};
  std::vector<double> w;
  for (int n : meshes) w.push_back(pinched_cylinder(n));
  check_convergence("pinched cylinder (MITC9)", meshes, w, 1.8248e-5);
}

TEST(Mitc9ObstacleCourse, PinchedHemisphereWithHole) {
  const std::vector<int> meshes = {4, 8, 16};
  std::vector<double> w;
  for (int n : meshes) w.push_back(pinched_hemisphere(n));
  check_convergence("pinched hemisphere (MITC9)", meshes, w, 0.094);
}

// Lowest frequency of a thin square plate (a/h = 1000), simply supported
// (Navier: lambda = 2 pi^2) and clamped (Leissa 1969, 35.985; the closed-form
// series value 35.9852 of Leissa's Table 4.23 is known to 5 digits).
double lowest_lambda(int n, bool clamped) {
  const double a = 1.0, h = 1e-3;
  const Material mat = steel();
  const Grid fine{2 * n, 2 * n};
  Model m = test::grid_model9(Grid{n, n}, [&](double s, double t) { return Vec3(a * s, a * t, 0); }, mat, h);
  Supports s(m.num_nodes());
  for (int j = 0; j <= 2 * n; ++j)
    for (int i = 0; i <= 2 * n; ++i) {
      const bool edge = i == 0 || j == 0 || i == 2 * n || j == 2 * n;
      if (!edge)
        s.restrict(fine.node(i, j), "z", "xy");
      else
        s.restrict(fine.node(i, j), "", clamped ? "" : "xy");
    }
  const SystemMatrices sys = assemble(m);
  const Reduction red = build_reduction(m, s.conditions());
  EigenRequest req;
  req.num_modes = 2;
  req.expected_rigid = 0;
  const EigenSolution sol = solve_eigen(SparseMatrix(red.T.transpose() * sys.K * red.T),
                                        SparseMatrix(red.T.transpose() * sys.M * red.T), req);
  const double D = mat.E * h * h * h / (12 * (1 - mat.nu * mat.nu));
  return std::sqrt(sol.omega2(0)) * a * a * std::sqrt(mat.rho * h / D);
}

TEST(Mitc9PlateModes, SimplySupportedSquareConvergesAtFourthOrder) {
  const double ref = 2 * kPi * kPi;
  std::vector<double> err;
  for (int n : {2, 4, 8}) {
    const double lam = lowest_lambda(n, false);
    err.push_back(std::abs(lam / ref - 1));
    std::printf("simply supported plate MITC9 %dx%d: lambda %.6f, error %.2e\n", n, n, lam, err.back());
  }
  const double order = std::log2(err[1] / err[2]);
  std::printf("observed order %.2f\n", order);
  EXPECT_GT(order, kMinOrder);
  EXPECT_LT(err.back(), kFrequencyTol);
}

TEST(Mitc9PlateModes, ClampedSquare) {
  const double lam = lowest_lambda(8, true);
  std::printf("clamped plate MITC9 8x8: lambda %.5f (ratio %.6f)\n", lam, lam / 35.985);
  EXPECT_NEAR(lam, 35.985, 3e-4 * 35.985);  // the reference's 5 digits
}

// A thin tube (issue 13's section: mid radius 0.16385 m, wall 2.3 mm,
// E = 1.1e11, nu = 0.3, rho = 1600) of length 3.2 m, both end rings rigid to
// axis nodes, x = 0 clamped; 9-node elements, `around` x (about square) along.
constexpr double kTubeR = (0.33 - 2.3e-3) / 2, kTubeWall = 2.3e-3, kTubeL = 3.2;
const Material kTubeMaterial{"tube", 1.1e11, 0.3, 1600};

std::vector<double> tube_frequencies(int around, int modes) {
  const int along = static_cast<int>(std::lround(around * kTubeL / (2 * kPi * kTubeR)));
  const int na = 2 * around, nx = 2 * along;
  Model m;
  m.source = "tube";
  ElementSet set{"tube", SetKind::Shell, kTubeMaterial, {}, {}};
  set.shell.thickness = kTubeWall;
  set.shell.formulation = ShellFormulation::Mitc9;
  m.sets.push_back(set);
  auto node = [&](int i, int j) { return j * na + (i % na); };
  for (int j = 0; j <= nx; ++j)
    for (int i = 0; i < na; ++i) {
      const double phi = 2 * kPi * i / na;
      m.add_node(Vec3(kTubeL * j / nx, kTubeR * std::cos(phi), kTubeR * std::sin(phi)));
    }
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i) {
      const int I = 2 * i, J = 2 * j;
      ShellElement e;
      e.set = 0;
      e.num_nodes = 9;
      e.tag = static_cast<long>(m.shells.size()) + 1;
      e.nodes = {node(I, J),         node(I, J + 2),     node(I + 2, J + 2), node(I + 2, J),   node(I, J + 1),
                 node(I + 1, J + 2), node(I + 2, J + 1), node(I + 1, J),     node(I + 1, J + 1)};
      m.shells.push_back(e);
    }
  const int a = m.add_node(Vec3(0, 0, 0)), b = m.add_node(Vec3(kTubeL, 0, 0));
  RigidLink r0{"ring 0", a, {}}, r1{"ring L", b, {}};
  for (int i = 0; i < na; ++i) {
    r0.dependents.push_back(node(i, 0));
    r1.dependents.push_back(node(i, nx));
  }
  m.rigid_links = {r0, r1};
  const SystemMatrices sys = assemble(m);
  const Reduction red = build_reduction(m, {NodeCondition::fixed(a, "clamp")});
  EigenRequest req;
  req.num_modes = modes;
  req.expected_rigid = 0;
  const EigenSolution sol = solve_eigen(SparseMatrix(red.T.transpose() * sys.K * red.T),
                                        SparseMatrix(red.T.transpose() * sys.M * red.T), req);
  const Eigen::VectorXd f = sol.frequency_hz();
  return std::vector<double>(f.data(), f.data() + f.size());
}

// Timoshenko cantilever beam of the tube's section (Cowper's shear factor):
// the project's beam element on 200 elements, converged to < 1e-8.
double timoshenko_first_bending() {
  Model m;
  m.source = "beam";
  const int n = 200;
  for (int i = 0; i <= n; ++i) m.add_node(Vec3(kTubeL * i / n, 0, 0));
  BeamSection sec = BeamSection::circular_tube(2 * kTubeR + kTubeWall, kTubeWall, kTubeMaterial.nu);
  sec.theory = BeamTheory::Timoshenko;
  sec.orientation = {0, 1, 0};
  m.sets.push_back(ElementSet{"beam", SetKind::Beam, kTubeMaterial, sec, {}});
  for (int i = 0; i < n; ++i) m.beams.push_back(BeamElement{0, {i, i + 1}, i + 1});
  const SystemMatrices sys = assemble(m);
  const Reduction red = build_reduction(m, {NodeCondition::fixed(0, "clamp")});
  EigenRequest req;
  req.num_modes = 1;
  const EigenSolution sol = solve_eigen(SparseMatrix(red.T.transpose() * sys.K * red.T),
                                        SparseMatrix(red.T.transpose() * sys.M * red.T), req);
  return sol.frequency_hz()(0);
}

// Observed order p from three meshes of sizes h_k ~ 1/n_k: solves
// (f1 - f2) / (f2 - f3) = (h1^p - h2^p) / (h2^p - h3^p) by bisection.
double observed_order(const double n[3], const double f[3]) {
  const double q = (f[0] - f[1]) / (f[1] - f[2]);
  auto g = [&](double p) { return (std::pow(n[0], -p) - std::pow(n[1], -p)) / (std::pow(n[1], -p) - std::pow(n[2], -p)) - q; };
  double lo = 0.5, hi = 8;
  if (g(lo) * g(hi) > 0) return std::nan("");
  for (int k = 0; k < 60; ++k) ((g(lo) * g(0.5 * (lo + hi)) <= 0) ? hi : lo) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

constexpr double kShellVsBeamTol = 1e-3;  // shell vs beam theory (end-ring effects; 2e-4 at L = 6.4 m, issue 13)

// The first bending pair: higher modes change order between these coarse
// meshes (ovalling families), so they are followed in tools/bench/tube_study.
TEST(Mitc9TubeModes, FirstBendingConvergesAtFourthOrderAndMatchesTheBeam) {
  const double n[3] = {6, 8, 12};
  std::vector<std::vector<double>> f;
  for (double around : n) f.push_back(tube_frequencies(static_cast<int>(around), 2));
  const double fk[3] = {f[0][0], f[1][0], f[2][0]};
  const double p = observed_order(n, fk);
  std::printf("tube first bending: %.7f %.7f %.7f Hz, observed order %.2f\n", fk[0], fk[1], fk[2], p);
  EXPECT_GT(p, kMinOrder);
  EXPECT_NEAR(f[2][0], f[2][1], 1e-7 * f[2][0]) << "the pair is degenerate by symmetry";
  const double beam = timoshenko_first_bending();
  std::printf("first bending: shell %.6f Hz, Timoshenko beam %.6f Hz (ratio %.6f)\n", f[2][0], beam, f[2][0] / beam);
  EXPECT_NEAR(f[2][0], beam, kShellVsBeamTol * beam);
}

std::string error_of(const std::vector<Vec3>& x, long tag) {
  try {
    shell_matrices(x, steel(), 0.01, MassFormulation::Consistent, tag);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Mitc9Element, BadInputNamesTheElement) {
  std::vector<Vec3> x = flat_element();
  EXPECT_EQ(error_of(x, 5), "no error");
  std::swap(x[1], x[3]);  // corners clockwise against the midside nodes
  EXPECT_THAT(error_of(x, 31), HasSubstr("shell element 31"));
  EXPECT_THAT(error_of(x, 31), HasSubstr("Quadrilateral 9"));
  std::vector<Vec3> y = flat_element();
  y[4] = y[1];  // midside node of edge 1-2 moved onto corner 2: Jacobian vanishes there
  EXPECT_THAT(error_of(y, 32), HasSubstr("inverted or badly distorted"));
}

}  // namespace
}  // namespace fmbd::fem
