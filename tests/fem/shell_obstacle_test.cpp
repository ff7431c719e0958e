// The shell obstacle course (MacNeal & Harder 1985, "A proposed standard set of
// problems to test finite element accuracy", Finite Elements in Analysis and
// Design 1; Belytschko, Stolarski, Liu, Carpenter & Ong 1985, "Stress
// projection for membrane and shear locking in shell finite elements", CMAME
// 51): Scordelis-Lo roof, pinched cylinder with rigid end diaphragms, pinched
// hemisphere with an 18-degree hole, each on a symmetric part at three meshes,
// and the roof on a distorted mesh. Structured meshes, static solve through
// assemble / build_reduction / solve_static.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/shell_element.hpp"
#include "fem/static_solve.hpp"
#include "tests/fem/shell_test_meshes.hpp"

namespace fmbd::fem {
namespace {

using test::Grid;
using test::Supports;

constexpr double kBenchmarkTol = 0.02;   // the accuracy target at the finest mesh
constexpr double kDistortionTol = 0.03;  // distorted vs regular mesh, same density
constexpr double kPi = std::numbers::pi;

double deg(double d) { return d * kPi / 180.0; }

Eigen::VectorXd solve(const Model& m, const Supports& s, const Eigen::VectorXd& f) {
  const SystemMatrices sys = assemble(m);
  const Reduction red = build_reduction(m, s.conditions());
  return solve_static(m, sys.K, red, f).u;
}

// Scordelis-Lo roof: R = 25, L = 50, t = 0.25, E = 4.32e8, nu = 0, self-weight
// 90 per unit area, curved edges on rigid diaphragms (uy = uz = rx = 0 with the
// axis along x), straight edges free. Quarter model x in [0, 25], phi in
// [0, 40 deg]. Reference: vertical displacement at the midpoint of the free
// edge 0.3024 (MacNeal & Harder 1985; Belytschko et al. 1985).
constexpr double kRoofReference = 0.3024;

double scordelis_lo(int n, bool triangles, bool distorted) {
  const double R = 25, half_length = 25, t = 0.25;
  const Grid g{n, n};
  auto surface = [&](double s, double q) {
    const double phi = deg(40) * q;
    return Vec3(half_length * s, R * std::sin(phi), R * std::cos(phi));
  };
  // Distortion: interior nodes moved by a quarter of the spacing in a
  // checkerboard pattern in both parameter directions.
  test::GridParams params = nullptr;
  if (distorted)
    params = [n](int i, int j) {
      Eigen::Vector2d st(double(i) / n, double(j) / n);
      if (i > 0 && i < n && j > 0 && j < n) {
        st.x() += 0.25 / n * ((i + j) % 2 ? 1 : -1);
        st.y() += 0.25 / n * (i % 2 ? 1 : -1);
      }
      return st;
    };
  Model m = test::grid_model(g, surface, Material{"roof", 4.32e8, 0.0, 1.0}, t, triangles, params);
  Supports s(m.num_nodes());
  for (int k = 0; k <= n; ++k) {
    s.restrict(g.node(0, k), "x", "yz");   // diaphragm
    s.restrict(g.node(n, k), "yz", "x");   // symmetry x = L/2
    s.restrict(g.node(k, 0), "xz", "y");   // symmetry y = 0
  }
  // Self-weight: consistent nodal forces of the uniform load (0, 0, -90) per area,
  // integrated with the element's own translational interpolation.
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.num_dofs());
  for (const auto& e : m.shells) {
    std::vector<Vec3> x;
    for (int a = 0; a < e.num_nodes; ++a) x.push_back(m.nodes[e.nodes[a]]);
    const ShellQuadrature q = shell_mass_quadrature(x);
    Eigen::VectorXd fe = Eigen::VectorXd::Zero(6 * e.num_nodes);
    for (size_t k = 0; k < q.weights.size(); ++k)
      fe += q.weights[k] * shell_translation_shape(x, q.points[k][0], q.points[k][1]).transpose() *
            Vec3(0, 0, -90);
    for (int a = 0; a < e.num_nodes; ++a) f.segment<6>(6 * e.nodes[a]) += fe.segment<6>(6 * a);
  }
  const Eigen::VectorXd u = solve(m, s, f);
  return -u(6 * g.node(n, n) + 2);
}

// Pinched cylinder with rigid end diaphragms: R = 300, L = 600, t = 3, E = 3e6,
// nu = 0.3, two opposed loads P = 1 at mid-length. Octant x in [0, 300]
// (x = 0 the diaphragm), phi in [0, 90 deg] from the loaded generator.
// Reference: displacement under the load 1.8248e-5 (Belytschko et al. 1985;
// MacNeal & Harder 1985).
constexpr double kCylinderReference = 1.8248e-5;

double pinched_cylinder(int n) {
  const double R = 300, half_length = 300, t = 3;
  const Grid g{n, n};
  auto surface = [&](double s, double q) {
    const double phi = deg(90) * q;
    return Vec3(half_length * s, R * std::sin(phi), R * std::cos(phi));
  };
  Model m = test::grid_model(g, surface, Material{"cylinder", 3e6, 0.3, 1.0}, t);
  Supports s(m.num_nodes());
  for (int k = 0; k <= n; ++k) {
    s.restrict(g.node(0, k), "x", "yz");   // diaphragm
    s.restrict(g.node(n, k), "yz", "x");   // symmetry x = L/2
    s.restrict(g.node(k, 0), "xz", "y");   // symmetry y = 0
    s.restrict(g.node(k, n), "xy", "z");   // symmetry z = 0
  }
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.num_dofs());
  const int loaded = g.node(n, 0);
  f(6 * loaded + 2) = -1.0 / 4;  // a quarter of P on the octant
  const Eigen::VectorXd u = solve(m, s, f);
  return -u(6 * loaded + 2);
}

