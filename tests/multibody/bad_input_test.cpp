// Bad input and numerical failure: clear errors naming the field or the time.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "beam_modes.hpp"
#include "core/errors.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/integrate.hpp"
#include "multibody/system.hpp"

namespace mb = fmbd::multibody;
using mb::Vec3;
using testing::HasSubstr;

namespace {

mb::SystemSpec two_rods() {
  mb::SystemSpec spec;
  for (const char* n : {"a", "b"}) {
    mb::BodySpec b;
    b.name = n;
    b.data = mb::rigid_body_data(n, 1.0, Vec3(0.5, 0, 0), Vec3(0.1, 0.3, 0.3).asDiagonal(), {{"tip", Vec3(1, 0, 0)}});
    spec.bodies.push_back(b);
  }
  mb::JointSpec j1;
  j1.name = "j1";
  j1.rotation_axes = {Vec3::UnitZ()};
  j1.child_body = "a";
  mb::JointSpec j2 = j1;
  j2.name = "j2";
  j2.parent_body = "a";
  j2.parent_interface = "tip";
  j2.child_body = "b";
  spec.joints = {j1, j2};
  return spec;
}

std::string build_error(const mb::SystemSpec& spec) {
  try {
    mb::build_system(spec);
  } catch (const fmbd::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(BadInput, UnknownBodyAndInterface) {
  auto s = two_rods();
  s.joints[1].parent_body = "nosuch";
  EXPECT_THAT(build_error(s), HasSubstr("parent body 'nosuch' is not a body"));
  s = two_rods();
  s.joints[1].parent_interface = "elbow";
  EXPECT_THAT(build_error(s), HasSubstr("has no interface 'elbow' (it has: q, tip)"));
  s = two_rods();
  s.joints[1].child_body = "c";
  EXPECT_THAT(build_error(s), HasSubstr("child body 'c' is not a body"));
}

TEST(BadInput, LoopInTree) {
  auto s = two_rods();
  s.joints[0].parent_body = "b";
  s.joints[0].parent_interface = "tip";
  EXPECT_THAT(build_error(s), HasSubstr("loop in the tree: bodies a, b"));
}

TEST(BadInput, MoreModesThanTheFileHas) {
  auto s = two_rods();
  s.bodies[0].data = beamtest::beam_data(beamtest::planar_modes(beamtest::Bc::PinnedFree, 3), 1, 1, 1);
  s.bodies[0].modes_kept = 5;
  s.joints[1].parent_interface = "tip";
  EXPECT_THAT(build_error(s), HasSubstr("modes_kept = 5 but the data hold only 3 modes"));
}

TEST(BadInput, UnitsDiffer) {
  auto s = two_rods();
  s.units = "SI";
  auto d = std::make_shared<fmbd::modes::ModalData>(*s.bodies[0].data);
  d->units = "slug-ft-s";
  s.bodies[0].data = d;
  EXPECT_THAT(build_error(s), HasSubstr("units 'slug-ft-s' differ from the scene's 'SI'"));
}

TEST(BadInput, NaNAndWrongSizes) {
  auto s = two_rods();
  s.joints[0].q0 = Eigen::VectorXd::Constant(1, NAN);
  EXPECT_THAT(build_error(s), HasSubstr("joint 'j1': q0: expected finite numbers"));
  s = two_rods();
  s.joints[0].u0 = Eigen::VectorXd::Zero(2);
  EXPECT_THAT(build_error(s), HasSubstr("u0: expected 1 values, found 2"));
  s = two_rods();
  s.gravity_W = Vec3(0, NAN, 0);
  EXPECT_THAT(build_error(s), HasSubstr("gravity"));
}

TEST(BadInput, NaNDuringTheRunNamesTheTime) {
  auto s = two_rods();
  mb::JointLoadSpec l;
  l.name = "bad";
  l.joint = "j1";
  l.direction = Eigen::VectorXd::Ones(1);
  l.profile = [](double t) { return t > 0.3 ? NAN : 0.0; };
  s.joint_loads.push_back(l);
  const mb::System sys = mb::build_system(s);
  mb::IntegratorOptions opt;
  opt.method = mb::Method::FixedErk;
  opt.step = 0.01;
  const auto r = mb::integrate(sys, mb::initial_state(sys), 1.0, opt);
  EXPECT_FALSE(r.complete);
  EXPECT_THAT(r.message, HasSubstr("t = 0.3"));
  EXPECT_THAT(r.message, HasSubstr("NaN"));
}

// One synthetic mode whose first-order term drives I_zz(eta) = 1 - 2 eta to
// zero: with eta = t (no stiffness, no rotation) the mass matrix turns
// singular at t = 0.5 and the run stops there, saying so.
TEST(BadInput, MassMatrixTurnsSingularDuringTheRun) {
  auto d = std::make_shared<fmbd::modes::ModalData>(*mb::rigid_body_data("soft", 1.0, Vec3::Zero(),
                                                                           Vec3(1, 1, 1).asDiagonal()));
  d->frequency_hz = Eigen::VectorXd::Zero(1);
  d->modal_mass = Eigen::MatrixXd::Identity(1, 1);
  d->modal_stiffness = Eigen::MatrixXd::Zero(1, 1);
  d->modal_damping = Eigen::MatrixXd::Zero(1, 1);
  d->alpha = Eigen::MatrixXd::Zero(1, 3);
  d->h = Eigen::MatrixXd::Zero(1, 3);
  Eigen::Matrix3d M1 = Eigen::Matrix3d::Zero();
  M1(2, 2) = -1;
  d->M = {M1};
  d->Y = {{Vec3::Zero()}};
  d->P = {{Eigen::Matrix3d::Zero()}};
  d->interfaces[0].phi = Eigen::MatrixXd::Zero(1, 3);
  d->interfaces[0].phi_rot = Eigen::MatrixXd::Zero(1, 3);
  mb::SystemSpec s;
  mb::BodySpec b;
  b.name = "soft";
  b.data = d;
  b.first_order = mb::TermChoice::On;
  b.eta_dot0 = Eigen::VectorXd::Ones(1);
  s.bodies.push_back(b);
  mb::JointSpec j;
  j.name = "pin";
  j.rotation_axes = {Vec3::UnitZ()};
  j.child_body = "soft";
  s.joints.push_back(j);
  const mb::System sys = mb::build_system(s);
  mb::IntegratorOptions opt;
  opt.method = mb::Method::FixedErk;
  opt.step = 0.01;
  const auto r = mb::integrate(sys, mb::initial_state(sys), 1.0, opt);
  EXPECT_FALSE(r.complete);
  EXPECT_THAT(r.message, HasSubstr("t = 0.5"));
  EXPECT_THAT(r.message, HasSubstr("mass matrix"));
  EXPECT_THAT(r.message, HasSubstr("body 'soft'"));
  EXPECT_NEAR(r.final_state.t, 0.5, 0.011);
}
