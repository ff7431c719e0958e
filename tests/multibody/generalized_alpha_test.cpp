// Generalized-alpha (multibody/generalized_alpha.hpp, issue 12 item 3).
// References, none of them the code's own output:
//   - the linear oscillator's closed form, for the convergence order (h, h/2, h/4);
//   - a free spinning flexible body (quaternions) and the paper's Example 1
//     pinned beam against tight CVODE runs;
//   - the scheme's amplification matrix on eta'' = -omega^2 eta, written out
//     here from the three equations of the scheme (Chung and Hulbert 1993):
//     its spectral radius -> rho_inf as h omega -> inf and 1 - c (h omega)^4
//     as h omega -> 0 (within the 1 - O((h omega)^3) asked for: the numerical
//     damping ratio is O((h omega)^3), so the loss per step is one power
//     higher); the code's trajectory obeys its characteristic
//     recurrence (Cayley-Hamilton), and its measured per-step decay matches;
//   - energy of free conservative bodies bounded for rho_inf = 1;
//   - scene errors naming the field (HasSubstr).
#include "multibody/generalized_alpha.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "beam_modes.hpp"
#include "core/errors.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/energy.hpp"
#include "multibody/integrate.hpp"
#include "scene/scene.hpp"
#include "multibody/system.hpp"
#include "pinned_beam_example.hpp"
#include "stiff_cases.hpp"

namespace mb = fmbd::multibody;
using namespace beamtest;
using mb::Vec3;
using ::testing::HasSubstr;

namespace {

constexpr double kOrderTolerance = 0.2;        // measured order within 2 +- 0.2
constexpr double kSpectralTolerance = 1e-3;    // closed-form rho(A) at h omega = 1e6 against rho_inf
constexpr double kRecurrenceTolerance = 1e-9;  // Cayley-Hamilton residual, relative to the amplitude
constexpr double kDecayTolerance = 0.03;       // measured per-step amplification against rho(A), relative
constexpr double kEnergyBound = 2e-3;          // rho_inf = 1: |dE| / E (measured 1.6e-3 and 2e-5)
const double kRhos[] = {1.0, 0.8, 0.5, 0.0};

// ---------------------------------------------------------------- the scheme's amplification matrix
// x = (q, u, a) on u_dot = -omega^2 q, Omega = h omega, h = 1 (omega = Omega):
//   q1 = q0 + u0 + (1/2 - beta) a0 + beta a1
//   u1 = u0 + (1 - gamma) a0 + gamma a1
//   (1 - alpha_m) a1 + alpha_m a0 = -(1 - alpha_f) Omega^2 q1 - alpha_f Omega^2 q0
Eigen::Matrix3d amplification(double rho_inf, double Omega) {
  const double am = (2 * rho_inf - 1) / (rho_inf + 1), af = rho_inf / (rho_inf + 1);
  const double g = 0.5 - am + af, b = 0.25 * (1 - am + af) * (1 - am + af);
  const double w2 = Omega * Omega;
  Eigen::Matrix3d L, R;
  L << 1, 0, -b, 0, 1, -g, (1 - af) * w2, 0, 1 - am;
  R << 1, 1, 0.5 - b, 0, 1, 1 - g, -af * w2, 0, -am;
  return L.inverse() * R;
}

double spectral_radius(const Eigen::Matrix3d& A) { return A.eigenvalues().cwiseAbs().maxCoeff(); }

// ---------------------------------------------------------------- models
// One cantilever mode of a clamped uniform beam: eta'' = -(k / mu) eta exactly
// (the body frame is fixed, so no velocity or coupling terms act).
mb::System oscillator(double eta0, double eta_dot0) {
  mb::SystemSpec spec;
  mb::BodySpec b;
  b.name = "beam";
  b.data = beam_data(planar_modes(Bc::Cantilever, 1), 1.0, 1.0, 1.0);
  b.eta0 = Eigen::VectorXd::Constant(1, eta0);
  b.eta_dot0 = Eigen::VectorXd::Constant(1, eta_dot0);
  spec.bodies.push_back(b);
  mb::JointSpec j;
  j.name = "clamp";
  j.type = mb::JointType::Locked;
  j.child_body = "beam";
  spec.joints.push_back(j);
  return mb::build_system(spec);
}

double omega_of(const mb::System& sys) {
  mb::Workspace ws(sys);
  Eigen::MatrixXd M;
  mb::mass_matrix(sys, ws, 0, mb::initial_state(sys).q, M);
  return std::sqrt(sys.bodies[0].K(0, 0) / M(0, 0));
}

// The free flexible beam of stiff_cases.hpp (two bending modes in two planes)
// spinning and tumbling faster, turned by q0, with second-order terms too:
// quaternion joint, gyroscopic and centrifugal coupling, no loads.
mb::System free_body() {
  mb::SystemSpec spec = stiffcases::free_beam();
  spec.second_order = mb::TermChoice::On;
  spec.joints[0].q0 = (Eigen::VectorXd(7) << 0.1, -0.2, 0.3, 0.9, 0.1, -0.3, 0.2).finished();
  spec.joints[0].u0 = (Eigen::VectorXd(6) << 0.2, 0.1, -0.1, 0.6, -0.4, 0.9).finished();
  return mb::build_system(spec);
}

double free_body_period() { return stiffcases::free_beam_period(); }

mb::IntegratorOptions galpha(double rho_inf, double h) {
  mb::IntegratorOptions o;
  o.method = mb::Method::GeneralizedAlpha;
  o.rho_inf = rho_inf;
  o.step = h;
  o.rtol = 1e-12;  // Newton well below the discretisation error
  o.atol = 1e-14;
  return o;
}

void print_orders(const char* what, double rho, const double e[3]) {
  std::printf("%s, rho_inf %.1f: errors %.3e %.3e %.3e, orders %.3f %.3f\n", what, rho, e[0], e[1], e[2],
              std::log2(e[0] / e[1]), std::log2(e[1] / e[2]));
}

}  // namespace

