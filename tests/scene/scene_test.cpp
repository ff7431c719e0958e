// Scene parsing (scene/scene.hpp) and time profiles (multibody/profiles.hpp).
// References: the profiles' closed forms written out here, finite differences
// and quadrature of the values (identities), the parallel-axis theorem, and
// Euler-angle round trips. Bad input: each error checked with HasSubstr.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "tests/multibody/beam_modes.hpp"
#include "core/so3.hpp"
#include "core/errors.hpp"
#include "modes/modal_file.hpp"
#include "multibody/profiles.hpp"
#include "scene/scene.hpp"
#include "scene/scene_overrides.hpp"

namespace mb = fmbd::multibody;
using ::testing::HasSubstr;

namespace {

constexpr double kClosedFormTolerance = 1e-12;    // relative to the amplitude
constexpr double kRateTolerance = 1e-5;           // central differences of the value, h = 1e-5
constexpr double kAccelTolerance = 1e-4;          // central differences of the rate, h = 1e-5
constexpr double kQuadratureTolerance = 1e-6;     // composite Simpson, 20000 panels, across kinks
constexpr double kRoundTripTolerance = 1e-12;     // radians

const double kDeg = M_PI / 180;

// The error message of parse_scene on `text` (empty when it parses).
std::string scene_error(const std::string& text, const std::string& dir = ".") {
  try {
    mb::parse_scene(text, "s.yaml", dir);
  } catch (const fmbd::InputError& e) {
    return e.what();
  }
  return "";
}

// `text` with its first `from` replaced by `to` (a failure when `from` is not in it).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "'" << from << "' is not in the scene text";
    return text;
  }
  return text.replace(at, from.size(), to);
}

// A folder with a 3-mode pinned-free beam modal file (units "nondimensional").
std::string modal_folder() {
  static std::string dir;
  if (dir.empty()) {
    dir = (std::filesystem::temp_directory_path() / ("scene_test_" + std::to_string(::getpid()))).string();
    std::filesystem::create_directories(dir);
    auto d = beamtest::beam_data(beamtest::planar_modes(beamtest::Bc::PinnedFree, 3), 1.0, 1.0, 1.0, 1e-3);
    fmbd::modes::write_modal_file(dir + "/beam.h5", *d);
  }
  return dir;
}

const char* kPendulum = R"(units: SI
gravity: [0, -9.81, 0]
bodies:
  - name: bar
    type: rigid
    mass: 2.0
    centre: [0.5, 0, 0]
    inertia: [0.1, 0.2, 0.25]   # a real body: principal moments obey the triangle inequality
    interfaces: {tip: [1, 0, 0]}
joints:
  - {name: pivot, type: revolute, parent: world, child: bar, axis: [0, 0, 2], q0: [30], u0: [90]}
loads:
  - {name: tau, joint: pivot, profile: {type: pulse, amplitude: 3, start: 0.1, duration: 0.2}}
  - {name: push, body: bar, interface: tip, force: [0, 1, 0], frame: body}
integrator: {method: arkode-erk, rtol: 1.0e-7, atol: 1.0e-9, max_steps: 500}
t_end: 2.5
output: {interval: 0.05, euler: "321", signals: [joints, energy, {body: bar, interface: tip}]}
)";

const char* kFlexible = R"(units: nondimensional
bodies:
  - {name: beam, type: flexible, modal_file: beam.h5, modes: 2, damping: 0.02, eta0: [0.1, 0]}
joints:
  - {name: pin, type: revolute, parent: world, child: beam, axis: [0, 0, 1]}
)";

}  // namespace

// ------------------------------------------------------------------ profiles

