// Geometric stiffening in the engine (issue 11 items 2, 3, 5) against
// references that share no code with it (rotating_beam_reference.hpp: a fine
// Hermite FE model of the rotating beam with the exact centrifugal tension, and
// the Kane-Ryan-Banerjee spin-up as a linear stiffened Ritz model by RK4).
// The engine's modal data are closed-form cantilever modes with closed-form
// load cases (beam_stiffening.hpp), so these tests check the engine's
// formulation (body_inertia.hpp) alone; the genmodes pipeline is checked in
// tests/tools.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "beam_stiffening.hpp"
#include "stiff_cases.hpp"
#include "core/errors.hpp"
#include "multibody/energy.hpp"
#include "multibody/integrate.hpp"
#include "multibody/kinematics.hpp"
#include "multibody/linearize.hpp"
#include "multibody/system.hpp"
#include "multibody/validity_monitor.hpp"
#include "rotating_beam_reference.hpp"

namespace mb = fmbd::multibody;
using namespace beamtest;
using mb::Vec3;
using testing::HasSubstr;

namespace {

constexpr double kFrequencyTolerance = 1e-3;   // issue 11: 0.1% against the rotating-beam tables
constexpr double kSpinUpTolerance = 1e-2;      // issue 11: 1% on the peak and the residual vibration
constexpr double kConservationTolerance = 1e-7;

using stiffcases::constant_spin;
using stiffcases::Rotor;

// Cantilever modes bending in y (dir 1) or z (dir 2).
std::vector<BeamMode> cantilever(int n, int dir, double L) {
  std::vector<BeamMode> m;
  for (int i = 1; i <= n; ++i) m.push_back({Shape{Bc::Cantilever, beam_root(Bc::Cantilever, i), L}, dir});
  return m;
}

std::shared_ptr<fmbd::modes::ModalData> stiffened_beam(const std::vector<BeamMode>& modes, double rho, double L,
                                                       double EI) {
  auto d = beam_data(modes, rho, L, EI, 0.0, 80);
  add_beam_geometric_stiffness(*d, modes, rho, L, 80);
  return d;
}

mb::System rotor(const Rotor& r, double horizon = 0) { return mb::build_system(stiffcases::rotor_spec(r, horizon)); }

// Linearised frequencies (rad/s) about the steady spin, ascending.
Eigen::VectorXd engine_frequencies(const mb::System& sys) {
  const mb::Linearization lin = mb::linearize(sys, mb::initial_state(sys));
  return lin.omega2.cwiseMax(0.0).cwiseSqrt();
}

rotbeam::RotatingBeam reference_beam(const Rotor& r) {
  rotbeam::RotatingBeam b;
  b.L = r.L;
  b.rhoA = r.rho;
  b.EI = r.EI;
  b.R = r.hub;
  b.tip_mass = r.tip_mass;
  return b;
}

double worst_frequency_error = 0;  // printed by the tests, for the notes

void expect_frequencies(const Rotor& r, double W, rotbeam::Plane plane, int count) {
  const Eigen::VectorXd got = engine_frequencies(rotor(r));
  const Eigen::VectorXd want = rotbeam::frequencies(reference_beam(r), W, plane, 200);
  for (int k = 0; k < count; ++k) worst_frequency_error = std::max(worst_frequency_error, std::abs(got(k) / want(k) - 1));
  for (int k = 0; k < count; ++k)
    EXPECT_NEAR(got(k) / want(k), 1.0, kFrequencyTolerance)
        << "mode " << k + 1 << " at Omega = " << W << " (hub " << r.hub << ", tip mass " << r.tip_mass << "): engine "
        << got(k) << ", reference " << want(k);
}

}  // namespace

// Rotating uniform cantilever, nondimensional speeds 0..12, hub radius 0 and
// R/L = 1: flapwise (modes out of the plane of rotation) and lead-lag.
TEST(GeometricStiffening, RotatingCantileverFrequenciesMatchTheRotatingBeamReference) {
  for (double hub : {0.0, 1.0})
    for (double W : {0.0, 2.0, 6.0, 12.0}) {
      Rotor flap;
      flap.hub = hub;
      flap.dir = 2;
      flap.stiffening = mb::TermChoice::On;
      flap.spin = constant_spin(W);
      expect_frequencies(flap, W, rotbeam::Plane::Flap, 2);
      Rotor lag = flap;
      lag.dir = 1;
      expect_frequencies(lag, W, rotbeam::Plane::LeadLag, 2);
    }
  std::cout << "largest relative frequency error " << worst_frequency_error << "\n";
}

