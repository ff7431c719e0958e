// `auto` modal terms (issue 5 item 3, issue 11, paper Secs. IV and VI): first
// order only for bodies rotating about non-parallel axes with non-negligible
// first-order coupling over those rotations (and fast enough where the rates
// are known); second order kept with first order (else I_q(eta) turns
// indefinite), otherwise off; the report says why.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <optional>

#include "beam_modes.hpp"
#include "multibody/system.hpp"

namespace mb = fmbd::multibody;
using namespace beamtest;
using mb::Vec3;
using testing::HasSubstr;

namespace {

mb::System beam_on(mb::JointType type, std::vector<BeamMode> modes, std::optional<mb::TermChoice> first = {},
                   std::optional<mb::TermChoice> second = {}) {
  mb::SystemSpec spec;
  mb::BodySpec b;
  b.name = "beam";
  b.data = beam_data(modes, 1.0, 1.0, 1.0, 0.01);
  b.first_order = first;
  b.second_order = second;
  spec.bodies.push_back(b);
  mb::JointSpec j;
  j.name = "j";
  j.type = type;
  if (type == mb::JointType::Axes) j.rotation_axes = {Vec3::UnitZ()};
  j.child_body = "beam";
  spec.joints.push_back(j);
  return mb::build_system(spec);
}

}  // namespace

TEST(AutoTerms, PlanarSlewLeavesFirstOrderOut) {
  const mb::System sys = beam_on(mb::JointType::Axes, planar_modes(Bc::PinnedFree, 3));
  ASSERT_EQ(sys.terms.entries.size(), 1u);
  EXPECT_FALSE(sys.bodies[0].first_order);
  EXPECT_FALSE(sys.bodies[0].second_order);
  EXPECT_THAT(sys.terms.text(), HasSubstr("one axis"));
  EXPECT_THAT(sys.terms.text(), HasSubstr("softening"));
}

TEST(AutoTerms, NonplanarRotationWithNonplanarModesKeepsFirstOrder) {
  std::vector<BeamMode> m = {{Shape{Bc::FreeFree, beam_root(Bc::FreeFree, 1), 1.0}, 1},
                             {Shape{Bc::FreeFree, beam_root(Bc::FreeFree, 1), 1.0}, 2}};
  const mb::System sys = beam_on(mb::JointType::Spherical, m);
  EXPECT_TRUE(sys.bodies[0].first_order);
  EXPECT_TRUE(sys.bodies[0].second_order);  // kept together (issue 11 item 4)
  EXPECT_THAT(sys.terms.text(), HasSubstr("non-parallel"));
  EXPECT_THAT(sys.terms.text(), HasSubstr("not known ahead"));
  EXPECT_THAT(sys.terms.text(), HasSubstr("kept with the first-order terms"));
}

TEST(AutoTerms, ExplicitChoicesOverrideAuto) {
  const mb::System sys =
      beam_on(mb::JointType::Axes, planar_modes(Bc::PinnedFree, 2), mb::TermChoice::On, mb::TermChoice::On);
  EXPECT_TRUE(sys.bodies[0].first_order);
  EXPECT_TRUE(sys.bodies[0].second_order);
  EXPECT_THAT(sys.terms.text(), HasSubstr("(asked)"));
}

// First order without second order: I_q(eta) linear in eta turns indefinite
// for slender bodies, so the scene that asks for it is warned, with the reason.
TEST(AutoTerms, FirstOrderWithoutSecondOrderIsWarned) {
  const mb::System sys =
      beam_on(mb::JointType::Axes, planar_modes(Bc::PinnedFree, 2), mb::TermChoice::On, mb::TermChoice::Off);
  ASSERT_EQ(sys.terms.warnings.size(), 1u);
  EXPECT_THAT(sys.terms.warnings[0], HasSubstr("first-order terms without second-order ones"));
  EXPECT_THAT(sys.terms.warnings[0], HasSubstr("indefinite"));
  EXPECT_THAT(sys.terms.text(), HasSubstr("WARNING"));
}

// Guideline 3: with the rates known (a prescribed slow tumble about three axes)
// the first-order terms are left out when (w_max / w_1)^2 is negligible, and
// kept when the same motion is fast.
TEST(AutoTerms, FirstOrderRuleWeighsTheRates) {
  std::vector<BeamMode> m = {{Shape{Bc::Cantilever, beam_root(Bc::Cantilever, 1), 1.0}, 1},
                             {Shape{Bc::Cantilever, beam_root(Bc::Cantilever, 1), 1.0}, 2}};
  auto tumble = [&](double rate) {
    mb::SystemSpec spec;
    spec.horizon = 1.0;
    mb::BodySpec b;
    b.name = "beam";
    b.data = beam_data(m, 1.0, 1.0, 1.0, 0.01);
    spec.bodies.push_back(b);
    mb::JointSpec j;
    j.name = "euler";
    j.rotation_axes = {Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitX()};
    j.child_body = "beam";
    j.prescribed = [rate](double t) {
      const Eigen::Vector3d w(rate, 0.5 * rate, 0.7 * rate);
      return mb::JointMotion{w * t, w, Eigen::Vector3d::Zero()};
    };
    spec.joints.push_back(j);
    return mb::build_system(spec);
  };
  // w_1 = 1.875^2 = 3.52 rad/s for this beam: 1e-3 rad/s is slow, 3 rad/s is not.
  const mb::System slow = tumble(1e-3), fast = tumble(3.0);
  EXPECT_FALSE(slow.bodies[0].first_order) << slow.terms.text();
  EXPECT_THAT(slow.terms.text(), HasSubstr("but slow"));
  EXPECT_TRUE(fast.bodies[0].first_order) << fast.terms.text();
  EXPECT_THAT(fast.terms.text(), HasSubstr("(w_max/w_1)^2"));
}
