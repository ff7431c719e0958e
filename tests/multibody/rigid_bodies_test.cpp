// Rigid cases against closed forms and an independent Lagrangian (issue 5):
// compound pendulum period, torque-free asymmetric body (conservation and the
// intermediate-axis instability), double pendulum.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "multibody/energy.hpp"
#include "multibody/integrate.hpp"
#include "multibody/linearize.hpp"
#include "multibody/system.hpp"

namespace mb = fmbd::multibody;
using mb::Mat3;
using mb::Vec3;

namespace {

constexpr double kConservationTolerance = 1e-10;  // relative, issue 5
constexpr double kPeriodTolerance = 1e-7;         // relative (amplitude 1e-4 rad: correction 6e-10)
constexpr double kDoublePendulumTolerance = 1e-7; // absolute on the angles (rad)

Mat3 rot_z(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

mb::JointSpec revolute_z(const std::string& name, const std::string& parent, const std::string& itf,
                         const std::string& child, double q0) {
  mb::JointSpec j;
  j.name = name;
  j.type = mb::JointType::Axes;
  j.rotation_axes = {Vec3::UnitZ()};
  j.parent_body = parent;
  j.parent_interface = itf;
  j.child_body = child;
  j.q0 = Eigen::VectorXd::Constant(1, q0);
  return j;
}

mb::BodySpec rod(const std::string& name, double m, double L) {
  mb::BodySpec b;
  b.name = name;
  Mat3 I = Mat3::Zero();
  I(0, 0) = 1e-3 * m * L * L;  // a slender rod with some polar inertia
  I(1, 1) = I(2, 2) = m * L * L / 3;
  b.data = mb::rigid_body_data(name, m, Vec3(L / 2, 0, 0), I, {{"tip", Vec3(L, 0, 0)}});
  return b;
}

}  // namespace

TEST(RigidBodies, CompoundPendulumSmallAmplitudePeriod) {
  const double m = 2.0, L = 1.5, g = 9.81, theta0 = 1e-4;
  mb::SystemSpec spec;
  spec.bodies.push_back(rod("rod", m, L));
  auto j = revolute_z("pivot", "", "", "rod", theta0);
  j.R_PF = rot_z(-M_PI / 2);  // the rod hangs along -y at q = 0
  spec.joints.push_back(j);
  spec.gravity_W = Vec3(0, -g, 0);
  const mb::System sys = mb::build_system(spec);
  const double period = 2 * M_PI * std::sqrt((m * L * L / 3) / (m * g * L / 2));
  // linearised frequency
  const mb::Linearization lin = mb::linearize(sys, mb::initial_state(sys));
  ASSERT_EQ(lin.omega2.size(), 1);
  EXPECT_NEAR(2 * M_PI / std::sqrt(lin.omega2(0)), period, 1e-6 * period);
  // time domain: theta(T/2) = -theta0 and theta(T) = theta0
  mb::IntegratorOptions opt;
  opt.method = mb::Method::CvodeBdf;
  opt.rtol = 1e-12;
  opt.atol = 1e-16;
  const auto half = mb::integrate(sys, mb::initial_state(sys), period / 2, opt);
  ASSERT_TRUE(half.complete) << half.message;
  EXPECT_NEAR(half.final_state.q(0), -theta0, kPeriodTolerance * theta0 * 2 * M_PI);
  const auto full = mb::integrate(sys, mb::initial_state(sys), period, opt);
  EXPECT_NEAR(full.final_state.q(0), theta0, kPeriodTolerance * theta0 * 2 * M_PI);
  EXPECT_NEAR(full.final_state.u(0), 0.0, kPeriodTolerance * theta0 * 2 * M_PI / period * 10);
}

namespace {

// A free asymmetric rigid body, node q off the centre of mass.
mb::System free_body(const Vec3& w0_B, const Vec3& v0) {
  const double m = 3.0;
  const Vec3 c(0.3, -0.2, 0.1);
  const Mat3 Ic = Vec3(1.0, 2.0, 3.0).asDiagonal();
  const Mat3 Iq = Ic + m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
  mb::SystemSpec spec;
  mb::BodySpec b;
  b.name = "box";
  b.data = mb::rigid_body_data("box", m, c, Iq);
  spec.bodies.push_back(b);
  mb::JointSpec j;
  j.name = "free";
  j.type = mb::JointType::Free;
  j.child_body = "box";
  j.q0 = (Eigen::VectorXd(7) << 0.1, 0.2, 0.3, 1, 0, 0, 0).finished();
  // joint velocities: d/dt p_FM (the node q) and w_FM_M
  j.u0 = (Eigen::VectorXd(6) << v0, w0_B).finished();
  spec.joints.push_back(j);
  return mb::build_system(spec);
}

}  // namespace

TEST(RigidBodies, TorqueFreeAsymmetricBodyConserves) {
  const mb::System sys = free_body(Vec3(0.4, 1.1, -0.7), Vec3(0.5, -0.3, 0.2));
  mb::Workspace ws(sys);
  const mb::State x0 = mb::initial_state(sys);
  const double E0 = mb::energy(sys, ws, 0, x0.q, x0.u).total();
  const mb::Momentum P0 = mb::momentum(sys, ws, 0, x0.q, x0.u);
  mb::IntegratorOptions opt;
  opt.method = mb::Method::ArkodeErk;
  opt.order = 8;
  opt.rtol = 1e-13;
  opt.atol = 1e-15;
  double worst_E = 0, worst_L = 0, worst_H = 0;
  std::vector<double> samples;
  for (int k = 1; k <= 100; ++k) samples.push_back(0.2 * k);
  const auto res = mb::integrate(sys, x0, 20.0, opt, samples, [&](const mb::State& x) {
    mb::Workspace w(sys);
    const double E = mb::energy(sys, w, x.t, x.q, x.u).total();
    const mb::Momentum P = mb::momentum(sys, w, x.t, x.q, x.u);
    worst_E = std::max(worst_E, std::abs(E - E0) / std::abs(E0));
    worst_L = std::max(worst_L, (P.linear_W - P0.linear_W).norm() / P0.linear_W.norm());
    worst_H = std::max(worst_H, (P.angular_W - P0.angular_W).norm() / P0.angular_W.norm());
  });
  ASSERT_TRUE(res.complete) << res.message;
  std::printf("torque-free body over 20 s: |dE|/E = %.3g, |dL|/|L| = %.3g, |dH|/|H| = %.3g (%ld steps)\n", worst_E,
              worst_L, worst_H, res.stats.steps);
  EXPECT_LT(worst_E, kConservationTolerance);
  EXPECT_LT(worst_L, kConservationTolerance);
  EXPECT_LT(worst_H, kConservationTolerance);
}

TEST(RigidBodies, IntermediateAxisSpinIsUnstable) {
  // q at the centre of mass for this one: body rates are the Euler rates.
  const double m = 1.0;
  const Mat3 I = Vec3(1.0, 2.0, 3.0).asDiagonal();
  auto run = [&](const Vec3& w0) {
    mb::SystemSpec spec;
    mb::BodySpec b;
    b.name = "box";
    b.data = mb::rigid_body_data("box", m, Vec3::Zero(), I);
    spec.bodies.push_back(b);
    mb::JointSpec j;
    j.name = "ball";
    j.type = mb::JointType::Spherical;
    j.child_body = "box";
    j.u0 = w0;
    spec.joints.push_back(j);
    const mb::System sys = mb::build_system(spec);
    mb::IntegratorOptions opt;
    opt.method = mb::Method::CvodeBdf;
    opt.rtol = 1e-10;
    opt.atol = 1e-12;
    Eigen::Vector3d lo = Vec3::Constant(1e9);
    std::vector<double> samples;
    for (int k = 1; k <= 400; ++k) samples.push_back(0.1 * k);
    mb::integrate(sys, mb::initial_state(sys), 40.0, opt, samples,
                  [&](const mb::State& x) { lo = lo.cwiseMin(x.u.head<3>()); });
    return lo;
  };
  const Vec3 inter = run(Vec3(1e-3, 1.0, 1e-3));
  EXPECT_LT(inter(1), -0.5) << "the intermediate-axis spin flips";
  const Vec3 major = run(Vec3(1e-3, 1e-3, 1.0));
  EXPECT_GT(major(2), 0.99) << "the major-axis spin is stable";
  const Vec3 minor = run(Vec3(1.0, 1e-3, 1e-3));
  EXPECT_GT(minor(0), 0.99) << "the minor-axis spin is stable";
}

TEST(RigidBodies, DoublePendulumAgainstItsLagrangian) {
  const double m1 = 1.0, L1 = 1.0, m2 = 0.7, L2 = 0.8, g = 9.81;
  const double a1_0 = 0.6, a2_0 = -0.4;  // absolute angles from the downward vertical
  mb::SystemSpec spec;
  spec.bodies.push_back(rod("upper", m1, L1));
  spec.bodies.push_back(rod("lower", m2, L2));
  auto j1 = revolute_z("shoulder", "", "", "upper", a1_0);
  j1.R_PF = rot_z(-M_PI / 2);
  spec.joints.push_back(revolute_z("elbow", "upper", "tip", "lower", a2_0 - a1_0));  // listed first: order is resolved
  spec.joints.push_back(j1);
  spec.gravity_W = Vec3(0, -g, 0);
  // the rods of rod(): I about the centre m L^2/12
  const mb::System sys = mb::build_system(spec);
  ASSERT_EQ(sys.bodies[0].name, "upper");
  mb::IntegratorOptions opt;
  opt.method = mb::Method::CvodeBdf;
  opt.rtol = 1e-12;
  opt.atol = 1e-14;
  const double t_end = 3.0;
  const auto res = mb::integrate(sys, mb::initial_state(sys), t_end, opt);
  ASSERT_TRUE(res.complete) << res.message;
  // Independent: the Lagrangian in absolute angles, classical RK4.
  const double I1 = m1 * L1 * L1 / 12, I2 = m2 * L2 * L2 / 12, c = m2 * L1 * L2 / 2;
  auto acc = [&](const Eigen::Vector4d& s) {
    const double a1 = s(0), a2 = s(1), w1 = s(2), w2 = s(3), D = a1 - a2;
    Eigen::Matrix2d M;
    M << m1 * L1 * L1 / 4 + I1 + m2 * L1 * L1, c * std::cos(D), c * std::cos(D), m2 * L2 * L2 / 4 + I2;
    const Eigen::Vector2d rhs(-c * std::sin(D) * w2 * w2 - (m1 * L1 / 2 + m2 * L1) * g * std::sin(a1),
                              c * std::sin(D) * w1 * w1 - m2 * g * L2 / 2 * std::sin(a2));
    const Eigen::Vector2d a = M.inverse() * rhs;
    return Eigen::Vector4d(w1, w2, a(0), a(1));
  };
  Eigen::Vector4d s(a1_0, a2_0, 0, 0);
  const int n = 30000;
  const double h = t_end / n;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector4d k1 = acc(s), k2 = acc(s + h / 2 * k1), k3 = acc(s + h / 2 * k2), k4 = acc(s + h * k3);
    s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const double a1 = res.final_state.q(0), a2 = res.final_state.q(0) + res.final_state.q(1);
  std::printf("double pendulum at t = 3: engine (%.10f, %.10f), Lagrangian (%.10f, %.10f)\n", a1, a2, s(0), s(1));
  EXPECT_NEAR(a1, s(0), kDoublePendulumTolerance);
  EXPECT_NEAR(a2, s(1), kDoublePendulumTolerance);
}
