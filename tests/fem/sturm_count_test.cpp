// Sturm count (eigenvalues of K x = lambda M x below lambda, by the inertia of
// K - lambda M) against closed-form spectra and a dense eigensolver:
//   simply supported square Kirchhoff plate (bending DOFs only):
//     omega_mn = pi^2 (m^2 + n^2) / a^2 sqrt(D / (rho h)), m, n >= 1 (Navier);
//   clamped-free and free-free Euler-Bernoulli beams bending in two planes
//     (Iy = 4 Iz: the x-z frequencies are twice the x-y ones),
//     omega = (b L)^2 / L^2 sqrt(E I / (rho A)) with b L the roots of
//     1 + cos cosh = 0 (clamped-free) and cos cosh = 1 (free-free, plus six
//     rigid-body modes at zero);
//   random sparse pencils, counted by Eigen's dense generalised eigensolver.
// Cutoffs are placed at the geometric mean of two consecutive closed-form
// frequencies more than kMinGap apart, so the discretisation error (below 1 %
// for the modes used) cannot move a mode across.
#include "fem/sturm_count.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "fem/assembly.hpp"
#include "core/errors.hpp"
#include "fem/constraints.hpp"
#include "fem/eigensolver.hpp"
#include "fem/model.hpp"
#include "tests/fem/shell_test_meshes.hpp"

namespace fmbd::fem {
namespace {

constexpr double kMinGap = 0.15;             // relative gap of omega^2 between closed-form modes around a cutoff
constexpr double kPlateFrequencyTol = 0.03;  // relative, FE against Navier, the six lowest plate modes at 24 x 24
constexpr double kResidualTol = 1e-6;        // eigenpair residual of the cutoff solve
constexpr double kOrthonormalTol = 1e-10;
constexpr double kPi = std::numbers::pi;

// Cutoffs (same units as `sorted`) in the gaps of an ascending list, with the
// number of entries below each.
struct Cut {
  double value;
  int below;
};
std::vector<Cut> cutoffs_in_gaps(const std::vector<double>& sorted, double min_gap) {
  std::vector<Cut> out;
  for (size_t k = 0; k + 1 < sorted.size(); ++k)
    if (sorted[k] > 0 && sorted[k + 1] > (1 + min_gap) * sorted[k])
      out.push_back({std::sqrt(sorted[k] * sorted[k + 1]), static_cast<int>(k + 1)});
  return out;
}

struct Pencil {
  SparseMatrix K, M;
  int rigid = 0;
};
Pencil reduce(const Model& model, const std::vector<NodeCondition>& conds) {
  const SystemMatrices sys = assemble(model);
  const Reduction red = build_reduction(model, conds);
  return {SparseMatrix(red.T.transpose() * sys.K * red.T), SparseMatrix(red.T.transpose() * sys.M * red.T),
          red.expected_rigid_modes};
}

// ---------------------------------------------------------------- plate

constexpr double kPlateSide = 1.0, kPlateThickness = 1e-3;
const Material kSteel{"steel", 2.1e11, 0.3, 7800};

Pencil simply_supported_plate(int n) {
  const test::Grid g{n, n};
  Model m = test::grid_model(
      g, [](double s, double t) { return Vec3(kPlateSide * s, kPlateSide * t, 0); }, kSteel, kPlateThickness);
  test::Supports s(m.num_nodes());
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool edge = i == 0 || j == 0 || i == n || j == n;
      s.restrict(g.node(i, j), edge ? "" : "z", "xy");  // bending DOFs only
    }
  return reduce(m, s.conditions());
}

// Navier's omega_mn^2 (rad^2/s^2), ascending, for m, n <= count.
std::vector<double> navier_omega2(int count) {
  const double D = kSteel.E * std::pow(kPlateThickness, 3) / (12 * (1 - kSteel.nu * kSteel.nu));
  const double c = kPi * kPi / (kPlateSide * kPlateSide) * std::sqrt(D / (kSteel.rho * kPlateThickness));
  std::vector<double> out;
  for (int a = 1; a <= count; ++a)
    for (int b = 1; b <= count; ++b) out.push_back(std::pow(c * (a * a + b * b), 2));
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SturmCount, SimplySupportedPlateMatchesNavier) {
  const Pencil p = simply_supported_plate(32);
  // Every mode with m^2 + n^2 <= 20 (m, n <= 4 suffice); omega_11^2 = 4 c^2.
  std::vector<double> ref = navier_omega2(4);
  const double c2 = ref[0] / 4;
  ref.erase(std::remove_if(ref.begin(), ref.end(), [&](double w2) { return w2 > 1.0001 * c2 * 400; }), ref.end());
  const std::vector<Cut> cuts = cutoffs_in_gaps(ref, kMinGap);
  ASSERT_GE(cuts.size(), 6u);
  for (const Cut& c : cuts) {
    const SturmCount sc = sturm_count(p.K, p.M, c.value);
    EXPECT_EQ(sc.below, c.below) << "cutoff omega^2 = " << c.value;
    EXPECT_GT(sc.min_relative_pivot, 1e-12);
  }
}

TEST(SturmCount, CutoffSolveOfThePlateFindsTheClosedFormCount) {
  const Pencil p = simply_supported_plate(24);
  const std::vector<double> ref = navier_omega2(6);
  // Between omega_{1,3} (10 pi^2) and omega_{2,3} (13 pi^2): modes (1,1),
  // (1,2), (2,1), (2,2), (1,3), (3,1).
  const double cut_omega = std::sqrt(std::sqrt(ref[5] * ref[6]));
  ASSERT_GT(ref[6], (1 + kMinGap) * ref[5]);
  EigenRequest req;
  req.cutoff_hz = cut_omega / (2 * kPi);
  const EigenSolution sol = solve_eigen(p.K, p.M, req);
  EXPECT_EQ(sol.sturm_count, 6);
  ASSERT_EQ(sol.omega2.size(), 6);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(std::sqrt(sol.omega2(k)), std::sqrt(ref[k]), kPlateFrequencyTol * std::sqrt(ref[k])) << "mode " << k;
    EXPECT_LT(sol.residual(k), kResidualTol);
  }
  const Eigen::MatrixXd G = sol.modes.transpose() * p.M * sol.modes;
  EXPECT_LT((G - Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), kOrthonormalTol);
}

