// The linear-validity monitor of every run (multibody/validity_monitor.hpp,
// run.hpp): a clamped beam under a slowly ramped tip force. Reference: the
// quasi-static Euler-Bernoulli tip deflection F L^3 / (3 EI) (closed form), so
// the deflection crosses kDeflectionLimit * L at t_c = 0.1 L 3 EI t_ramp / (L^3 Fmax),
// and the tip slope F L^2 / (2 EI) crosses kRotationLimit at t_r = 0.1 2 EI t_ramp / (L^2 Fmax).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scene/run.hpp"
#include "stiff_cases.hpp"

namespace mb = fmbd::multibody;
using ::testing::HasSubstr;

namespace {

// Quasi-static: the ramp lags by 2 zeta / omega_1 * rate and the start
// transient decays as exp(-zeta omega_1 t) (~5e-4 of L at t_c); 4 cantilever
// modes give the static tip flexibility to 1e-4. Crossing time within 2%.
constexpr double kCrossingTolerance = 0.02;
constexpr double kRatioTolerance = 0.02;
constexpr double kTRamp = 20, kTEnd = 12;

mb::RunReport run(double Fmax, mb::Scene& sc) {
  mb::IntegratorOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  sc = stiffcases::scene_of(stiffcases::clamped_beam(Fmax, kTRamp), kTEnd, opt, 0.02, "clamped-beam");
  const mb::System sys = mb::build_system(sc.spec);
  return mb::run_scene(sys, sc);
}

}  // namespace

TEST(StiffValidityMonitor, WarnsWhenTheDeflectionExceedsTheLimit) {
  const double Fmax = 0.6;  // EI = L = 1
  mb::Scene sc;
  const mb::RunReport r = run(Fmax, sc);
  ASSERT_TRUE(r.result.complete) << r.result.message;
  const double t_c = mb::kDeflectionLimit * 3 * kTRamp / Fmax;
  const mb::ValidityWarning* w = r.validity.first(mb::ValidityKind::Deflection, "beam");
  ASSERT_NE(w, nullptr);
  std::printf("deflection warning at t = %.4f (quasi-static crossing %.4f), interface %s\n", w->t, t_c, w->interface.c_str());
  EXPECT_NEAR(w->t, t_c, kCrossingTolerance * t_c);
  EXPECT_EQ(w->interface, "tip");
  EXPECT_GT(w->value, mb::kDeflectionLimit);
  EXPECT_FALSE(r.validity.valid());
  const double t_r = mb::kRotationLimit * 2 * kTRamp / Fmax;
  const mb::ValidityWarning* wr = r.validity.first(mb::ValidityKind::Rotation, "beam");
  ASSERT_NE(wr, nullptr);
  std::printf("rotation warning at t = %.4f (quasi-static crossing %.4f)\n", wr->t, t_r);
  EXPECT_NEAR(wr->t, t_r, kCrossingTolerance * t_r);
  // the summaries say so first, with the time and the body
  const std::string text = mb::summary_text(sc, r);
  EXPECT_THAT(text, HasSubstr("RESULTS NOT VALID"));
  EXPECT_THAT(text, HasSubstr("WARNING (deflection)"));
  EXPECT_THAT(text, HasSubstr("body 'beam'"));
  const nlohmann::json j = mb::summary_json(sc, r);
  EXPECT_FALSE(j["valid"].get<bool>());
  ASSERT_EQ(j["warnings"].size(), 2u);  // rotation first (t_r < t_c), then deflection
  EXPECT_EQ(j["warnings"][0]["kind"], "rotation");
  EXPECT_EQ(j["warnings"][1]["kind"], "deflection");
  EXPECT_EQ(j["warnings"][1]["body"], "beam");
  EXPECT_NEAR(j["warnings"][1]["t"].get<double>(), w->t, 1e-12);
}

TEST(StiffValidityMonitor, QuietBelowTheLimitAndTracksTheLargestDeflection) {
  const double Fmax = 0.3;
  mb::Scene sc;
  const mb::RunReport r = run(Fmax, sc);
  ASSERT_TRUE(r.result.complete) << r.result.message;
  EXPECT_TRUE(r.validity.valid()) << mb::summary_text(sc, r);  // tip slope 0.09 rad < kRotationLimit
  const double expected = Fmax * kTEnd / kTRamp / 3;  // F(t_end) L^3 / (3 EI) / L
  EXPECT_NEAR(r.validity.max_deflection_ratio, expected, kRatioTolerance * expected);
  EXPECT_EQ(r.validity.max_deflection_body, "beam");
  EXPECT_GT(r.validity.checks, 0);
  EXPECT_THAT(mb::summary_text(sc, r), ::testing::Not(HasSubstr("WARNING")));
}