TEST(GeneralizedAlpha, ParametersAreChungHulbert) {
  const auto p1 = mb::generalized_alpha_parameters(1.0);  // the trapezoidal rule
  EXPECT_DOUBLE_EQ(p1.alpha_m, 0.5);
  EXPECT_DOUBLE_EQ(p1.alpha_f, 0.5);
  EXPECT_DOUBLE_EQ(p1.gamma, 0.5);
  EXPECT_DOUBLE_EQ(p1.beta, 0.25);
  const auto p0 = mb::generalized_alpha_parameters(0.0);
  EXPECT_DOUBLE_EQ(p0.alpha_m, -1.0);
  EXPECT_DOUBLE_EQ(p0.alpha_f, 0.0);
  EXPECT_DOUBLE_EQ(p0.gamma, 1.5);
  EXPECT_DOUBLE_EQ(p0.beta, 1.0);
  EXPECT_THROW(mb::generalized_alpha_parameters(1.01), fmbd::InputError);
  EXPECT_THROW(mb::generalized_alpha_parameters(-0.1), fmbd::InputError);
}

// (a) eta(t) = eta0 cos(w t) + eta_dot0 / w sin(w t) at t = 2 periods, 80, 160, 320 steps per period
// (at 20 per period rho_inf = 0 is still pre-asymptotic: 1.75).
TEST(GeneralizedAlpha, SecondOrderOnTheLinearOscillator) {
  const double eta0 = 0.1, eta_dot0 = 0.2;
  const mb::System sys = oscillator(eta0, eta_dot0);
  const double w = omega_of(sys), T = 2 * (2 * M_PI / w);
  const double exact_q = eta0 * std::cos(w * T) + eta_dot0 / w * std::sin(w * T);
  const double exact_u = -eta0 * w * std::sin(w * T) + eta_dot0 * std::cos(w * T);
  for (double rho : kRhos) {
    double e[3];
    for (int k = 0; k < 3; ++k) {
      const int n = 160 << k;
      const auto r = mb::integrate(sys, mb::initial_state(sys), T, galpha(rho, T / n));
      ASSERT_TRUE(r.complete) << r.message;
      EXPECT_EQ(r.stats.steps, n);
      e[k] =
          std::hypot(w * (r.final_state.q(0) - exact_q), r.final_state.u(0) - exact_u) / std::hypot(w * eta0, eta_dot0);
    }
    print_orders("oscillator", rho, e);
    EXPECT_NEAR(std::log2(e[0] / e[1]), 2.0, kOrderTolerance) << "rho_inf " << rho;
    EXPECT_NEAR(std::log2(e[1] / e[2]), 2.0, kOrderTolerance) << "rho_inf " << rho;
  }
}