TEST(Profiles, ClosedFormValues) {
  const double A = 2.5;
  auto make = [&](mb::ProfileShape s, double start, double dur) {
    mb::TimeProfile p;
    p.shape = s;
    p.amplitude = A;
    p.start = start;
    p.duration = dur;
    return p;
  };
  const double tol = kClosedFormTolerance * A;
  const auto pulse = make(mb::ProfileShape::Pulse, 1, 0.5);
  EXPECT_EQ(pulse.value(0.99), 0);
  EXPECT_NEAR(pulse.value(1.2), A, tol);
  EXPECT_EQ(pulse.value(1.5), 0);
  EXPECT_NEAR(pulse.integral(3), A * 0.5, tol);
  const auto ramp = make(mb::ProfileShape::Ramp, 1, 2);
  EXPECT_NEAR(ramp.value(2), A / 2, tol);
  EXPECT_NEAR(ramp.value(5), A, tol);
  EXPECT_NEAR(ramp.integral(5), A * (1.0 + 2.0), tol);  // A d/2 + A (t - s - d)
  const auto half = make(mb::ProfileShape::HalfSine, 0.5, 1);
  EXPECT_NEAR(half.value(1.0), A, tol);
  EXPECT_NEAR(half.integral(2), 2 * A / M_PI, tol);
  const auto vers = make(mb::ProfileShape::Versine, 0, 2);
  EXPECT_NEAR(vers.value(1), A, tol);
  EXPECT_NEAR(vers.integral(3), A, tol);  // mean A/2 over d = 2
  // spin-up: omega(t) = (W/T)[t - (T/2pi) sin(2 pi t/T)], W after T; angle W T/2 at T
  const double T = 4;
  const auto spin = make(mb::ProfileShape::SpinUp, 0, T);
  const double t = 1.3;
  EXPECT_NEAR(spin.value(t), A / T * (t - T / (2 * M_PI) * std::sin(2 * M_PI * t / T)), tol);
  EXPECT_NEAR(spin.value(T), A, tol);
  EXPECT_NEAR(spin.rate(T / 2), 2 * A / T, tol);  // (W/T)(1 - cos pi)
  EXPECT_NEAR(spin.integral(T), A * T / 2, tol);
  EXPECT_NEAR(spin.integral(T + 1), A * T / 2 + A, tol);
  mb::TimeProfile sine;
  sine.shape = mb::ProfileShape::Sine;
  sine.amplitude = A;
  sine.frequency_hz = 2;
  sine.phase = M_PI / 6;
  sine.offset = 0.5;
  EXPECT_NEAR(sine.value(0), 0.5 + A * 0.5, tol);
  EXPECT_NEAR(sine.integral(0.5), 0.5 * 0.5, tol);  // a whole period of the sine
  mb::TimeProfile pl;
  pl.shape = mb::ProfileShape::PiecewiseLinear;
  pl.points = {{0, 0}, {1, 2}, {3, -2}};
  EXPECT_NEAR(pl.value(0.5), 1, tol);
  EXPECT_NEAR(pl.value(2), 0, tol);
  EXPECT_NEAR(pl.value(10), -2, tol);
  EXPECT_NEAR(pl.integral(3), 1.0 + 0.0, tol);  // triangle 1, then +1 and -1 over [1, 3]
}

TEST(Profiles, DerivativesAndIntegralsAgreeWithTheValues) {
  std::vector<mb::TimeProfile> ps;
  for (auto s : {mb::ProfileShape::Ramp, mb::ProfileShape::Sine, mb::ProfileShape::HalfSine, mb::ProfileShape::Versine,
                 mb::ProfileShape::SpinUp, mb::ProfileShape::PiecewiseLinear, mb::ProfileShape::Constant}) {
    mb::TimeProfile p;
    p.shape = s;
    p.amplitude = 1.7;
    p.start = 0.3;
    p.duration = 1.1;
    p.frequency_hz = 0.8;
    p.phase = 0.4;
    p.offset = -0.2;
    p.points = {{-1, 1}, {0.5, 2}, {1.2, -1}};
    ps.push_back(p);
  }
  const double h = 1e-5;
  for (const auto& p : ps) {
    SCOPED_TRACE(p.describe());
    for (double t : {0.1, 0.7, 1.05, 2.3}) {  // away from the kinks
      EXPECT_NEAR(p.rate(t), (p.value(t + h) - p.value(t - h)) / (2 * h), kRateTolerance) << "t = " << t;
      EXPECT_NEAR(p.accel(t), (p.rate(t + h) - p.rate(t - h)) / (2 * h), kAccelTolerance) << "t = " << t;
      // Simpson's rule on [0, t]
      const int n = 20000;
      double s = p.value(0) + p.value(t);
      for (int k = 1; k < n; ++k) s += (k % 2 ? 4 : 2) * p.value(t * k / n);
      EXPECT_NEAR(p.integral(t), s * t / (3 * n), kQuadratureTolerance) << "t = " << t;
    }
  }
}

