// Issue-3 item 2: the static solve under pressure on a shell group. A thin
// square plate (a/h = 1000, so transverse shear changes w by ~1e-6) under a
// uniform pressure q, nodal loads from shell_set_pressure_load (the group's
// elements' consistent loads), solved by solve_static. References:
//  - simply supported (Navier, Timoshenko & Woinowsky-Krieger Sec. 30):
//      w(a/2, a/2) = 16 q / (pi^6 D) sum_{m,n odd} (-1)^((m+n)/2 - 1) / (m n (m^2 + n^2)^2 / a^4),
//    summed here (about 0.00406235 q a^4 / D);
//  - clamped: 0.00126532 q a^4 / D (Taylor & Govindjee 2004, Commun. Numer.
//    Meth. Engng 20; 0.00126 in Timoshenko & Woinowsky-Krieger Table 35);
//  - equilibrium: the support reactions carry the whole load q a^2, and the
//    pressure loads' resultant is q a^2 along the normal.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fem/assembly.hpp"
#include "core/errors.hpp"
#include "fem/constraints.hpp"
#include "fem/pressure_load.hpp"
#include "fem/shell_element.hpp"
#include "fem/static_solve.hpp"
#include "tests/fem/shell_test_meshes.hpp"

namespace fmbd::fem {
namespace {

using test::Grid;
using test::Supports;

constexpr double kPlateTol = 0.01;        // centre deflection at the finest mesh, relative (issue 3 plates)
constexpr double kEquilibriumTol = 1e-9;  // load resultant and reactions, relative
// Backward error of the direct solve, a sanity check (not the accuracy claim):
// about eps times the condition number of a plate with a/h = 1000.
constexpr double kSolveResidualTol = 1e-8;
constexpr double kPi = std::numbers::pi;
constexpr double kClampedCoefficient = 0.00126532;

double navier_centre_coefficient() {  // w D / (q a^4) at the centre
  double s = 0;
  for (int m = 1; m < 400; m += 2)
    for (int n = 1; n < 400; n += 2) {
      const double sign = ((m + n) / 2 - 1) % 2 ? -1.0 : 1.0;
      s += sign / (m * n * std::pow(double(m * m + n * n), 2));
    }
  return 16 * s / std::pow(kPi, 6);
}

enum class Edge { SimplySupported, Clamped };

struct PlateResult {
  double w_coefficient;  // w_centre D / (q a^4)
  double load_resultant_error, reaction_error;
};

PlateResult plate(int n, Edge edge, bool triangles) {
  const double a = 1.0, h = 1e-3, q = 1.0;
  const Material mat{"steel", 2.1e11, 0.3, 7800};
  const Grid g{n, n};
  Model m = test::grid_model(g, [&](double s, double t) { return Vec3(a * s, a * t, 0); }, mat, h, triangles);
  Supports s(m.num_nodes());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const int node = g.node(i, j);
      // Bending DOFs only inside (membrane and drilling decouple from a flat plate's bending).
      if (i > 0 && i < n && j > 0 && j < n) {
        s.restrict(node, "z", "xy");
        continue;
      }
      // Hard simple support: w = 0 and no rotation about the edge normal (slope
      // along the edge is zero); clamped: no rotation at all.
      std::string rot = "";
      if (edge == Edge::SimplySupported) {
        const bool x_edge = i == 0 || i == n, y_edge = j == 0 || j == n;
        rot = x_edge && y_edge ? "" : (x_edge ? "y" : "x");
      }
      s.restrict(node, "", rot);
    }
  // The pressure on the shell group (normal +z: -q pushes down).
  const Eigen::VectorXd f = shell_set_pressure_load(m, "shell", -q);
  double fz = 0;
  for (int k = 0; k < m.num_nodes(); ++k) fz += f(6 * k + 2);
  const SystemMatrices sys = assemble(m);
  const Reduction red = build_reduction(m, s.conditions());
  const StaticSolution sol = solve_static(m, sys.K, red, f);
  EXPECT_LT(sol.residual, kSolveResidualTol);
  // Reactions r = K u - f on the supported DOFs: their z sum balances the load.
  const Eigen::VectorXd r = sys.K * sol.u - f;
  double rz = 0;
  for (int k = 0; k < m.num_nodes(); ++k) rz += r(6 * k + 2);
  const double D = mat.E * h * h * h / (12 * (1 - mat.nu * mat.nu));
  // The centre is a node for even n.
  const double w = -sol.u(6 * g.node(n / 2, n / 2) + 2);
  return {w * D / (q * std::pow(a, 4)), std::abs(fz / (-q * a * a) - 1), std::abs(rz / (q * a * a) - 1)};
}

void check(const char* name, Edge edge, bool triangles, double reference) {
  const std::vector<int> meshes = {4, 8, 16};
  std::vector<double> c;
  for (int n : meshes) {
    const PlateResult p = plate(n, edge, triangles);
    c.push_back(p.w_coefficient);
    EXPECT_LT(p.load_resultant_error, kEquilibriumTol) << name << " " << n;
    EXPECT_LT(p.reaction_error, kEquilibriumTol) << name << " " << n;
    std::printf("%s %2dx%-2d  w D/(q a^4) = %.7f (ratio to reference %.5f); |sum f_z / (q a^2) + 1| %.1e, "
                "reactions %.1e\n",
                name, n, n, p.w_coefficient, p.w_coefficient / reference, p.load_resultant_error, p.reaction_error);
  }
  for (size_t k = 1; k < meshes.size(); ++k)
    EXPECT_LT(std::abs(c[k] - reference), std::abs(c[k - 1] - reference)) << name << " must converge";
  EXPECT_NEAR(c.back(), reference, kPlateTol * reference) << name << " at the finest mesh";
}

TEST(StaticPressure, NavierSeriesIsTheTabulatedValue) {
  // Timoshenko & Woinowsky-Krieger Table 8, b/a = 1: alpha = 0.00406.
  EXPECT_NEAR(navier_centre_coefficient(), 0.00406, 5e-6);
}

TEST(StaticPressure, SimplySupportedSquarePlateMitc4) {
  check("SS plate, pressure, MITC4", Edge::SimplySupported, false, navier_centre_coefficient());
}

TEST(StaticPressure, SimplySupportedSquarePlateTriangles) {
  check("SS plate, pressure, DKT", Edge::SimplySupported, true, navier_centre_coefficient());
}

TEST(StaticPressure, ClampedSquarePlateMitc4) {
  check("clamped plate, pressure, MITC4", Edge::Clamped, false, kClampedCoefficient);
}

TEST(StaticPressure, PressureOnAMissingOrNonShellSetIsRefused) {
  Model m = test::grid_model(Grid{2, 2}, [](double s, double t) { return Vec3(s, t, 0); },
                             Material{"steel", 2.1e11, 0.3, 7800}, 1e-3);
  m.source = "plate.msh";
  try {
    shell_set_pressure_load(m, "roof", 1.0);
    ADD_FAILURE() << "no error for a missing set";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("roof"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("shell"));  // the sets there are
  }
  m.sets.push_back(ElementSet{"stiffener", SetKind::Beam, m.sets[0].material, {}, {}});
  try {
    shell_set_pressure_load(m, "stiffener", 1.0);
    ADD_FAILURE() << "no error for a beam set";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("plate.msh: pressure on set 'stiffener': not a shell set"));
  }
}

}  // namespace
}  // namespace fmbd::fem
