// Issue 14: the scene reader refuses what a careless or hostile user writes,
// naming the file, line and field, what was expected and what was found; and
// warns where the input is legal but suspicious. A table of edits of the
// shipped pendulum scene (meshes/scenes/pendulum.yaml).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "modes/modal_file.hpp"
#include "multibody/linearize.hpp"
#include "scene/scene.hpp"
#include "multibody/state.hpp"

namespace fmbd::multibody {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string pendulum() {
  std::ifstream in(std::string(FMBD_SOURCE_DIR) + "/meshes/scenes/pendulum.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string error_for(const std::string& text, const std::string& dir = ".") {
  try {
    parse_scene(text, "edited.yaml", dir);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

struct Edit {
  const char* name;
  const char* from;
  const char* to;
  const char* fragment;
};

class SceneTest : public ::testing::TestWithParam<Edit> {};

TEST_P(SceneTest, RefusedWithLineFieldAndValue) {
  std::string text = pendulum();
  const auto at = text.find(GetParam().from);
  ASSERT_NE(at, std::string::npos) << GetParam().from;
  text.replace(at, std::string(GetParam().from).size(), GetParam().to);
  EXPECT_THAT(error_for(text), HasSubstr(GetParam().fragment)) << GetParam().name;
}

INSTANTIATE_TEST_SUITE_P(
    Issue14, SceneTest,
    ::testing::Values(
        Edit{"interval_tiny", "interval: 0.01", "interval: 1e-12",
             "edited.yaml:26: output: interval 1e-12 over t_end 5: 5e+12 output samples exceed the limit of 10000000 "
             "(set FMBD_MAX_SAMPLES"},
        Edit{"t_end_inf", "t_end: 5", "t_end: .inf", "edited.yaml:24: t_end: expected a finite number"},
        Edit{"t_end_huge", "t_end: 5", "t_end: 1e308", "output samples exceed the limit"},
        Edit{"rtol_10", "rtol: 1.0e-10", "rtol: 10", "integrator: rtol: expected a relative tolerance in (0, 0.5]"},
        Edit{"max_steps_overflow", "atol: 1.0e-12}", "atol: 1.0e-12, max_steps: 1e30}",
             "integrator: max_steps: expected a whole number from 1 to 10000000000, found 1e+30"},
        Edit{"max_steps_fraction", "atol: 1.0e-12}", "atol: 1.0e-12, max_steps: 2.5}", "max_steps: expected a whole number from 1 to 10000000000, found 2.5"},
        Edit{"units", "units: SI", "units: furlongs", "edited.yaml:5: units: expected one of SI"},
        Edit{"duplicate_key", "    mass: 1.0\n", "    mass: 1.0\n    mass: 5.0\n",
             "edited.yaml:11: duplicate key 'mass' (first given at edited.yaml:10)"},
        Edit{"triangle", "inertia: [1.0e-6, 0.0833333333333333, 0.0833333333333333]", "inertia: [1, 1, 5]",
             "body 'bar': inertia: principal moments 1, 1, 5 violate the triangle inequality"},
        Edit{"body_name_path", "  - name: bar", "  - name: a/b", "bodies[0]: name: expected a name usable in a file name"},
        Edit{"joint_name_empty", "  - name: pivot", "  - name: \".\"", "joints[0]: name: expected a name usable"},
        Edit{"joint_axis_zero", "axis: [0, 0, 1]", "axis: [0, 0, 0]", "joint 'pivot': axis: expected a nonzero axis"},
        Edit{"centre_nan", "centre: [0.5, 0, 0]", "centre: [.nan, 0, 0]", "expected a finite number"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(SceneLimits, ShippedSceneAcceptedAndOverridesRechecked) {
  Scene sc = parse_scene(pendulum(), "pendulum.yaml", ".");
  EXPECT_NO_THROW(check_scene_limits(sc));
  sc.t_end = 1e308;  // mbrun -t 1e308
  try {
    check_scene_limits(sc);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("output samples exceed the limit"));
  }
  sc.t_end = INFINITY;  // mbrun -t inf
  EXPECT_THROW(check_scene_limits(sc), InputError);
}

TEST(SceneWarnings, CutoffBelowTheFirstModeSaysTheBodyIsRigid) {
  const fs::path dir = fs::temp_directory_path() / msg("fmbd-hostile-scene-", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  modes::ModalData d;
  d.units = "SI";
  d.body = "beam";
  d.mode_set = "pinned";
  d.generator = "hostile_scene_test";
  d.mass = 1.0;
  d.I_q = Eigen::Vector3d(0.01, 0.34, 0.34).asDiagonal();
  d.r_qc = modes::Vec3(0.5, 0, 0);
  d.frequency_hz = Eigen::Vector2d(2.0, 9.0);
  d.modal_mass = Eigen::MatrixXd::Identity(2, 2);
  d.modal_stiffness = (2 * M_PI * d.frequency_hz).array().square().matrix().asDiagonal();
  d.modal_damping = Eigen::MatrixXd::Zero(2, 2);
  d.alpha = d.h = Eigen::MatrixXd::Zero(2, 3);
  d.M.assign(2, modes::Mat3::Zero());
  d.Y.assign(2, std::vector<modes::Vec3>(2, modes::Vec3::Zero()));
  d.P.assign(2, std::vector<modes::Mat3>(2, modes::Mat3::Zero()));
  d.interfaces = {{"root", "inboard", 1, modes::Vec3::Zero(), Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Zero(2, 3)}};
  modes::write_modal_file((dir / "beam.h5").string(), d);
  const std::string scene =
      "units: SI\nbodies:\n  - {name: beam, type: flexible, modal_file: beam.h5, cutoff_hz: 1.0}\n"
      "joints:\n  - {name: pin, type: revolute, parent: world, child: beam, axis: [0, 0, 1]}\n";
  const Scene sc = parse_scene(scene, "flex.yaml", dir.string());
  std::string notes;
  for (const auto& n : sc.notes) notes += n + "\n";
  EXPECT_THAT(notes, HasSubstr("warning: flex.yaml:3: body beam: cutoff_hz 1 Hz is below the first mode"));
  EXPECT_THAT(notes, HasSubstr("the body is rigid"));
  fs::remove_all(dir);
}

// An inverted pendulum (the shipped bar turned up, q0 = 180 deg): the
// linearisation has omega^2 = -m g d / I_pivot < 0 and must say the mode is
// unstable, not report 0 Hz. Closed form: d = 0.5, I_pivot = 1/12 + 1/4 = 1/3.
TEST(LinearizeUnstable, InvertedPendulumIsReportedUnstable) {
  std::string text = pendulum();
  text.replace(text.find("q0: [5]"), 7, "q0: [180]");
  const Scene sc = parse_scene(text, "inverted.yaml", ".");
  const System sys = build_scene_system(sc);
  const Linearization lin = linearize(sys, initial_state(sys));
  ASSERT_EQ(lin.unstable.size(), 1u);
  const double expected = -1.0 * 9.81 * 0.5 / (1.0 / 3.0);
  EXPECT_NEAR(lin.omega2(lin.unstable[0]), expected, 1e-5 * std::abs(expected));
  EXPECT_EQ(lin.frequencies_hz(lin.unstable[0]), 0.0);
  // Hanging down it is stable: the same magnitude, positive.
  const Scene down = parse_scene(pendulum(), "pendulum.yaml", ".");
  const System sys_down = build_scene_system(down);
  const Linearization stable = linearize(sys_down, initial_state(sys_down));
  EXPECT_TRUE(stable.unstable.empty());
}

}  // namespace
}  // namespace fmbd::multibody
