// Convergence order of every integrator by halving the step (issue 5), on a
// compound pendulum released from rest at a large angle: after one period it
// is back at rest at theta0, and the period is the closed form
//   T = 4 sqrt(I / (m g d)) K(sin(theta0 / 2))
// (K the complete elliptic integral of the first kind, by the arithmetic-
// geometric mean), so the error of each run is measured against a closed form.
// The adaptive methods run at a constant step: max_step = initial step = h,
// samples on the grid k h (each step lands on one) and tolerances loose
// enough that the error test never shortens a step (checked: steps = N).
// The measured order is the slope between N and 2N steps, taken where it has
// settled (at 2 rad the pre-asymptotic range is wide: ERK 4 reads 2.0 at 40 steps).
// integrators_test.cpp holds the fixed-step double-pendulum orders (ERK 2, 4;
// DIRK 2, 3); here the others.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "multibody/integrate.hpp"
#include "multibody/system.hpp"

namespace mb = fmbd::multibody;
using mb::Vec3;

namespace {

constexpr double kOrderTolerance = 0.25;  // measured order within +-0.25 of the method's
constexpr double kTheta0 = 2.0;           // rad: strongly nonlinear (T / T_small = 1.33)
constexpr double kMass = 1.0, kLength = 1.0, kGravity = 9.81;

double period() {
  const double I = kMass * kLength * kLength / 3, d = kLength / 2;
  double a = 1, b = std::cos(kTheta0 / 2);  // AGM(1, sqrt(1 - k^2)), k = sin(theta0 / 2)
  for (int i = 0; i < 30; ++i) {
    const double an = (a + b) / 2;
    b = std::sqrt(a * b);
    a = an;
  }
  return 4 * std::sqrt(I / (kMass * kGravity * d)) * M_PI / (2 * a);
}

mb::System pendulum() {
  mb::SystemSpec spec;
  mb::BodySpec b;
  b.name = "rod";
  b.data = mb::rigid_body_data("rod", kMass, Vec3(kLength / 2, 0, 0),
                               Vec3(1e-3, kMass * kLength * kLength / 3, kMass * kLength * kLength / 3).asDiagonal());
  spec.bodies.push_back(b);
  mb::JointSpec j;
  j.name = "pivot";
  j.rotation_axes = {Vec3::UnitZ()};
  j.R_PF = Eigen::AngleAxisd(-M_PI / 2, Vec3::UnitZ()).toRotationMatrix();  // hangs along -y at q = 0
  j.child_body = "rod";
  j.q0 = Eigen::VectorXd::Constant(1, kTheta0);
  spec.joints.push_back(j);
  spec.gravity_W = Vec3(0, -kGravity, 0);
  return mb::build_system(spec);
}

// Error at t = T against (theta0, 0), with N constant steps.
double error_after_one_period(const mb::System& sys, mb::IntegratorOptions opt, int n) {
  const double T = period(), h = T / n;
  std::vector<double> grid;
  const bool adaptive = opt.method == mb::Method::CvodeBdf || opt.method == mb::Method::ArkodeErk;
  opt.step = h;
  if (adaptive) {
    opt.max_step = h;
    for (int k = 1; k < n; ++k) grid.push_back(k * h);
  }
  const auto r = mb::integrate(sys, mb::initial_state(sys), T, opt, grid);
  EXPECT_TRUE(r.complete) << r.message;
  EXPECT_EQ(r.stats.steps, n) << mb::method_name(opt.method) << ": the step was not constant";
  // theta and T * theta_dot: both in radians
  return std::hypot(r.final_state.q(0) - kTheta0, T * r.final_state.u(0));
}

double measured_order(mb::IntegratorOptions opt, int n) {
  const mb::System sys = pendulum();
  const double e1 = error_after_one_period(sys, opt, n), e2 = error_after_one_period(sys, opt, 2 * n);
  const double p = std::log2(e1 / e2);
  std::printf("%s order %d: error %.3e with %d steps, %.3e with %d: measured order %.3f\n",
              mb::method_name(opt.method), opt.order, e1, n, e2, 2 * n, p);
  return p;
}

mb::IntegratorOptions options(mb::Method m, int order, double rtol = 1.0, double atol = 1.0) {
  mb::IntegratorOptions o;
  o.method = m;
  o.order = order;
  o.rtol = rtol;
  o.atol = atol;
  return o;
}

}  // namespace

// The reference itself: the AGM against the midpoint rule on K's integral
// (periodic and smooth, so the rule converges geometrically).
TEST(IntegratorOrders, PeriodIsTheClosedForm) {
  const double T0 = 2 * M_PI * std::sqrt((kLength * kLength / 3) / (kGravity * kLength / 2));
  const double k = std::sin(kTheta0 / 2);
  const int n = 2000;
  double K = 0;
  for (int i = 0; i < n; ++i) K += 1 / std::sqrt(1 - std::pow(k * std::sin((i + 0.5) * M_PI / (2 * n)), 2));
  K *= M_PI / (2 * n);
  EXPECT_NEAR(period() / T0, 2 / M_PI * K, 1e-12);
}

// CVODE BDF held at a constant step, at maximum order 1 (backward Euler) and
// 2. At rtol = atol = 1 CVODE never raises the order (every order's step
// estimate is capped alike), so maxord 1 is measured there; maxord 2 needs a
// tolerance at which CVODE raises the order yet never shortens the step
// (1e-2, checked by the step count). Its orders 3-5 cannot be held at a
// fixed step this way (they fall back to 2): integrators_test.cpp checks
// that its error follows the tolerance instead. The step counts are where
// the measured order has settled (it does from ~1000 steps at this amplitude).
TEST(IntegratorOrders, CvodeBdf) {
  EXPECT_NEAR(measured_order(options(mb::Method::CvodeBdf, 1), 1280), 1.0, kOrderTolerance);
  EXPECT_NEAR(measured_order(options(mb::Method::CvodeBdf, 2, 1e-2, 1e-2), 1600), 2.0, kOrderTolerance);
}

// ARKODE ERK, adaptive, held at a constant step: its default order (4), and 3 and 5.
TEST(IntegratorOrders, ArkodeErk) {
  EXPECT_NEAR(measured_order(options(mb::Method::ArkodeErk, 0), 640), 4.0, kOrderTolerance);
  EXPECT_NEAR(measured_order(options(mb::Method::ArkodeErk, 3), 160), 3.0, kOrderTolerance);
  EXPECT_NEAR(measured_order(options(mb::Method::ArkodeErk, 5), 80), 5.0, kOrderTolerance);
}

TEST(IntegratorOrders, FixedErkOrders3And5) {
  EXPECT_NEAR(measured_order(options(mb::Method::FixedErk, 3), 160), 3.0, kOrderTolerance);
  EXPECT_NEAR(measured_order(options(mb::Method::FixedErk, 5), 80), 5.0, kOrderTolerance);
}

TEST(IntegratorOrders, FixedDirkOrders4And5) {
  EXPECT_NEAR(measured_order(options(mb::Method::FixedDirk, 4), 160), 4.0, kOrderTolerance);
  EXPECT_NEAR(measured_order(options(mb::Method::FixedDirk, 5), 80), 5.0, kOrderTolerance);
}
