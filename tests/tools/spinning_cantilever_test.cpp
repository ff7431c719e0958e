// The issue-11 scene as a new user runs it (meshes/scenes/spinning_cantilever.yaml):
// genmodes on the shipped unit beam writes the cantilever set with its load
// cases; mbrun, terms on auto, keeps the geometric stiffening, says why, and
// the run stays bounded; `mbrun --linearize` about the steady spin gives the
// first lead-lag frequency of the beam with its tip body against the
// independent rotating-beam reference (tests/multibody/rotating_beam_reference.hpp).
// With the stiffening switched off the same scene is flagged: the monitor names
// the body, the mode and the time its effective stiffness turns negative.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/multibody/rotating_beam_reference.hpp"

namespace fs = std::filesystem;
using testing::AnyOf;
using testing::HasSubstr;

namespace {

constexpr double kFrequencyTolerance = 1e-3;  // issue 11: 0.1% (5 FE cantilever modes per plane; measured 7e-5)

const std::string kSource = FMBD_SOURCE_DIR;
const std::string kTools = std::string(FMBD_BINARY_DIR) + "/tools/";

std::string run(const std::string& cmd, int& status) {
  const fs::path out = fs::path(FMBD_BINARY_DIR) / "spinning-cantilever" / "out.txt";
  std::cerr << "+ " << cmd << std::endl;
  status = std::system((cmd + " > '" + out.string() + "' 2>&1").c_str());
  std::ifstream f(out);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

TEST(SpinningCantilever, AutoKeepsTheStiffeningAndTheRunStaysBounded) {
  const fs::path dir = fs::path(FMBD_BINARY_DIR) / "spinning-cantilever";
  fs::create_directories(dir);
  int st = 0;
  run(kTools + "genmodes " + kSource + "/meshes/beams/cantilever.yaml --set cantilever -q -o " + dir.string(), st);
  ASSERT_EQ(st, 0);
  const std::string scene = kSource + "/meshes/scenes/spinning_cantilever.yaml";
  const std::string text =
      run(kTools + "mbrun " + scene + " --modal-dir " + dir.string() + " -o " + dir.string(), st);
  ASSERT_EQ(st, 0) << text;
  EXPECT_THAT(text, HasSubstr("geometric stiffening on (auto"));
  EXPECT_THAT(text, HasSubstr("softening from the outboard bodies (tip_body) is present"));
  EXPECT_THAT(text, testing::Not(HasSubstr("NOT VALID"))) << text;

  const std::string lin =
      run(kTools + "mbrun " + scene + " --modal-dir " + dir.string() + " --linearize --json", st);
  ASSERT_EQ(st, 0) << lin;
  const auto j = nlohmann::json::parse(lin.substr(lin.find('{')));
  const double f1 = j["frequencies_hz"][0].get<double>() * 2 * M_PI;
  rotbeam::RotatingBeam ref;
  ref.tip_mass = 1.0;
  const double want = rotbeam::frequencies(ref, 3.0, rotbeam::Plane::LeadLag, 200)(0);
  EXPECT_NEAR(f1 / want, 1.0, kFrequencyTolerance) << "engine " << f1 << " rad/s, reference " << want;
  std::cout << "first lead-lag frequency at 3 rad/s: " << f1 << " rad/s, reference " << want << "\n";

  // The same scene with the stiffening switched off (the scene's terms line changed).
  std::ifstream in(scene);
  std::stringstream text_in;
  text_in << in.rdbuf();
  std::string off = text_in.str();
  const std::string terms = "geometric_stiffness: auto}";
  ASSERT_NE(off.find(terms), std::string::npos);
  off.replace(off.find(terms), terms.size(), "geometric_stiffness: off}");
  const fs::path off_scene = dir / "spinning_cantilever_off.yaml";
  std::ofstream(off_scene) << off;
  const std::string flagged =
      run(kTools + "mbrun " + off_scene.string() + " --modal-dir " + dir.string() + " -o " + dir.string(), st);
  EXPECT_THAT(flagged, HasSubstr("RESULTS NOT VALID"));
  // Modes 1 and 2 are the round beam's first pair (one frequency): which of them dominates the lead-lag
  // direction depends on the rotation rounding gives the pair, so either is right.
  EXPECT_THAT(flagged, AnyOf(HasSubstr("body 'beam': the effective modal stiffness turns negative, mode 1 (0.5595"),
                             HasSubstr("body 'beam': the effective modal stiffness turns negative, mode 2 (0.5595")));
  EXPECT_THAT(flagged, HasSubstr("set geometric_stiffness: on"));
}
