// The run layer and the mbrun program (scene/run.hpp, output.hpp, tools/mbrun.cpp).
// References: the compound pendulum's small-amplitude period 2 pi sqrt(I/(m g d))
// (closed form); the modal file's own pinned-free frequencies for a pinned
// beam with pinned-free modes (rigid and modal equations decouple, H = 0);
// identities for the output files (what is written is read back).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/multibody/beam_modes.hpp"
#include "core/errors.hpp"
#include "modes/modal_file.hpp"
#include "scene/run.hpp"
#include "scene/scene.hpp"

namespace mb = fmbd::multibody;
namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

// Period from zero crossings vs the closed form: the finite-amplitude
// correction theta0^2/16 = 4.8e-6 at 0.5 deg, crossings interpolated linearly
// where the curvature vanishes, integrator at rtol 1e-10.
constexpr double kPeriodTolerance = 2e-5;
constexpr double kEnergyDriftTolerance = 1e-6;     // relative, rtol 1e-10 over 3 periods
constexpr double kFrequencyTolerance = 1e-6;       // relative; finite-difference K (linearize.hpp)
constexpr double kRigidModeTolerance = 1e-6;       // Hz, the pin's zero frequency

std::string temp_folder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("mbrun_test_" + std::to_string(::getpid())) / name;
  fs::create_directories(p);
  return p.string();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
}

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Runs a command, stdout to `out`, stderr to `err`; returns the exit status.
int run(const std::string& cmd, const std::string& out, const std::string& err) {
  const int rc = std::system((cmd + " > " + out + " 2> " + err).c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

const std::string kMbrun = std::string(FMBD_BINARY_DIR) + "/tools/mbrun";
const std::string kGenmodes = std::string(FMBD_BINARY_DIR) + "/tools/genmodes";

// A uniform bar (m, L) pinned at one end about z, hanging along -y.
std::string pendulum_scene(double m, double L, double theta0_deg, double t_end, double interval) {
  return fmbd::msg(R"(units: SI
gravity: [0, -9.81, 0]
bodies:
  - name: bar
    type: rigid
    mass: )", m, R"(
    centre: [)", L / 2, R"(, 0, 0]
    inertia: [1.0e-9, )", m * L * L / 12, ", ", m * L * L / 12, R"(]
    interfaces: {tip: [)", L, R"(, 0, 0]}
joints:
  - name: pivot
    type: revolute
    parent: world
    child: bar
    axis: [0, 0, 1]
    frame: {sequence: "123", angles: [0, 0, -90]}
    q0: [)", theta0_deg, R"(]
integrator: {method: cvode-bdf, rtol: 1.0e-10, atol: 1.0e-12}
t_end: )", t_end, R"(
output:
  interval: )", interval, R"(
  signals: [joints, energy, momentum, bodies, nodes]
)");
}

int signal_index(const mb::TimeHistory& h, const std::string& name) {
  for (size_t s = 0; s < h.signals.size(); ++s)
    if (h.signals[s].name == name) return static_cast<int>(s);
  return -1;
}

}  // namespace

TEST(RunLayer, CompoundPendulumPeriod) {
  const double m = 1.3, L = 0.8, g = 9.81;
  const double I = m * L * L / 3, d = L / 2;
  const double T_ref = 2 * M_PI * std::sqrt(I / (m * g * d));
  const mb::Scene sc = mb::parse_scene(pendulum_scene(m, L, 0.5, 3.2 * T_ref, 1e-3), "pendulum.yaml", ".");
  const mb::System sys = mb::build_scene_system(sc);
  const mb::RunReport rep = mb::run_scene(sys, sc);
  ASSERT_TRUE(rep.result.complete) << rep.result.message;
  const int s = signal_index(rep.history, "pivot.q");
  ASSERT_GE(s, 0);
  const auto& q = rep.history.values[s];
  const auto& t = rep.history.time;
  std::vector<double> down;  // descending zero crossings
  for (size_t k = 1; k < t.size(); ++k)
    if (q[k - 1] > 0 && q[k] <= 0) down.push_back(t[k - 1] + (t[k] - t[k - 1]) * q[k - 1] / (q[k - 1] - q[k]));
  ASSERT_GE(down.size(), 3u);
  const double T = (down.back() - down.front()) / (down.size() - 1);
  EXPECT_NEAR(T, T_ref, kPeriodTolerance * T_ref);
  EXPECT_TRUE(rep.energy.meaningful);
  EXPECT_LT(rep.energy.value, kEnergyDriftTolerance);
  EXPECT_FALSE(rep.linear_momentum.meaningful);  // gravity and a pin
  const std::string text = mb::summary_text(sc, rep);
  EXPECT_THAT(text, HasSubstr("steps"));
  EXPECT_THAT(text, HasSubstr("rejected"));
  EXPECT_THAT(text, HasSubstr("RHS evaluations"));
  EXPECT_THAT(text, HasSubstr("Jacobian evaluations"));
  EXPECT_THAT(text, HasSubstr("bar: rigid"));
}

TEST(RunLayer, OutputFileRoundTrip) {
  const std::string dir = temp_folder("roundtrip");
  const mb::Scene sc = mb::parse_scene(pendulum_scene(1, 1, 20, 0.5, 0.01), "pendulum.yaml", ".");
  const mb::System sys = mb::build_scene_system(sc);
  const mb::RunReport rep = mb::run_scene(sys, sc);
  ASSERT_TRUE(rep.result.complete);
  const std::string path = dir + "/out.h5";
  mb::write_history_hdf5(path, rep.history, sc.units, true, "", mb::resolved_options(sc, path));
  const mb::HistoryFileInfo info = mb::read_history_info(path);
  EXPECT_TRUE(info.complete);
  EXPECT_EQ(info.samples, 51);  // 0, 0.01, ..., 0.5
  EXPECT_EQ(info.attributes.at("units"), "SI");
  EXPECT_EQ(info.attributes.at("integrator"), "cvode-bdf");
  EXPECT_EQ(info.attributes.at("rtol"), "1e-10");
  const std::map<std::string, unsigned long long> widths = {
      {"pivot.q", 1}, {"pivot.u", 1}, {"energy", 4}, {"momentum.linear", 3}, {"momentum.angular", 3},
      {"bar.position", 3}, {"bar.quaternion", 4}, {"bar.euler123", 3}, {"bar.tip.position", 3},
      {"bar.tip.deflection", 3}, {"bar.tip.rotation", 3}, {"bar.q.position", 3}};
  for (const auto& [name, k] : widths) {
    ASSERT_TRUE(info.shapes.count(name)) << name;
    EXPECT_EQ(info.shapes.at(name), (std::vector<unsigned long long>{51, k})) << name;
  }
  // values read back equal the samples; the tip of a rigid bar is at L from the pivot
  const auto q = mb::read_history_signal(path, "pivot.q");
  const int s = signal_index(rep.history, "pivot.q");
  EXPECT_EQ(q, rep.history.values[s]);
  EXPECT_NEAR(q.front(), 20 * M_PI / 180, 1e-12);
  const auto tip = mb::read_history_signal(path, "bar.tip.position");
  for (size_t r = 0; r < 51; ++r)
    EXPECT_NEAR(std::hypot(tip[3 * r], tip[3 * r + 1], tip[3 * r + 2]), 1.0, 1e-12);
  // CSV: header and one line per sample
  const std::string csv = dir + "/out.csv";
  mb::write_history_csv(csv, rep.history, true);
  const std::string text = read_text(csv);
  EXPECT_THAT(text, HasSubstr("# complete = true"));
  EXPECT_THAT(text, HasSubstr("time,pivot.q[r1],pivot.u[r1],energy[kinetic]"));
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2 + 51);
  // no temporary left behind
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_THAT(e.path().string(), ::testing::Not(HasSubstr(".tmp-")));
}