TEST(Profiles, BadParameters) {
  mb::TimeProfile p;
  p.shape = mb::ProfileShape::Pulse;
  try {
    mb::validate_profile(p, "load 'x'");
    FAIL() << "expected an error";
  } catch (const fmbd::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("duration > 0"));
  }
  EXPECT_THROW(mb::profile_shape_from_name("square"), fmbd::InputError);
}

// -------------------------------------------------------------- Euler angles

TEST(Euler, RoundTrip) {
  const Eigen::Vector3d a(0.3, -0.7, 1.9);
  for (std::string seq : {"123", "321", "231", "312", "132", "213"}) {
    const Eigen::Matrix3d R = fmbd::core::euler_to_rotation(seq, a);
    EXPECT_LT((fmbd::core::rotation_to_euler(seq, R) - a).norm(), kRoundTripTolerance) << seq;
  }
  const Eigen::Vector3d b(0.3, 0.7, -1.9);  // proper Euler: middle angle in [0, pi]
  for (std::string seq : {"313", "121", "232", "131", "212", "323"}) {
    const Eigen::Matrix3d R = fmbd::core::euler_to_rotation(seq, b);
    EXPECT_LT((fmbd::core::rotation_to_euler(seq, R) - b).norm(), kRoundTripTolerance) << seq;
  }
  // "321": yaw about z first
  const Eigen::Matrix3d Rz = fmbd::core::euler_to_rotation("321", Eigen::Vector3d(0.5, 0, 0));
  EXPECT_NEAR(Rz(1, 0), std::sin(0.5), kRoundTripTolerance);
  EXPECT_THROW(fmbd::core::euler_sequence_axes("112", "x"), fmbd::InputError);
}

// ------------------------------------------------------------- good scenes

TEST(Scene, RigidPendulum) {
  const mb::Scene sc = mb::parse_scene(kPendulum, "s.yaml", ".");
  ASSERT_EQ(sc.spec.bodies.size(), 1u);
  const auto& d = *sc.spec.bodies[0].data;
  EXPECT_EQ(d.mass, 2.0);
  // parallel axes: I_q = I_c + m (|c|^2 1 - c c^T), c = (0.5, 0, 0)
  EXPECT_NEAR(d.I_q(0, 0), 0.1, 1e-15);
  EXPECT_NEAR(d.I_q(1, 1), 0.2 + 2.0 * 0.25, 1e-15);
  EXPECT_NEAR(d.I_q(2, 2), 0.25 + 2.0 * 0.25, 1e-15);
  ASSERT_EQ(d.interfaces.size(), 2u);
  EXPECT_EQ(d.interfaces[1].name, "tip");
  EXPECT_EQ(d.interfaces[1].position, Eigen::Vector3d(1, 0, 0));
  const auto& j = sc.spec.joints[0];
  EXPECT_EQ(j.type, mb::JointType::Axes);
  ASSERT_EQ(j.rotation_axes.size(), 1u);
  EXPECT_NEAR(j.q0(0), 30 * kDeg, 1e-15);  // degrees in the file
  EXPECT_NEAR(j.u0(0), 90 * kDeg, 1e-15);
  EXPECT_EQ(sc.spec.gravity_W, Eigen::Vector3d(0, -9.81, 0));
  ASSERT_EQ(sc.spec.joint_loads.size(), 1u);
  EXPECT_EQ(sc.spec.joint_loads[0].profile(0.2), 3.0);
  EXPECT_EQ(sc.spec.joint_loads[0].profile(0.35), 0.0);
  ASSERT_EQ(sc.spec.node_loads.size(), 1u);
  EXPECT_EQ(sc.spec.node_loads[0].frame, mb::LoadFrame::Body);
  EXPECT_EQ(sc.spec.node_loads[0].profile(7.0), 1.0);  // default: constant 1
  EXPECT_EQ(sc.integrator.method, mb::Method::ArkodeErk);
  EXPECT_EQ(sc.integrator.rtol, 1e-7);
  EXPECT_EQ(sc.integrator.max_steps, 500);
  EXPECT_EQ(sc.t_end, 2.5);
  EXPECT_EQ(sc.output.interval, 0.05);
  ASSERT_EQ(sc.output.signals.size(), 3u);
  EXPECT_EQ(sc.output.signals[2].kind, mb::SignalSpec::Kind::Node);
  EXPECT_EQ(sc.output.signals[2].euler, "321");
  const mb::System sys = mb::build_scene_system(sc);
  EXPECT_EQ(sys.nv(), 1);
}

