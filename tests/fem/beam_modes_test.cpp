// Issue-2 acceptance: beam frequencies from assemble() + build_reduction() +
// solve_eigen() against closed forms whose roots the test finds itself.
//
// Euler-Bernoulli: W(x) = A cos bx + B sin bx + C cosh bx + D sinh bx,
// w^2 = b^4 EI / (rho A), lambda = b L. The end conditions give a determinant in
// lambda whose roots are bracketed on a fine grid and bisected.
//   clamped-free  1 + cos cosh = 0;  pinned-free  tan = tanh;  free-free  cos cosh = 1.
//   clamped with a tip mass Me and tip rotary inertia Je: from the variation of
//   the Lagrangian, the tip conditions are EI W''(L) = w^2 Je W'(L) and
//   EI W'''(L) = -w^2 Me W(L); with W = A(cos - cosh) + B(sin - sinh) (clamped
//   root) and mu = Me/(rho A L), eta = Je/(rho A L^3) they give the 2x2
//   determinant in tip_mass_determinant() below.
// Timoshenko, simply supported: w = W sin(a x), psi = P cos(a x), a = n pi / L,
// gives det [[rho A w^2 - kGA a^2, kGA a], [kGA a, rho I w^2 - EI a^2 - kGA]] = 0,
// a quadratic in w^2 whose two roots per n (bending and shear branches) are all
// natural frequencies of the beam.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/beam_element.hpp"
#include "fem/constraints.hpp"
#include "fem/eigensolver.hpp"
#include "fem/strain_energy.hpp"
#include "fem/model.hpp"

