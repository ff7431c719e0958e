// Issue 14: the component-spec reader refuses what a careless or hostile user
// writes, naming the file, line and field, what was expected and what was
// found. A table of edits of the tiny beam spec (tests/tools/data/beam.yaml),
// each with the fragment its message must hold.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "modes/component_spec.hpp"

namespace fmbd::modes {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Edit {
  const char* name;
  const char* from;  // replaced once in beam.yaml
  const char* to;
  const char* fragment;
};

class SpecTest : public ::testing::TestWithParam<Edit> {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / msg("fmbd-hostile-spec-", ::getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(std::string(FMBD_SOURCE_DIR) + "/tests/tools/data/beam.geo", dir_ / "beam.geo");
    base_ = text_of(std::string(FMBD_SOURCE_DIR) + "/tests/tools/data/beam.yaml");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string error_for(const std::string& text, const std::string& file = "spec.yaml") {
    const std::string path = (dir_ / file).string();
    std::ofstream(path) << text;
    try {
      read_component_spec(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(accepted)";
  }
  static inline fs::path dir_;
  static inline std::string base_;
};

TEST_P(SpecTest, RefusedWithFileLineFieldAndValue) {
  const Edit& e = GetParam();
  std::string text = base_;
  const auto at = text.find(e.from);
  ASSERT_NE(at, std::string::npos) << e.from;
  text.replace(at, std::string(e.from).size(), e.to);
  const std::string m = error_for(text);
  EXPECT_THAT(m, HasSubstr((dir_ / "spec.yaml").string())) << e.name;
  EXPECT_THAT(m, HasSubstr(e.fragment)) << e.name;
}

INSTANTIATE_TEST_SUITE_P(
    Issue14, SpecTest,
    ::testing::Values(
        Edit{"duplicate_key", "E: 1.0e6,", "E: 5, E: 1.0e8,", ":6: duplicate key 'E'"},
        Edit{"body_escapes", "body: beam", "body: ../../escape", ":2: body: expected a name usable in a file name"},
        Edit{"body_empty", "body: beam", "body: \"\"", "body: expected a name, found ''"},
        Edit{"set_hidden", "name: pinned\n", "name: .hidden\n", "mode set.name: expected a name usable in a file name"},
        Edit{"units", "units: SI", "units: furlongs", ":3: units: expected one of SI, slug-ft-s"},
        Edit{"n_elements_zero", "mesh: beam.geo", "mesh: beam.geo\nmesh_options: {parameters: {n_elements: 0}}",
             "mesh_options.parameters.n_elements: expected a whole number from 1 to 1000000000, found 0"},
        Edit{"n_elements_negative", "mesh: beam.geo", "mesh: beam.geo\nmesh_options: {parameters: {n_elements: -5}}",
             "found -5"},
        Edit{"n_elements_fraction", "mesh: beam.geo", "mesh: beam.geo\nmesh_options: {parameters: {n_elements: 2.5}}",
             "found 2.5"},
        Edit{"n_elements_huge", "mesh: beam.geo", "mesh: beam.geo\nmesh_options: {parameters: {n_elements: 1e9}}",
             "1000000000 mesh elements exceed the limit of 2000000 (set FMBD_MAX_ELEMENTS"},
        Edit{"parameter_nan", "mesh: beam.geo", "mesh: beam.geo\nmesh_options: {parameters: {length: .nan}}",
             "mesh_options.parameters.length: expected a finite number"},
        Edit{"parameter_huge", "mesh: beam.geo", "mesh: beam.geo\nmesh_options: {parameters: {length: 1e300}}",
             "expected a finite number of magnitude at most 1000000000"},
        Edit{"element_size_inf", "mesh: beam.geo", "mesh: beam.geo\nmesh_options: {element_size: .inf}",
             "mesh_options.element_size: expected a finite number"},
        Edit{"material_nan", "E: 1.0e6,", "E: .nan,", "material 'unit'.E: expected a finite number"},
        Edit{"joint_axis_zero", "axis: [0, 0, 1]}}", "axis: [0, 0, 0]}}",
             "interface 'root'.joint.axis: expected a nonzero axis, got '[0, 0, 0]'"},
        Edit{"two_interfaces_one_node", "node: tip,", "node: root,", "two interfaces cannot share a node"},
        Edit{"augmentation_at_q", "      tip: {mass: 0.5}", "      root: {mass: 0.5}",
             "'root' is the inboard interface q"},
        Edit{"triangle_inequality", "tip: {mass: 0.5}", "tip: {mass: 0.5, inertia: [1, 1, 5]}",
             "violate the triangle inequality"},
        Edit{"offset_nan", "tip: {mass: 0.5}", "tip: {mass: 0.5, offset: [.nan, 0, 0]}", "expected a finite number"},
        Edit{"list_as_key", "materials:\n", "materials:\n  [a, b]: {E: 1, nu: 0.3, density: 1}\n",
             "materials: expected a name as key, found a list of 2"},
        Edit{"include_device", "body: beam", "include: /dev/zero\nbody: beam", "is not a regular file"},
        Edit{"cb_unknown_interface", "    modes: 4\n", "    modes: 4\n    craig_bampton: {elbow: all}\n", "craig_bampton: 'elbow' is not a declared interface (expected one of: root, tip)"},
        Edit{"cb_bad_dof", "    modes: 4\n", "    modes: 4\n    craig_bampton: {tip: [ux, wz]}\n", "craig_bampton.tip: expected DOF names ux, uy, uz, rx, ry, rz, found 'wz'"},
        Edit{"cb_dof_twice", "    modes: 4\n", "    modes: 4\n    craig_bampton: {tip: [ux, ux]}\n", "DOF 'ux' is given twice"},
        Edit{"cb_empty_dofs", "    modes: 4\n", "    modes: 4\n    craig_bampton: {tip: []}\n", "expected all or a non-empty list of DOFs"},
        Edit{"cb_not_a_map", "    modes: 4\n", "    modes: 4\n    craig_bampton: [tip]\n", "craig_bampton: expected a map interface: all | [ux, uy, uz, rx, ry, rz], found"},
        Edit{"cb_on_fixed_interface", "    modes: 4\n", "    modes: 4\n    craig_bampton: {root: all}\n", "interface 'root' is pinned in this set's boundary; expected an interface the boundary leaves free"},
        Edit{"rf_unknown_interface", "    modes: 4\n", "    modes: 4\n    residual_flexibility: [wrist]\n", "residual_flexibility: 'wrist' is not a declared interface"},
        Edit{"rf_twice", "    modes: 4\n", "    modes: 4\n    residual_flexibility: [tip, tip]\n", "interface 'tip' is given twice"},
        Edit{"rf_on_fixed_interface", "    modes: 4\n", "    modes: 4\n    residual_flexibility: [root]\n", "interface 'root' is pinned in this set's boundary"},
        Edit{"rf_and_cb", "    modes: 4\n", "    modes: 4\n    craig_bampton: {tip: all}\n    residual_flexibility: [tip]\n", "expected either craig_bampton (fixed-interface modes) or residual_flexibility (free-interface modes), found both"},
        Edit{"basis_unknown", "    modes: 4\n", "    modes: 4\n    craig_bampton: {tip: all}\n    basis: skew\n", "basis: expected orthogonal or raw, found 'skew'"},
        Edit{"basis_alone", "    modes: 4\n", "    modes: 4\n    basis: raw\n", "basis: applies to craig_bampton or residual_flexibility sets; this set has neither"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST_F(SpecTest, TheUnchangedSpecIsAccepted) { EXPECT_EQ(error_for(base_), "(accepted)"); }

TEST_F(SpecTest, AFolderOrASymlinkLoopIsNamedAsSuch) {
  fs::create_directories(dir_ / "folder.yaml");
  EXPECT_THAT(error_for(base_, "ok.yaml"), "(accepted)");
  try {
    read_component_spec((dir_ / "folder.yaml").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("folder.yaml: is a folder, not a file"));
  }
  fs::create_symlink(dir_ / "l1", dir_ / "l2");
  fs::create_symlink(dir_ / "l2", dir_ / "l1");
  try {
    read_component_spec((dir_ / "l1").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("Too many levels of symbolic links"));
  }
}

}  // namespace
}  // namespace fmbd::modes
