// Augmentation from a scene (issue 6 item 1): the inertia outboard of a node,
// against closed forms: the composite rigid inertia across locked joints is
// the sum of the bodies' 6x6 masses moved to the node (fem::point_mass_matrix,
// an independent construction); across a revolute joint the articulated-body
// inertia transmits nothing about the joint axis, and for a bob on a pin the
// push perpendicular to the arm meets the reduced mass m I_c / (I_c + m d^2).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "fem/model.hpp"
#include "scene/outboard_inertia.hpp"

namespace fs = std::filesystem;
using fmbd::multibody::outboard_inertia;
using Mat6 = Eigen::Matrix<double, 6, 6>;

namespace {

constexpr double kTol = 1e-12;

std::string write_scene(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "fmbd_outboard_inertia_test";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

// base on a free joint; its interface p at (1, 0, 0); `joint` from p to a bob
// of mass 2, centre (0.5, 0, 0) from its node, inertia diag(0.01, 0.02, 0.03);
// the bob carries a second body, a 3 slug point-like mass locked at its tip (0.8, 0.2, 0).
std::string scene(const std::string& joint) {
  return R"(units: SI
bodies:
  - {name: base, type: rigid, mass: 5, centre: [0.5, 0, 0], inertia: [1, 1, 1], interfaces: {p: [1, 0, 0]}}
  - {name: bob, type: rigid, mass: 2, centre: [0.5, 0, 0], inertia: [0.01, 0.02, 0.03], interfaces: {tip: [0.8, 0.2, 0]}}
  - {name: tipmass, type: rigid, mass: 3, centre: [0, 0, 0.1], inertia: [0.004, 0.005, 0.006]}
joints:
  - {name: free, type: free, parent: world, child: base}
  - )" + joint + R"(
  - {name: tiplock, type: locked, parent: bob, interface: tip, child: tipmass}
)";
}

Mat6 bob_and_tip_about_p() {
  return fmbd::fem::point_mass_matrix(2, Eigen::Vector3d(0.01, 0.02, 0.03).asDiagonal(), {0.5, 0, 0}) +
         fmbd::fem::point_mass_matrix(3, Eigen::Vector3d(0.004, 0.005, 0.006).asDiagonal(), {0.8, 0.2, 0.1});
}

}  // namespace

TEST(OutboardInertia, LockedJointsGiveTheCompositeRigidInertia) {
  const auto path = write_scene("locked.yaml", scene("{name: j, type: locked, parent: base, interface: p, child: bob}"));
  const auto oi = outboard_inertia(path, "base", "p");
  const Mat6 expected = bob_and_tip_about_p();
  EXPECT_LT((oi.M - expected).norm(), kTol * expected.norm()) << oi.M << "\n\n" << expected;
  EXPECT_EQ(oi.free_dofs, 0);
  EXPECT_EQ(oi.bodies, (std::vector<std::string>{"bob", "tipmass"}));
  EXPECT_NE(oi.description.find("composite rigid inertia"), std::string::npos);
}

TEST(OutboardInertia, RotatedJointFrameRotatesTheInertiaIntoTheParentAxes) {
  // The joint frame F turned 90 degrees about z in p's frame: the subtree's
  // axes are turned, so its 6x6 about p in the parent's axes is T^T M T.
  const auto path = write_scene(
      "rotated.yaml", scene("{name: j, type: locked, parent: base, interface: p, child: bob, frame: {sequence: '123', angles: [0, 0, 90]}}"));
  const auto oi = outboard_inertia(path, "base", "p");
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Mat6 T = Mat6::Zero();
  T.topLeftCorner<3, 3>() = R.transpose();
  T.bottomRightCorner<3, 3>() = R.transpose();
  const Mat6 expected = T.transpose() * bob_and_tip_about_p() * T;
  EXPECT_LT((oi.M - expected).norm(), 1e-10 * expected.norm()) << oi.M << "\n\n" << expected;
}