namespace fmbd::fem {
namespace {

constexpr double kEulerBernoulliTol = 5e-4;  // relative frequency error, issue 2
constexpr double kTimoshenkoTol = 5e-3;      // relative, L/h = 5, issue 2
constexpr double kRigidTol = 1e-6;           // |f_rigid| / f_1, issue 2
constexpr double kResidualTol = 1e-6;        // solver's ||Kx - w^2 Mx|| / ||Kx||: converged, not the accuracy claim
constexpr double kPureMode = 0.99;           // kinetic-energy share of one bending plane
constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------- closed forms

// Roots of f on (a, b), bracketed on a grid of `step` and bisected to machine precision.
std::vector<double> roots(const std::function<double(double)>& f, double a, double b, int count,
                          double step = 1e-3) {
  std::vector<double> out;
  double x0 = a, f0 = f(a);
  while (x0 < b && static_cast<int>(out.size()) < count) {
    const double x1 = x0 + step, f1 = f(x1);
    if ((f0 < 0) != (f1 < 0)) {
      double lo = x0, hi = x1, flo = f0;
      for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
        const double mid = 0.5 * (lo + hi), fm = f(mid);
        if ((fm < 0) == (flo < 0)) {
          lo = mid;
          flo = fm;
        } else {
          hi = mid;
        }
      }
      out.push_back(0.5 * (lo + hi));
    }
    x0 = x1;
    f0 = f1;
  }
  return out;
}

// All functions are divided by cosh^2 so they stay O(1).
double clamped_free(double l) { return (1 + std::cos(l) * std::cosh(l)) / std::cosh(l); }
double pinned_free(double l) { return (std::sin(l) * std::cosh(l) - std::cos(l) * std::sinh(l)) / std::cosh(l); }
double free_free(double l) { return (1 - std::cos(l) * std::cosh(l)) / std::cosh(l); }

// Clamped at x = 0, tip mass ratio mu and tip rotary-inertia ratio eta at x = L.
// Rows: the moment and shear conditions at the tip for (A, B) (see the file comment).
double tip_mass_determinant(double l, double mu, double eta) {
  const double c = std::cos(l), s = std::sin(l), ch = std::cosh(l), sh = std::sinh(l);
  const double l3 = l * l * l;
  // W''/b^2 - l^3 eta W'/b = 0
  const double a11 = (-c - ch) - l3 * eta * (-s - sh);
  const double a12 = (-s - sh) - l3 * eta * (c - ch);
  // W'''/b^3 + l mu W = 0
  const double a21 = (s - sh) + l * mu * (c - ch);
  const double a22 = (-c - ch) + l * mu * (s - sh);
  return (a11 * a22 - a12 * a21) / (ch * ch);
}

// ---------------------------------------------------------------- the beam model

Material aluminium() { return {"aluminium", 70e9, 0.33, 2700}; }

// Slender general section: radius of gyration r = L/5000 about z, so rotary
// inertia (in the FE mass, not in Euler-Bernoulli theory) shifts the fifth
// frequency by ~(lambda r / L)^2 / 2 < 1e-5. Iy = 4 Iz keeps the two bending
// planes apart.
constexpr double kLength = 10.0;
BeamSection slender_section() {
  BeamSection s;
  s.A = 1e-2;
  const double r = kLength / 5000;
  s.Iz = s.A * r * r;
  s.Iy = 4 * s.Iz;
  s.J = s.Iy + s.Iz;
  s.orientation = {0, 1, 0};  // element y = model y: bending in x-y uses Iz
  return s;
}

// `n` equal elements along x from the origin; node i at x = i L / n.
Model straight_beam(int n, double L, const Material& mat, const BeamSection& sec) {
  Model m;
  m.source = "straight beam";
  for (int i = 0; i <= n; ++i) m.add_node(Vec3(L * i / n, 0, 0));
  m.sets.push_back(ElementSet{"beam", SetKind::Beam, mat, sec, {}});
  for (int i = 0; i < n; ++i) m.beams.push_back(BeamElement{0, {i, i + 1}, i + 1});
  return m;
}

struct Modes {
  EigenSolution sol;
  Eigen::MatrixXd full;       // elastic modes on all DOFs
  std::vector<double> f_xy;   // frequencies (Hz) of the modes bending in x-y (uy, rz)
};

// Kinetic-energy share of the (uy, rz) DOFs: element y = model y, so the
// consistent mass does not couple them with the other DOFs of a beam along x.
double xy_share(const Eigen::VectorXd& u, const SparseMatrix& M) {
  Eigen::VectorXd uxy = Eigen::VectorXd::Zero(u.size());
  for (int i = 0; i < u.size(); ++i)
    if (i % 6 == 1 || i % 6 == 5) uxy(i) = u(i);
  return uxy.dot(M * uxy) / u.dot(M * u);
}

Modes solve(const Model& model, const std::vector<NodeCondition>& conds, int num_modes,
            MassFormulation form = MassFormulation::Consistent) {
  const SystemMatrices sys = assemble(model, form);
  const Reduction red = build_reduction(model, conds);
  const SparseMatrix Kr = SparseMatrix(red.T.transpose() * sys.K * red.T);
  const SparseMatrix Mr = SparseMatrix(red.T.transpose() * sys.M * red.T);
  EigenRequest req;
  req.num_modes = num_modes;
  req.expected_rigid = red.expected_rigid_modes;
  Modes out{solve_eigen(Kr, Mr, req), {}, {}};
  refine_rigid_eigenvalues(model, red, Mr, out.sol);
  out.full = red.T * out.sol.modes;
  const Eigen::VectorXd f = out.sol.frequency_hz();
  for (int k = 0; k < f.size(); ++k)
    if (xy_share(out.full.col(k), sys.M) > kPureMode) out.f_xy.push_back(f(k));
  for (int k = 0; k < out.sol.residual.size(); ++k) EXPECT_LT(out.sol.residual(k), kResidualTol) << "mode " << k;
  return out;
}

double eb_frequency_hz(double lambda, double L, const Material& m, const BeamSection& s) {
  return lambda * lambda * std::sqrt(m.E * s.Iz / (m.rho * s.A)) / (L * L) / (2 * kPi);
}

// Compares the first five x-y bending frequencies with lambda roots; returns the worst relative error.
double compare_five(const Modes& modes, const std::vector<double>& lambdas, const char* name) {
  const Material m = aluminium();
  const BeamSection s = slender_section();
  EXPECT_GE(modes.f_xy.size(), 5u) << name;
  EXPECT_GE(lambdas.size(), 5u) << name;
  double worst = 0;
  for (size_t i = 0; i < 5 && i < modes.f_xy.size() && i < lambdas.size(); ++i) {
    const double ref = eb_frequency_hz(lambdas[i], kLength, m, s);
    const double err = modes.f_xy[i] / ref - 1;
    EXPECT_LT(std::abs(err), kEulerBernoulliTol) << name << " mode " << i + 1 << ": FE " << modes.f_xy[i]
                                                 << " Hz, closed form " << ref << " Hz";
    worst = std::max(worst, std::abs(err));
  }
  std::printf("  %-34s worst relative error of the first five: %.2e\n", name, worst);
  return worst;
}

constexpr int kElements = 40;

// ---------------------------------------------------------------- Euler-Bernoulli

TEST(BeamModes, ClampedFreeMatchesEulerBernoulli) {
  const Model beam = straight_beam(kElements, kLength, aluminium(), slender_section());
  const Modes modes = solve(beam, {NodeCondition::fixed(0, "root")}, 12);
  EXPECT_EQ(modes.sol.rigid_omega2.size(), 0);
  compare_five(modes, roots(clamped_free, 0.5, 20, 5), "clamped-free (1 + cos cosh = 0)");
}

TEST(BeamModes, PinnedFreeAboutZMatchesEulerBernoulliWithOneRigidMode) {
  const Model beam = straight_beam(kElements, kLength, aluminium(), slender_section());
  const Modes modes = solve(beam, {NodeCondition::pinned(0, {Vec3(0, 0, 1)}, "root")}, 12);
  ASSERT_EQ(modes.sol.rigid_omega2.size(), 1);
  EXPECT_TRUE(modes.sol.warnings.empty());
  const double f1 = modes.sol.frequency_hz()(0);
  const double f_rigid = std::sqrt(std::abs(modes.sol.rigid_omega2(0))) / (2 * kPi);
  EXPECT_LT(f_rigid, kRigidTol * f1);
  std::printf("  pinned-free rigid mode |f| / f1 = %.2e\n", f_rigid / f1);
  // The rigid mode is the rotation about z (the x-y plane).
  const Eigen::VectorXd rigid_full = build_reduction(beam, {NodeCondition::pinned(0, {Vec3(0, 0, 1)})}).T *
                                     modes.sol.rigid_modes.col(0);
  EXPECT_GT(xy_share(rigid_full, assemble(beam).M), kPureMode);
  compare_five(modes, roots(pinned_free, 0.5, 20, 5), "pinned-free (tan = tanh)");
}

TEST(BeamModes, FreeFreeMatchesEulerBernoulliWithSixRigidModes) {
  const Model beam = straight_beam(kElements, kLength, aluminium(), slender_section());
  const Modes modes = solve(beam, {}, 12);
  ASSERT_EQ(modes.sol.rigid_omega2.size(), 6);
  EXPECT_TRUE(modes.sol.warnings.empty());
  const double f1 = modes.sol.frequency_hz()(0);
  double worst = 0;
  for (int k = 0; k < 6; ++k) worst = std::max(worst, std::sqrt(std::abs(modes.sol.rigid_omega2(k))) / (2 * kPi));
  EXPECT_LT(worst, kRigidTol * f1);
  std::printf("  free-free largest rigid |f| / f1 = %.2e\n", worst / f1);
  // The rigid modes span the six rigid-body motions: M-projection onto them is complete.
  const SystemMatrices sys = assemble(beam);
  const Eigen::MatrixXd R = rigid_body_modes(beam, Vec3(5, 0, 0));
  const Eigen::MatrixXd X = modes.sol.rigid_modes;  // no reduction: full DOFs
  const Eigen::MatrixXd P = X.transpose() * sys.M * R;  // X is M-orthonormal
  const Eigen::MatrixXd G = R.transpose() * sys.M * R;
  EXPECT_NEAR((P.transpose() * P).trace() / G.trace(), 1.0, 1e-8);
  compare_five(modes, roots(free_free, 1.0, 20, 5), "free-free (cos cosh = 1)");
}

TEST(BeamModes, ClampedWithTipMassMatchesItsFrequencyEquation) {
  const Material mat = aluminium();
  const BeamSection sec = slender_section();
  const double mass = mat.rho * sec.A * kLength;
  struct Case {
    const char* name;
    double mu, eta;
  };
  // Tip mass 0.5 m; then also a tip rotary inertia Je = 0.02 m L^2 (eta = 0.02).
  for (const Case c : {Case{"clamped + tip mass 0.5 m", 0.5, 0.0},
                       Case{"clamped + tip mass + rotary inertia", 0.5, 0.02}}) {
    Model beam = straight_beam(kElements, kLength, mat, sec);
    const double Je = c.eta * mass * kLength * kLength;
    beam.masses.push_back(
        PointMass{"tip", kElements, point_mass_matrix(c.mu * mass, Vec3(Je, Je, Je).asDiagonal(), Vec3::Zero())});
    const Modes modes = solve(beam, {NodeCondition::fixed(0, "root")}, 12);
    const double mu = c.mu, eta = c.eta;
    const auto lambdas = roots([&](double l) { return tip_mass_determinant(l, mu, eta); }, 0.3, 20, 5);
    compare_five(modes, lambdas, c.name);
  }
}

TEST(BeamModes, TipMassDeterminantReducesToTheClampedFreeEquation) {
  // Identity check of the derivation: det = 2 (1 + cos cosh) / cosh^2 without tip mass.
  for (double l : {0.7, 1.875, 3.3, 7.9, 12.0})
    EXPECT_NEAR(tip_mass_determinant(l, 0, 0), 2 * clamped_free(l) / std::cosh(l), 1e-12);
}

TEST(BeamModes, LumpedMassConvergesToEulerBernoulli) {
  // Not an acceptance case: the lumped mass is second-order accurate; with 40
  // elements the first five clamped-free frequencies are within 1%.
  const Model beam = straight_beam(kElements, kLength, aluminium(), slender_section());
  const Modes modes = solve(beam, {NodeCondition::fixed(0, "root")}, 12, MassFormulation::Lumped);
  const auto lambdas = roots(clamped_free, 0.5, 20, 5);
  ASSERT_GE(modes.f_xy.size(), 5u);
  double worst = 0;
  for (int i = 0; i < 5; ++i) {
    const double err = modes.f_xy[i] / eb_frequency_hz(lambdas[i], kLength, aluminium(), slender_section()) - 1;
    EXPECT_LT(std::abs(err), 1e-2) << "mode " << i + 1;
    worst = std::max(worst, std::abs(err));
  }
  std::printf("  lumped clamped-free worst relative error of the first five: %.2e\n", worst);
}

// ---------------------------------------------------------------- Timoshenko

// Natural frequencies (Hz) of the simply supported Timoshenko beam, ascending,
// both branches of n = 1..nmax.
std::vector<double> timoshenko_ss_hz(double L, const Material& m, const BeamSection& s, int nmax) {
  const double EI = m.E * s.Iz, kGA = s.ky * m.G() * s.A, rA = m.rho * s.A, rI = m.rho * s.Iz;
  std::vector<double> f;
  for (int n = 1; n <= nmax; ++n) {
    const double a = n * kPi / L;
    // (rA x - kGA a^2)(rI x - EI a^2 - kGA) - (kGA a)^2 = 0,  x = w^2.
    const double qa = rA * rI;
    const double qb = -(rA * (EI * a * a + kGA) + rI * kGA * a * a);
    const double qc = kGA * a * a * (EI * a * a + kGA) - kGA * kGA * a * a;
    const double disc = std::sqrt(qb * qb - 4 * qa * qc);
    const double x1 = 2 * qc / (-qb + disc);  // small root without cancellation
    const double x2 = (-qb + disc) / (2 * qa);
    f.push_back(std::sqrt(x1) / (2 * kPi));
    f.push_back(std::sqrt(x2) / (2 * kPi));
  }
  std::sort(f.begin(), f.end());
  return f;
}

// Rectangle, depth h in the x-y bending plane (along y), width 2h along z.
Modes simply_supported(double L, double h, BeamTheory theory, int modes_wanted) {
  BeamSection s = BeamSection::rectangle(h, 2 * h, aluminium().nu);
  s.theory = theory;
  s.orientation = {0, 1, 0};
  const Model beam = straight_beam(kElements, L, aluminium(), s);
  const Vec3 ey(0, 1, 0), ez(0, 0, 1);
  return solve(beam, {NodeCondition::pinned(0, {ey, ez}, "left"), NodeCondition::pinned(kElements, {ey, ez}, "right")},
               modes_wanted);
}

TEST(BeamModes, ShortTimoshenkoBeamMatchesTimoshenkoTheory) {
  const double L = 1.0, h = L / 5;
  BeamSection s = BeamSection::rectangle(h, 2 * h, aluminium().nu);
  const Modes modes = simply_supported(L, h, BeamTheory::Timoshenko, 20);
  const auto ref = timoshenko_ss_hz(L, aluminium(), s, 10);
  ASSERT_GE(modes.f_xy.size(), 4u);
  double worst = 0;
  for (int i = 0; i < 4; ++i) {
    const double err = modes.f_xy[i] / ref[i] - 1;
    EXPECT_LT(std::abs(err), kTimoshenkoTol) << "mode " << i + 1 << ": FE " << modes.f_xy[i] << ", theory " << ref[i];
    worst = std::max(worst, std::abs(err));
  }
  // Shear and rotary inertia matter here: Euler-Bernoulli is far off.
  const double eb1 = kPi * kPi / (L * L) * std::sqrt(aluminium().E * s.Iz / (aluminium().rho * s.A)) / (2 * kPi);
  EXPECT_GT(eb1 / modes.f_xy[0] - 1, 0.03);
  std::printf("  Timoshenko L/h = 5, simply supported: worst error of the first four %.2e (EB off by %.1f%%)\n",
              worst, 100 * (eb1 / modes.f_xy[0] - 1));
}

TEST(BeamModes, TimoshenkoRecoversEulerBernoulliForSlenderBeams) {
  const double L = 1.0;
  double previous = 1.0;
  for (double slenderness : {5.0, 10.0, 20.0, 50.0, 100.0, 200.0}) {
    const double h = L / slenderness;
    BeamSection s = BeamSection::rectangle(h, 2 * h, aluminium().nu);
    const Modes modes = simply_supported(L, h, BeamTheory::Timoshenko, 8);
    ASSERT_GE(modes.f_xy.size(), 1u);
    const double eb1 = kPi * kPi / (L * L) * std::sqrt(aluminium().E * s.Iz / (aluminium().rho * s.A)) / (2 * kPi);
    const double timo1 = timoshenko_ss_hz(L, aluminium(), s, 1)[0];
    const double gap = std::abs(modes.f_xy[0] / eb1 - 1);
    EXPECT_LT(std::abs(modes.f_xy[0] / timo1 - 1), kTimoshenkoTol) << "L/h = " << slenderness;
    EXPECT_LT(gap, previous) << "L/h = " << slenderness;
    previous = gap;
    std::printf("  L/h = %5.0f: Timoshenko FE vs EB %.2e, vs Timoshenko theory %.2e\n", slenderness, gap,
                std::abs(modes.f_xy[0] / timo1 - 1));
  }
  EXPECT_LT(previous, kEulerBernoulliTol);  // L/h = 200
}

}  // namespace
}  // namespace fmbd::fem
