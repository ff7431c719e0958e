// `auto` modal terms (issue 5 item 3, issue 11, paper Secs. IV and VI): first
// order only for bodies rotating about non-parallel axes with non-negligible
// first-order coupling over those rotations (and fast enough where the rates
// are known); second order kept with first order (else I_q(eta) turns
// indefinite), otherwise off; the report says why.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "beam_modes.hpp"
#include "multibody/system.hpp"

namespace mb = fmbd::multibody;
using namespace beamtest;
using mb::Vec3;
using testing::HasSubstr;

namespace {

mb::System beam_on(mb::JointType type, std::vector<BeamMode> modes) {
  mb::SystemSpec spec;
  mb::BodySpec b;
  b.name = "beam";
  b.data = beam_data(modes, 1.0, 1.0, 1.0, 0.01);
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
  mb::SystemSpec spec;
  mb::BodySpec b;
  b.name = "beam";
  b.data = beam_data(planar_modes(Bc::PinnedFree, 2), 1.0, 1.0, 1.0, 0.01);
  b.first_order = mb::TermChoice::On;
  b.second_order = mb::TermChoice::On;
  spec.bodies.push_back(b);
  mb::JointSpec j;
  j.name = "j";
  j.rotation_axes = {Vec3::UnitZ()};
  j.child_body = "beam";
  spec.joints.push_back(j);
  const mb::System sys = mb::build_system(spec);
  EXPECT_TRUE(sys.bodies[0].first_order);
  EXPECT_TRUE(sys.bodies[0].second_order);
  EXPECT_THAT(sys.terms.text(), HasSubstr("(asked)"));
}