TEST(Scene, FlexibleBodyAndJointKinds) {
  const std::string dir = modal_folder();
  mb::Scene sc = mb::parse_scene(kFlexible, "s.yaml", dir);
  ASSERT_EQ(sc.spec.bodies.size(), 1u);
  const auto& b = sc.spec.bodies[0];
  EXPECT_EQ(b.modes_kept, 2);
  ASSERT_TRUE(b.damping_ratio.has_value());
  EXPECT_EQ(b.damping_ratio->size(), 2);
  EXPECT_EQ(b.eta0.size(), 2);
  // cutoff between the 2nd and 3rd pinned-free frequencies keeps 2
  const double f2 = b.data->frequency_hz(1), f3 = b.data->frequency_hz(2);
  std::string cut = kFlexible;
  cut.replace(cut.find("modes: 2"), 8, "cutoff_hz: " + std::to_string(0.5 * (f2 + f3)));
  EXPECT_EQ(mb::parse_scene(cut, "s.yaml", dir).spec.bodies[0].modes_kept, 2);
  EXPECT_EQ(mb::build_scene_system(sc).nv(), 3);

  const char* kinds = R"(units: SI
bodies:
  - {name: a, type: rigid, mass: 1, inertia: [1, 1, 1], interfaces: {end: [1, 0, 0]}}
  - {name: b, type: rigid, mass: 1, inertia_q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], interfaces: {end: [1, 0, 0]}}
  - {name: c, type: rigid, mass: 1, inertia: [1, 1, 1], interfaces: {end: [1, 0, 0]}}
  - {name: d, type: rigid, mass: 1, inertia: [1, 1, 1]}
  - {name: e, type: rigid, mass: 1, inertia: [1, 1, 1]}
joints:
  - {name: j1, type: free, child: a, position0: [1, 2, 3], orientation0: {sequence: "321", angles: [90, 0, 0]}, angular_velocity0: [0, 0, 180]}
  - {name: j2, type: spherical, parent: a, interface: end, child: b, quaternion0: [2, 0, 0, 0]}
  - {name: j3, type: euler, parent: b, interface: end, child: c, sequence: "321", q0: [10, 20, 30]}
  - {name: j4, type: translation, parent: c, interface: end, child: d, translations: [[1, 0, 0], [0, 1, 0]]}
  - name: j5
    type: revolute
    parent: c
    interface: end
    child: e
    axis: [0, 0, 1]
    prescribed: {rate: {type: spin_up, amplitude: 360, duration: 2}}
)";
  const mb::Scene k = mb::parse_scene(kinds, "s.yaml", ".");
  const auto& j = k.spec.joints;
  EXPECT_EQ(j[0].type, mb::JointType::Free);
  ASSERT_EQ(j[0].q0.size(), 7);
  EXPECT_NEAR(j[0].q0(3), std::cos(M_PI / 4), 1e-15);  // 90 deg about z: w = cos 45
  EXPECT_NEAR(j[0].q0(6), std::sin(M_PI / 4), 1e-15);
  EXPECT_NEAR(j[0].u0(5), M_PI, 1e-15);
  EXPECT_EQ(j[1].type, mb::JointType::Spherical);
  EXPECT_NEAR(j[1].q0(0), 1.0, 1e-15);  // normalised
  ASSERT_EQ(j[2].rotation_axes.size(), 3u);
  EXPECT_EQ(j[2].rotation_axes[0], Eigen::Vector3d::UnitZ());
  EXPECT_EQ(j[2].rotation_axes[2], Eigen::Vector3d::UnitX());
  EXPECT_NEAR(j[2].q0(2), 30 * kDeg, 1e-15);
  EXPECT_EQ(j[3].translation_axes.size(), 2u);
  // prescribed spin-up, by rate: angle W T/2 at T, rate W, in radians
  ASSERT_TRUE(j[4].prescribed);
  const mb::JointMotion m = j[4].prescribed(2.0);
  EXPECT_NEAR(m.q(0), 2 * M_PI * 2 / 2, 1e-12);
  EXPECT_NEAR(m.v(0), 2 * M_PI, 1e-12);
  // acceleration d omega/dt = (W/T)(1 - cos(2 pi t/T)): 2 W/T at T/2, W/T at T/4
  EXPECT_NEAR(j[4].prescribed(1.0).vdot(0), 2 * (2 * M_PI) / 2, 1e-12);
  EXPECT_NEAR(j[4].prescribed(0.5).vdot(0), (2 * M_PI) / 2, 1e-12);
  const mb::System sys = mb::build_scene_system(k);
  EXPECT_EQ(sys.nv(), 6 + 3 + 3 + 2 + 1);
}