// Pinched hemisphere with an 18-degree hole: R = 10, t = 0.04, E = 6.825e7,
// nu = 0.3, loads of 2 at the equator, alternately outward and inward at 90
// degrees. Quarter model (longitude 0..90, latitude 0..72 deg) carries half of
// each of two loads. Reference: 0.094 under the load (MacNeal & Harder 1985).
constexpr double kHemisphereReference = 0.094;

double pinched_hemisphere(int n, bool triangles) {
  const double R = 10, t = 0.04;
  const Grid g{n, n};
  auto surface = [&](double s, double q) {
    const double lon = deg(90) * s, lat = deg(72) * q;
    return Vec3(R * std::cos(lat) * std::cos(lon), R * std::cos(lat) * std::sin(lon), R * std::sin(lat));
  };
  Model m = test::grid_model(g, surface, Material{"hemisphere", 6.825e7, 0.3, 1.0}, t, triangles);
  Supports s(m.num_nodes());
  for (int k = 0; k <= n; ++k) {
    s.restrict(g.node(0, k), "xz", "y");  // symmetry y = 0
    s.restrict(g.node(n, k), "yz", "x");  // symmetry x = 0
  }
  s.restrict(g.node(0, n), "xy", "xyz");  // one node held in z: no rigid z translation
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.num_dofs());
  f(6 * g.node(0, 0) + 0) = 1.0;   // outward along x
  f(6 * g.node(n, 0) + 1) = -1.0;  // inward along y
  const Eigen::VectorXd u = solve(m, s, f);
  if (!triangles) {  // the one-diagonal triangulation is not symmetric about x = y
    EXPECT_NEAR(u(6 * g.node(0, 0)), -u(6 * g.node(n, 0) + 1), 1e-6 * std::abs(u(6 * g.node(0, 0))))
        << "the two load points must move alike by symmetry";
  }
  return u(6 * g.node(0, 0));
}

void check_convergence(const char* name, const std::vector<int>& meshes, const std::vector<double>& values,
                       double reference) {
  for (size_t k = 0; k < meshes.size(); ++k)
    std::printf("%s %2dx%-2d  %.6g  (ratio to reference %.4f)\n", name, meshes[k], meshes[k], values[k],
                values[k] / reference);
  for (size_t k = 1; k < values.size(); ++k)
    EXPECT_LT(std::abs(values[k] - reference), std::abs(values[k - 1] - reference))
        << name << ": the error must decrease from mesh " << meshes[k - 1] << " to " << meshes[k];
  EXPECT_NEAR(values.back(), reference, kBenchmarkTol * reference) << name << " at the finest mesh";
}

TEST(ShellObstacleCourse, ScordelisLoRoof) {
  const std::vector<int> meshes = {4, 8, 16};
  std::vector<double> w;
  for (int n : meshes) w.push_back(scordelis_lo(n, false, false));
  check_convergence("Scordelis-Lo roof (MITC4)", meshes, w, kRoofReference);
}

TEST(ShellObstacleCourse, ScordelisLoRoofTriangles) {
  const std::vector<int> meshes = {8, 16, 32};
  std::vector<double> w;
  for (int n : meshes) w.push_back(scordelis_lo(n, true, false));
  check_convergence("Scordelis-Lo roof (DKT + Allman)", meshes, w, kRoofReference);
}

TEST(ShellObstacleCourse, ScordelisLoRoofDistortedMeshDoesNotLock) {
  const int n = 16;
  const double regular = scordelis_lo(n, false, false);
  const double distorted = scordelis_lo(n, false, true);
  std::printf("Scordelis-Lo roof %dx%d regular %.6g distorted %.6g (ratio %.4f)\n", n, n, regular, distorted,
              distorted / regular);
  EXPECT_NEAR(distorted, regular, kDistortionTol * regular);
}

TEST(ShellObstacleCourse, PinchedCylinderWithDiaphragms) {
  const std::vector<int> meshes = {8, 16, 32};
  std::vector<double> w;
  for (int n : meshes) w.push_back(pinched_cylinder(n));
  check_convergence("pinched cylinder (MITC4)", meshes, w, kCylinderReference);
}

