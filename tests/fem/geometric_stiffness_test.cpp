// Geometric stiffness of beams and flat shells (fem/geometric_stiffness.hpp).
// References: closed forms (the textbook beam K_G matrix, Euler buckling of a
// cantilever column, buckling of a simply supported square plate under
// uniaxial compression, the constant membrane force of a uniformly loaded
// plate) and identities (symmetry, no stress under rigid-body motion).
#include "fem/geometric_stiffness.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/beam_element.hpp"
#include "fem/constraints.hpp"
#include "fem/static_solve.hpp"
#include "shell_test_meshes.hpp"

namespace fmbd::fem {
namespace {

constexpr double kTol = 1e-11;             // relative: identities and exact element closed forms
constexpr double kBeamBucklingTol = 1e-6;  // relative: 16 cubic elements against Euler's load
// MITC4 on a 16 x 16 mesh: bilinear w in K_G and MITC4 bending both converge
// as h^2; measured 2.06% at 8 x 8, 0.33% at 16 x 16 (ratio 6.2).
constexpr double kQuadPlateTol = 5e-3;
// Triangles (DKT bending, linear w in K_G): measured 0.168% at 2 x 8 x 8 and
// 0.041% at 2 x 16 x 16 (ratio 4.05, the h^2 rate). The error is small by
// partial cancellation of DKT's bending error against the K_G interpolation
// error, which need not persist for other meshes or loads, so the tolerance
// is the coarse-mesh error scaled by the h^2 rate with a margin of 3, looser
// than the measured fine-mesh error by more than the quadrilateral's.
constexpr double kTriPlateTol = 1.3e-3;

constexpr double kPi = std::numbers::pi;

double rel_diff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

// Lowest lambda of K_r x = lambda (-G_r) x by power iteration on K_r^-1 (-G_r)
// (the largest 1/lambda), K_r positive definite, -G_r positive semi-definite.
double lowest_buckling_factor(const SparseMatrix& Kr, const SparseMatrix& Gr) {
  Eigen::SimplicialLDLT<SparseMatrix> K(Kr);
  EXPECT_EQ(K.info(), Eigen::Success);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(Kr.rows());
  double lambda = 0;
  for (int it = 0; it < 500; ++it) {
    Eigen::VectorXd y = K.solve(-(Gr * x));
    y /= y.norm();
    const double next = y.dot(Kr * y) / y.dot(-(Gr * y));
    x = y;
    if (it > 5 && std::abs(next - lambda) < 1e-14 * std::abs(next)) return next;
    lambda = next;
  }
  return lambda;
}

double buckling_factor(const Model& m, const std::vector<NodeCondition>& conds, const Eigen::VectorXd& f) {
  const SystemMatrices KM = assemble(m);
  const Reduction red = build_reduction(m, conds);
  const StaticSolution s = solve_static(m, KM.K, red, f);
  EXPECT_LT(s.residual, 1e-10);
  const SparseMatrix G = assemble_geometric_stiffness(m, s.u);
  const SparseMatrix Kr = red.T.transpose() * KM.K * red.T;
  const SparseMatrix Gr = red.T.transpose() * G * red.T;
  return lowest_buckling_factor(Kr, Gr);
}

Material unit_material() { return {"unit", 1.0e4, 0.3, 1.0}; }

BeamSection section(const Vec3& v) {
  BeamSection s;
  s.A = 1.0;
  s.Iz = 1.0e-4;  // the weak plane: bending in element x-y
  s.Iy = 3.0e-4;
  s.J = 2.0e-4;
  s.orientation = v;
  return s;
}

// ------------------------------------------------------------------ beams

// The textbook element: N/(30L) [36, 3L, -36, 3L; 3L, 4L^2, -3L, -L^2; ...] in
// each bending plane (slope +theta_z in x-y, -theta_y in x-z) plus N/L on the
// axial translation, in element axes, rotated to model axes.
TEST(BeamGeometricStiffness, MatchesTheClosedFormElement) {
  const Vec3 x1(0.3, -0.2, 0.5), x2(1.1, 0.9, 0.1);
  const BeamSection sec = section(Vec3(0.2, 0.1, 1.0));
  const double L = (x2 - x1).norm(), N = 2.5;
  Eigen::Matrix4d k;
  k << 36, 3 * L, -36, 3 * L, 3 * L, 4 * L * L, -3 * L, -L * L, -36, -3 * L, 36, -3 * L, 3 * L, -L * L, -3 * L,
      4 * L * L;
  k *= N / (30 * L);
  Mat12 local = Mat12::Zero();
  const int xy[4] = {1, 5, 7, 11}, xz[4] = {2, 4, 8, 10};
  const double sxz[4] = {1, -1, 1, -1};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      local(xy[i], xy[j]) += k(i, j);
      local(xz[i], xz[j]) += sxz[i] * sxz[j] * k(i, j);
    }
  local(0, 0) = local(6, 6) = N / L;
  local(0, 6) = local(6, 0) = -N / L;
  const Mat3 R = beam_axes(x1, x2, sec.orientation);
  Mat12 T = Mat12::Zero();
  for (int b = 0; b < 4; ++b) T.block<3, 3>(3 * b, 3 * b) = R;
  const Mat12 expected = T.transpose() * local * T;
  EXPECT_LT(rel_diff(beam_geometric_stiffness(x1, x2, unit_material(), sec, N), expected), kTol);
}

TEST(BeamGeometricStiffness, AxialForceFromTheAxialStrain) {
  const Vec3 x1(0, 0, 0), x2(2, 1, 2);  // L = 3
  const BeamSection sec = section(Vec3(0, 0, 1));
  Eigen::Matrix<double, 12, 1> d = Eigen::Matrix<double, 12, 1>::Zero();
  const Vec3 ex = (x2 - x1) / 3.0;
  d.segment<3>(6) = 0.03 * ex + Vec3(0.2, -0.4, 0.0).cross(ex) * 0.1;  // stretch 1% plus a transverse move
  const double expected = unit_material().E * sec.A * 0.01;
  EXPECT_NEAR(beam_axial_force(x1, x2, unit_material(), sec, d), expected, kTol * expected);
}

// Cantilever column of length L under a compressive tip load P = 1: the
// lowest buckling factor is Euler's pi^2 E I / (4 L^2) about the weak axis.
TEST(BeamBuckling, CantileverColumnEulerLoad) {
  const double L = 2.0;
  const int n = 16;
  Model m;
  m.source = "cantilever column";
  const Vec3 dir = Vec3(1, 2, 2) / 3.0;  // not along a model axis
  for (int i = 0; i <= n; ++i) m.add_node(dir * (L * i / n));
  m.sets.push_back(ElementSet{"beam", SetKind::Beam, unit_material(), section(Vec3(0, 0, 1)), {}});
  for (int i = 0; i < n; ++i) m.beams.push_back(BeamElement{0, {i, i + 1}, i + 1});
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.num_dofs());
  f.segment<3>(6 * n) = -dir;  // unit compression
  const double lambda = buckling_factor(m, {NodeCondition::fixed(0, "root")}, f);
  const double euler = kPi * kPi * unit_material().E * 1.0e-4 / (4 * L * L);
  std::cout << "relative error of the Euler load: " << std::abs(lambda / euler - 1) << "\n";
  EXPECT_NEAR(lambda, euler, kBeamBucklingTol * euler);
}