TEST(RunLayer, EarlyStopByMaxStepsIsIncomplete) {
  const std::string dir = temp_folder("maxsteps");
  mb::Scene sc = mb::parse_scene(pendulum_scene(1, 1, 20, 2.0, 0.01), "pendulum.yaml", ".");
  sc.integrator.max_steps = 20;
  const mb::System sys = mb::build_scene_system(sc);
  const mb::RunReport rep = mb::run_scene(sys, sc);
  EXPECT_FALSE(rep.result.complete);
  EXPECT_THAT(rep.result.message, HasSubstr("t = "));
  EXPECT_THAT(rep.result.message, HasSubstr("max_steps"));
  EXPECT_GT(rep.history.samples(), 0);
  const std::string path = dir + "/out.h5";
  mb::write_history_hdf5(path, rep.history, sc.units, rep.result.complete, rep.result.message, {});
  const auto info = mb::read_history_info(path);
  EXPECT_FALSE(info.complete);
  EXPECT_THAT(info.attributes.at("stop_reason"), HasSubstr("max_steps"));
  EXPECT_EQ(info.samples, rep.history.samples());
}

TEST(RunLayer, EarlyStopByNaNLoadNamesTheTime) {
  std::string text = pendulum_scene(1, 1, 20, 2.0, 0.01);
  text += "loads:\n  - {name: tau, joint: pivot}\n";
  mb::Scene sc = mb::parse_scene(text, "pendulum.yaml", ".");
  sc.spec.joint_loads[0].profile = [](double t) { return t < 0.3 ? 0.0 : std::numeric_limits<double>::quiet_NaN(); };
  const mb::System sys = mb::build_scene_system(sc);
  const mb::RunReport rep = mb::run_scene(sys, sc);
  EXPECT_FALSE(rep.result.complete);
  EXPECT_THAT(rep.result.message, HasSubstr("t = 0.3"));
  EXPECT_THAT(rep.result.message, HasSubstr("NaN"));
  ASSERT_GT(rep.history.samples(), 0);
  EXPECT_LE(rep.history.time.back(), 0.3 + 1e-9);
  EXPECT_GE(rep.history.time.back(), 0.29);
}

