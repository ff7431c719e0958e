// A free flexible body and a flexible chain without loads: the model is
// exactly Lagrangian for every choice of kept terms, so energy, linear and
// angular momentum are conserved (issue 5: 1e-8 relative over 100 periods of
// the lowest mode at tight tolerance). Modal data: closed-form free-free beam
// modes in two planes (the first bending pair: non-planar, Y_12 != 0), every integral computed in beam_modes.hpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "beam_modes.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/energy.hpp"
#include "multibody/integrate.hpp"
#include "multibody/kinematics.hpp"
#include "multibody/system.hpp"

namespace mb = fmbd::multibody;
using namespace beamtest;
using mb::Vec3;

namespace {

constexpr double kConservationTolerance = 1e-8;  // relative, issue 5
constexpr double kPeriods = 100;
constexpr double kEI = 0.2, kRho = 1.0, kL = 1.0;

std::shared_ptr<fmbd::modes::ModalData> free_beam() {
  std::vector<BeamMode> m;
  for (int i = 1; i <= 1; ++i)
    for (int dir : {1, 2}) m.push_back({Shape{Bc::FreeFree, beam_root(Bc::FreeFree, i), kL}, dir});
  return beam_data(m, kRho, kL, kEI, 0.02);
}

double lowest_period() {
  const double w1 = std::pow(beam_root(Bc::FreeFree, 1), 2) * std::sqrt(kEI / (kRho * std::pow(kL, 4)));
  return 2 * M_PI / w1;
}

mb::BodySpec beam_body(const std::string& name, mb::TermChoice first, mb::TermChoice second, double e0) {
  mb::BodySpec b;
  b.name = name;
  b.data = free_beam();
  b.first_order = first;
  b.second_order = second;
  b.eta0 = (Eigen::VectorXd(2) << e0, -0.5 * e0).finished();
  b.eta_dot0 = (Eigen::VectorXd(2) << 0.1 * e0, 0.2 * e0).finished();
  return b;
}

mb::System free_body(mb::TermChoice first, mb::TermChoice second) {
  mb::SystemSpec spec;
  spec.bodies.push_back(beam_body("beam", first, second, 0.02));
  mb::JointSpec j;
  j.name = "free";
  j.type = mb::JointType::Free;
  j.child_body = "beam";
  j.q0 = (Eigen::VectorXd(7) << 0.1, -0.2, 0.3, 0.9, 0.1, -0.3, 0.2).finished();
  j.u0 = (Eigen::VectorXd(6) << 0.2, 0.1, -0.1, 0.6, -0.4, 0.9).finished();
  spec.joints.push_back(j);
  return mb::build_system(spec);
}

mb::System chain(mb::TermChoice first, mb::TermChoice second) {
  mb::SystemSpec spec;
  spec.bodies.push_back(beam_body("upper", first, second, 0.02));
  spec.bodies.push_back(beam_body("lower", first, second, -0.015));
  mb::JointSpec j;
  j.name = "free";
  j.type = mb::JointType::Free;
  j.child_body = "upper";
  j.u0 = (Eigen::VectorXd(6) << 0.2, 0.1, -0.1, 0.3, -0.2, 0.5).finished();
  spec.joints.push_back(j);
  mb::JointSpec s;
  s.name = "ball";
  s.type = mb::JointType::Spherical;
  s.parent_body = "upper";
  s.parent_interface = "tip";
  s.child_body = "lower";
  s.q0 = (Eigen::VectorXd(4) << 0.8, 0.3, 0.4, -0.2).finished();
  s.u0 = Vec3(-0.4, 0.7, 0.2);
  spec.joints.push_back(s);
  return mb::build_system(spec);
}

struct Drift { double E = 0, L = 0, H = 0; long steps = 0; };

Drift run(const mb::System& sys) {
  const mb::State x0 = mb::initial_state(sys);
  mb::Workspace ws(sys);
  const double E0 = mb::energy(sys, ws, 0, x0.q, x0.u).total();
  const mb::Momentum P0 = mb::momentum(sys, ws, 0, x0.q, x0.u);
  mb::IntegratorOptions opt;
  opt.method = mb::Method::ArkodeErk;
  opt.order = 8;
  opt.rtol = 1e-11;
  opt.atol = 1e-13;
  const double T = kPeriods * lowest_period();
  std::vector<double> samples;
  for (int k = 1; k <= 50; ++k) samples.push_back(T * k / 50);
  Drift d;
  const auto res = mb::integrate(sys, x0, T, opt, samples, [&](const mb::State& x) {
    const double E = mb::energy(sys, ws, x.t, x.q, x.u).total();
    const mb::Momentum P = mb::momentum(sys, ws, x.t, x.q, x.u);
    d.E = std::max(d.E, std::abs(E - E0) / std::abs(E0));
    d.L = std::max(d.L, (P.linear_W - P0.linear_W).norm() / P0.linear_W.norm());
    d.H = std::max(d.H, (P.angular_W - P0.angular_W).norm() / P0.angular_W.norm());
  });
  EXPECT_TRUE(res.complete) << res.message;
  d.steps = res.stats.steps;
  return d;
}

const char* name(mb::TermChoice c) { return c == mb::TermChoice::On ? "on" : "off"; }

}  // namespace