// The published table itself (Wright et al. 1982, first flapwise frequency at
// Omega = 12: 13.1702), so the chain of references is visible in one place.
TEST(GeometricStiffening, FirstFlapFrequencyAtTwelveMatchesThePublishedValue) {
  Rotor flap;
  flap.dir = 2;
  flap.stiffening = mb::TermChoice::On;
  flap.spin = constant_spin(12.0);
  EXPECT_NEAR(engine_frequencies(rotor(flap))(0) / 13.1702, 1.0, kFrequencyTolerance);
}

// The case: unit cantilever, 1 kg tip body, spun about the normal of
// the bending plane at 3 and 10 rad/s with terms on auto.
TEST(GeometricStiffening, SpinningCantileverWithTipBodyIsStiffenedOnAuto) {
  for (double W : {3.0, 10.0}) {
    Rotor r;
    r.tip_mass = 1.0;
    r.spin = constant_spin(W);
    const mb::System sys = rotor(r);
    const int b = sys.body_index("beam");
    EXPECT_TRUE(sys.bodies[b].geometric_stiffness) << sys.terms.text();
    EXPECT_TRUE(sys.bodies[b].second_order) << sys.terms.text();
    EXPECT_THAT(sys.terms.text(), HasSubstr("geometric stiffening on (auto"));
    EXPECT_THAT(sys.terms.text(), HasSubstr("softening from the outboard bodies (tip_body) is present"));
    expect_frequencies(r, W, rotbeam::Plane::LeadLag, 2);
    // bounded: a perturbed steady spin over 6 s keeps its amplitude
    mb::State x0 = mb::initial_state(sys);
    x0.q(sys.layout.q_eta[b]) = 1e-3;
    double peak = 0;
    mb::Workspace ws(sys);
    std::vector<double> samples;
    for (int k = 1; k <= 600; ++k) samples.push_back(0.01 * k);
    mb::IntegratorOptions opt;
    opt.rtol = 1e-8;
    const mb::RunResult run = mb::integrate(sys, x0, 6.0, opt, samples, [&](const mb::State& x) {
      peak = std::max(peak, mb::node_deflection(sys.bodies[b], 1, mb::eta(sys, x.q, b)).u.norm());
    });
    ASSERT_TRUE(run.complete) << run.message;
    const double start = mb::node_deflection(sys.bodies[b], 1, mb::eta(sys, x0.q, b)).u.norm();
    EXPECT_LT(peak, 3 * start) << "at " << W << " rad/s";
  }
  std::cout << "largest relative frequency error " << worst_frequency_error << "\n";
}

// Without stiffening the same scene softens: the monitor names the body, the
// mode and the time, and says that stiffening would hold it.
TEST(GeometricStiffening, MonitorNamesTheSofteningWhenStiffeningIsOff) {
  Rotor r;
  r.tip_mass = 1.0;
  r.modes = 4;
  r.spin = constant_spin(3.0);
  r.stiffening = mb::TermChoice::Off;
  const mb::System sys = rotor(r);
  mb::IntegratorOptions opt;
  mb::ValidityMonitor mon(sys, opt, 1);
  mon.check(mb::initial_state(sys));
  const mb::ValidityWarning* w = mon.report().first(mb::ValidityKind::Softening, "beam");
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->mode, 0);
  EXPECT_THAT(w->text, HasSubstr("body 'beam'"));
  EXPECT_THAT(w->text, HasSubstr("mode 1"));
  EXPECT_THAT(w->text, HasSubstr("t = 0"));
  EXPECT_THAT(w->text, HasSubstr("set geometric_stiffness: on"));
  // and with stiffening on, nothing to report
  r.stiffening = mb::TermChoice::On;
  const mb::System on = rotor(r);
  mb::ValidityMonitor mon_on(on, opt, 1);
  mon_on.check(mb::initial_state(on));
  EXPECT_EQ(mon_on.report().first(mb::ValidityKind::Softening, "beam"), nullptr);
}