// Parse, then resolve (issue 16 item 2): parsing reads no modal file; the
// resolve step reads them, and its errors point at the scene's lines.
TEST(Scene, ParsingReadsNoModalFileResolvingDoes) {
  const std::string dir = modal_folder();
  std::string missing = kFlexible;
  missing.replace(missing.find("beam.h5"), 7, "nothere.h5");
  mb::Scene parsed = mb::parse_scene_text(missing, "s.yaml");  // no modal file is opened
  EXPECT_FALSE(parsed.resolved);
  ASSERT_EQ(parsed.flexible.size(), 1u);
  EXPECT_EQ(parsed.flexible[0].modal_file.value, "nothere.h5");
  EXPECT_EQ(parsed.spec.bodies[0].data, nullptr);
  const int line = parsed.flexible[0].modal_file.line0 + 1;
  try {
    mb::resolve_scene(parsed, dir);
    ADD_FAILURE() << "resolving a scene whose modal file is missing succeeded";
  } catch (const fmbd::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("s.yaml:" + std::to_string(line) + ": body 'beam': modal_file"));
    EXPECT_THAT(e.what(), HasSubstr("nothere.h5"));
  }
  // The same scene resolved from the folder that holds the file equals parse_scene's.
  mb::Scene sc = mb::parse_scene_text(kFlexible, "s.yaml");
  mb::resolve_scene(sc, dir);
  const mb::Scene once = mb::parse_scene(kFlexible, "s.yaml", dir);
  EXPECT_EQ(sc.spec.bodies[0].modes_kept, once.spec.bodies[0].modes_kept);
  EXPECT_EQ(sc.spec.bodies[0].data->frequency_hz, once.spec.bodies[0].data->frequency_hz);
  EXPECT_EQ(sc.notes, once.notes);
  // A flexible body's interfaces are known only from its modal file: a wrong
  // one parses and is refused when resolved, at the joint's line.
  std::string itf = kFlexible;
  const size_t at = itf.find("joints:");
  itf.insert(itf.find('\n', at) + 1,
             "  - {name: weld, type: locked, parent: beam, interface: nowhere, child: tip}\n");
  itf.insert(itf.find("joints:"), "  - {name: tip, type: rigid, mass: 1, inertia: [1, 1, 1]}\n");
  EXPECT_FALSE(mb::parse_scene_text(itf, "s.yaml").resolved);  // parses: beam's interfaces are not known yet
  EXPECT_THAT(scene_error(itf, dir), HasSubstr("joint 'weld': interface: body 'beam' has no interface 'nowhere' (it has: "));
  EXPECT_THAT(scene_error(replaced(kFlexible, "modes: 2", "modes: 4294967296"), dir),
              HasSubstr("modes: expected a count below 2^31, found 4294967296"));
}

// --------------------------------------------------------------- bad input

