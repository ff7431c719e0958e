// Checks of the rotating-beam references (rotating_beam_reference.hpp) against
// independent facts: the closed-form cantilever roots, the published
// frequencies of the rotating uniform cantilever (Wright, Smith, Thresher &
// Wang 1982, J. Appl. Mech. 49:197-202; Hodges & Rutkowski 1981, AIAA J.
// 19:1459-1466), the closed-form tip-mass cantilever and tensioned massless
// beam, the exact flap/lag identity, FE against assumed modes (two
// discretisations of one model), and the Kane-Ryan-Banerjee (1987) spin-up
// by its convergence, its quasi-static limit and the unstiffened model's divergence.
#include "rotating_beam_reference.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace rb = rotbeam;

// The suite is named after the file (not CamelCase) so that `ctest -R rotating_beam_reference` selects it.

namespace {

constexpr double kRootDigits = 1e-5;          // relative: the roots are given to 6 significant figures
constexpr double kPublished = 1e-4;           // relative: the tables' 5 significant figures
constexpr double kElementConvergence = 1e-6;  // relative change, 100 -> 200 elements
// relative: FE (100 elements) against Ritz (40 modes). The Ritz frequencies converge from above, slowly as the
// tension grows: at Omega_bar = 12, lambda_1 is 1.2e-6 high with 20 modes (R = 0, flap) and 8e-6 high (R/L = 1,
// lag), 1.5e-7 and 3e-7 with 40 modes.
constexpr double kTwoDiscretisations = 1e-6;
// relative to omega_flap^2: the identity is exact, this is the dense eigensolver's roundoff, about
// eps * omega_max^2 / omega_1^2 (20 elements: omega_max^2 ~ 1e8)
constexpr double kIdentity = 1e-8;
constexpr double kClosedForm = 1e-6;         // relative: FE against closed forms (tip mass, massless beam)
constexpr double kRounding = 0.5e-4 + 2e-6;  // absolute: half a unit of the 4th decimal, plus the FE's error
constexpr double kStepConvergence = 1e-6;    // relative change of the peak when dt is halved
constexpr double kModeConvergence = 1e-3;    // relative change of the peak, 4 -> 8 modes
constexpr double kQuasiStatic = 2e-3;        // relative to the peak: inertia ~ ((2 pi / T) / omega_1)^2 ~ 1e-4
constexpr int kElements = 100;
constexpr int kRitzModes = 40;

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

// Wright et al. (1982), Table 1 (R = 0, no tip mass), as tabulated widely (quoted from memory of the
// literature, not from the paper in hand): Omega_bar, lambda_1, lambda_2 (flap). Against the converged FE
// (200 elements, checked by a 40-mode Ritz) every entry is its correct rounding to 4 decimals but one:
// Omega_bar = 11, lambda_2 = 35.5887, where the converged value is 35.58897 (2.7e-4 high, 7.5e-6 relative):
// the quoted digit is likely misremembered (or a misprint); it still agrees at kPublished.
struct PublishedRow {
  double Omega_bar, lambda1, lambda2;
  bool lambda2_rounds_right = true;
};
constexpr PublishedRow kWright[] = {
    {0, 3.5160, 22.0345},   {1, 3.6816, 22.1810},  {2, 4.1373, 22.6149},   {3, 4.7973, 23.3203},
    {4, 5.5850, 24.2734},   {5, 6.4495, 25.4461},  {6, 7.3604, 26.8091},   {7, 8.2996, 28.3341},
    {8, 9.2568, 29.9954},   {9, 10.2257, 31.7705}, {10, 11.2023, 33.6404}, {11, 12.1843, 35.5887, false},
    {12, 13.1702, 37.6031},
};

}  // namespace

TEST(rotating_beam_reference, CantileverRootsAtRest) {
  const double roots[] = {1.87510, 4.69409, 7.85476};
  for (rb::Plane plane : {rb::Plane::Flap, rb::Plane::LeadLag}) {
    const Eigen::VectorXd lam = rb::nondimensional_frequencies(0.0, plane, kElements);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(rel(lam(i), roots[i] * roots[i]), kRootDigits) << "mode " << i + 1;
      EXPECT_LT(rel(rb::cantilever_root(i + 1), roots[i]), kRootDigits) << "root " << i + 1;
    }
  }
  // the dimensional scale: the Kane beam's first frequency, 3.80 rad/s in the paper
  EXPECT_NEAR(rb::frequencies(rb::kane_beam(), 0.0, rb::Plane::LeadLag, kElements)(0), 3.80, 0.005);
}