// (b) the free spinning flexible body over one lowest period, against CVODE at 1e-12.
TEST(GeneralizedAlpha, SecondOrderOnAFreeSpinningFlexibleBody) {
  const mb::System sys = free_body();
  const mb::State x0 = mb::initial_state(sys);
  const double T = free_body_period();
  mb::IntegratorOptions ref;
  ref.rtol = 1e-12;
  ref.atol = 1e-14;
  const auto truth = mb::integrate(sys, x0, T, ref);
  ASSERT_TRUE(truth.complete) << truth.message;
  const Eigen::VectorXd& qr = truth.final_state.q;
  const Eigen::VectorXd& ur = truth.final_state.u;
  for (double rho : kRhos) {
    double e[3];
    for (int k = 0; k < 3; ++k) {
      const int n = 40 << k;
      const auto r = mb::integrate(sys, x0, T, galpha(rho, T / n));
      ASSERT_TRUE(r.complete) << r.message;
      const Eigen::VectorXd& q = r.final_state.q;
      EXPECT_NEAR(q.segment<4>(3).norm(), 1.0, 1e-14) << "the quaternion stays on the unit sphere";
      e[k] = (q - qr).norm() / qr.norm() + (r.final_state.u - ur).norm() / ur.norm();
    }
    print_orders("free flexible body", rho, e);
    EXPECT_NEAR(std::log2(e[0] / e[1]), 2.0, kOrderTolerance) << "rho_inf " << rho;
    EXPECT_NEAR(std::log2(e[1] / e[2]), 2.0, kOrderTolerance) << "rho_inf " << rho;
  }
}

// (b') the paper's Example 1: the pinned beam with 2 cantilever modes, no
// torque, spinning at 1 rad/s and deformed in its first mode, over 1 s
// against CVODE at 1e-12 (which agrees with ERK 8 to 2e-9). 3200..12800 steps:
// below, the constrained system's high frequency (cantilever modes under a
// pin, the paper's Sec. IV) keeps the error pre-asymptotic.
TEST(GeneralizedAlpha, SecondOrderOnThePinnedBeam) {
  mb::SystemSpec spec = pinned_beam_spec(beam_data(planar_modes(Bc::Cantilever, 2), 1.0, 1.0, 1.0), 2);
  spec.joint_loads.clear();  // the unit torque is linearize()'s input, not a load here
  spec.joints[0].u0 = Eigen::VectorXd::Constant(1, 1.0);
  spec.bodies[0].eta0 = (Eigen::VectorXd(2) << 0.01, 0.0).finished();
  const mb::System sys = mb::build_system(spec);
  const mb::State x0 = mb::initial_state(sys);
  const double T = 1.0;
  mb::IntegratorOptions ref;
  ref.rtol = 1e-12;
  ref.atol = 1e-14;
  const auto truth = mb::integrate(sys, x0, T, ref);
  ASSERT_TRUE(truth.complete) << truth.message;
  for (double rho : kRhos) {
    double e[3];
    for (int k = 0; k < 3; ++k) {
      const int n = 3200 << k;
      const auto r = mb::integrate(sys, x0, T, galpha(rho, T / n));
      ASSERT_TRUE(r.complete) << r.message;
      e[k] = (r.final_state.q - truth.final_state.q).norm() / truth.final_state.q.norm() +
             (r.final_state.u - truth.final_state.u).norm() / truth.final_state.u.norm();
    }
    print_orders("pinned beam", rho, e);
    EXPECT_NEAR(std::log2(e[0] / e[1]), 2.0, kOrderTolerance) << "rho_inf " << rho;
    EXPECT_NEAR(std::log2(e[1] / e[2]), 2.0, kOrderTolerance) << "rho_inf " << rho;
  }
}

