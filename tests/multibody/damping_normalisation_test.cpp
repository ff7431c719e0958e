// Damping ratios given in a scene for an augmented mode set (issue 11 item 4):
// the modes are mass-normalised over the augmented model, so the body alone has
// mu_ii < 1 and the outboard bodies carry the rest of the modal mass. A ratio
// zeta must come out as the damping ratio of the assembled system's mode.
// Reference: a one-mode body clamped to W whose mode carries modal mass
// mu = 0.6 itself and 0.4 through a 1 kg tip body (phi_tip^2 m_tip = 0.4), so
// the assembled mode has unit modal mass and stiffness omega^2: its damped
// eigenvalues are -zeta omega +- i omega sqrt(1 - zeta^2) (closed form).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "multibody/linearize.hpp"
#include "multibody/system.hpp"
#include "stiff_cases.hpp"

namespace mb = fmbd::multibody;
using mb::Vec3;

namespace {

constexpr double kRatioTolerance = 1e-6;  // relative; finite-difference C and K
constexpr double kOmega = 10.0, kZeta = 0.02, kMuBody = 0.6, kTipMass = 1.0;

std::shared_ptr<fmbd::modes::ModalData> augmented_body() {
  auto d = std::make_shared<fmbd::modes::ModalData>();
  d->units = "SI";
  d->body = "link";
  d->mode_set = "fixed-augmented";
  d->mass = 1.0;
  d->r_qc = Vec3(0.5, 0, 0);
  d->I_q = Eigen::Vector3d(0.01, 0.34, 0.34).asDiagonal();
  d->frequency_hz = Eigen::VectorXd::Constant(1, kOmega / (2 * M_PI));
  d->modal_mass = Eigen::MatrixXd::Constant(1, 1, kMuBody);
  d->modal_stiffness = Eigen::MatrixXd::Constant(1, 1, kOmega * kOmega);
  d->modal_damping = Eigen::MatrixXd::Zero(1, 1);
  d->alpha = Eigen::MatrixXd::Zero(1, 3);
  d->h = Eigen::MatrixXd::Zero(1, 3);
  for (int e = 0; e < 2; ++e) {
    fmbd::modes::Interface itf;
    itf.name = e == 0 ? "q" : "tip";
    itf.role = e == 0 ? "inboard" : "outboard";
    itf.position = Vec3(e == 0 ? 0.0 : 1.0, 0, 0);
    itf.phi = Eigen::MatrixXd::Zero(1, 3);
    itf.phi_rot = Eigen::MatrixXd::Zero(1, 3);
    if (e == 1) itf.phi(0, 1) = std::sqrt((1 - kMuBody) / kTipMass);
    d->interfaces.push_back(itf);
  }
  return d;
}

}  // namespace

TEST(DampingNormalisation, AugmentedSetRatioIsTheAssembledModesRatio) {
  mb::SystemSpec spec;
  mb::BodySpec link;
  link.name = "link";
  link.data = augmented_body();
  link.damping_ratio = Eigen::VectorXd::Constant(1, kZeta);
  spec.bodies.push_back(link);
  mb::BodySpec tip;
  tip.name = "tip_body";
  tip.data = mb::rigid_body_data("tip_body", kTipMass, Vec3::Zero(), 1e-9 * Eigen::Matrix3d::Identity());
  spec.bodies.push_back(tip);
  mb::JointSpec clamp;
  clamp.name = "clamp";
  clamp.type = mb::JointType::Locked;
  clamp.child_body = "link";
  spec.joints.push_back(clamp);
  spec.joints.push_back(stiffcases::locked_joint("lock", "link", "tip", "tip_body"));
  const mb::System sys = mb::build_system(spec);
  const mb::Linearization lin = mb::linearize(sys, mb::initial_state(sys));
  ASSERT_EQ(lin.M.rows(), 1);
  EXPECT_NEAR(lin.M(0, 0), 1.0, 1e-12);  // the tip body restores the unit modal mass
  // First-order system x' = [[0, 1], [-K/M, -C/M]] x: eigenvalues -zeta w +- i w sqrt(1 - zeta^2).
  Eigen::Matrix2d A;
  A << 0, 1, -lin.K(0, 0) / lin.M(0, 0), -lin.C(0, 0) / lin.M(0, 0);
  const Eigen::Vector2cd lambda = Eigen::EigenSolver<Eigen::Matrix2d>(A).eigenvalues();
  const double ratio = -lambda(0).real() / std::abs(lambda(0));
  EXPECT_NEAR(ratio / kZeta, 1.0, kRatioTolerance);
  EXPECT_NEAR(std::abs(lambda(0)) / kOmega, 1.0, kRatioTolerance);
}