TEST(OutboardInertia, PrescribedJointIsLockedWhereItStands) {
  // A prescribed revolute joint about z at q0 = 60 deg, plus a ramp that is 0
  // at t = 0 and adds 30 deg over 1 s: it transmits everything and stands at
  // q0 + p(0) = 60 deg, so the subtree is the locked one turned by 60 deg
  // about z (the closed form of the rotated-frame case above).
  const auto path = write_scene(
      "prescribed.yaml",
      scene("{name: j, type: revolute, parent: base, interface: p, child: bob, axis: [0, 0, 1], q0: [60], "
            "prescribed: {coordinate: {type: ramp, amplitude: 30, start: 0, duration: 1}}}"));
  const auto oi = outboard_inertia(path, "base", "p");
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Mat6 T = Mat6::Zero();
  T.topLeftCorner<3, 3>() = R.transpose();
  T.bottomRightCorner<3, 3>() = R.transpose();
  const Mat6 expected = T.transpose() * bob_and_tip_about_p() * T;
  EXPECT_LT((oi.M - expected).norm(), 1e-10 * expected.norm()) << oi.M << "\n\n" << expected;
  EXPECT_EQ(oi.free_dofs, 0);
}

TEST(OutboardInertia, RevoluteJointTransmitsNothingAboutItsAxis) {
  const auto path = write_scene("pin.yaml", scene("{name: j, type: revolute, axis: [0, 0, 1], parent: base, interface: p, child: bob}"));
  const auto oi = outboard_inertia(path, "base", "p");
  EXPECT_EQ(oi.free_dofs, 1);
  // Featherstone's articulated inertia across a revolute joint, s = (0, 0, 0, 0, 0, 1).
  const Mat6 M = bob_and_tip_about_p();
  Eigen::Matrix<double, 6, 1> s = Eigen::Matrix<double, 6, 1>::Zero();
  s(5) = 1;
  const Mat6 expected = M - (M * s) * (s.transpose() * M) / (s.transpose() * M * s)(0);
  EXPECT_LT((oi.M - expected).norm(), kTol * expected.norm());
  EXPECT_LT((oi.M * s).norm(), 1e-12 * M.norm()) << "a torque-free pin transmits no moment about its axis";
  EXPECT_NE(oi.description.find("articulated-body inertia"), std::string::npos);
}

TEST(OutboardInertia, BobOnAPinHasTheReducedMassAcrossTheArm) {
  // A single bob (mass m, centre d along x, I_c about z) on a pin about z at p:
  // pushing p along x (along the arm) meets m; along y (across) m I_c / (I_c + m d^2).
  const std::string text = R"(units: SI
bodies:
  - {name: base, type: rigid, mass: 5, inertia: [1, 1, 1], interfaces: {p: [1, 0, 0]}}
  - {name: bob, type: rigid, mass: 2, centre: [0.5, 0, 0], inertia: [0.01, 0.02, 0.03]}
joints:
  - {name: free, type: free, parent: world, child: base}
  - {name: j, type: revolute, axis: [0, 0, 1], parent: base, interface: p, child: bob}
)";
  const auto oi = outboard_inertia(write_scene("bob.yaml", text), "base", "p");
  const double m = 2, d = 0.5, Ic = 0.03;
  EXPECT_NEAR(oi.M(0, 0), m, 1e-12);
  EXPECT_NEAR(oi.M(1, 1), m * Ic / (Ic + m * d * d), 1e-12);
  EXPECT_NEAR(oi.M(2, 2), m, 1e-12);
}

TEST(OutboardInertia, BadInputNamesTheSceneAndTheNode) {
  const auto path = write_scene("bad.yaml", scene("{name: j, type: locked, parent: base, interface: p, child: bob}"));
  try {
    outboard_inertia(path, "nobody", "p");
    FAIL() << "unknown body accepted";
  } catch (const fmbd::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no body named 'nobody'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
  }
  try {
    outboard_inertia(path, "tipmass", "q");
    FAIL() << "a node with nothing outboard accepted";
  } catch (const fmbd::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nothing is outboard"), std::string::npos) << e.what();
  }
  EXPECT_THROW(outboard_inertia(path + ".absent", "base", "p"), fmbd::InputError);
}