TEST(ShellObstacleCourse, PinchedHemisphereWithHole) {
  const std::vector<int> meshes = {4, 8, 16};
  std::vector<double> w;
  for (int n : meshes) w.push_back(pinched_hemisphere(n, false));
  check_convergence("pinched hemisphere (MITC4)", meshes, w, kHemisphereReference);
}

TEST(ShellObstacleCourse, PinchedHemisphereWithHoleTriangles) {
  const std::vector<int> meshes = {8, 16, 32};
  std::vector<double> w;
  for (int n : meshes) w.push_back(pinched_hemisphere(n, true));
  check_convergence("pinched hemisphere (DKT + Allman)", meshes, w, kHemisphereReference);
}

// Straight cantilever beam (MacNeal & Harder 1985): L = 6, width 0.2,
// t = 0.1, E = 1e7, nu = 0.3, unit tip shear in-plane or out-of-plane, 6 x 1
// elements. References: Timoshenko beam tip deflection PL^3/(3EI) + PL/(k G A)
// with k = 5/6 (0.1081 in-plane and 0.4321 out-of-plane, as tabulated by
// MacNeal & Harder). In-plane bending checks the membrane for shear locking.
double cantilever_tip(int nx, int ny, bool triangles, int load_dir) {
  const double L = 6, b = 0.2, t = 0.1;
  const Grid g{nx, ny};
  Model m = test::grid_model(
      g, [&](double s, double q) { return Vec3(L * s, b * q, 0); }, Material{"beam", 1e7, 0.3, 1.0}, t,
      triangles);
  Supports s(m.num_nodes());
  for (int j = 0; j <= ny; ++j) s.restrict(g.node(0, j), "", "");
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.num_dofs());
  for (int j = 0; j <= ny; ++j) f(6 * g.node(nx, j) + load_dir) = (j == 0 || j == ny ? 0.5 : 1.0) / ny;
  const Eigen::VectorXd u = solve(m, s, f);
  double tip = 0;
  for (int j = 0; j <= ny; ++j) tip += u(6 * g.node(nx, j) + load_dir) / (ny + 1);
  return tip;
}

TEST(ShellObstacleCourse, StraightCantileverInPlaneAndOutOfPlane) {
  const double L = 6, b = 0.2, t = 0.1, E = 1e7, G = E / 2.6, P = 1;
  const double in_plane = P * L * L * L / (3 * E * t * b * b * b / 12) + P * L / (kShellShearFactor * G * b * t);
  const double out_of_plane = P * L * L * L / (3 * E * b * t * t * t / 12) + P * L / (kShellShearFactor * G * b * t);
  // Quadrilaterals on MacNeal & Harder's 6 x 1 mesh (aspect ratio 5).
  const double wi = cantilever_tip(6, 1, false, 1), wo = cantilever_tip(6, 1, false, 2);
  std::printf("cantilever 6x1 MITC4 + QM6: in-plane %.5g (ratio %.4f), out-of-plane %.5g (ratio %.4f)\n", wi,
              wi / in_plane, wo, wo / out_of_plane);
  EXPECT_NEAR(wi, in_plane, kBenchmarkTol * in_plane);
  EXPECT_NEAR(wo, out_of_plane, kBenchmarkTol * out_of_plane);
}

// Triangles: the Allman membrane keeps the tangential edge displacement
// linear, so in-plane bending across the diagonals is stiff: 0.19 of the
// reference on the 6 x 1 mesh of aspect-5 triangles, 0.93 at 48 x 8 (a known
// limitation of Allman's triangle; use quadrilaterals where in-plane bending
// matters). Here: monotone convergence in-plane, and the DKT out-of-plane
// answer within the benchmark tolerance at the finest mesh.
TEST(ShellObstacleCourse, StraightCantileverTrianglesConverge) {
  const double L = 6, b = 0.2, t = 0.1, E = 1e7, G = E / 2.6, P = 1;
  const double in_plane = P * L * L * L / (3 * E * t * b * b * b / 12) + P * L / (kShellShearFactor * G * b * t);
  const double out_of_plane = P * L * L * L / (3 * E * b * t * t * t / 12) + P * L / (kShellShearFactor * G * b * t);
  std::vector<int> meshes = {1, 2, 4, 8};
  std::vector<double> wi, wo;
  for (int ny : meshes) {
    wi.push_back(cantilever_tip(6 * ny, ny, true, 1));
    wo.push_back(cantilever_tip(6 * ny, ny, true, 2));
    std::printf("cantilever %dx%d DKT + Allman: in-plane %.5g (ratio %.4f), out-of-plane %.5g (ratio %.4f)\n",
                6 * ny, ny, wi.back(), wi.back() / in_plane, wo.back(), wo.back() / out_of_plane);
  }
  for (size_t k = 1; k < meshes.size(); ++k) {
    EXPECT_LT(std::abs(wi[k] - in_plane), std::abs(wi[k - 1] - in_plane));
    EXPECT_LT(std::abs(wo[k] - out_of_plane), std::abs(wo[k - 1] - out_of_plane));
  }
  EXPECT_NEAR(wo.back(), out_of_plane, kBenchmarkTol * out_of_plane);
}

}  // namespace
}  // namespace fmbd::fem