// Kane, Ryan and Banerjee (1987): L = 10 m, rho A = 1.2 kg/m, EI = 14000 N m^2,
// omega(t) = (Os/T)[t - (T/2pi) sin(2pi t/T)], T = 15 s; peak tip deflection
// and the residual vibration after T against the stiffened linear reference.
TEST(GeometricStiffening, KaneRyanBanerjeeSpinUpMatchesTheStiffenedReference) {
  const double T = 15.0, t_end = 30.0;
  for (double Os : {4.0, 6.0, 10.0}) {
    rotbeam::SpinUpProfile profile;
    profile.Os = Os;
    profile.T = T;
    Rotor r;
    r.L = 10;
    r.rho = 1.2;
    r.EI = 14000;
    r.modes = 8;
    r.spin = [profile, T](double t) {
      const double w = 2 * M_PI / T;
      const double angle = t < T ? (profile.Os / T) * (0.5 * t * t + (std::cos(w * t) - 1) / (w * w))
                                 : (profile.Os / T) * (0.5 * T * T) + profile.Os * (t - T);
      return mb::JointMotion{Eigen::VectorXd::Constant(1, angle), Eigen::VectorXd::Constant(1, profile.rate(t)),
                             Eigen::VectorXd::Constant(1, profile.acceleration(t))};
    };
    const mb::System sys = rotor(r, t_end);
    const int b = sys.body_index("beam");
    ASSERT_TRUE(sys.bodies[b].geometric_stiffness) << sys.terms.text();
    std::vector<double> samples;
    for (int k = 1; k <= 3000; ++k) samples.push_back(0.01 * k);
    double peak = 0, residual = 0;
    mb::IntegratorOptions opt;
    opt.rtol = 1e-9;
    opt.atol = 1e-11;
    const mb::RunResult run = mb::integrate(sys, mb::initial_state(sys), t_end, opt, samples, [&](const mb::State& x) {
      const double v = mb::node_deflection(sys.bodies[b], 1, mb::eta(sys, x.q, b)).u.y();
      peak = std::max(peak, std::abs(v));
      if (x.t >= T) residual = std::max(residual, std::abs(v));
    });
    ASSERT_TRUE(run.complete) << run.message;
    const rotbeam::SpinUpResult ref = rotbeam::spin_up(reference_beam(r), profile, 8, 1e-3, t_end);
    EXPECT_NEAR(peak / ref.peak, 1.0, kSpinUpTolerance) << "Os = " << Os << ": engine " << peak << " m, reference "
                                                        << ref.peak << " m";
    EXPECT_NEAR(residual / ref.residual_amplitude, 1.0, kSpinUpTolerance)
        << "Os = " << Os << ": engine " << residual << " m, reference " << ref.residual_amplitude << " m";
    std::cout << "KRB Os = " << Os << ": peak " << peak << " m (reference " << ref.peak << "), residual " << residual
              << " m (reference " << ref.residual_amplitude << "), steps " << run.stats.steps << "\n";
  }
}

// Energy and angular momentum of a spinning flexible body with a tip body,
// stiffening, first- and second-order terms on, no loads: a rigid hub on a
// spherical joint at W (so the angular momentum about W is conserved), the
// beam clamped at its rim, a tip body locked at the tip, tumbling in 3D. The
// stiffening enters through a Lagrangian (body_inertia.hpp), so both
// quantities are conserved to the integrator's tolerance.
TEST(GeometricStiffening, SpinningBodyConservesEnergyAndMomentum) {
  mb::SystemSpec spec;
  std::vector<BeamMode> modes = cantilever(2, 1, 1.0);
  for (auto& m : cantilever(2, 2, 1.0)) modes.push_back(m);
  mb::BodySpec hub;
  hub.name = "hub";
  hub.data = mb::rigid_body_data("hub", 2.0, Vec3::Zero(), Eigen::Vector3d(0.3, 0.4, 0.5).asDiagonal(),
                                 {{"rim", Vec3(0.2, 0, 0)}});
  spec.bodies.push_back(hub);
  mb::BodySpec beam;
  beam.name = "beam";
  beam.data = stiffened_beam(modes, 1.0, 1.0, 1.0);
  beam.first_order = beam.second_order = beam.geometric_stiffness = mb::TermChoice::On;
  beam.eta0 = (Eigen::VectorXd(4) << 0.02, -0.01, 0.015, 0.01).finished();
  spec.bodies.push_back(beam);
  mb::BodySpec tip;
  tip.name = "tip_body";
  tip.data = mb::rigid_body_data("tip_body", 0.5, Vec3(0.05, 0, 0), 0.01 * Eigen::Matrix3d::Identity());
  spec.bodies.push_back(tip);
  mb::JointSpec ball;
  ball.name = "ball";
  ball.type = mb::JointType::Spherical;
  ball.child_body = "hub";
  ball.u0 = (Eigen::VectorXd(3) << 0.5, 1.0, 3.0).finished();
  spec.joints.push_back(ball);
  spec.joints.push_back(stiffcases::locked_joint("root", "hub", "rim", "beam"));
  spec.joints.push_back(stiffcases::locked_joint("lock", "beam", "tip", "tip_body"));
  const mb::System sys = mb::build_system(spec);
  mb::Workspace ws(sys);
  const mb::State x0 = mb::initial_state(sys);
  auto total = [&](const mb::State& x) {
    const mb::Energy e = mb::energy(sys, ws, x.t, x.q, x.u);
    return e.kinetic + e.strain + e.gravity;
  };
  const double E0 = total(x0);
  const Vec3 H0 = mb::momentum(sys, ws, x0.t, x0.q, x0.u).angular_W;
  double dE = 0, dH = 0;
  std::vector<double> samples;
  for (int k = 1; k <= 200; ++k) samples.push_back(0.05 * k);
  mb::IntegratorOptions opt;
  opt.rtol = 1e-11;
  opt.atol = 1e-13;
  const mb::RunResult run = mb::integrate(sys, x0, 10.0, opt, samples, [&](const mb::State& x) {
    dE = std::max(dE, std::abs(total(x) - E0) / std::abs(E0));
    dH = std::max(dH, (mb::momentum(sys, ws, x.t, x.q, x.u).angular_W - H0).norm() / H0.norm());
  });
  ASSERT_TRUE(run.complete) << run.message;
  EXPECT_LT(dE, kConservationTolerance);
  EXPECT_LT(dH, kConservationTolerance);
  std::cout << "energy drift " << dE << ", angular momentum drift " << dH << " over 10 s\n";
}