TEST(rotating_beam_reference, ConvergesInElements) {
  for (rb::Plane plane : {rb::Plane::Flap, rb::Plane::LeadLag}) {
    const Eigen::VectorXd a = rb::nondimensional_frequencies(12.0, plane, 100);
    const Eigen::VectorXd b = rb::nondimensional_frequencies(12.0, plane, 200);
    for (int i = 0; i < 3; ++i) EXPECT_LT(rel(a(i), b(i)), kElementConvergence) << "mode " << i + 1;
  }
}

// Converged FE (and, two ways, a 40-mode Ritz) against the published flapwise table. Measured: every
// entry agrees at kPublished, the largest relative difference 1.3e-5 (Omega_bar = 1, lambda_1 = 3.681648,
// a rounding) and 7.5e-6 for the one entry that is not a correct rounding (see kWright).
TEST(rotating_beam_reference, PublishedFlapwiseFrequencies) {
  double worst = 0;
  std::printf("Omega_bar  lambda1(FE)  pub      rel       lambda2(FE)  pub      rel       FE-Ritz\n");
  for (const PublishedRow& row : kWright) {
    const Eigen::VectorXd fe = rb::nondimensional_frequencies(row.Omega_bar, rb::Plane::Flap, kElements);
    rb::RotatingBeam unit;
    const Eigen::VectorXd ritz = rb::ritz_frequencies(unit, row.Omega_bar, rb::Plane::Flap, kRitzModes);
    const double r1 = rel(fe(0), row.lambda1), r2 = rel(fe(1), row.lambda2);
    const double two_ways = std::max(rel(ritz(0), fe(0)), rel(ritz(1), fe(1)));
    std::printf("%5.0f      %10.6f %8.4f  %8.1e  %10.6f   %8.4f  %8.1e  %8.1e\n", row.Omega_bar, fe(0), row.lambda1, r1,
                fe(1), row.lambda2, r2, two_ways);
    EXPECT_LT(r1, kPublished) << "Omega_bar = " << row.Omega_bar;
    EXPECT_LT(r2, kPublished) << "Omega_bar = " << row.Omega_bar;
    EXPECT_LT(two_ways, kTwoDiscretisations) << "Omega_bar = " << row.Omega_bar;
    EXPECT_LT(std::abs(fe(0) - row.lambda1), kRounding) << "Omega_bar = " << row.Omega_bar;
    if (row.lambda2_rounds_right) {
      EXPECT_LT(std::abs(fe(1) - row.lambda2), kRounding) << "Omega_bar = " << row.Omega_bar;
    }
    worst = std::max({worst, r1, r2});
  }
  std::printf("largest relative difference to the published table: %.2e\n", worst);
}

TEST(rotating_beam_reference, LeadLagIsFlapMinusSpinSquared) {
  for (double hub : {0.0, 1.0}) {
    for (double Ob : {1.0, 4.0, 12.0}) {
      const Eigen::VectorXd f = rb::nondimensional_frequencies(Ob, rb::Plane::Flap, 20, hub);
      const Eigen::VectorXd l = rb::nondimensional_frequencies(Ob, rb::Plane::LeadLag, 20, hub);
      for (int i = 0; i < 3; ++i)
        EXPECT_LT(std::abs(l(i) * l(i) - (f(i) * f(i) - Ob * Ob)) / (f(i) * f(i)), kIdentity)
            << "R/L = " << hub << ", Omega_bar = " << Ob << ", mode " << i + 1;
    }
  }
}

// No published value for R/L = 1 is known reliably enough here: FE against a 40-mode Ritz.
TEST(rotating_beam_reference, HubRadiusLeadLagTwoWays) {
  rb::RotatingBeam unit;
  unit.R = 1.0;
  for (double Ob : {2.0, 6.0, 12.0}) {
    const Eigen::VectorXd fe = rb::frequencies(unit, Ob, rb::Plane::LeadLag, kElements);
    const Eigen::VectorXd ritz = rb::ritz_frequencies(unit, Ob, rb::Plane::LeadLag, kRitzModes);
    std::printf("R/L = 1, Omega_bar = %4.1f: first lag lambda FE %.6f, Ritz %.6f\n", Ob, fe(0), ritz(0));
    EXPECT_LT(rel(ritz(0), fe(0)), kTwoDiscretisations) << "Omega_bar = " << Ob;
    EXPECT_LT(rel(ritz(1), fe(1)), kTwoDiscretisations) << "Omega_bar = " << Ob;
  }
}