// ---------------------------------------------------------------- beams

constexpr double kLength = 10.0;
const Material kAluminium{"aluminium", 70e9, 0.33, 2700};

BeamSection two_plane_section() {
  BeamSection s;
  s.A = 1e-2;
  const double r = kLength / 5000;  // slender: rotary inertia negligible
  s.Iz = s.A * r * r;
  s.Iy = 4 * s.Iz;
  s.J = s.Iy + s.Iz;
  s.orientation = {0, 1, 0};
  return s;
}

Model straight_beam(int elements) {
  Model m;
  m.source = "straight beam";
  for (int i = 0; i <= elements; ++i) m.add_node(Vec3(kLength * i / elements, 0, 0));
  m.sets.push_back(ElementSet{"beam", SetKind::Beam, kAluminium, two_plane_section(), {}});
  for (int i = 0; i < elements; ++i) m.beams.push_back(BeamElement{0, {i, i + 1}, i + 1});
  return m;
}

// The first `count` positive roots of f, bracketed on a grid and bisected.
template <class F>
std::vector<double> roots(F f, int count) {
  std::vector<double> out;
  for (double x0 = 0.5, step = 1e-3; static_cast<int>(out.size()) < count; x0 += step) {
    if ((f(x0) < 0) == (f(x0 + step) < 0)) continue;
    double lo = x0, hi = x0 + step;
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (lo + hi);
      ((f(mid) < 0) == (f(lo) < 0) ? lo : hi) = mid;
    }
    out.push_back(0.5 * (lo + hi));
  }
  return out;
}

// omega^2 of both bending planes from the roots b L, ascending, with `rigid` zeros first.
std::vector<double> two_plane_omega2(const std::vector<double>& bl, int rigid) {
  const BeamSection s = two_plane_section();
  std::vector<double> out(rigid, 0.0);
  for (double l : bl)
    for (double I : {s.Iz, s.Iy})
      out.push_back(std::pow(l * l / (kLength * kLength), 2) * kAluminium.E * I / (kAluminium.rho * s.A));
  std::sort(out.begin(), out.end());
  return out;
}

// The first axial and torsional frequencies (clamped-free quarter waves, the
// lowest of the other families) bound the cutoffs tested.
double first_axial_omega2() { return std::pow(kPi / (2 * kLength), 2) * kAluminium.E / kAluminium.rho; }

