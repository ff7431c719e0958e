// Scene-level modal cut (scene/scene_parse.cpp, `modes:` and `cutoff_hz:`):
// a modal file of a beam with equal bending stiffness in y and z, whose
// closed-form modes (beam_modes.hpp) come in exact pairs; the second member of
// the first pair is moved by 1e-10 relative, as an FE pair of a symmetric
// section would be. A cut inside a pair keeps the pair and says so in the notes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iomanip>
#include <sstream>

#include "tests/multibody/beam_modes.hpp"
#include "modes/modal_file.hpp"
#include "scene/scene.hpp"

namespace mb = fmbd::multibody;
using ::testing::HasSubstr;

namespace {

constexpr double kRoundoffSplit = 1e-10;  // relative, FE pair of a symmetric section

// Modes y1, z1, y2, z2 of a pinned-free beam (two exact pairs).
std::string pair_folder() {
  static std::string dir;
  if (dir.empty()) {
    dir = (std::filesystem::temp_directory_path() / ("scene_cut_test_" + std::to_string(::getpid()))).string();
    std::filesystem::create_directories(dir);
    std::vector<beamtest::BeamMode> m;
    for (int i = 1; i <= 2; ++i) {
      const beamtest::Shape s{beamtest::Bc::PinnedFree, beamtest::beam_root(beamtest::Bc::PinnedFree, i), 1.0};
      m.push_back({s, 1});
      m.push_back({s, 2});
    }
    auto d = beamtest::beam_data(m, 1.0, 1.0, 1.0, 1e-3);
    d->frequency_hz(1) *= 1 + kRoundoffSplit;
    fmbd::modes::write_modal_file(dir + "/pairs.h5", *d);
  }
  return dir;
}

mb::Scene scene_with(const std::string& cut) {
  const std::string text = "units: nondimensional\nbodies:\n  - {name: beam, type: flexible, modal_file: pairs.h5, " +
                           cut + "}\njoints:\n  - {name: pin, type: spherical, parent: world, child: beam}\n";
  return mb::parse_scene(text, "s.yaml", pair_folder());
}

std::string all_notes(const mb::Scene& sc) {
  std::string s;
  for (const auto& n : sc.notes) s += n + "\n";
  return s;
}

TEST(SceneCut, ModeCountInsideAPairKeepsThePair) {
  const mb::Scene sc = scene_with("modes: 1");
  EXPECT_EQ(sc.spec.bodies[0].modes_kept, 2);
  EXPECT_THAT(all_notes(sc), HasSubstr("body beam: modes: 1 would split the degenerate pair"));
  EXPECT_THAT(all_notes(sc), HasSubstr("kept 2 modes instead of 1"));
  EXPECT_EQ(mb::build_scene_system(sc).nv(), 3 + 2);
}

TEST(SceneCut, CutoffAtTheLowerMemberKeepsThePair) {
  const mb::Scene probe = scene_with("modes: 4");
  const double f1 = probe.spec.bodies[0].data->frequency_hz(0);
  std::ostringstream fc;  // full precision: the cutoff sits between the members
  fc << std::setprecision(17) << f1;
  const mb::Scene sc = scene_with("cutoff_hz: " + fc.str());
  EXPECT_EQ(sc.spec.bodies[0].modes_kept, 2);
  EXPECT_THAT(all_notes(sc), HasSubstr("would split the degenerate pair"));
}

TEST(SceneCut, CutBetweenPairsIsNotExtended) {
  const mb::Scene sc = scene_with("modes: 2");
  EXPECT_EQ(sc.spec.bodies[0].modes_kept, 2);
  EXPECT_THAT(all_notes(sc), ::testing::Not(HasSubstr("split")));
}

TEST(SceneCut, ExtensionToTheFilesLastModeSaysSo) {
  const mb::Scene sc = scene_with("modes: 3");
  EXPECT_EQ(sc.spec.bodies[0].modes_kept, 4);
  EXPECT_THAT(all_notes(sc), HasSubstr("ends at the last of the 4 modes available"));
}

}  // namespace
