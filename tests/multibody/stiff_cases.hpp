#pragma once
// The stiff and extreme cases of issue 7 item 2, built from closed-form beam
// modes (beam_modes.hpp): shared by the tests tests/multibody/stiff_*_test.cpp
// and the report writer tests/multibody/stiff_report.cpp, so that both run the same models.
#include <cmath>
#include <string>
#include <vector>

#include "beam_modes.hpp"
#include "beam_stiffening.hpp"
#include "multibody/profiles.hpp"
#include "scene/scene.hpp"
#include "multibody/system.hpp"

namespace stiffcases {

namespace mb = fmbd::multibody;
using beamtest::Bc;
using mb::Vec3;

inline mb::Profile profile_of(const mb::TimeProfile& p) {
  return [p](double t) { return p.value(t); };
}

inline mb::Scene scene_of(const mb::SystemSpec& spec, double t_end, const mb::IntegratorOptions& opt,
                          double interval, const std::string& name) {
  mb::Scene sc;
  sc.path = name;
  sc.spec = spec;
  sc.t_end = t_end;
  sc.integrator = opt;
  sc.output.interval = interval;
  mb::SignalSpec energy;
  energy.kind = mb::SignalSpec::Kind::Energy;
  sc.output.signals = {energy};
  return sc;
}

// ---------------------------------------------------------------- Example 1
/// The paper's Example 1 (rho = sigma = EI = 1): a beam pinned about z at
/// x = 0, NM planar modes of type `bc`, a smooth torque bump (versine,
/// amplitude `torque`, duration 0.5) on the pin.
inline mb::SystemSpec pinned_beam(Bc bc, int nm, double torque = 1.0) {
  mb::SystemSpec spec;
  mb::BodySpec b;
  b.name = "beam";
  b.data = beamtest::beam_data(beamtest::planar_modes(bc, nm), 1.0, 1.0, 1.0);
  spec.bodies.push_back(b);
  mb::JointSpec j;
  j.name = "pin";
  j.rotation_axes = {Vec3::UnitZ()};
  j.child_body = "beam";
  spec.joints.push_back(j);
  mb::TimeProfile p;
  p.shape = mb::ProfileShape::Versine;
  p.amplitude = torque;
  p.duration = 0.5;
  spec.joint_loads.push_back({"tau", "pin", Eigen::VectorXd::Ones(1), profile_of(p)});
  return spec;
}

/// HH^T / I0 of Eq. 31 (H_i = 2/lambda_i^2, I0 = 1/3): the paper's 0.9986 (NM 3), 0.9994 (NM 4).
inline double hh_over_i0(int nm) {
  double s = 0;
  for (int i = 1; i <= nm; ++i) s += 4 / std::pow(beamtest::beam_root(Bc::Cantilever, i), 4);
  return 3 * s;
}

/// cond(M) of Eq. 32 in closed form: M = [[I0, H], [H^T, I]] has NM - 1 unit
/// eigenvalues and the two of [[I0, |H|], [|H|, 1]].
inline double example1_condition(int nm) {
  const double I0 = 1.0 / 3.0, h2 = hh_over_i0(nm) * I0;
  const double m = 0.5 * (I0 + 1), r = std::sqrt(0.25 * (I0 - 1) * (I0 - 1) + h2);
  return (m + r) / (m - r);
}

// ---------------------------------------------------------------- SRMS-like arm
/// A planar SRMS-like arm: shoulder (revolute z, W) -> upper boom (flexible,
/// `nm` pinned-free modes) -> elbow (revolute z) -> lower boom (flexible) ->
/// wrist (revolute z) -> payload (rigid, a uniform block of length 0.25 along
/// x, mass = ratio * the arm's mass 2). Booms: rho = L = 1, EI = 1. Initial
/// angles and rates make the motion nontrivial; no loads or gravity, so energy is conserved.
inline mb::SystemSpec srms_like(double ratio, int nm = 2) {
  mb::SystemSpec spec;
  const double m_arm = 2.0, lp = 0.25, mp = ratio * m_arm;
  for (const char* n : {"upper", "lower"}) {
    mb::BodySpec b;
    b.name = n;
    b.data = beamtest::beam_data(beamtest::planar_modes(Bc::PinnedFree, nm), 1.0, 1.0, 1.0, 1e-3);
    b.eta0 = Eigen::VectorXd::Constant(nm, 0.002);
    spec.bodies.push_back(b);
  }
  mb::Mat3 Ip = mb::Mat3::Zero();
  Ip(0, 0) = mp * lp * lp / 6;  // square section lp/2 x lp/2: (b^2 + b^2)/12
  Ip(1, 1) = Ip(2, 2) = mp * lp * lp / 3 + mp * lp * lp / 48;
  mb::BodySpec p;
  p.name = "payload";
  p.data = mb::rigid_body_data("payload", mp, Vec3(0.5 * lp, 0, 0), Ip);
  spec.bodies.push_back(p);
  auto rev = [&](const std::string& name, const std::string& parent, const std::string& child, double q0, double u0) {
    mb::JointSpec j;
    j.name = name;
    j.rotation_axes = {Vec3::UnitZ()};
    j.parent_body = parent;
    j.parent_interface = parent.empty() ? "" : "tip";
    j.child_body = child;
    j.q0 = Eigen::VectorXd::Constant(1, q0);
    j.u0 = Eigen::VectorXd::Constant(1, u0);
    spec.joints.push_back(j);
  };
  rev("shoulder", "", "upper", 0.3, 0.2);
  rev("elbow", "upper", "lower", -0.8, -0.3);
  rev("wrist", "lower", "payload", 0.5, 0.4);
  return spec;
}

// ---------------------------------------------------------------- circular tube
/// A circular tube (rho = L = 1, EI = 1 in both planes, polar inertia 0.01)
/// on a two-axis joint (z then y) at W, with the first two cantilever
/// bending pairs (4 modes); pair k turned about x by angles[k]. Loads: versine
/// torques on both axes and an oblique tip force pulse. First-order terms on.
inline mb::SystemSpec tube(const std::vector<double>& angles) {
  std::vector<beamtest::BeamMode> modes;
  for (int k = 0; k < 2; ++k)
    for (int dir : {1, 2})
      modes.push_back({beamtest::Shape{Bc::Cantilever, beamtest::beam_root(Bc::Cantilever, k + 1), 1.0}, dir, angles[k]});
  mb::SystemSpec spec;
  spec.first_order = mb::TermChoice::On;
  spec.second_order = mb::TermChoice::On;
  mb::BodySpec b;
  b.name = "tube";
  b.data = beamtest::beam_data(modes, 1.0, 1.0, 1.0, 0.01);
  spec.bodies.push_back(b);
  mb::JointSpec j;
  j.name = "gimbal";
  j.rotation_axes = {Vec3::UnitZ(), Vec3::UnitY()};
  j.child_body = "tube";
  j.u0 = (Eigen::VectorXd(2) << 1.0, -0.7).finished();
  spec.joints.push_back(j);
  mb::TimeProfile bump;
  bump.shape = mb::ProfileShape::Versine;
  bump.duration = 0.4;
  bump.amplitude = 0.6;
  spec.joint_loads.push_back({"torques", "gimbal", (Eigen::VectorXd(2) << 1.0, 0.5).finished(), profile_of(bump)});
  mb::TimeProfile pulse;
  pulse.shape = mb::ProfileShape::HalfSine;
  pulse.start = 0.2;
  pulse.duration = 0.3;
  mb::NodeLoadSpec f;
  f.name = "push";
  f.body = "tube";
  f.interface = "tip";
  f.force = Vec3(0.05, 0.3, -0.4);
  f.frame = mb::LoadFrame::Body;
  f.profile = profile_of(pulse);
  spec.node_loads.push_back(f);
  return spec;
}

// ---------------------------------------------------------------- free body, long run
/// A free flexible body: a free-free beam (rho = L = 1, EI = 0.2, polar
/// inertia 0.02) with its first bending pair, tumbling (all six rates
/// nonzero), first-order terms on; no loads: energy is conserved.
inline mb::SystemSpec free_beam() {
  std::vector<beamtest::BeamMode> m;
  for (int dir : {1, 2}) m.push_back({beamtest::Shape{Bc::FreeFree, beamtest::beam_root(Bc::FreeFree, 1), 1.0}, dir});
  mb::SystemSpec spec;
  spec.first_order = mb::TermChoice::On;
  mb::BodySpec b;
  b.name = "beam";
  b.data = beamtest::beam_data(m, 1.0, 1.0, 0.2, 0.02);
  b.eta0 = (Eigen::VectorXd(2) << 0.02, -0.01).finished();
  b.eta_dot0 = (Eigen::VectorXd(2) << 0.002, 0.004).finished();
  spec.bodies.push_back(b);
  mb::JointSpec j;
  j.name = "free";
  j.type = mb::JointType::Free;
  j.child_body = "beam";
  j.u0 = (Eigen::VectorXd(6) << 0.2, 0.1, -0.1, 0.3, -0.2, 0.4).finished();
  spec.joints.push_back(j);
  return spec;
}
inline double free_beam_period() {
  return 2 * M_PI / (std::pow(beamtest::beam_root(Bc::FreeFree, 1), 2) * std::sqrt(0.2));
}

// ---------------------------------------------------------------- Kane et al. 1987
constexpr double kKaneL = 10, kKaneRhoA = 1.2, kKaneEI = 14000, kKaneT = 15;
/// First cantilever bending frequency lambda_1^2 sqrt(EI/(rho A L^4)) [rad/s].
inline double kane_omega1() {
  return std::pow(beamtest::beam_root(Bc::Cantilever, 1), 2) * std::sqrt(kKaneEI / (kKaneRhoA * std::pow(kKaneL, 4)));
}
/// The hub rate omega(t) = (Os/T)[t - (T/2pi) sin(2 pi t/T)] for t < T, Os after.
inline double kane_rate(double Os, double t) {
  return t < kKaneT ? Os / kKaneT * (t - kKaneT / (2 * M_PI) * std::sin(2 * M_PI * t / kKaneT)) : Os;
}
/// The beam (nm in-plane cantilever modes, root on the spin axis z), hub
/// rate prescribed by the spin_up profile. second_order On = the conventional
/// linear model that keeps the centrifugal softening but no geometric
/// stiffening; `stiffening` On adds the closed-form load cases of
/// beam_stiffening.hpp and keeps them (the consistent model of issue 11).
inline mb::SystemSpec kane_spin_up(double Os, int nm, mb::TermChoice second_order,
                                   mb::TermChoice stiffening = mb::TermChoice::Off) {
  mb::SystemSpec spec;
  spec.second_order = second_order;
  spec.geometric_stiffness = stiffening;
  mb::BodySpec b;
  b.name = "beam";
  const auto modes = beamtest::planar_modes(Bc::Cantilever, nm, kKaneL);
  auto data = beamtest::beam_data(modes, kKaneRhoA, kKaneL, kKaneEI);
  if (stiffening != mb::TermChoice::Off) beamtest::add_beam_geometric_stiffness(*data, modes, kKaneRhoA, kKaneL);
  b.data = data;
  spec.bodies.push_back(b);
  mb::JointSpec j;
  j.name = "hub";
  j.rotation_axes = {Vec3::UnitZ()};
  j.child_body = "beam";
  mb::TimeProfile p;
  p.shape = mb::ProfileShape::SpinUp;
  p.amplitude = Os;
  p.duration = kKaneT;
  j.prescribed = [p](double t) {
    mb::JointMotion m;
    m.q = Eigen::VectorXd::Constant(1, p.integral(t));
    m.v = Eigen::VectorXd::Constant(1, p.value(t));
    m.vdot = Eigen::VectorXd::Constant(1, p.rate(t));
    return m;
  };
  spec.joints.push_back(j);
  return spec;
}

// ---------------------------------------------------------------- rotating cantilever
/// A rigid hub on a revolute joint about z at W, its rate prescribed by
/// `spin`, carrying a uniform cantilever (nm closed-form modes bending in y,
/// dir 1: in the plane of rotation, lead-lag; or z, dir 2: flapwise) clamped
/// at radius `hub` along x, with the closed-form load cases of
/// beam_stiffening.hpp, and optionally a point-like tip body locked at the tip.
struct Rotor {
  double L = 1, rho = 1, EI = 1, hub = 0, tip_mass = 0;
  int dir = 1;
  int modes = 12;
  mb::TermChoice stiffening = mb::TermChoice::Auto;
  mb::PrescribedMotion spin;
};

inline mb::PrescribedMotion constant_spin(double W) {
  return [W](double t) {
    return mb::JointMotion{Eigen::VectorXd::Constant(1, W * t), Eigen::VectorXd::Constant(1, W), Eigen::VectorXd::Zero(1)};
  };
}

/// A locked joint from `parent`'s interface `itf` to `child`.
inline mb::JointSpec locked_joint(const std::string& name, const std::string& parent, const std::string& itf,
                                  const std::string& child) {
  mb::JointSpec j;
  j.name = name;
  j.type = mb::JointType::Locked;
  j.parent_body = parent;
  j.parent_interface = itf;
  j.child_body = child;
  return j;
}

inline mb::SystemSpec rotor_spec(const Rotor& r, double horizon = 0) {
  mb::SystemSpec spec;
  spec.horizon = horizon;
  mb::BodySpec hub;
  hub.name = "hub";
  hub.data = mb::rigid_body_data("hub", 1.0, Vec3::Zero(), Eigen::Matrix3d::Identity(), {{"rim", Vec3(r.hub, 0, 0)}});
  spec.bodies.push_back(hub);
  std::vector<beamtest::BeamMode> modes;
  for (int i = 1; i <= r.modes; ++i)
    modes.push_back({beamtest::Shape{Bc::Cantilever, beamtest::beam_root(Bc::Cantilever, i), r.L}, r.dir});
  auto data = beamtest::beam_data(modes, r.rho, r.L, r.EI, 0.0, 80);
  beamtest::add_beam_geometric_stiffness(*data, modes, r.rho, r.L, 80);
  mb::BodySpec beam;
  beam.name = "beam";
  beam.data = data;
  beam.geometric_stiffness = r.stiffening;
  spec.bodies.push_back(beam);
  mb::JointSpec spin;
  spin.name = "spin";
  spin.rotation_axes = {Vec3::UnitZ()};
  spin.child_body = "hub";
  spin.prescribed = r.spin;
  spec.joints.push_back(spin);
  spec.joints.push_back(locked_joint("root", "hub", "rim", "beam"));
  if (r.tip_mass > 0) {
    mb::BodySpec tip;
    tip.name = "tip_body";
    tip.data = mb::rigid_body_data("tip_body", r.tip_mass, Vec3::Zero(), 1e-9 * Eigen::Matrix3d::Identity());
    spec.bodies.push_back(tip);
    spec.joints.push_back(locked_joint("tip_lock", "beam", "tip", "tip_body"));
  }
  return spec;
}

// ---------------------------------------------------------------- clamped beam, static tip load
/// A cantilever (locked to W; rho = L = 1, EI = 1, 4 modes, 5% damping) under
/// a slowly ramped tip force F(t) = Fmax t / t_ramp along y: quasi-static
/// tip deflection F L^3 / (3 EI).
inline mb::SystemSpec clamped_beam(double Fmax, double t_ramp) {
  mb::SystemSpec spec;
  mb::BodySpec b;
  b.name = "beam";
  b.data = beamtest::beam_data(beamtest::planar_modes(Bc::Cantilever, 4), 1.0, 1.0, 1.0);
  b.damping_ratio = Eigen::VectorXd::Constant(4, 0.05);
  spec.bodies.push_back(b);
  mb::JointSpec j;
  j.name = "clamp";
  j.type = mb::JointType::Locked;
  j.child_body = "beam";
  spec.joints.push_back(j);
  mb::TimeProfile p;
  p.shape = mb::ProfileShape::Ramp;
  p.amplitude = 1;
  p.duration = t_ramp;
  mb::NodeLoadSpec f;
  f.name = "tip_force";
  f.body = "beam";
  f.interface = "tip";
  f.force = Vec3(0, Fmax, 0);
  f.profile = profile_of(p);
  spec.node_loads.push_back(f);
  return spec;
}

}  // namespace stiffcases