TEST(RunLayer, PinnedBeamLinearizationGivesThePinnedFreeFrequencies) {
  const std::string dir = temp_folder("linearize");
  const int nm = 4;
  auto d = beamtest::beam_data(beamtest::planar_modes(beamtest::Bc::PinnedFree, nm), 1.0, 1.0, 1.0, 1e-3);
  fmbd::modes::write_modal_file(dir + "/beam.pinned.h5", *d);
  const std::string scene = dir + "/pinned.yaml";
  write_text(scene, R"(units: nondimensional
bodies:
  - {name: beam, type: flexible, modal_file: beam.pinned.h5}
joints:
  - {name: pin, type: revolute, parent: world, child: beam, axis: [0, 0, 1]}
loads:
  - {name: tau, joint: pin}
)");
  // in process
  const mb::Scene sc = mb::read_scene(scene);
  const mb::System sys = mb::build_scene_system(sc);
  const auto lin = mb::linearize(sys, mb::initial_state(sys), sc.linearize_inputs);
  const nlohmann::json j = mb::linearization_json(sys, lin);
  // and through the program
  ASSERT_TRUE(fs::exists(kMbrun)) << "build the mbrun target first: " << kMbrun;
  const std::string out = dir + "/lin.json", err = dir + "/lin.err";
  ASSERT_EQ(run(kMbrun + " " + scene + " --linearize --json", out, err), 0) << read_text(err);
  const nlohmann::json jp = nlohmann::json::parse(read_text(out));
  for (const nlohmann::json* js : {&j, &jp}) {
    const std::vector<double> f = (*js)["frequencies_hz"];
    ASSERT_EQ(f.size(), static_cast<size_t>(nm + 1));
    EXPECT_LT(std::abs(f[0]), kRigidModeTolerance);
    for (int i = 0; i < nm; ++i) EXPECT_NEAR(f[i + 1], d->frequency_hz(i), kFrequencyTolerance * d->frequency_hz(i));
    EXPECT_TRUE(js->contains("influence"));
    EXPECT_EQ((*js)["influence"]["tau"].size(), static_cast<size_t>(nm + 1));
    EXPECT_GE((*js)["mass_matrix_condition"].get<double>(), 1.0);
    EXPECT_EQ((*js)["mass_matrix"].size(), static_cast<size_t>(nm + 1));
    EXPECT_EQ((*js)["stiffness_matrix"].size(), static_cast<size_t>(nm + 1));
  }
}

// ------------------------------------------------------------- the program

TEST(MbrunProgram, RunsATinySceneAndWritesItsOutputs) {
  ASSERT_TRUE(fs::exists(kMbrun)) << "build the mbrun target first: " << kMbrun;
  const std::string dir = temp_folder("program");
  write_text(dir + "/tiny.yaml", pendulum_scene(1, 1, 10, 0.2, 0.01));
  const std::string out = dir + "/run.out", err = dir + "/run.err";
  ASSERT_EQ(run(kMbrun + " " + dir + "/tiny.yaml -o " + dir + " --csv --json --t-end 0.1 --integrator arkode-erk --rtol 1e-9 --atol 1e-11", out, err), 0)
      << read_text(err);
  const nlohmann::json j = nlohmann::json::parse(read_text(out));
  EXPECT_TRUE(j["complete"].get<bool>());
  EXPECT_EQ(j["integrator"]["method"], "arkode-erk");
  EXPECT_GT(j["integrator"]["steps"].get<long>(), 0);
  EXPECT_EQ(j["options"]["t_end"], "0.1");
  EXPECT_THAT(read_text(err), HasSubstr("rtol: 1e-09"));  // resolved options printed at start
  const auto info = mb::read_history_info(dir + "/tiny.h5");
  EXPECT_TRUE(info.complete);
  EXPECT_EQ(info.attributes.at("integrator"), "arkode-erk");
  EXPECT_EQ(info.samples, 11);
  EXPECT_TRUE(fs::exists(dir + "/tiny.csv"));
  EXPECT_EQ(j["output"], dir + "/tiny.h5");  // -o is the folder, the files take the scene's name
  EXPECT_EQ(j["csv"], dir + "/tiny.csv");
}