// The bias accelerations come from differentiating the kinematics: check J
// against a finite difference of the body velocities and Jdot u against a
// finite difference of J along the motion (chain: deformed-node kinematics).
TEST(FlexibleConservation, KinematicsDerivativesAreConsistent) {
  const mb::System sys = chain(mb::TermChoice::On, mb::TermChoice::On);
  const mb::State x = mb::initial_state(sys);
  mb::Workspace ws(sys), wp(sys), wm(sys);
  mb::update_kinematics(sys, ws, 0, x.q, x.u, true);
  const double h = 1e-6;
  Eigen::VectorXd qd;
  mb::q_dot_from_u(sys, x.q, x.u, qd);
  mb::update_kinematics(sys, wp, 0, x.q + h * qd, x.u, false);
  mb::update_kinematics(sys, wm, 0, x.q - h * qd, x.u, false);
  for (int b = 0; b < 2; ++b) {
    // velocity of the origin in W from positions
    const Vec3 v_fd = (wp.frames[b].p_WB - wm.frames[b].p_WB) / (2 * h);
    EXPECT_LT((v_fd - ws.frames[b].R_WB * ws.frames[b].v_WBo_B).norm(), 1e-8);
    const Eigen::Matrix3d Rd = (wp.frames[b].R_WB - wm.frames[b].R_WB) / (2 * h);
    const Eigen::Matrix3d W = ws.frames[b].R_WB.transpose() * Rd;  // [w_B]x
    EXPECT_LT((Vec3(W(2, 1), W(0, 2), W(1, 0)) - ws.frames[b].w_WB_B).norm(), 1e-8);
    const Eigen::VectorXd bias_fd = (wp.J[b] - wm.J[b]) * x.u / (2 * h);
    EXPECT_LT((bias_fd - ws.Jdot_u[b]).norm(), 1e-7 * (1 + bias_fd.norm())) << "body " << b;
  }
}

TEST(FlexibleConservation, FreeBodyEveryChoiceOfTerms) {
  for (auto first : {mb::TermChoice::Off, mb::TermChoice::On})
    for (auto second : {mb::TermChoice::Off, mb::TermChoice::On}) {
      const mb::System sys = free_body(first, second);
      const Drift d = run(sys);
      std::printf("free body, first %s, second %s: |dE|/E = %.2e, |dL|/L = %.2e, |dH|/H = %.2e (%ld steps)\n",
                  name(first), name(second), d.E, d.L, d.H, d.steps);
      EXPECT_LT(d.E, kConservationTolerance);
      EXPECT_LT(d.L, kConservationTolerance);
      EXPECT_LT(d.H, kConservationTolerance);
    }
}

TEST(FlexibleConservation, ChainEveryChoiceOfTerms) {
  for (auto first : {mb::TermChoice::Off, mb::TermChoice::On})
    for (auto second : {mb::TermChoice::Off, mb::TermChoice::On}) {
      const mb::System sys = chain(first, second);
      const Drift d = run(sys);
      std::printf("chain, first %s, second %s: |dE|/E = %.2e, |dL|/L = %.2e, |dH|/H = %.2e (%ld steps)\n",
                  name(first), name(second), d.E, d.L, d.H, d.steps);
      EXPECT_LT(d.E, kConservationTolerance);
      EXPECT_LT(d.L, kConservationTolerance);
      EXPECT_LT(d.H, kConservationTolerance);
    }
}