// The closed form: rho(A) -> rho_inf at h omega -> inf; 1 - rho(A) ~ c Omega^4 at small Omega.
TEST(GeneralizedAlpha, SpectralRadiusClosedForm) {
  for (double rho : kRhos) {
    EXPECT_NEAR(spectral_radius(amplification(rho, 1e6)), rho, kSpectralTolerance) << "rho_inf " << rho;
    const double d1 = 1 - spectral_radius(amplification(rho, 0.02)), d2 = 1 - spectral_radius(amplification(rho, 0.01));
    std::printf(
        "rho_inf %.1f: rho(A) at Omega = 1e6: %.6f; 1 - rho(A) at Omega = 0.02, 0.01: %.3e, %.3e (order %.2f)\n", rho,
        spectral_radius(amplification(rho, 1e6)), d1, d2, rho < 1 ? std::log2(d1 / d2) : 0.0);
    if (rho < 1) {
      EXPECT_NEAR(std::log2(d1 / d2), 4.0, kOrderTolerance) << "dissipation c Omega^4, rho_inf " << rho;
      EXPECT_LT(d1, std::pow(0.02, 3)) << "within O(Omega^3)";
    } else {
      EXPECT_NEAR(d1, 0.0, 1e-12) << "no dissipation at rho_inf = 1";
    }
  }
}

// The code's steps are the matrix A: eta_n obeys A's characteristic recurrence
// eta_{n+3} = tr(A) eta_{n+2} - c1 eta_{n+1} + det(A) eta_n; and the measured
// decay of (omega eta, eta_dot) per step is rho(A), at large and at small h omega.
TEST(GeneralizedAlpha, DampingOfTheLinearOscillator) {
  const double eta0 = 0.1, eta_dot0 = 0.2;
  const mb::System sys = oscillator(eta0, eta_dot0);
  const double w = omega_of(sys);
  for (double rho : kRhos) {
    for (double Omega : {0.1, 1.0, 1000.0}) {
      const double h = Omega / w;
      const int n = Omega < 1 ? 20000 : 160;
      std::vector<double> times, q, amp;
      for (int k = 1; k < n; ++k) times.push_back(k * h);
      const auto r = mb::integrate(sys, mb::initial_state(sys), n * h, galpha(rho, h), times, [&](const mb::State& x) {
        q.push_back(x.q(0));
        amp.push_back(std::hypot(w * x.q(0), x.u(0)));
      });
      ASSERT_TRUE(r.complete) << r.message;
      ASSERT_EQ(static_cast<int>(q.size()), n + 1);
      const Eigen::Matrix3d A = amplification(rho, Omega);
      const double c2 = A.trace(), c0 = A.determinant();
      const double c1 = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0) + A(0, 0) * A(2, 2) - A(0, 2) * A(2, 0) +
                        A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1);
      double worst = 0;
      for (int k = 0; k + 3 <= std::min(n, 40); ++k)
        worst = std::max(worst, std::abs(q[k + 3] - (c2 * q[k + 2] - c1 * q[k + 1] + c0 * q[k])) /
                                    (std::abs(q[k]) + std::abs(q[k + 1]) + std::abs(q[k + 2]) + 1e-300));
      EXPECT_LT(worst, kRecurrenceTolerance) << "rho_inf " << rho << ", h omega " << Omega;
      const double radius = spectral_radius(A);
      // measured: least-squares slope of log amp over the tail (the spurious root has died out)
      // (ending before it underflows: rho_inf = 0 at h omega = 1000 loses 2 digits a step)
      double measured = 0;
      int k1 = n;
      while (k1 > 8 && amp[k1] < 1e-200) --k1;
      const int k0 = k1 / 4;
      {
        double sx = 0, sy = 0, sxx = 0, sxy = 0, m = 0;
        for (int k = k0; k <= k1; ++k, ++m) {
          sx += k;
          sy += std::log(amp[k]);
          sxx += double(k) * k;
          sxy += k * std::log(amp[k]);
        }
        measured = std::exp((m * sxy - sx * sy) / (m * sxx - sx * sx));
      }
      std::printf("rho_inf %.1f, h omega %g: rho(A) %.8f, measured per-step amplification %.8f\n", rho, Omega, radius,
                  measured);
      if (Omega < 1 && rho == 1) {
        EXPECT_NEAR(measured, 1.0, 1e-9) << "no dissipation at rho_inf = 1";
      } else if (Omega < 1) {  // the dissipation itself, 1 - rho, is what is compared
        EXPECT_NEAR((1 - measured) / (1 - radius), 1.0, kDecayTolerance) << "rho_inf " << rho;
      } else {
        EXPECT_NEAR(measured, radius, kDecayTolerance * std::max(radius, 0.1)) << "rho_inf " << rho;
      }
      if (Omega > 100) {
        EXPECT_NEAR(measured, rho, 0.05) << "large h omega: the amplification is rho_inf";
      }
    }
  }
}