TEST(MbrunProgram, StoppedEarlyWritesIncompleteAndExitsNonzero) {
  ASSERT_TRUE(fs::exists(kMbrun)) << "build the mbrun target first: " << kMbrun;
  const std::string dir = temp_folder("stopped");
  write_text(dir + "/tiny.yaml", pendulum_scene(1, 1, 10, 2.0, 0.01));
  const std::string out = dir + "/run.out", err = dir + "/run.err";
  EXPECT_EQ(run(kMbrun + " " + dir + "/tiny.yaml -q -o " + dir + " --max-steps 10", out, err), 2);
  EXPECT_THAT(read_text(err), HasSubstr("t = "));
  EXPECT_FALSE(mb::read_history_info(dir + "/tiny.h5").complete);
}

TEST(MbrunProgram, BadInputIsOneLineAndNonzero) {
  ASSERT_TRUE(fs::exists(kMbrun)) << "build the mbrun target first: " << kMbrun;
  const std::string dir = temp_folder("bad");
  std::string s = pendulum_scene(1, 1, 10, 0.2, 0.01);
  s.replace(s.find("child: bar"), 10, "child: baz");
  write_text(dir + "/bad.yaml", s);
  const std::string out = dir + "/run.out", err = dir + "/run.err";
  EXPECT_EQ(run(kMbrun + " " + dir + "/bad.yaml -q", out, err), 1);
  const std::string e = read_text(err);
  EXPECT_THAT(e, HasSubstr("bad.yaml:"));
  EXPECT_THAT(e, HasSubstr("unknown body 'baz'"));
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1);
  EXPECT_NE(run(kMbrun + " " + dir + "/bad.yaml --no-such-flag", out, err), 0);
  EXPECT_EQ(run(kMbrun + " " + dir + "/missing.yaml -q", out, err), 1);
}

// The example scene with modes from genmodes (meshes/beams/cantilever.yaml, set
// "pinned": bending in the pin's plane pinned-free, the rest clamped-free; none
// couples to the pin's rotation), so the system frequencies are 0 and the file's.
TEST(MbrunProgram, ExamplePinnedBeamSceneWithGenmodes) {
  ASSERT_TRUE(fs::exists(kMbrun)) << "build the mbrun target first: " << kMbrun;
  ASSERT_TRUE(fs::exists(kGenmodes)) << "build the genmodes target first: " << kGenmodes;
  const std::string dir = temp_folder("example");
  const std::string src = FMBD_SOURCE_DIR;
  const std::string out = dir + "/out", err = dir + "/err";
  ASSERT_EQ(run(kGenmodes + " " + src + "/meshes/beams/cantilever.yaml --set pinned -q -o " + dir, out, err), 0)
      << read_text(err);
  fs::copy_file(src + "/meshes/scenes/pinned_beam.yaml", dir + "/pinned_beam.yaml", fs::copy_options::overwrite_existing);
  ASSERT_EQ(run(kMbrun + " " + dir + "/pinned_beam.yaml --linearize --json -q", out, err), 0) << read_text(err);
  const nlohmann::json j = nlohmann::json::parse(read_text(out));
  const auto data = fmbd::modes::read_modal_file(dir + "/beam.pinned.h5");
  const std::vector<double> f = j["frequencies_hz"];
  const int kept = static_cast<int>(f.size()) - 1;
  ASSERT_GE(kept, 1);
  EXPECT_LT(std::abs(f[0]), kRigidModeTolerance);
  for (int i = 0; i < kept; ++i) EXPECT_NEAR(f[i + 1], data.frequency_hz(i), kFrequencyTolerance * data.frequency_hz(i));
  EXPECT_TRUE(j["influence"].contains("tau"));
  EXPECT_TRUE(j["influence"].contains("tip_push"));
  // and a short run of the same scene
  ASSERT_EQ(run(kMbrun + " " + dir + "/pinned_beam.yaml -q -o " + dir + "/run --t-end 0.05", out, err), 0)
      << read_text(err);
  const auto info = mb::read_history_info(dir + "/run/pinned_beam.h5");
  EXPECT_TRUE(info.complete);
  EXPECT_TRUE(info.shapes.count("beam.eta"));
  EXPECT_EQ(info.shapes.at("beam.eta")[1], static_cast<unsigned long long>(kept));
  EXPECT_TRUE(info.shapes.count("beam.tip.deflection"));
}
