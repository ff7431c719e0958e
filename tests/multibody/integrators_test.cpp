// Integrators: convergence order by halving the step, tolerance
// proportionality of the adaptive ones, the explicit method's stiffness
// diagnostic, and a 1000-degree rotation through a quaternion joint.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "beam_modes.hpp"
#include "pinned_beam_example.hpp"
#include "multibody/integrate.hpp"
#include "multibody/kinematics.hpp"
#include "multibody/system.hpp"

namespace mb = fmbd::multibody;
using mb::Mat3;
using mb::Vec3;

namespace {

constexpr double kOrderTolerance = 0.25;     // measured order within +-0.25 of the method's
constexpr double kRotationTolerance = 1e-9;  // 1000-degree rotation, |R - R_exact|

// A rigid double pendulum under gravity (nonlinear, smooth).
mb::System double_pendulum() {
  mb::SystemSpec spec;
  for (const char* n : {"upper", "lower"}) {
    mb::BodySpec b;
    b.name = n;
    b.data = mb::rigid_body_data(n, 1.0, Vec3(0.5, 0, 0), Vec3(1e-3, 1.0 / 3, 1.0 / 3).asDiagonal(),
                                 {{"tip", Vec3(1, 0, 0)}});
    spec.bodies.push_back(b);
  }
  mb::JointSpec j1;
  j1.name = "shoulder";
  j1.rotation_axes = {Vec3::UnitZ()};
  j1.child_body = "upper";
  j1.q0 = Eigen::VectorXd::Constant(1, -1.0);
  mb::JointSpec j2 = j1;
  j2.name = "elbow";
  j2.parent_body = "upper";
  j2.parent_interface = "tip";
  j2.child_body = "lower";
  j2.q0 = Eigen::VectorXd::Constant(1, 0.7);
  spec.joints = {j1, j2};
  spec.gravity_W = Vec3(0, -9.81, 0);
  return mb::build_system(spec);
}

Eigen::VectorXd final_q(const mb::System& sys, const mb::IntegratorOptions& opt, double t_end) {
  const auto r = mb::integrate(sys, mb::initial_state(sys), t_end, opt);
  EXPECT_TRUE(r.complete) << r.message;
  return r.final_state.q;
}

double measured_order(const mb::System& sys, mb::Method m, int order, double h, double t_end,
                      const Eigen::VectorXd& ref) {
  mb::IntegratorOptions opt;
  opt.method = m;
  opt.order = order;
  opt.step = h;
  const double e1 = (final_q(sys, opt, t_end) - ref).norm();
  opt.step = h / 2;
  const double e2 = (final_q(sys, opt, t_end) - ref).norm();
  const double p = std::log2(e1 / e2);
  std::printf("%s order %d: error %.3e at h = %g, %.3e at h/2: measured order %.3f\n", mb::method_name(m), order, e1,
              h, e2, p);
  return p;
}

}  // namespace

TEST(Integrators, ConvergenceOrderByHalvingTheStep) {
  const mb::System sys = double_pendulum();
  const double t_end = 1.0;
  mb::IntegratorOptions ref_opt;
  ref_opt.method = mb::Method::ArkodeErk;
  ref_opt.order = 8;
  ref_opt.rtol = 1e-13;
  ref_opt.atol = 1e-15;
  const Eigen::VectorXd ref = final_q(sys, ref_opt, t_end);
  EXPECT_NEAR(measured_order(sys, mb::Method::FixedErk, 2, 1.0 / 200, t_end, ref), 2.0, kOrderTolerance);
  EXPECT_NEAR(measured_order(sys, mb::Method::FixedErk, 4, 1.0 / 100, t_end, ref), 4.0, kOrderTolerance);
  EXPECT_NEAR(measured_order(sys, mb::Method::FixedDirk, 2, 1.0 / 200, t_end, ref), 2.0, kOrderTolerance);
  EXPECT_NEAR(measured_order(sys, mb::Method::FixedDirk, 3, 1.0 / 100, t_end, ref), 3.0, kOrderTolerance);
}