// ------------------------------------------------------------------ shells

// Simply supported square plate a = b = 1 under uniform compression N_x = -1
// (in-plane free edges y = 0, b): N_cr = 4 pi^2 D / b^2 (m = 1, n = 1).
double plate_buckling(int nx, bool triangles, double* worst_resultant_error = nullptr) {
  const Material mat{"plate", 1.0e6, 0.3, 1.0};
  const double t = 0.01;
  test::Grid g{nx, nx};
  Model m = test::grid_model(
      g, [](double s, double r) { return Vec3(s, r, 0); }, mat, t, triangles);
  test::Supports sup(m.num_nodes());
  for (int j = 0; j <= nx; ++j)
    for (int i = 0; i <= nx; ++i) {
      const bool edge = i == 0 || j == 0 || i == nx || j == nx;
      if (edge) sup.restrict(g.node(i, j), "xy", "xyz");   // w = 0
      if (i == 0) sup.restrict(g.node(i, j), "y", "xyz");  // u = 0 on x = 0
    }
  sup.restrict(g.node(0, 0), "", "xyz");  // v = 0 at one corner
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.num_dofs());
  const double h = 1.0 / nx;
  for (int j = 0; j <= nx; ++j) f(6 * g.node(nx, j)) = -(j == 0 || j == nx ? 0.5 : 1.0) * h;  // N_x = -1
  if (triangles) {
    // Allman's edge-normal field L/8 (rz_j - rz_i) 4 l_i l_j n makes the
    // consistent load of a uniform normal traction include drilling moments
    // -+ p L^2/12 at each edge's ends; they cancel except at the corners of
    // the two loaded edges (the support at x = 0 reacts forces, not these).
    f(6 * g.node(nx, 0) + 5) = h * h / 12;
    f(6 * g.node(nx, nx) + 5) = -h * h / 12;
    f(6 * g.node(0, 0) + 5) = -h * h / 12;
    f(6 * g.node(0, nx) + 5) = h * h / 12;
  }
  if (worst_resultant_error) {
    const SystemMatrices KM = assemble(m);
    const StaticSolution s = solve_static(m, KM.K, build_reduction(m, sup.conditions()), f);
    double worst = 0;
    for (const auto& e : m.shells) {
      std::vector<Vec3> xs;
      Eigen::VectorXd d(6 * e.num_nodes);
      for (int a = 0; a < e.num_nodes; ++a) {
        xs.push_back(m.nodes[e.nodes[a]]);
        d.segment<6>(6 * a) = s.u.segment<6>(6 * e.nodes[a]);
      }
      // In element axes (e1 along an edge): a uniaxial -1 has trace -1 and
      // determinant 0.
      for (const Eigen::Vector3d& N : shell_membrane_resultants(xs, mat, t, d, e.tag))
        worst = std::max({worst, std::abs(N(0) + N(1) + 1), std::abs(N(0) * N(1) - N(2) * N(2))});
    }
    *worst_resultant_error = worst;
  }
  return buckling_factor(m, sup.conditions(), f);
}