// At rest with a tip mass ratio mu: 1 + cos l cosh l + mu l (cos l sinh l - sin l cosh l) = 0 (closed form).
TEST(rotating_beam_reference, TipMassAtRestClosedForm) {
  const double mu = 1.0;
  auto f = [&](double l) {
    return (1 + std::cos(l) * std::cosh(l) + mu * l * (std::cos(l) * std::sinh(l) - std::sin(l) * std::cosh(l))) /
           std::cosh(l);
  };
  double lo = 0.5, hi = 2.0;
  for (int it = 0; it < 200; ++it) {
    const double m = 0.5 * (lo + hi);
    ((f(m) > 0) == (f(lo) > 0) ? lo : hi) = m;
  }
  const double root = 0.5 * (lo + hi);
  EXPECT_NEAR(root, 1.24792, 1e-5);  // Blevins, Formulas for Natural Frequency and Mode Shape, tip-mass cantilever
  const Eigen::VectorXd lam = rb::nondimensional_frequencies(0.0, rb::Plane::Flap, kElements, 0.0, mu);
  EXPECT_LT(rel(lam(0), root * root), kClosedForm);
}

// A nearly massless beam carrying a tip mass m (offset e) under the tension F = m Omega^2 (R + L + e): the
// beam's static solution w = A + B x + C cosh kx + D sinh kx, k^2 = F/EI, under a lateral force P at the
// mass gives the mass's displacement u; omega_flap^2 = P / (m u), omega_lag^2 = omega_flap^2 - Omega^2.
TEST(rotating_beam_reference, TensionedMasslessBeamWithTipMass) {
  for (double e : {0.0, 0.2}) {
    rb::RotatingBeam b;
    b.rhoA = 1e-6;  // the beam's mass changes omega^2 by ~1e-6 relative (measured 1e-8); 1e-9 loses digits
    b.R = 0.5;
    b.tip_mass = 1.0;
    b.tip_offset = e;
    const double Omega = 3.0, F = b.tip_mass * Omega * Omega * (b.R + b.L + e), k = std::sqrt(F / b.EI);
    const double P = 1.0, B = P / F, D = -B / k, ch = std::cosh(k * b.L), sh = std::sinh(k * b.L);
    const double C = (B / k) * (sh + e * k * ch) / (ch + e * k * sh), A = -C;
    const double w_L = A + B * b.L + C * ch + D * sh, theta_L = B + k * (C * sh + D * ch);
    const double w2 = P / (b.tip_mass * (w_L + e * theta_L));
    const double flap = rb::frequencies(b, Omega, rb::Plane::Flap, kElements)(0);
    const double lag = rb::frequencies(b, Omega, rb::Plane::LeadLag, kElements)(0);
    EXPECT_LT(rel(flap * flap, w2), kClosedForm) << "e = " << e;
    EXPECT_LT(rel(lag * lag, w2 - Omega * Omega), kClosedForm) << "e = " << e;
  }
}

TEST(rotating_beam_reference, SpinUpConvergesInStepAndModes) {
  const rb::RotatingBeam b = rb::kane_beam();
  for (double Os : {4.0, 6.0, 10.0}) {
    const rb::SpinUpProfile prof{Os, 15.0};
    const rb::SpinUpResult coarse = rb::spin_up(b, prof, 8, 2e-3, 20.0);
    const rb::SpinUpResult fine = rb::spin_up(b, prof, 8, 1e-3, 20.0);
    const rb::SpinUpResult four = rb::spin_up(b, prof, 4, 1e-3, 20.0);
    EXPECT_LT(rel(coarse.peak, fine.peak), kStepConvergence) << "Os = " << Os;
    EXPECT_LT(rel(four.peak, fine.peak), kModeConvergence) << "Os = " << Os;
    std::printf("Os = %4.1f: peak dt 2e-3 %.9f, 1e-3 %.9f; 4 modes %.9f (rel %.1e)\n", Os, coarse.peak, fine.peak,
                four.peak, rel(four.peak, fine.peak));
  }
}

