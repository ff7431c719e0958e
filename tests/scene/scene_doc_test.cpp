// The scene format's documentation (docs/scene.md) against the parser
// (scene/scene_parse.cpp), two independent statements of one format: every
// example in the document parses, and every field the parser accepts, at the
// top level, in bodies, joints of each type, loads, profiles, the integrator
// and the output, is documented (the parser's own "expected one of" list,
// got by giving it an unknown field, against the document's text).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "tests/multibody/beam_modes.hpp"
#include "core/errors.hpp"
#include "modes/modal_file.hpp"
#include "scene/scene.hpp"

namespace mb = fmbd::multibody;

namespace {

constexpr int kMinExamples = 5;  // the document's examples: a complete scene and four fragments

std::string doc_text() {
  std::ifstream in(std::string(FMBD_SOURCE_DIR) + "/docs/scene.md");
  EXPECT_TRUE(in.good()) << "docs/scene.md not found under " << FMBD_SOURCE_DIR;
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> yaml_blocks(const std::string& md) {
  std::vector<std::string> blocks;
  const std::regex fence("```yaml\n([\\s\\S]*?)```");
  for (auto it = std::sregex_iterator(md.begin(), md.end(), fence); it != std::sregex_iterator(); ++it)
    blocks.push_back((*it)[1].str());
  return blocks;
}

// A folder with the complete example's modal file: a 6-mode pinned-free beam in SI.
std::string modal_folder() {
  static std::string dir;
  if (dir.empty()) {
    dir = (std::filesystem::temp_directory_path() / ("scene_doc_test_" + std::to_string(::getpid()))).string();
    std::filesystem::create_directories(dir);
    auto d = beamtest::beam_data(beamtest::planar_modes(beamtest::Bc::PinnedFree, 6), 1.0, 1.0, 1.0, 1e-3);
    d->units = "SI";
    fmbd::modes::write_modal_file(dir + "/beam.pinned.h5", *d);
  }
  return dir;
}

std::string parse_error(const std::string& text) {
  try {
    mb::parse_scene(text, "doc.yaml", modal_folder());
  } catch (const fmbd::InputError& e) {
    return e.what();
  }
  return "";
}

// The fields named in the parser's "unknown field 'zz_unknown' (expected one of: a, b)".
std::vector<std::string> accepted_fields(const std::string& text) {
  const std::string e = parse_error(text);
  const std::smatch m = [&] {
    std::smatch r;
    std::regex_search(e, r, std::regex("unknown field 'zz_unknown'.*expected one of: ([^)]*)\\)"));
    return r;
  }();
  EXPECT_FALSE(m.empty()) << "no list of fields in: " << e;
  std::vector<std::string> out;
  std::stringstream s(m.empty() ? "" : m[1].str());
  for (std::string f; std::getline(s, f, ',');) out.push_back(f.substr(f.find_first_not_of(' ')));
  return out;
}

}  // namespace

// Complete examples parse alone; a fragment beginning with `bodies:` starts a
// scene (units SI added), and the fragments after it (loads, output) are added
// to that scene, as the document presents them.
TEST(SceneDoc, EveryExampleParses) {
  const auto blocks = yaml_blocks(doc_text());
  ASSERT_GE(static_cast<int>(blocks.size()), kMinExamples);
  std::string scene;
  for (const std::string& b : blocks) {
    if (b.find("units:") != std::string::npos) scene = b;
    else if (b.rfind("bodies:", 0) == 0) scene = "units: SI\n" + b;
    else scene += b;
    EXPECT_EQ(parse_error(scene), "") << "example:\n" << b;
  }
}

// Each context's accepted fields, from the parser, appear in the document as `field`.
TEST(SceneDoc, EveryAcceptedFieldIsDocumented) {
  const std::string md = doc_text();
  const std::string bodies = "bodies:\n  - {name: b, type: rigid, mass: 1, inertia: [1, 1, 1]}\n";
  const std::string world_joint = "joints:\n  - {name: j, type: revolute, parent: world, child: b, axis: [0, 0, 1]}\n";
  const std::vector<std::pair<std::string, std::string>> contexts = {
      {"top level", "units: SI\nzz_unknown: 1\n" + bodies + world_joint},
      {"rigid body", "units: SI\nbodies:\n  - {name: b, type: rigid, mass: 1, inertia: [1, 1, 1], zz_unknown: 1}\n" +
                         world_joint},
      {"flexible body", "units: SI\nbodies:\n  - {name: b, type: flexible, modal_file: beam.pinned.h5, zz_unknown: 1}\n" +
                            world_joint},
      {"node load", "units: SI\n" + bodies + world_joint +
                        "loads:\n  - {name: l, body: b, interface: q, force: [1, 0, 0], zz_unknown: 1}\n"},
      {"joint load", "units: SI\n" + bodies + world_joint + "loads:\n  - {name: l, joint: j, zz_unknown: 1}\n"},
      {"integrator", "units: SI\n" + bodies + world_joint + "integrator: {zz_unknown: 1}\n"},
      {"output", "units: SI\n" + bodies + world_joint + "output: {zz_unknown: 1}\n"},
      {"output signal", "units: SI\n" + bodies + world_joint + "output: {signals: [{body: b, zz_unknown: 1}]}\n"},
      {"terms", "units: SI\nterms: {zz_unknown: 1}\n" + bodies + world_joint},
      {"dynamics", "units: SI\ndynamics: {zz_unknown: 1}\n" + bodies + world_joint},
      {"linearize", "units: SI\nlinearize: {zz_unknown: 1}\n" + bodies + world_joint},
      {"orientation", "units: SI\n" + bodies +
                          "joints:\n  - {name: j, type: locked, child: b, frame: {angles: [0, 0, 0], zz_unknown: 1}}\n"},
      {"prescribed", "units: SI\n" + bodies +
                         "joints:\n  - {name: j, type: revolute, child: b, axis: [0, 0, 1], prescribed: {zz_unknown: 1}}\n"},
  };
  int fields = 0;
  for (const auto& [what, text] : contexts)
    for (const std::string& f : accepted_fields(text)) {
      EXPECT_NE(md.find("`" + f + "`"), std::string::npos) << what << ": field '" << f << "' is not in docs/scene.md";
      ++fields;
    }
  for (const char* type : {"locked", "revolute", "euler", "translation", "spherical", "free"}) {
    const std::string text = "units: SI\n" + bodies + "joints:\n  - {name: j, type: " + type +
                             ", child: b, zz_unknown: 1}\n";
    const std::string e = parse_error(text);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(e, m, std::regex("expected one of: ([^)]*)\\)"))) << e;
    std::stringstream s(m[1].str());
    for (std::string f; std::getline(s, f, ',');) {
      f = f.substr(f.find_first_not_of(' '));
      EXPECT_NE(md.find("`" + f + "`"), std::string::npos) << type << " joint: field '" << f << "' is not documented";
      ++fields;
    }
    EXPECT_NE(md.find("`" + std::string(type) + "`"), std::string::npos) << "joint type " << type;
  }
  for (const char* word : {"joints", "modal", "bodies", "nodes", "energy", "momentum", "cvode-bdf", "arkode-erk",
                           "fixed-erk", "fixed-dirk", "generalized-alpha", "constant", "step", "pulse", "ramp",
                           "piecewise_linear", "sine", "half_sine", "versine", "spin_up"})
    EXPECT_NE(md.find("`" + std::string(word) + "`"), std::string::npos) << word;
  EXPECT_GT(fields, 60);  // the contexts above name this many fields in all
}