double plate_ncr() {
  const double t = 0.01, E = 1.0e6, nu = 0.3;
  const double D = E * t * t * t / (12 * (1 - nu * nu));
  return 4 * kPi * kPi * D;
}

TEST(ShellBuckling, SimplySupportedSquarePlateMitc4) {
  double resultant_error = 0;
  const double coarse = plate_buckling(8, false);
  const double fine = plate_buckling(16, false, &resultant_error);
  EXPECT_LT(resultant_error, 1e-9);  // uniform compression is a patch test
  const double e_coarse = std::abs(coarse / plate_ncr() - 1), e_fine = std::abs(fine / plate_ncr() - 1);
  std::cout << "relative error of N_cr: " << e_coarse << " (8 x 8), " << e_fine << " (16 x 16)\n";
  EXPECT_LT(e_fine, kQuadPlateTol);
  EXPECT_GT(e_coarse / e_fine, 3.0);  // second-order convergence
}

TEST(ShellBuckling, SimplySupportedSquarePlateTriangles) {
  double resultant_error = 0;
  const double coarse = plate_buckling(8, true);
  const double fine = plate_buckling(16, true, &resultant_error);
  EXPECT_LT(resultant_error, 1e-9);
  const double e_coarse = std::abs(coarse / plate_ncr() - 1), e_fine = std::abs(fine / plate_ncr() - 1);
  std::cout << "relative error of N_cr: " << e_coarse << " (8 x 8), " << e_fine << " (16 x 16)\n";
  EXPECT_LT(e_fine, kTriPlateTol);
  EXPECT_GT(e_coarse / e_fine, 3.0);
}

// ------------------------------------------------------------------ identities

// A frame of beams and a warped shell patch (quadrilaterals and triangles).
Model mixed_model() {
  const Material mat{"m", 7.0e4, 0.33, 2.7};
  test::Grid g{3, 2};
  Model m = test::grid_model(
      g, [](double s, double r) { return Vec3(s, 0.8 * r, 0.05 * s * r); }, mat, 0.02, false);
  Model tri = test::grid_model(
      g, [](double s, double r) { return Vec3(s, 0.8 * r + 1.0, 0.1 * s); }, mat, 0.02, true);
  const int offset = m.num_nodes();
  for (const Vec3& x : tri.nodes) m.add_node(x);
  for (ShellElement e : tri.shells) {
    for (int a = 0; a < e.num_nodes; ++a) e.nodes[a] += offset;
    e.tag += 1000;
    m.shells.push_back(e);
  }
  BeamSection s = section(Vec3(0.3, -0.2, 1.0));
  s.theory = BeamTheory::Timoshenko;
  s.ky = s.kz = 0.85;
  m.sets.push_back(ElementSet{"beam", SetKind::Beam, mat, s, {}});
  m.beams.push_back(BeamElement{1, {0, offset}, 1});
  m.beams.push_back(BeamElement{1, {g.node(3, 2), offset + g.node(3, 2)}, 2});
  return m;
}

TEST(GeometricStiffness, SymmetricForAnyDisplacement) {
  const Model m = mixed_model();
  const Eigen::VectorXd u = Eigen::VectorXd::Random(m.num_dofs()) * 1e-3;
  const Eigen::MatrixXd G(assemble_geometric_stiffness(m, u));
  ASSERT_GT(G.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT((G - G.transpose()).cwiseAbs().maxCoeff(), kTol * G.cwiseAbs().maxCoeff());
}

// A rigid motion strains nothing, so it leaves no prestress.
TEST(GeometricStiffness, RigidBodyMotionGivesZero) {
  const Model m = mixed_model();
  const Eigen::MatrixXd R = rigid_body_modes(m, Vec3(0.4, -0.3, 0.2));
  const Eigen::VectorXd strained = Eigen::VectorXd::Random(m.num_dofs()) * 1e-3;
  const double scale = Eigen::MatrixXd(assemble_geometric_stiffness(m, strained)).cwiseAbs().maxCoeff();
  for (int k = 0; k < 6; ++k) {
    const Eigen::MatrixXd G(assemble_geometric_stiffness(m, 1e-3 * R.col(k)));
    EXPECT_LT(G.cwiseAbs().maxCoeff(), kTol * scale) << "rigid mode " << k;
  }
}

}  // namespace
}  // namespace fmbd::fem