TEST(rotating_beam_reference, SlowSpinUpIsQuasiStatic) {
  const rb::RotatingBeam b = rb::kane_beam();
  const rb::SpinUpProfile prof{6.0, 150.0};
  const double dt = 2e-3;
  const rb::SpinUpResult r = rb::spin_up(b, prof, 4, dt, 150.0);
  double worst = 0;
  for (size_t k = 0; k < r.t.size(); k += 500) {
    if (r.t[k] >= prof.T) break;
    worst = std::max(worst, std::abs(r.v_tip[k] - rb::quasi_static_tip(b, prof, 4, r.t[k])));
  }
  std::printf("T = 150 s: peak %.6e m, largest difference to quasi-static %.3e m (%.2e of the peak)\n", r.peak, worst,
              worst / r.peak);
  EXPECT_LT(worst, kQuasiStatic * r.peak);
}

TEST(rotating_beam_reference, UnstiffenedDivergesAboveCriticalSpeed) {
  const rb::RotatingBeam b = rb::kane_beam();
  // critical speed of the softening-only model: the first bending frequency
  const double critical = rb::cantilever_root(1) * rb::cantilever_root(1) * b.frequency_scale();
  const double Os = 6.0;
  ASSERT_GT(Os, critical);
  EXPECT_LT(rb::ritz_frequencies(b, Os, rb::Plane::LeadLag, 4, rb::Stiffening::Off)(0), 0);
  EXPECT_GT(rb::ritz_frequencies(b, Os, rb::Plane::LeadLag, 4, rb::Stiffening::On)(0), 0);
  const rb::SpinUpProfile prof{Os, 15.0};
  const rb::SpinUpResult on = rb::spin_up(b, prof, 4, 1e-3, 30.0);
  const rb::SpinUpResult off = rb::spin_up(b, prof, 4, 1e-3, 30.0, rb::Stiffening::Off);
  std::printf("Os = 6: stiffened peak %.4f m, residual %.4f m; unstiffened |v_tip(30 s)| = %.3e m\n", on.peak,
              on.residual_amplitude, std::abs(off.v_tip.back()));
  EXPECT_LT(on.residual_amplitude, on.peak);
  EXPECT_LE(on.residual_amplitude, on.residual_bound * (1 + 1e-9));
  EXPECT_GT(std::abs(off.v_tip.back()), 1e3 * on.peak);
}

// The quotable numbers of Kane, Ryan & Banerjee's case: 8 modes, dt = 1 ms (converged, above). The tip lags:
// v_tip < 0 during the spin-up (v positive in the sense of rotation).
TEST(rotating_beam_reference, KaneSpinUpNumbers) {
  const rb::RotatingBeam b = rb::kane_beam();
  for (double Os : {4.0, 6.0, 10.0}) {
    const rb::SpinUpResult r = rb::spin_up(b, rb::SpinUpProfile{Os, 15.0}, 8, 1e-3, 30.0);
    std::cout << "KRB Os = " << Os << " rad/s: peak |v_tip| = " << r.peak
              << " m, residual max |v_tip| (15-30 s) = " << r.residual_amplitude
              << " m, residual modal bound = " << r.residual_bound << " m (first mode " << r.first_mode_residual
              << " m)\n";
    ::testing::Test::RecordProperty("peak_Os" + std::to_string(static_cast<int>(Os)), std::to_string(r.peak));
    ::testing::Test::RecordProperty("residual_Os" + std::to_string(static_cast<int>(Os)),
                                    std::to_string(r.residual_amplitude));
    EXPECT_GT(r.peak, 0);
    EXPECT_LT(*std::min_element(r.v_tip.begin(), r.v_tip.end()), -0.99 * r.peak);
    EXPECT_LE(r.residual_amplitude, r.residual_bound * (1 + 1e-9));
  }
}

TEST(rotating_beam_reference, SpinUpRejectsAnUnstableStep) {
  try {
    rb::spin_up(rb::kane_beam(), rb::SpinUpProfile{6.0, 15.0}, 8, 0.05, 1.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("does not resolve the highest mode"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("omega_max dt < 2.5"));
  }
}