// Adaptive methods: the error follows the tolerance (tol / 100 -> error / ~100^(p/(p+1))).
TEST(Integrators, AdaptiveErrorFollowsTolerance) {
  const mb::System sys = double_pendulum();
  mb::IntegratorOptions ref_opt;
  ref_opt.method = mb::Method::ArkodeErk;
  ref_opt.order = 8;
  ref_opt.rtol = 1e-13;
  ref_opt.atol = 1e-15;
  const Eigen::VectorXd ref = final_q(sys, ref_opt, 1.0);
  for (mb::Method m : {mb::Method::CvodeBdf, mb::Method::ArkodeErk}) {
    mb::IntegratorOptions opt;
    opt.method = m;
    double prev = INFINITY;
    for (double tol : {1e-5, 1e-7, 1e-9}) {
      opt.rtol = tol;
      opt.atol = tol * 1e-2;
      const auto r = mb::integrate(sys, mb::initial_state(sys), 1.0, opt);
      const double e = (r.final_state.q - ref).norm();
      std::printf("%s rtol %g: error %.3e, steps %ld, rejected %ld, rhs %ld, jac %ld\n", mb::method_name(m), tol, e,
                  r.stats.steps, r.stats.rejected_steps, r.stats.rhs_evaluations, r.stats.jacobian_evaluations);
      EXPECT_LT(e, 0.2 * prev) << mb::method_name(m) << " rtol " << tol;
      EXPECT_LT(e, 1e3 * tol);
      prev = e;
      EXPECT_GT(r.stats.rhs_evaluations, r.stats.steps);
      if (m == mb::Method::CvodeBdf) EXPECT_GT(r.stats.jacobian_evaluations, 0);
    }
  }
}

// Cantilever modes on the pinned beam make the set stiff (paper Table 1: the
// highest system frequency grows as gamma_{NM+1}^2): the explicit method says so.
TEST(Integrators, ExplicitMethodReportsStiffness) {
  mb::SystemSpec spec =
      beamtest::pinned_beam_spec(beamtest::beam_data(beamtest::planar_modes(beamtest::Bc::Cantilever, 5), 1.0, 1.0, 1.0));
  spec.joint_loads[0].profile = [](double t) { return 1.0 - std::cos(t); };  // smooth: the stiff modes follow quasi-statically
  const mb::System sys = mb::build_system(spec);
  mb::IntegratorOptions opt;
  opt.method = mb::Method::ArkodeErk;
  opt.rtol = 1e-4;
  opt.atol = 1e-6;
  const auto e = mb::integrate(sys, mb::initial_state(sys), 5.0, opt);
  ASSERT_TRUE(e.complete) << e.message;
  std::printf("arkode-erk: %ld steps, mean step %.3g, omega_max %.4g: %s\n", e.stats.steps, e.stats.mean_step,
              e.stats.omega_max, e.stats.note.c_str());
  EXPECT_TRUE(e.stats.stiff);
  EXPECT_THAT(e.stats.note, testing::HasSubstr("stiff"));
  opt.method = mb::Method::CvodeBdf;
  const auto c = mb::integrate(sys, mb::initial_state(sys), 5.0, opt);
  ASSERT_TRUE(c.complete) << c.message;
  std::printf("cvode-bdf: %ld steps, %ld rhs, %ld jacobians\n", c.stats.steps, c.stats.rhs_evaluations,
              c.stats.jacobian_evaluations);
  EXPECT_FALSE(c.stats.stiff);
}

// An isotropic body on a spherical joint (and on a free joint) spinning about
// a fixed tilted axis turns 1000 degrees: R(t) = exp(w t), no singularity.
TEST(Integrators, ThousandDegreeRotationThroughQuaternionJoints) {
  for (mb::JointType type : {mb::JointType::Spherical, mb::JointType::Free}) {
    const Vec3 axis = Vec3(1, -2, 0.5).normalized();
    const double angle = 1000.0 * M_PI / 180.0, t_end = 2.0;
    const Vec3 w = axis * (angle / t_end);
    mb::SystemSpec spec;
    mb::BodySpec b;
    b.name = "ball";
    b.data = mb::rigid_body_data("ball", 2.0, Vec3::Zero(), 0.7 * Mat3::Identity());
    spec.bodies.push_back(b);
    mb::JointSpec j;
    j.name = "j";
    j.type = type;
    j.child_body = "ball";
    j.u0 = type == mb::JointType::Free ? Eigen::VectorXd((Eigen::VectorXd(6) << 0, 0, 0, w).finished())
                                       : Eigen::VectorXd(w);
    spec.joints.push_back(j);
    const mb::System sys = mb::build_system(spec);
    mb::IntegratorOptions opt;
    opt.method = mb::Method::ArkodeErk;
    opt.order = 8;
    opt.rtol = 1e-12;
    opt.atol = 1e-14;
    double max_err = 0;
    std::vector<double> samples;
    for (int k = 1; k <= 100; ++k) samples.push_back(t_end * k / 100);
    const auto r = mb::integrate(sys, mb::initial_state(sys), t_end, opt, samples, [&](const mb::State& x) {
      const Eigen::Vector4d qq = x.q.segment<4>(type == mb::JointType::Free ? 3 : 0);
      const Mat3 R = mb::quaternion_to_rotation(qq);
      max_err = std::max(max_err, (R - Eigen::AngleAxisd(angle * x.t / t_end, axis).toRotationMatrix()).norm());
    });
    ASSERT_TRUE(r.complete) << r.message;
    EXPECT_LT(max_err, kRotationTolerance);
  }
}
