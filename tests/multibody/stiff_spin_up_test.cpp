// The spin-up of Kane, Ryan and Banerjee (1987): a cantilever (L = 10 m,
// rho A = 1.2 kg/m, EI = 14000 N m^2) with its root on the spin axis, the hub
// rate prescribed as omega(t) = (Os/T)[t - (T/2 pi) sin(2 pi t/T)], T = 15 s,
// Os after. The linear model that keeps the centrifugal softening (second-order
// terms) but no geometric stiffening has, for in-plane mass-normalised modes,
// K_eff = diag(omega_i^2) - omega^2 I (P_ik about z = mu_ik = delta_ik), so it
// turns unstable when omega(t) reaches the first bending frequency omega_1:
// the run must say so at that time. References: omega_1 = lambda_1^2
// sqrt(EI/(rho A L^4)) (closed form; the paper's 3.80 rad/s) and the time t*
// at which omega(t*) = omega_1 (closed form, solved by bisection).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene/run.hpp"
#include "stiff_cases.hpp"

namespace mb = fmbd::multibody;
namespace sc = stiffcases;
using ::testing::HasSubstr;

namespace {

constexpr double kPublishedOmega1 = 3.80;   // rad/s, Kane et al., 2 decimals
constexpr double kSofteningTolerance = 1e-6; // relative; central differences of a quadratic
constexpr int kModes = 3;

double crossing_time(double Os, double w) {  // omega(t) = w, omega increasing on [0, T]
  double a = 0, b = sc::kKaneT;
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (a + b);
    (sc::kane_rate(Os, m) < w ? a : b) = m;
  }
  return 0.5 * (a + b);
}

mb::RunReport run(double Os, mb::TermChoice second, mb::Scene& scene, double t_end = 30) {
  mb::IntegratorOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  scene = sc::scene_of(sc::kane_spin_up(Os, kModes, second), t_end, opt, 0.05, "kane-spin-up");
  const mb::System sys = mb::build_system(scene.spec);
  return mb::run_scene(sys, scene);
}

}  // namespace

TEST(StiffSpinUp, FirstBendingFrequency) {
  // lambda_1 = 1.87510 (not 1.875: the brief's 3.757 was an arithmetic slip; 1.875^2 * 1.0801 = 3.797)
  EXPECT_NEAR(sc::kane_omega1(), kPublishedOmega1, 0.005);
  std::printf("omega_1 = %.5f rad/s\n", sc::kane_omega1());
}

TEST(StiffSpinUp, EffectiveStiffnessSoftensByOmegaSquared) {
  const double Os = 6;
  const mb::System sys = mb::build_system(sc::kane_spin_up(Os, kModes, mb::TermChoice::On));
  mb::State x = mb::initial_state(sys, 20.0);  // after T: omega = Os
  mb::apply_prescribed(sys, x.t, x.q, x.u);
  mb::Workspace ws(sys);
  const double s = mb::softening_measure(sys, ws, 0, x.t, x.q, x.u);
  const auto& K = sys.bodies[0].K;
  const double expected = (K(0, 0) - Os * Os) / K(kModes - 1, kModes - 1);
  EXPECT_NEAR(s, expected, kSofteningTolerance * std::abs(expected));
  // zeroth order only: no softening (T does not depend on eta), K_eff = K
  const mb::System sys0 = mb::build_system(sc::kane_spin_up(Os, kModes, mb::TermChoice::Off));
  mb::Workspace ws0(sys0);
  const double s0 = mb::softening_measure(sys0, ws0, 0, x.t, x.q, x.u);
  EXPECT_NEAR(s0, K(0, 0) / K(kModes - 1, kModes - 1), kSofteningTolerance);
}

TEST(StiffSpinUp, DivergenceAboveTheFirstFrequencyIsDetectedAndSaid) {
  const double Os = 6;
  mb::Scene scene;
  const mb::RunReport r = run(Os, mb::TermChoice::On, scene);
  const mb::ValidityWarning* w = r.validity.first(mb::ValidityKind::Softening, "beam");
  ASSERT_NE(w, nullptr) << mb::summary_text(scene, r);
  const double t_star = crossing_time(Os, sc::kane_omega1());
  const double check_interval = scene.t_end / 100 + scene.output.interval;  // the monitor's spacing
  std::printf("softening warning at t = %.3f (omega(t*) = omega_1 at t* = %.3f)\n", w->t, t_star);
  EXPECT_GE(w->t, t_star);
  EXPECT_LE(w->t, t_star + check_interval);
  // The deflection leaves the linear model too: already before t*, since the
  // quasi-static response to the hub's acceleration, ~ h_i omega_dot / (omega_i^2 - omega^2),
  // grows without bound as omega -> omega_1; after t* it grows exponentially.
  const mb::ValidityWarning* d = r.validity.first(mb::ValidityKind::Deflection, "beam");
  ASSERT_NE(d, nullptr);
  EXPECT_LT(d->t, t_star + check_interval);
  EXPECT_GT(r.validity.max_deflection_ratio, 1e3);  // diverged
  std::printf("deflection warning at t = %.3f; complete %d, max deflection ratio %.3g\n", d->t, r.result.complete,
              r.validity.max_deflection_ratio);
  const std::string text = mb::summary_text(scene, r);
  EXPECT_THAT(text, HasSubstr("RESULTS NOT VALID"));
  EXPECT_THAT(text, HasSubstr("WARNING (softening)"));
  EXPECT_THAT(text, HasSubstr("diverges"));
  EXPECT_FALSE(mb::summary_json(scene, r)["valid"].get<bool>());
}

TEST(StiffSpinUp, BelowTheFirstFrequencyAndWithoutSofteningTheRunIsValid) {
  mb::Scene scene;
  const mb::RunReport slow = run(2, mb::TermChoice::On, scene);
  ASSERT_TRUE(slow.result.complete) << slow.result.message;
  EXPECT_TRUE(slow.validity.valid()) << mb::summary_text(scene, slow);
  // zeroth order (the default: second order auto = off) neither softens nor stiffens: stable at any rate
  const mb::RunReport fast0 = run(6, mb::TermChoice::Auto, scene);
  ASSERT_TRUE(fast0.result.complete) << fast0.result.message;
  EXPECT_TRUE(fast0.validity.valid()) << mb::summary_text(scene, fast0);
  std::printf("Os = 2 (second order on): max deflection ratio %.3g; Os = 6 (zeroth order): %.3g\n",
              slow.validity.max_deflection_ratio, fast0.validity.max_deflection_ratio);
}