// Gravity stiffens through the potential, a frame acceleration through the
// inertia terms: two routes through the engine that the equivalence principle
// says must agree. A cantilever hanging in gravity g along +x (the tension
// rho g (L - x) raises its frequencies) against the same cantilever without
// gravity, its clamp accelerating at -g along x on a prescribed slider.
TEST(GeometricStiffening, HangingBeamEqualsTheAcceleratedOne) {
  const double g = 5.0;
  const auto modes = cantilever(6, 1, 1.0);
  auto model = [&](bool gravity) {
    mb::SystemSpec spec;
    if (gravity) spec.gravity_W = Vec3(g, 0, 0);
    mb::BodySpec beam;
    beam.name = "beam";
    beam.data = stiffened_beam(modes, 1.0, 1.0, 1.0);
    beam.geometric_stiffness = mb::TermChoice::On;
    spec.bodies.push_back(beam);
    mb::JointSpec j;
    j.name = "clamp";
    j.child_body = "beam";
    if (gravity) {
      j.type = mb::JointType::Locked;
    } else {
      j.translation_axes = {Vec3::UnitX()};
      j.prescribed = [g](double t) {
        return mb::JointMotion{Eigen::VectorXd::Constant(1, -0.5 * g * t * t), Eigen::VectorXd::Constant(1, -g * t),
                               Eigen::VectorXd::Constant(1, -g)};
      };
    }
    spec.joints.push_back(j);
    return mb::build_system(spec);
  };
  const Eigen::VectorXd hanging = engine_frequencies(model(true)), accelerated = engine_frequencies(model(false));
  const double w1 = std::pow(beam_root(Bc::Cantilever, 1), 2);
  EXPECT_GT(hanging(0), w1 * (1 + 1e-3));  // stiffened by the tension
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(accelerated(k) / hanging(k), 1.0, 1e-7) << "mode " << k + 1;
}

// Asking for stiffening from a file without load cases is an input error that
// names the body and says how to get them.
TEST(GeometricStiffening, OnWithoutLoadCasesNamesTheBodyAndTheFix) {
  mb::SystemSpec spec;
  mb::BodySpec beam;
  beam.name = "beam";
  beam.data = beam_data(cantilever(2, 1, 1.0), 1.0, 1.0, 1.0);
  beam.source = "beam.cantilever.h5";
  beam.geometric_stiffness = mb::TermChoice::On;
  spec.bodies.push_back(beam);
  mb::JointSpec clamp;
  clamp.name = "clamp";
  clamp.type = mb::JointType::Locked;
  clamp.child_body = "beam";
  spec.joints.push_back(clamp);
  try {
    mb::build_system(spec);
    FAIL() << "expected an InputError";
  } catch (const fmbd::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("body 'beam'"));
    EXPECT_THAT(e.what(), HasSubstr("beam.cantilever.h5 has no /geometric_stiffness"));
    EXPECT_THAT(e.what(), HasSubstr("geometric_stiffness: true"));
  }
}