TEST(SceneErrors, UnknownFieldNamesFieldAndLine) {
  std::string s = kPendulum;
  s.replace(s.find("    mass: 2.0"), 13, "    mas: 2.0");
  const std::string e = scene_error(s);
  EXPECT_THAT(e, HasSubstr("s.yaml:6:"));
  EXPECT_THAT(e, HasSubstr("unknown field 'mas'"));
  EXPECT_THAT(scene_error(std::string(kPendulum) + "t_ned: 3\n"), HasSubstr("unknown field 't_ned'"));
  EXPECT_THAT(scene_error(replaced(kPendulum, "axis: [0, 0, 2]", "axes: [0, 0, 2]")),
              HasSubstr("unknown field 'axes' for a revolute joint"));
  EXPECT_THAT(scene_error(replaced(kPendulum, "duration: 0.2", "duraton: 0.2")), HasSubstr("unknown field 'duraton'"));
}

TEST(SceneErrors, UnknownBodyOrInterfaceInAJoint) {
  const char* base = R"(units: SI
bodies:
  - {name: a, type: rigid, mass: 1, inertia: [1, 1, 1], interfaces: {end: [1, 0, 0]}}
  - {name: b, type: rigid, mass: 1, inertia: [1, 1, 1]}
joints:
  - {name: j1, type: revolute, child: a, axis: [0, 0, 1]}
  - {name: j2, type: revolute, parent: PARENT, interface: IFACE, child: b, axis: [0, 0, 1]}
)";
  auto with = [&](const std::string& parent, const std::string& iface) {
    std::string s = base;
    s.replace(s.find("PARENT"), 6, parent);
    s.replace(s.find("IFACE"), 5, iface);
    return scene_error(s);
  };
  EXPECT_EQ(with("a", "end"), "");
  const std::string e1 = with("c", "end");
  EXPECT_THAT(e1, HasSubstr("s.yaml:7:"));
  EXPECT_THAT(e1, HasSubstr("unknown body 'c'"));
  const std::string e2 = with("a", "middle");
  EXPECT_THAT(e2, HasSubstr("s.yaml:7:"));
  EXPECT_THAT(e2, HasSubstr("has no interface 'middle'"));
  EXPECT_THAT(e2, HasSubstr("end"));  // lists what it has
}

TEST(SceneErrors, LoopInTheTree) {
  const char* s = R"(units: SI
bodies:
  - {name: a, type: rigid, mass: 1, inertia: [1, 1, 1], interfaces: {end: [1, 0, 0]}}
  - {name: b, type: rigid, mass: 1, inertia: [1, 1, 1], interfaces: {end: [1, 0, 0]}}
joints:
  - {name: j1, type: revolute, parent: b, interface: end, child: a, axis: [0, 0, 1]}
  - {name: j2, type: revolute, parent: a, interface: end, child: b, axis: [0, 0, 1]}
)";
  const std::string e = scene_error(s);
  EXPECT_THAT(e, HasSubstr("s.yaml:6:"));
  EXPECT_THAT(e, HasSubstr("loop in the tree"));
  const char* twice = R"(units: SI
bodies:
  - {name: a, type: rigid, mass: 1, inertia: [1, 1, 1]}
joints:
  - {name: j1, type: revolute, child: a, axis: [0, 0, 1]}
  - {name: j2, type: locked, child: a}
)";
  EXPECT_THAT(scene_error(twice), HasSubstr("already has inboard joint 'j1'"));
  const char* orphan = R"(units: SI
bodies:
  - {name: a, type: rigid, mass: 1, inertia: [1, 1, 1]}
  - {name: b, type: rigid, mass: 1, inertia: [1, 1, 1]}
joints:
  - {name: j1, type: revolute, child: a, axis: [0, 0, 1]}
)";
  EXPECT_THAT(scene_error(orphan), HasSubstr("s.yaml:4: body 'b': no joint has it as child"));
}

TEST(SceneErrors, UnitsAndModes) {
  const std::string dir = modal_folder();
  std::string units = kFlexible;
  units.replace(units.find("nondimensional"), 14, "SI");
  const std::string e = scene_error(units, dir);
  EXPECT_THAT(e, HasSubstr("s.yaml:3:"));
  EXPECT_THAT(e, HasSubstr("units 'nondimensional'"));
  EXPECT_THAT(e, HasSubstr("units 'SI'"));
  std::string many = kFlexible;
  many.replace(many.find("modes: 2"), 8, "modes: 5");
  const std::string e2 = scene_error(many, dir);
  EXPECT_THAT(e2, HasSubstr("modes: 5 asked for"));
  EXPECT_THAT(e2, HasSubstr("has only 3 modes"));
  EXPECT_THAT(scene_error(replaced(kFlexible, "eta0: [0.1, 0]", "eta0: [0.1]"), dir),
              HasSubstr("expected 2 numbers, found a list of 1"));
  EXPECT_THAT(scene_error(replaced(kFlexible, "beam.h5", "nothere.h5"), dir), HasSubstr("nothere.h5"));
}