// Euler's free rigid body (centre at the joint origin, so the rotation is
// Euler's equations alone), rho_inf = 1: the energy error stays at its
// O(h^2) level with no growth over ~300 revolutions.
TEST(GeneralizedAlpha, EnergyOfAFreeRigidBodyBoundedWithoutDamping) {
  mb::SystemSpec spec;
  mb::BodySpec b;
  b.name = "box";
  b.data = mb::rigid_body_data("box", 2.0, Vec3::Zero(), Eigen::Vector3d(0.5, 1.0, 1.7).asDiagonal());
  spec.bodies.push_back(b);
  mb::JointSpec j;
  j.name = "free";
  j.type = mb::JointType::Free;
  j.child_body = "box";
  j.q0 = (Eigen::VectorXd(7) << 0.1, -0.2, 0.3, 0.9, 0.1, -0.3, 0.2).finished();
  j.u0 = (Eigen::VectorXd(6) << 0.2, 0.1, -0.1, 0.3, -0.2, 2.0).finished();
  spec.joints.push_back(j);
  const mb::System sys = mb::build_system(spec);
  const mb::State x0 = mb::initial_state(sys);
  mb::Workspace ws(sys);
  const double E0 = mb::energy(sys, ws, 0, x0.q, x0.u).total(), T = 1000;
  std::vector<double> samples;
  for (int k = 1; k < 10000; ++k) samples.push_back(T * k / 10000);
  double window[4] = {0, 0, 0, 0};
  const auto r = mb::integrate(sys, x0, T, galpha(1.0, 0.05), samples, [&](const mb::State& x) {
    const double dE = std::abs(mb::energy(sys, ws, x.t, x.q, x.u).total() - E0) / std::abs(E0);
    double& w = window[std::min(3, static_cast<int>(4 * x.t / T))];
    w = std::max(w, dE);
  });
  ASSERT_TRUE(r.complete) << r.message;
  std::printf("rigid body, rho_inf 1, h = 0.05: max |dE|/E per quarter of 1000 s: %.4e %.4e %.4e %.4e\n", window[0],
              window[1], window[2], window[3]);
  EXPECT_LT(window[3], kEnergyBound);
  EXPECT_LT(window[3], 1.02 * window[0]) << "no growth";
}

