// Issue-4 bad input: the component spec (modes/component_spec.hpp) names the
// file and line of every missing, unknown or mistyped field and refuses bad
// values; an interface node the mesh lacks and a cutoff below the first mode
// are refused when the set is computed. Each spec below is the good spec with
// one line changed; the line numbers in the expected messages are those lines.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fem/assembly.hpp"
#include "core/errors.hpp"
#include "fem/mesh.hpp"
#include "fem/model_builder.hpp"
#include "modes/component_spec.hpp"
#include "modes/mode_set.hpp"

namespace fmbd::modes {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr double kExactTol = 1e-15;  // values copied from the spec text

// A tiny beam mesh (10 elements on [0, 1]) with the groups the spec names.
constexpr const char* kGeo = R"(DefineConstant[
  length = {1.0, Name "Parameters/length"},
  n_elements = {10, Name "Parameters/n_elements"}
];
Point(1) = {0, 0, 0};
Point(2) = {length, 0, 0};
Line(1) = {1, 2};
Transfinite Curve{1} = n_elements + 1;
Physical Curve("beam") = {1};
Physical Point("root") = {1};
Physical Point("tip") = {2};
)";

// The good spec, one entry per line (line numbers are 1-based indices).
const std::vector<std::string> kSpec = {
    "body: beam",                                                                         // 1
    "units: SI",                                                                          // 2
    "mesh: beam.geo",                                                                     // 3
    "mesh_options:",                                                                      // 4
    "  parameters: {length: 1.0, n_elements: 10}",                                        // 5
    "materials:",                                                                         // 6
    "  unit: {E: 1.0e6, nu: 0.3, density: 1.0}",                                          // 7
    "sets:",                                                                              // 8
    "  beam:",                                                                            // 9
    "    material: unit",                                                                 // 10
    "    beam: {A: 1.0, Iy: 1.0e-6, Iz: 1.0e-6, J: 2.0e-6, orientation: [0, 1, 0]}",     // 11
    "interfaces:",                                                                        // 12
    "  - {name: root, node: root, role: inboard, joint: {type: revolute, axis: [0, 0, 1]}}",  // 13
    "  - {name: tip, node: tip, role: outboard}",                                         // 14
    "mode_sets:",                                                                         // 15
    "  - name: pinned",                                                                   // 16
    "    boundary: {root: {pinned: [[0, 0, 1]]}}",                                        // 17
    "    modes: 4",                                                                       // 18
    "  - name: augmented",                                                                // 19
    "    boundary: {root: {pinned: [[0, 0, 1]]}}",                                        // 20
    "    augmentation:",                                                                  // 21
    "      tip: {mass: 0.5, inertia: [0.01, 0.02, 0.03], offset: [0.1, 0, 0]}",           // 22
    "    modes: 4",                                                                       // 23
    "    damping: 0.02",                                                                  // 24
};

class ComponentSpecTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fmbd-spec-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "beam.geo") << kGeo;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes the spec with line `line` replaced by `text` (line 0: no change).
  std::string write(int line = 0, const std::string& text = "") {
    std::vector<std::string> lines = kSpec;
    if (line > 0) lines[line - 1] = text;
    const std::string path = (dir_ / "spec.yaml").string();
    std::ofstream out(path);
    for (const auto& l : lines) out << l << "\n";
    return path;
  }
  // The InputError message of reading the spec (empty when it reads). Any
  // other exception is a bug (the CLI would print it without file or field).
  std::string error(int line, const std::string& text) {
    try {
      read_component_spec(write(line, text));
    } catch (const InputError& e) {
      return e.what();
    } catch (const std::exception& e) {
      return std::string("not an InputError: ") + e.what();
    }
    return "";
  }
  // The InputError message of reading the spec and computing mode set `set`.
  std::string compute_error(int line, const std::string& text, const std::string& set) {
    try {
      const ComponentSpec spec = read_component_spec(write(line, text));
      const fem::Model model = fem::build_model(fem::read_mesh(spec.mesh_path, spec.mesh_options), spec.recipe);
      compute_mode_set(spec, model, fem::assemble(model, spec.mass), spec.mode_set(set));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(ComponentSpecTest, GoodSpecReadsEveryField) {
  const ComponentSpec s = read_component_spec(write());
  EXPECT_EQ(s.body, "beam");
  EXPECT_EQ(s.units, "SI");
  EXPECT_EQ(fs::path(s.mesh_path), dir_ / "beam.geo");
  EXPECT_EQ(s.mesh_options.parameters.at("n_elements"), 10);
  ASSERT_EQ(s.recipe.beams.size(), 1u);
  EXPECT_EQ(s.recipe.beams[0].group, "beam");
  EXPECT_NEAR(s.recipe.beams[0].material.E, 1e6, kExactTol * 1e6);
  EXPECT_NEAR(s.recipe.beams[0].section.J, 2e-6, kExactTol);
  ASSERT_EQ(s.interfaces.size(), 2u);
  EXPECT_EQ(s.inboard().name, "root");
  EXPECT_EQ(s.inboard().at, s.path + ":13");
  EXPECT_EQ(s.inboard().joint.type, "revolute");
  ASSERT_EQ(s.inboard().joint.axes.size(), 1u);
  EXPECT_EQ(s.inboard().joint.axes[0], Vec3::UnitZ());
  EXPECT_EQ(s.interfaces[1].node.group, "tip");
  ASSERT_EQ(s.mode_sets.size(), 2u);
  const ModeSetSpec& p = s.mode_set("pinned");
  EXPECT_EQ(p.num_modes, 4);
  ASSERT_EQ(p.boundary.size(), 1u);
  EXPECT_EQ(p.boundary[0].first, "root");
  EXPECT_EQ(p.boundary[0].second.condition, "pinned");
  ASSERT_EQ(p.boundary[0].second.free_rotations.size(), 1u);
  EXPECT_TRUE(p.boundary[0].second.free_translations.empty());
  const ModeSetSpec& a = s.mode_set("augmented");
  ASSERT_EQ(a.augmentation.size(), 1u);
  EXPECT_EQ(a.augmentation[0].interface, "tip");
  const Mat6 ref = fem::point_mass_matrix(0.5, Vec3(0.01, 0.02, 0.03).asDiagonal(), Vec3(0.1, 0, 0));
  EXPECT_LT((a.augmentation[0].M - ref).norm(), kExactTol * ref.norm());
  ASSERT_EQ(a.damping.size(), 1u);
  EXPECT_EQ(a.damping[0], 0.02);
  EXPECT_EQ(a.at, s.path + ":19");
  EXPECT_THAT(error(0, ""), ::testing::IsEmpty());
}

TEST_F(ComponentSpecTest, UnknownSetNameListsTheSets) {
  const ComponentSpec s = read_component_spec(write());
  try {
    s.mode_set("cantilever");
    FAIL() << "no error for an unknown mode set";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'cantilever'"));
    EXPECT_THAT(e.what(), HasSubstr("pinned, augmented"));
  }
}

TEST_F(ComponentSpecTest, MissingFieldIsNamedWithItsLine) {
  std::string e = error(22, "      tip: {inertia: [0.01, 0.02, 0.03]}");
  EXPECT_THAT(e, HasSubstr("spec.yaml:22"));
  EXPECT_THAT(e, HasSubstr("missing field 'mass'"));
  e = error(2, "# no units");
  EXPECT_THAT(e, HasSubstr("spec.yaml:"));
  EXPECT_THAT(e, HasSubstr("missing field 'units'"));
  e = error(7, "  unit: {E: 1.0e6, nu: 0.3}");
  EXPECT_THAT(e, HasSubstr("spec.yaml:7"));
  EXPECT_THAT(e, HasSubstr("missing field 'density'"));
  e = error(13, "  - {name: root, role: inboard}");
  EXPECT_THAT(e, HasSubstr("spec.yaml:13"));
  EXPECT_THAT(e, HasSubstr("missing field 'node'"));
}

TEST_F(ComponentSpecTest, ShellElementChoiceIsCheckedWithItsLine) {
  const std::string e = error(11, "    shell: {thickness: 0.01, element: mitc8}");
  EXPECT_THAT(e, HasSubstr("spec.yaml:11"));
  EXPECT_THAT(e, HasSubstr("shell.element: expected 'mitc4' or 'mitc9', got 'mitc8'"));
}

TEST_F(ComponentSpecTest, UnknownFieldIsNamedWithItsLine) {
  std::string e = error(18, "    modez: 4");
  EXPECT_THAT(e, HasSubstr("spec.yaml:18"));
  EXPECT_THAT(e, HasSubstr("unknown field 'modez'"));
  e = error(7, "  unit: {E: 1.0e6, nu: 0.3, densty: 1.0}");
  EXPECT_THAT(e, HasSubstr("spec.yaml:7"));
  EXPECT_THAT(e, HasSubstr("unknown field 'densty'"));
  EXPECT_THAT(e, HasSubstr("density"));  // the list of expected fields
  e = error(22, "      tip: {mass: 0.5, inertai: [0.01, 0.02, 0.03]}");
  EXPECT_THAT(e, HasSubstr("spec.yaml:22"));
  EXPECT_THAT(e, HasSubstr("unknown field 'inertai'"));
  e = error(3, "mesh_file: beam.geo");
  EXPECT_THAT(e, HasSubstr("spec.yaml:3"));
  EXPECT_THAT(e, HasSubstr("unknown field 'mesh_file'"));
}

TEST_F(ComponentSpecTest, MistypedFieldIsNamedWithItsLine) {
  std::string e = error(18, "    modes: four");
  EXPECT_THAT(e, HasSubstr("spec.yaml:18"));
  EXPECT_THAT(e, HasSubstr("modes"));
  EXPECT_THAT(e, HasSubstr("expected an integer, found 'four'"));
  e = error(7, "  unit: {E: stiff, nu: 0.3, density: 1.0}");
  EXPECT_THAT(e, HasSubstr("spec.yaml:7"));
  EXPECT_THAT(e, HasSubstr("E: expected a number, found 'stiff'"));
  e = error(22, "      tip: {mass: 0.5, offset: [0.1, 0]}");
  EXPECT_THAT(e, HasSubstr("spec.yaml:22"));
  EXPECT_THAT(e, HasSubstr("expected 3 numbers"));
  e = error(17, "    boundary: {root: clamped}");
  EXPECT_THAT(e, HasSubstr("spec.yaml:17"));
  EXPECT_THAT(e, HasSubstr("'clamped'"));
  e = error(13, "  - {name: root, node: root, role: inbord}");
  EXPECT_THAT(e, HasSubstr("spec.yaml:13"));
  EXPECT_THAT(e, HasSubstr("'inbord'"));
}

TEST_F(ComponentSpecTest, MistypedBooleanIsNamedWithItsLine) {
  const std::string e = error(5, "  recombine: maybe");
  EXPECT_THAT(e, HasSubstr("spec.yaml:5"));
  EXPECT_THAT(e, HasSubstr("recombine"));
}

TEST_F(ComponentSpecTest, AugmentationWithNonPositiveMassIsRefused) {
  for (const char* m : {"0", "-0.5"}) {
    const std::string e = error(22, std::string("      tip: {mass: ") + m + "}");
    EXPECT_THAT(e, HasSubstr("spec.yaml:22")) << m;
    EXPECT_THAT(e, HasSubstr("mass: expected a value > 0")) << m;
  }
}

TEST_F(ComponentSpecTest, AugmentationInertiaNotPositiveDefiniteIsRefused) {
  std::string e = error(22, "      tip: {mass: 0.5, inertia: [0.01, -0.02, 0.03]}");
  EXPECT_THAT(e, HasSubstr("spec.yaml:22"));
  EXPECT_THAT(e, HasSubstr("inertia"));
  EXPECT_THAT(e, HasSubstr("positive definite"));
  e = error(22, "      tip: {mass: 0.5, inertia: [[1, 2, 0], [2, 1, 0], [0, 0, 1]]}");  // eigenvalues -1, 1, 3
  EXPECT_THAT(e, HasSubstr("spec.yaml:22"));
  EXPECT_THAT(e, HasSubstr("positive definite"));
  e = error(22, "      tip: {mass: 0.5, inertia: [[1, 0.1, 0], [0, 1, 0], [0, 0, 1]]}");  // not symmetric
  EXPECT_THAT(e, HasSubstr("spec.yaml:22"));
  EXPECT_THAT(e, HasSubstr("symmetric"));
  e = error(22, "      tip: {matrix: [[1,0,0,0,0,0],[0,1,0,0,0,0],[0,0,1,0,0,0],[0,0,0,1,0,0],[0,0,0,0,1,0],"
                "[0,0,0,0,0,0]]}");
  EXPECT_THAT(e, HasSubstr("spec.yaml:22"));
  EXPECT_THAT(e, HasSubstr("not positive definite"));
}

TEST_F(ComponentSpecTest, NotExactlyOneInboardInterfaceIsRefused) {
  std::string e = error(14, "  - {name: tip, node: tip, role: inboard}");
  EXPECT_THAT(e, HasSubstr("spec.yaml:13"));
  EXPECT_THAT(e, HasSubstr("exactly one with role inboard"));
  EXPECT_THAT(e, HasSubstr("found 2"));
  e = error(13, "  - {name: root, node: root, role: outboard}");
  EXPECT_THAT(e, HasSubstr("exactly one with role inboard"));
  EXPECT_THAT(e, HasSubstr("found 0"));
}

TEST_F(ComponentSpecTest, OtherBadValuesAreRefused) {
  std::string e = error(17, "    boundary: {rot: fixed}");
  EXPECT_THAT(e, HasSubstr("spec.yaml:17"));
  EXPECT_THAT(e, HasSubstr("'rot' is not a declared interface"));
  e = error(18, "    damping: 0.01");
  EXPECT_THAT(e, HasSubstr("spec.yaml:16"));
  EXPECT_THAT(e, HasSubstr("give modes (a count) or cutoff_hz"));
  e = error(24, "    damping: 1.5");
  EXPECT_THAT(e, HasSubstr("spec.yaml:24"));
  EXPECT_THAT(e, HasSubstr("[0, 1)"));
  e = error(14, "  - {name: root, node: tip, role: outboard}");
  EXPECT_THAT(e, HasSubstr("declared twice"));
  e = error(18, "    modes: 0");
  EXPECT_THAT(e, HasSubstr("spec.yaml:18"));
  EXPECT_THAT(e, HasSubstr("expected a count > 0"));
  e = error(10, "    material: steel");
  EXPECT_THAT(e, HasSubstr("spec.yaml:10"));
  EXPECT_THAT(e, HasSubstr("unknown material 'steel'"));
}

TEST_F(ComponentSpecTest, UnreadableSpecIsNamed) {
  std::string e;
  try {
    read_component_spec((dir_ / "absent.yaml").string());
  } catch (const InputError& x) {
    e = x.what();
  }
  EXPECT_THAT(e, HasSubstr("absent.yaml"));
  EXPECT_THAT(error(11, "    beam: {A: 1.0, Iy: [1.0e-6"), HasSubstr("not valid YAML"));
}

TEST_F(ComponentSpecTest, InterfaceNodeNotInTheMeshIsRefused) {
  std::string e = compute_error(14, "  - {name: tip, node: 999, role: outboard}", "pinned");
  EXPECT_THAT(e, HasSubstr("interface 'tip'"));
  EXPECT_THAT(e, HasSubstr("node id 999 is not in the mesh"));
  e = compute_error(14, "  - {name: tip, node: nosuch, role: outboard}", "pinned");
  EXPECT_THAT(e, HasSubstr("'nosuch'"));
  EXPECT_THAT(e, HasSubstr("interface 'tip'"));
}

TEST_F(ComponentSpecTest, CutoffThatKeepsNoModeIsRefused) {
  // The lowest elastic mode of this set (x-z bending, clamped there) is near 0.56 Hz.
  const std::string e = compute_error(18, "    cutoff_hz: 0.001", "pinned");
  EXPECT_THAT(e, HasSubstr("no elastic mode below the cutoff"));
  EXPECT_THAT(e, HasSubstr("mode set 'pinned'"));
}

TEST_F(ComponentSpecTest, SourceHashFollowsSpecAndMesh) {
  const ComponentSpec s = read_component_spec(write());
  const std::string h1 = source_sha256(s);
  EXPECT_EQ(h1.size(), 64u);
  EXPECT_EQ(source_sha256(read_component_spec(write())), h1);
  EXPECT_NE(source_sha256(read_component_spec(write(24, "    damping: 0.03"))), h1);
  std::ofstream(dir_ / "beam.geo", std::ios::app) << "// touched\n";
  EXPECT_NE(source_sha256(read_component_spec(write())), h1);
}

}  // namespace
}  // namespace fmbd::modes