TEST(SceneErrors, ValuesAndNames) {
  EXPECT_THAT(scene_error(replaced(kPendulum, "mass: 2.0", "mass: two")),
              HasSubstr("mass: expected a number, found 'two'"));
  EXPECT_THAT(scene_error(replaced(kPendulum, "mass: 2.0", "mass: -1")), HasSubstr("expected a positive number"));
  EXPECT_THAT(scene_error(replaced(kPendulum, "mass: 2.0", "mass: .nan")), HasSubstr("finite"));
  EXPECT_THAT(scene_error(replaced(kPendulum, "type: revolute", "type: hinge")),
              HasSubstr("type: expected one of locked, revolute"));
  EXPECT_THAT(scene_error(replaced(kPendulum, "type: pulse", "type: square")), HasSubstr("found 'square'"));
  EXPECT_THAT(scene_error(replaced(kPendulum, "arkode-erk", "rk45")), HasSubstr("found 'rk45'"));
  EXPECT_THAT(scene_error(replaced(kPendulum, "euler: \"321\"", "euler: \"331\"")), HasSubstr("Euler sequence"));
  EXPECT_THAT(scene_error(replaced(kPendulum, "joint: pivot,", "joint: pivt,")), HasSubstr("unknown joint 'pivt'"));
  EXPECT_THAT(scene_error(replaced(kPendulum, "{body: bar, interface: tip}", "{body: bar, interface: top}")),
              HasSubstr("has no interface 'top'"));
  EXPECT_THAT(scene_error("units: SI\njoints: []\n"), HasSubstr("missing field 'bodies'"));
  EXPECT_THAT(scene_error("units: [SI\n"), HasSubstr("not valid YAML"));
}

TEST(SceneErrors, IntegratorJacobian) {
  const std::string head = std::string(kPendulum).substr(0, std::string(kPendulum).find("integrator:"));
  const std::string tail = std::string(kPendulum).substr(std::string(kPendulum).find("t_end:"));
  auto with = [&](const std::string& integrator) { return head + "integrator: " + integrator + "\n" + tail; };
  EXPECT_EQ(mb::parse_scene(with("{method: cvode-bdf}"), "s.yaml", ".").integrator.jacobian, mb::Jacobian::Modal);
  EXPECT_EQ(mb::parse_scene(with("{method: fixed-dirk, step: 0.01, jacobian: difference-quotient}"), "s.yaml", ".")
                .integrator.jacobian,
            mb::Jacobian::DifferenceQuotient);
  const std::string bad = scene_error(with("{method: cvode-bdf, jacobian: exact}"));
  EXPECT_THAT(bad, HasSubstr("s.yaml:15:"));
  EXPECT_THAT(bad, HasSubstr("jacobian: expected modal or difference-quotient, found 'exact'"));
  const std::string explicit_method = scene_error(with("{method: arkode-erk, jacobian: modal}"));
  EXPECT_THAT(explicit_method, HasSubstr("s.yaml:15:"));
  EXPECT_THAT(explicit_method, HasSubstr("arkode-erk is explicit and uses no Jacobian"));
}