// The free flexible body, rho_inf = 1, h = T1 / 40 over 50 lowest periods: the
// error stays at the O(h^2) level. (It is not flat: over 400 periods it grows
// linearly, 1.6e-3 -> 9e-3 at T1 / 40, 4e-4 -> 2.2e-3 at T1 / 80; the plain
// trapezoidal rule on x_dot = F(x) drifts likewise on a rigid body whose centre
// is off the joint origin, M(q) coupling translation and rotation: a property
// of trapezoidal schemes in these coordinates, not of the Lie-group update.)
TEST(GeneralizedAlpha, EnergyOfAFreeFlexibleBodyWithoutDamping) {
  const mb::System sys = free_body();
  const mb::State x0 = mb::initial_state(sys);
  mb::Workspace ws(sys);
  const double E0 = mb::energy(sys, ws, 0, x0.q, x0.u).total();
  const double T1 = free_body_period(), T = 50 * T1;
  std::vector<double> samples;
  for (int k = 1; k < 500; ++k) samples.push_back(T * k / 500);
  double worst = 0;
  const auto r = mb::integrate(sys, x0, T, galpha(1.0, T1 / 40), samples, [&](const mb::State& x) {
    worst = std::max(worst, std::abs(mb::energy(sys, ws, x.t, x.q, x.u).total() - E0) / std::abs(E0));
  });
  ASSERT_TRUE(r.complete) << r.message;
  std::printf(
      "flexible body, rho_inf 1, h = T1/40, 50 periods: max |dE|/E %.3e (%ld steps, %ld Jacobians, "
      "%ld Newton iterations, %ld F evaluations)\n",
      worst, r.stats.steps, r.stats.jacobian_evaluations, r.stats.nonlinear_iterations, r.stats.rhs_evaluations);
  EXPECT_LT(worst, kEnergyBound);
}

TEST(GeneralizedAlpha, StatisticsAndSampling) {
  const mb::System sys = free_body();
  const double T = free_body_period();
  std::vector<double> times = {0.33 * T, 0.57 * T};  // off the step grid: steps are shortened onto them
  std::vector<double> seen;
  const auto r = mb::integrate(sys, mb::initial_state(sys), T, galpha(0.8, T / 20), times,
                               [&](const mb::State& x) { seen.push_back(x.t); });
  ASSERT_TRUE(r.complete) << r.message;
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[1], times[0]);
  EXPECT_EQ(seen[2], times[1]);
  EXPECT_EQ(seen[3], T);
  // 6 steps + 1 short to 0.33 T, 4 + 1 to 0.57 T, 8 + 1 to T (the grid restarts at each landing)
  EXPECT_EQ(r.stats.steps, 21);
  EXPECT_GE(r.stats.jacobian_evaluations, 1);
  EXPECT_GE(r.stats.nonlinear_iterations, r.stats.steps);
  EXPECT_GT(r.stats.rhs_evaluations, r.stats.nonlinear_iterations);
  EXPECT_GT(r.stats.jacobian_rhs_evaluations, 0);
  // interpolated outputs: close to the landed ones
  mb::IntegratorOptions o = galpha(0.8, T / 20);
  o.land_on_outputs = false;
  std::vector<mb::State> xs;
  const auto ri = mb::integrate(sys, mb::initial_state(sys), T, o, times, [&](const mb::State& x) { xs.push_back(x); });
  ASSERT_TRUE(ri.complete) << ri.message;
  EXPECT_EQ(ri.stats.steps, 20);
  ASSERT_EQ(xs.size(), 4u);
  EXPECT_EQ(xs[1].t, times[0]);
  EXPECT_NEAR(xs[1].q.segment<4>(3).norm(), 1.0, 1e-14);
}

