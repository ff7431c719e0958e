// Lowest natural frequency of thin square plates (MITC4 and DKT shells,
// out-of-plane DOFs only) against the Kirchhoff closed forms:
// lambda = omega a^2 sqrt(rho h / D), simply supported 2 pi^2 = 19.739
// (Navier), clamped 35.985 (Leissa 1969, "Vibration of Plates", NASA SP-160,
// Table 4.23). a/h = 1000, so shear and rotary inertia change lambda by < 1e-5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/eigensolver.hpp"
#include "fem/shell_element.hpp"
#include "tests/fem/shell_test_meshes.hpp"

namespace fmbd::fem {
namespace {

using test::Grid;
using test::Supports;

constexpr double kFrequencyTol = 0.01;   // the target
constexpr double kResidualTol = 1e-6;    // eigenpair residual ||Kx - w^2 Mx|| / ||Kx||
constexpr double kSimplySupported = 2 * std::numbers::pi * std::numbers::pi;  // 19.739
constexpr double kClamped = 35.985;

enum class Edge { SimplySupported, Clamped };

double lowest_lambda(int n, Edge edge, bool triangles, MassFormulation form) {
  const double a = 1.0, h = 1e-3;
  const Material mat{"steel", 2.1e11, 0.3, 7800};
  const Grid g{n, n};
  Model m = test::grid_model(g, [&](double s, double t) { return Vec3(a * s, a * t, 0); }, mat, h, triangles);
  Supports s(m.num_nodes());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool on_edge = i == 0 || j == 0 || i == n || j == n;
      if (!on_edge)
        s.restrict(g.node(i, j), "z", "xy");  // plate bending DOFs only
      else
        s.restrict(g.node(i, j), "", edge == Edge::Clamped ? "" : "xy");
    }
  const SystemMatrices sys = assemble(m, form);
  const Reduction red = build_reduction(m, s.conditions());
  const SparseMatrix K = red.T.transpose() * sys.K * red.T;
  const SparseMatrix M = red.T.transpose() * sys.M * red.T;
  EigenRequest req;
  req.num_modes = 3;
  req.expected_rigid = 0;
  const EigenSolution sol = solve_eigen(K, M, req);
  EXPECT_EQ(sol.rigid_omega2.size(), 0);
  for (int k = 0; k < sol.residual.size(); ++k) EXPECT_LT(sol.residual(k), kResidualTol);
  const double D = mat.E * h * h * h / (12 * (1 - mat.nu * mat.nu));
  return std::sqrt(sol.omega2(0)) * a * a * std::sqrt(mat.rho * h / D);
}

void check(const char* name, Edge edge, bool triangles, MassFormulation form, double reference) {
  const std::vector<int> meshes = {8, 16, 24};
  std::vector<double> lambda;
  for (int n : meshes) {
    lambda.push_back(lowest_lambda(n, edge, triangles, form));
    std::printf("%s %2dx%-2d lambda %.5f (ratio to reference %.5f)\n", name, n, n, lambda.back(),
                lambda.back() / reference);
  }
  for (size_t k = 1; k < meshes.size(); ++k)
    EXPECT_LT(std::abs(lambda[k] - reference), std::abs(lambda[k - 1] - reference)) << name << " must converge";
  EXPECT_NEAR(lambda.back(), reference, kFrequencyTol * reference) << name << " at the finest mesh";
}

TEST(PlateModes, SimplySupportedSquareMitc4) {
  check("simply supported, MITC4, consistent", Edge::SimplySupported, false, MassFormulation::Consistent,
        kSimplySupported);
}
TEST(PlateModes, ClampedSquareMitc4) {
  check("clamped, MITC4, consistent", Edge::Clamped, false, MassFormulation::Consistent, kClamped);
}
TEST(PlateModes, SimplySupportedSquareMitc4Lumped) {
  check("simply supported, MITC4, lumped", Edge::SimplySupported, false, MassFormulation::Lumped,
        kSimplySupported);
}
TEST(PlateModes, SimplySupportedSquareTriangles) {
  check("simply supported, DKT, consistent", Edge::SimplySupported, true, MassFormulation::Consistent,
        kSimplySupported);
}
TEST(PlateModes, ClampedSquareTriangles) {
  check("clamped, DKT, consistent", Edge::Clamped, true, MassFormulation::Consistent, kClamped);
}

}  // namespace
}  // namespace fmbd::fem
