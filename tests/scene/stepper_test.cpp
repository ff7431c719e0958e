// The step-wise driver (scene/stepper.hpp) and the run overrides
// (scene/scene_overrides.hpp) on a rigid compound pendulum with a pivot
// torque: stepping with a fixed-step method takes the full run's steps
// (kRounding), a held input acts as the same constant profile would (exactly),
// and bad inputs and overrides are refused with messages naming them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>

#include "core/errors.hpp"
#include "scene/run.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/stepper.hpp"

namespace mb = fmbd::multibody;
using ::testing::HasSubstr;

namespace {

constexpr double kRounding = 1e-12;  // relative to the largest angle/rate

std::string pendulum(double torque) {
  return fmbd::msg(R"(units: SI
gravity: [0, -9.81, 0]
bodies:
  - {name: bar, type: rigid, mass: 1.0, centre: [0.5, 0, 0], inertia: [1.0e-6, 0.0833, 0.0833]}
joints:
  - {name: pivot, type: revolute, parent: world, child: bar, axis: [0, 0, 1], q0: [20]}
loads:
  - {name: tau, joint: pivot, profile: {type: constant, amplitude: )", torque, R"(}}
integrator: {method: fixed-erk, step: 1.0e-3, order: 4}
t_end: 1
output: {interval: 0.01, signals: [joints]}
)");
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const fmbd::InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace

TEST(Stepper, FixedStepSteppingReproducesTheFullRun) {
  const mb::Scene sc = mb::parse_scene(pendulum(0.3), "pendulum", ".");
  const mb::System sys = mb::build_scene_system(sc);
  const mb::RunReport full = mb::run_scene(sys, sc);
  int k = 0;
  const auto& q = full.history.values_of("pivot.q", k);
  mb::Stepper st(sc);
  double worst = 0;
  for (int i = 1; i < full.history.samples(); ++i) {
    st.step(0.01);
    EXPECT_NEAR(st.state().t, full.history.time[i], 1e-12);
    worst = std::max(worst, std::abs(st.state().q(0) - q[i]));
  }
  EXPECT_LT(worst, kRounding * 1.0);
  EXPECT_EQ(st.total_stats().steps, full.result.stats.steps);
}

TEST(Stepper, HeldInputActsAsTheConstantProfile) {
  mb::Stepper with_profile(mb::parse_scene(pendulum(0.3), "pendulum", "."));
  mb::Stepper with_input(mb::parse_scene(pendulum(0.0), "pendulum", "."));
  with_input.set_input("tau", 0.3);
  for (int i = 0; i < 50; ++i) {
    with_profile.step(0.01);
    with_input.step(0.01);
  }
  EXPECT_EQ(with_input.state().q, with_profile.state().q);
  EXPECT_EQ(with_input.state().u, with_profile.state().u);
  EXPECT_THAT(message_of([&] { with_input.set_input("thrust", 1); }), HasSubstr("no load 'thrust' in pendulum (loads: tau)"));
  EXPECT_THAT(message_of([&] { with_input.step(-1); }), HasSubstr("expected dt > 0"));
  EXPECT_THAT(message_of([&] { with_input.set_state(0, Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(1)); }),
              HasSubstr("q: expected 1 coordinates, found 2"));
}

TEST(SceneOverrides, AppliedAndChecked) {
  mb::Scene sc = mb::parse_scene(pendulum(0), "pendulum", ".");
  mb::SceneOverrides o;
  o.t_end = 2.5;
  o.method = mb::Method::CvodeBdf;
  o.rtol = 1e-6;
  o.max_steps = 1000;
  o.first_order = mb::TermChoice::Off;
  mb::apply_overrides(sc, o);
  EXPECT_EQ(sc.t_end, 2.5);
  EXPECT_EQ(sc.integrator.method, mb::Method::CvodeBdf);
  EXPECT_EQ(sc.integrator.rtol, 1e-6);
  EXPECT_EQ(sc.integrator.max_steps, 1000);
  EXPECT_EQ(sc.spec.first_order, mb::TermChoice::Off);

  mb::SceneOverrides bad;
  bad.rtol = 2.0;
  EXPECT_THAT(message_of([&] { mb::apply_overrides(sc, bad); }),
              ::testing::StartsWith("rtol: expected a relative tolerance in (0, 0.5]"));
  mb::SceneOverrides cut;
  cut.bodies["arm"].cut = fmbd::modes::CutRequest::modes(2);
  EXPECT_THAT(message_of([&] { mb::apply_overrides(sc, cut); }),
              HasSubstr("body 'arm': the scene pendulum has no such body (bodies: bar)"));
  mb::SceneOverrides rigid;
  rigid.bodies["bar"].cut = fmbd::modes::CutRequest::cutoff(10);
  EXPECT_THAT(message_of([&] { mb::apply_overrides(sc, rigid); }), HasSubstr("body 'bar': is rigid"));
}