TEST(GeneralizedAlpha, NewtonFailureNamesTheTimeAndTheStep) {
  // A pendulum released at 2 rad, one step of several periods: Newton cannot follow.
  mb::SystemSpec spec;
  mb::BodySpec b;
  b.name = "rod";
  b.data = mb::rigid_body_data("rod", 1.0, Vec3(0.5, 0, 0), Vec3(1e-3, 1.0 / 3, 1.0 / 3).asDiagonal());
  spec.bodies.push_back(b);
  mb::JointSpec j;
  j.name = "pivot";
  j.rotation_axes = {Vec3::UnitZ()};
  j.child_body = "rod";
  j.q0 = Eigen::VectorXd::Constant(1, 2.0);
  j.u0 = Eigen::VectorXd::Constant(1, 30.0);
  spec.joints.push_back(j);
  spec.gravity_W = Vec3(0, -9.81, 0);
  const mb::System sys = mb::build_system(spec);
  const auto r = mb::integrate(sys, mb::initial_state(sys), 20.0, galpha(0.5, 10.0));
  ASSERT_FALSE(r.complete);
  std::printf("%s\n", r.message.c_str());
  EXPECT_THAT(r.message, HasSubstr("t = 0: generalized-alpha"));
  EXPECT_THAT(r.message, HasSubstr("too large"));
  EXPECT_THAT(r.message, HasSubstr("reduce integrator: step"));
  EXPECT_EQ(r.final_state.t, 0.0);
}

TEST(GeneralizedAlpha, SceneField) {
  const std::string head = R"(units: SI
bodies:
  - {name: bar, type: rigid, mass: 2.0, centre: [0.5, 0, 0], inertia: [0.1, 0.2, 0.25]}
joints:
  - {name: pivot, type: revolute, parent: world, child: bar, axis: [0, 0, 1]}
)";
  auto parse = [&](const std::string& integrator) {
    return mb::parse_scene(head + "integrator: " + integrator + "\nt_end: 1\n", "s.yaml", ".");
  };
  auto error = [&](const std::string& integrator) -> std::string {
    try {
      parse(integrator);
    } catch (const fmbd::InputError& e) {
      return e.what();
    }
    return "";
  };
  const mb::Scene sc = parse("{method: generalized-alpha, step: 0.01, rho_inf: 0.8}");
  EXPECT_EQ(sc.integrator.method, mb::Method::GeneralizedAlpha);
  EXPECT_EQ(sc.integrator.rho_inf, 0.8);
  EXPECT_EQ(sc.integrator.step, 0.01);
  EXPECT_EQ(parse("{method: generalized-alpha, step: 0.01}").integrator.rho_inf, 0.9);
  EXPECT_EQ(parse("{method: generalized-alpha, step: 0.01, jacobian: difference-quotient}").integrator.jacobian,
            mb::Jacobian::DifferenceQuotient);
  const std::string bad = error("{method: generalized-alpha, step: 0.01, rho_inf: 1.5}");
  EXPECT_THAT(bad, HasSubstr("s.yaml:6:"));
  EXPECT_THAT(bad, HasSubstr("integrator: rho_inf: expected a number in [0, 1]"));
  EXPECT_THAT(bad, HasSubstr("found 1.5"));
  EXPECT_THAT(error("{method: generalized-alpha, step: 0.01, rho_inf: -0.2}"), HasSubstr("integrator: rho_inf"));
  EXPECT_THAT(error("{method: generalized-alpha, step: 0.01, rho_inf: high}"),
              HasSubstr("integrator: rho_inf: expected a number"));
  EXPECT_THAT(error("{method: cvode-bdf, rho_inf: 0.5}"), HasSubstr("only generalized-alpha takes rho_inf"));
  EXPECT_THAT(error("{method: generalized-alpha, step: 0.01, order: 3}"), HasSubstr("integrator: order"));
  // integrate() checks the options it is given, too
  mb::IntegratorOptions o = galpha(1.2, 0.01);
  const mb::System sys = mb::build_scene_system(sc);
  EXPECT_THROW(mb::integrate(sys, mb::initial_state(sys), 1.0, o), fmbd::InputError);
  o.rho_inf = 0.5;
  o.step = 0;
  EXPECT_THROW(mb::integrate(sys, mb::initial_state(sys), 1.0, o), fmbd::InputError);
}