void check_beam_counts(const Pencil& p, const std::vector<double>& ref, int rigid) {
  const double G = kAluminium.E / (2 * (1 + kAluminium.nu));
  const double limit = std::min(first_axial_omega2(), std::pow(kPi / (2 * kLength), 2) * G / kAluminium.rho) / 4;
  int tested = 0;
  for (const Cut& c : cutoffs_in_gaps(ref, kMinGap)) {
    if (c.value > limit || c.below > 16 + rigid) break;
    EXPECT_EQ(sturm_count(p.K, p.M, c.value).below, c.below) << "cutoff omega^2 = " << c.value;
    ++tested;
  }
  EXPECT_GE(tested, 5);
  // Below the first elastic frequency only the rigid modes count.
  EXPECT_EQ(sturm_count(p.K, p.M, 0.5 * ref[rigid]).below, rigid);
}

TEST(SturmCount, ClampedFreeBeamMatchesEulerBernoulli) {
  const Model m = straight_beam(60);
  const Pencil p = reduce(m, {NodeCondition::fixed(0, "root")});
  ASSERT_EQ(p.rigid, 0);
  const auto bl = roots([](double l) { return (1 + std::cos(l) * std::cosh(l)) / std::cosh(l); }, 10);
  check_beam_counts(p, two_plane_omega2(bl, 0), 0);
}

TEST(SturmCount, FreeFreeBeamCountsTheSixRigidModes) {
  const Model m = straight_beam(60);
  const Pencil p = reduce(m, {});
  ASSERT_EQ(p.rigid, 6);
  const auto bl = roots([](double l) { return (1 - std::cos(l) * std::cosh(l)) / std::cosh(l); }, 10);
  check_beam_counts(p, two_plane_omega2(bl, 6), 6);
}

// ---------------------------------------------------------------- a second algorithm

// A random sparse SPD pencil: a 2-DOF-per-node grid with random springs
// (coupling the two DOFs at each node too) and a random consistent-like mass.
Pencil random_pencil(int nx, int ny, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.2, 2.0);
  const int n = 2 * nx * ny;
  auto id = [&](int i, int j, int d) { return 2 * (j * nx + i) + d; };
  std::vector<Eigen::Triplet<double, int>> kt, mt;
  auto spring = [&](std::vector<Eigen::Triplet<double, int>>& t, int a, int b, double k) {
    t.emplace_back(a, a, k);
    t.emplace_back(b, b, k);
    t.emplace_back(a, b, -k);
    t.emplace_back(b, a, -k);
  };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      for (int d = 0; d < 2; ++d) {
        const int a = id(i, j, d);
        kt.emplace_back(a, a, 0.05 * u(gen));  // grounded a little: K positive definite
        mt.emplace_back(a, a, u(gen));
        if (i + 1 < nx) {
          spring(kt, a, id(i + 1, j, d), u(gen));
          spring(mt, a, id(i + 1, j, d), 0.1 * u(gen));  // keeps M diagonally dominant
        }
        if (j + 1 < ny) spring(kt, a, id(i, j + 1, d), u(gen));
        if (d == 0) spring(kt, a, id(i, j, 1), u(gen));
      }
  Pencil p;
  p.K.resize(n, n);
  p.M.resize(n, n);
  p.K.setFromTriplets(kt.begin(), kt.end());
  p.M.setFromTriplets(mt.begin(), mt.end());
  // M = diag + spring-like couplings with negative sign flipped to keep it SPD.
  p.M = SparseMatrix(p.M.cwiseAbs());
  return p;
}

TEST(SturmCount, AgreesWithADenseEigensolverOnRandomPencils) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Pencil p = random_pencil(18, 14, seed);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(p.K), Eigen::MatrixXd(p.M)};
    ASSERT_EQ(es.info(), Eigen::Success);
    const Eigen::VectorXd lam = es.eigenvalues();
    const int n = static_cast<int>(lam.size());
    for (int k : {0, 1, 7, n / 3, n / 2, n - 2}) {
      const double cut = k == 0 ? 0.5 * lam(0) : 0.5 * (lam(k - 1) + lam(k));
      EXPECT_EQ(sturm_count(p.K, p.M, cut).below, k) << "seed " << seed << ", between eigenvalues " << k;
    }
    EXPECT_EQ(sturm_count(p.K, p.M, 2 * lam(n - 1)).below, n);
  }
}

TEST(SturmCount, AnEigenvalueAtTheShiftIsReported) {
  const int n = 5;
  SparseMatrix K(n, n), M(n, n);
  for (int i = 0; i < n; ++i) {
    K.insert(i, i) = i + 1.0;
    M.insert(i, i) = 1.0;
  }
  try {
    sturm_count(K, M, 3.0);
    FAIL() << "expected a zero-pivot error";
  } catch (const NumericalError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("eigenvalue to working precision"));
  }
  EXPECT_EQ(sturm_count(K, M, 3.5).below, 3);
}

}  // namespace
}  // namespace fmbd::fem