// The source map (issue 16 item 3): what only the engine checks (here made
// wrong after parsing, as an override or a program could) comes back as an
// InputError naming the part's kind and name, and the scene puts the line of
// that joint, load or body in front of it.
TEST(SceneErrors, EngineErrorsPointAtTheirLines) {
  const mb::Scene good = mb::parse_scene(kPendulum, "s.yaml", ".");
  auto engine_error = [](const mb::Scene& sc) -> std::pair<std::string, fmbd::ErrorSubject> {
    try {
      mb::build_scene_system(sc);
    } catch (const fmbd::InputError& e) {
      return {e.what(), e.subject()};
    }
    return {"", {}};
  };
  EXPECT_EQ(engine_error(good).first, "");

  mb::Scene q0 = good;
  q0.spec.joints.at(0).q0 = Eigen::VectorXd::Zero(3);
  const auto [m1, s1] = engine_error(q0);
  EXPECT_THAT(m1, HasSubstr("s.yaml:11: joint 'pivot': q0: expected 1 values, found 3"));
  EXPECT_EQ(s1.kind, "joint");
  EXPECT_EQ(s1.name, "pivot");

  mb::Scene load = good;
  load.spec.node_loads.at(0).interface = "elbow";
  const auto [m2, s2] = engine_error(load);
  EXPECT_THAT(m2, HasSubstr("s.yaml:14: load 'push': body 'bar' has no interface 'elbow'"));
  EXPECT_EQ(s2.kind, "load");

  mb::Scene body = good;
  body.spec.units = "nondimensional";
  auto data = std::make_shared<fmbd::modes::ModalData>(*body.spec.bodies.at(0).data);
  data->units = "SI";
  body.spec.bodies.at(0).data = data;
  const auto [m3, s3] = engine_error(body);
  EXPECT_THAT(m3, HasSubstr("s.yaml:4: body 'bar': "));
  EXPECT_THAT(m3, HasSubstr("units 'SI' differ from the scene's 'nondimensional'"));
  EXPECT_EQ(s3.name, "bar");
}

// SceneOverrides (scene/scene_overrides.hpp): a cut changes the kept mode
// count, and every per-mode vector follows it: cut to the new count, a repeated
// value (the scalar damping 0.02) extended, distinct values refused; the count
// is checked against the file, as the scene's own `modes` is.
TEST(SceneOverrides, CutCarriesPerModeData) {
  const std::string dir = modal_folder();
  mb::Scene sc = mb::parse_scene(kFlexible, "s.yaml", dir);
  ASSERT_EQ(sc.spec.bodies[0].modes_kept, 2);
  mb::SceneOverrides one;
  one.bodies["beam"].cut = fmbd::modes::CutRequest::modes(1);
  mb::apply_overrides(sc, one);
  const mb::BodySpec& b = sc.spec.bodies[0];
  EXPECT_EQ(b.modes_kept, 1);
  ASSERT_EQ(b.eta0.size(), 1);
  EXPECT_EQ(b.eta0(0), 0.1);
  ASSERT_TRUE(b.damping_ratio.has_value());
  EXPECT_EQ(b.damping_ratio->size(), 1);

  mb::Scene up = mb::parse_scene(kFlexible, "s.yaml", dir);
  mb::SceneOverrides three;
  three.cut_all = fmbd::modes::CutRequest::modes(3);
  std::string e;
  try {
    mb::apply_overrides(up, three);
  } catch (const fmbd::InputError& x) {
    e = x.what();
  }
  // eta0 = [0.1, 0] has two distinct values: no third can be made up.
  EXPECT_THAT(e, HasSubstr("body 'beam': eta0: the scene gives 2 values"));

  std::string no_eta = kFlexible;
  no_eta.replace(no_eta.find(", eta0: [0.1, 0]"), 16, "");
  mb::Scene ok = mb::parse_scene(no_eta, "s.yaml", dir);
  mb::apply_overrides(ok, three);
  EXPECT_EQ(ok.spec.bodies[0].modes_kept, 3);
  ASSERT_TRUE(ok.spec.bodies[0].damping_ratio.has_value());
  EXPECT_EQ(*ok.spec.bodies[0].damping_ratio, Eigen::VectorXd::Constant(3, 0.02));
  EXPECT_NO_THROW(mb::build_scene_system(ok));  // the engine takes the carried data

  mb::SceneOverrides many;
  many.bodies["beam"].cut = fmbd::modes::CutRequest::modes(5);
  try {
    mb::apply_overrides(ok, many);
    ADD_FAILURE() << "5 modes of a 3-mode file accepted";
  } catch (const fmbd::InputError& x) {
    EXPECT_THAT(x.what(), HasSubstr("modes: 5 asked for, but"));
    EXPECT_THAT(x.what(), HasSubstr("has only 3 modes"));
  }
}
