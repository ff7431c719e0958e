// The shipped SRMS-like arm specs (meshes/srms/*.yaml, issue 3 item 4 and
// issue 4 item 4), beam models only: every beam spec parses and builds; the
// upper arm's augmentation at E, built by rigid_of from the lower arm's spec,
// equals a closed-form sum of the lower boom tube, the wrist housing and the
// payload about E; the one-body free-free set has exactly six rigid modes; the
// shell specs carry the same physical numbers as the beam ones; and bad
// include / rigid_of input is refused with a clear message.
#include "modes/augmentation.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>

#include "fem/assembly.hpp"
#include "core/errors.hpp"
#include "fem/mesh.hpp"
#include "fem/model_builder.hpp"
#include "modes/component_spec.hpp"
#include "modes/mode_set.hpp"

namespace fmbd::modes {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The beam's consistent mass integrates rigid motions exactly, so R^T M R is
// the closed form to round-off (a few ulps of the largest entry, times the sums).
constexpr double kRigidMassTolerance = 1e-10;
// Same numbers in two files parsed from the same text: equal to round-off.
constexpr double kSameNumberTolerance = 1e-14;

const std::string kDir = std::string(FMBD_SOURCE_DIR) + "/meshes/srms/";

// Issue 3 item 4, written out here independently of srms_common.yaml and the .geo files.
constexpr double kFt = 1.0, kIn = 1.0 / 12.0;
constexpr double kOuterDiameter = 13.0 * kIn, kWall = 0.08 * kIn;
constexpr double kDensity = 3.221;            // slug/ft^3
constexpr double kXE = 20.93 * kFt, kXW = 44.10 * kFt, kZOffset = 0.75 * kFt;
constexpr double kWristMass = 10.0, kWristInertia = 1.2;
constexpr double kPayloadMass = 100.0, kPayloadInertia = 100.0, kPayloadOffsetX = 1.5;

Mat3 cross_matrix(const Vec3& c) {
  Mat3 C;
  C << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
  return C;
}

// 6x6 rigid mass about P of a body of mass m, centre c (from P), inertia I_c
// about its centre: kinetic energy with v_centre = v_P + w x c, and the
// parallel-axis theorem I_P = I_c + m (|c|^2 1 - c c^T).
Mat6 body_about(double m, const Vec3& c, const Mat3& I_c) {
  Mat6 M = Mat6::Zero();
  M.topLeftCorner<3, 3>() = m * Mat3::Identity();
  M.topRightCorner<3, 3>() = -m * cross_matrix(c);
  M.bottomLeftCorner<3, 3>() = m * cross_matrix(c);
  M.bottomRightCorner<3, 3>() = I_c + m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
  return M;
}

struct Built {
  ComponentSpec spec;
  fem::Model model;
  fem::SystemMatrices KM;
};

Built build(const std::string& file) {
  Built b{read_component_spec(kDir + file), {}, {}};
  b.model = fem::build_model(fem::read_mesh(b.spec.mesh_path, b.spec.mesh_options), b.spec.recipe);
  b.KM = fem::assemble(b.model, b.spec.mass);
  return b;
}

TEST(SrmsSpecs, EveryBeamSpecParsesAndBuilds) {
  struct Case {
    const char* file;
    size_t beams, masses, links;
    std::vector<std::string> sets;
  };
  // Issue 15: the Craig-Bampton and residual-flexibility sets, one per cut of the comparison.
  const std::vector<std::string> per_cut{"craig-bampton-100", "craig-bampton-300", "craig-bampton-1000",
                                         "residual-100",      "residual-300",      "residual-1000"};
  auto with_per_cut = [&](std::vector<std::string> v) {
    v.insert(v.end(), per_cut.begin(), per_cut.end());
    return v;
  };
  const std::vector<Case> cases{{"upper_arm_beam.yaml", 40, 2, 0, with_per_cut({"free-free", "free-augmented"})},
                                {"lower_arm_beam.yaml", 40, 1, 1, with_per_cut({"fixed", "fixed-augmented"})},
                                {"arm_beam.yaml", 80, 4, 1, {"free-free"}}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const Built b = build(c.file);
    EXPECT_EQ(b.spec.units, "slug-ft-s");
    EXPECT_EQ(b.model.beams.size(), c.beams);
    EXPECT_EQ(b.model.masses.size(), c.masses);
    EXPECT_EQ(b.model.rigid_links.size(), c.links);
    ASSERT_EQ(b.spec.mode_sets.size(), c.sets.size());
    for (size_t k = 0; k < c.sets.size(); ++k) {
      EXPECT_EQ(b.spec.mode_sets[k].name, c.sets[k]);
      const std::string& name = c.sets[k];
      const double cut = name.find('-') != std::string::npos && std::isdigit(name.back())
                             ? std::stod(name.substr(name.rfind('-') + 1))
                             : 1000.0;
      EXPECT_EQ(b.spec.mode_sets[k].cutoff_hz, cut) << name;
    }
    EXPECT_EQ(b.model.sets[0].beam.theory, fem::BeamTheory::Timoshenko);
    // The include is part of the source hash.
    ASSERT_FALSE(b.spec.sources.empty());
    EXPECT_EQ(fs::path(b.spec.sources[0]).filename(), "srms_common.yaml");
  }
}

TEST(SrmsSpecs, UpperArmAugmentationIsLowerArmAndPayloadAboutE) {
  ComponentSpec upper = read_component_spec(kDir + "upper_arm_beam.yaml");
  // Parsing did no FE work: the lower arm's rigid mass is only named, and a
  // mode set that needs it is refused until it is resolved.
  {
    const AugmentationSpec& parsed = upper.mode_set("free-augmented").augmentation.at(0);
    EXPECT_FALSE(parsed.resolved);
    ASSERT_EQ(parsed.rigid_of.size(), 1u);
    EXPECT_EQ(parsed.rigid_of[0].mode_set, "fixed-augmented");
    EXPECT_TRUE(parsed.M.isZero(0));
    const Built up = build("upper_arm_beam.yaml");
    try {
      compute_mode_set(up.spec, up.model, up.KM, up.spec.mode_set("free-augmented"));
      ADD_FAILURE() << "an unresolved augmentation was used";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("must be resolved first"));
      EXPECT_THAT(e.what(), HasSubstr("upper_arm_beam.yaml:"));
    }
  }
  resolve_augmentations(upper);
  const ModeSetSpec& set = upper.mode_set("free-augmented");
  ASSERT_EQ(set.augmentation.size(), 1u);
  const AugmentationSpec& a = set.augmentation[0];
  EXPECT_TRUE(a.resolved);
  EXPECT_EQ(a.interface, "E");

  // Closed form about E = (x_E, 0, 0): the lower boom tube from B = (x_E, 0, z)
  // to W = (x_W, 0, z), the wrist housing on W, the payload at W + (1.5, 0, 0).
  const double Ro = kOuterDiameter / 2, Ri = Ro - kWall, L = kXW - kXE;
  const double m_tube = kDensity * std::numbers::pi * (Ro * Ro - Ri * Ri) * L;
  const double r2 = Ro * Ro + Ri * Ri;  // thick-walled tube: Ixx = m r2 / 2, Iyy = m (r2 / 4 + L^2 / 12)
  const Mat3 I_tube = Vec3(m_tube * r2 / 2, m_tube * (r2 / 4 + L * L / 12), m_tube * (r2 / 4 + L * L / 12)).asDiagonal();
  const Mat6 expected = body_about(m_tube, Vec3(L / 2, 0, kZOffset), I_tube) +
                        body_about(kWristMass, Vec3(L, 0, kZOffset), kWristInertia * Mat3::Identity()) +
                        body_about(kPayloadMass, Vec3(L + kPayloadOffsetX, 0, kZOffset),
                                   kPayloadInertia * Mat3::Identity());
  EXPECT_LT((a.M - expected).norm(), kRigidMassTolerance * expected.norm())
      << "got\n" << a.M << "\nexpected\n" << expected;
  EXPECT_NEAR(a.M(0, 0), m_tube + kWristMass + kPayloadMass, kRigidMassTolerance * expected.norm());
  EXPECT_THAT(a.description, HasSubstr("lower_arm_beam.yaml"));
  EXPECT_THAT(a.description, HasSubstr("fixed-augmented"));

  // The 6x6 was taken about the lower arm's E, which is the upper arm's E.
  const Built up = build("upper_arm_beam.yaml");
  RigidSource src;
  src.spec_path = kDir + "lower_arm_beam.yaml";
  const RigidMass r = rigid_mass_of(src, "E");
  EXPECT_EQ(r.interface, "E");
  EXPECT_LT((r.point - up.model.nodes[interface_node(up.model, up.spec.interfaces[1])]).norm(), 1e-12 * kXE);
  // Without the payload: the tube and the housing alone.
  const Mat6 arm_only = expected - body_about(kPayloadMass, Vec3(L + kPayloadOffsetX, 0, kZOffset),
                                              kPayloadInertia * Mat3::Identity());
  EXPECT_LT((r.M - arm_only).norm(), kRigidMassTolerance * arm_only.norm());
}

TEST(SrmsSpecs, OneBodyFreeFreeHasSixRigidModes) {
  const Built b = build("arm_beam.yaml");
  const ModeSetResult res = compute_mode_set(b.spec, b.model, b.KM, b.spec.mode_set("free-free"));
  EXPECT_EQ(res.report.expected_rigid, 6);
  EXPECT_EQ(res.report.rigid_frequency_hz.size(), 6);
  ASSERT_GT(res.report.frequency_hz.size(), 0);
  EXPECT_GT(res.report.frequency_hz(0), 0.0);
  EXPECT_LT(res.report.frequency_hz(res.report.frequency_hz.size() - 1), 1000.0);
}

// Beam and shell versions of each link: the same material, housings, payload,
// and a tube whose shell (mid-surface radius R, thickness t) has the beam's area.
TEST(SrmsSpecs, ShellSpecsUseTheBeamSpecsNumbers) {
  for (const auto& [beam_file, shell_file] :
       std::vector<std::pair<std::string, std::string>>{{"lower_arm_beam.yaml", "lower_arm_shell.yaml"},
                                                         {"arm_beam.yaml", "arm_shell.yaml"}}) {
    SCOPED_TRACE(shell_file);
    const ComponentSpec beam = read_component_spec(kDir + beam_file);
    const ComponentSpec shell = read_component_spec(kDir + shell_file);
    ASSERT_FALSE(shell.recipe.shells.empty());
    const auto& bs = beam.recipe.beams[0];
    const auto& ss = shell.recipe.shells[0];
    EXPECT_EQ(bs.material.E, ss.material.E);
    EXPECT_EQ(bs.material.nu, ss.material.nu);
    EXPECT_EQ(bs.material.rho, ss.material.rho);
    const double D = shell.mesh_options.parameters.at("outer_diameter");
    const double t = shell.mesh_options.parameters.at("wall");
    EXPECT_EQ(ss.thickness, t);
    const double R = (D - t) / 2;
    EXPECT_NEAR(2 * std::numbers::pi * R * t, bs.section.A, kSameNumberTolerance * bs.section.A);
    ASSERT_EQ(beam.recipe.masses.size(), shell.recipe.masses.size());
    for (size_t k = 0; k < beam.recipe.masses.size(); ++k) {
      EXPECT_EQ(beam.recipe.masses[k].mass, shell.recipe.masses[k].mass);
      EXPECT_EQ(beam.recipe.masses[k].inertia, shell.recipe.masses[k].inertia);
      EXPECT_EQ(beam.recipe.masses[k].offset, shell.recipe.masses[k].offset);
    }
    // The shell specs hold the normal-mode sets only (the Craig-Bampton and
    // residual-flexibility sets of issue 15 are generated for the beam links).
    ASSERT_FALSE(shell.mode_sets.empty());
    for (const auto& ss_set : shell.mode_sets) {
      const ModeSetSpec& bs_set = beam.mode_set(ss_set.name);
      ASSERT_EQ(bs_set.augmentation.size(), ss_set.augmentation.size()) << ss_set.name;
      for (size_t j = 0; j < bs_set.augmentation.size(); ++j) {
        ASSERT_TRUE(bs_set.augmentation[j].resolved && ss_set.augmentation[j].resolved);  // given in the spec
        EXPECT_EQ(bs_set.augmentation[j].M, ss_set.augmentation[j].M) << ss_set.name;
      }
    }
  }
}

class SrmsBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("srms_specs_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    fs::copy_file(kDir + "lower_arm_beam.geo", dir_ / "lower_arm_beam.geo");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::string error_of(const std::string& path) {
    try {
      ComponentSpec s = read_component_spec(path);
      resolve_augmentations(s);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
  static std::string spec(const std::string& head, const std::string& augmentation) {
    return head +
           "body: b\nunits: slug-ft-s\nmesh: lower_arm_beam.geo\n"
           "materials: {m: {E: 1.0e9, nu: 0.3, density: 3.0}}\n"
           "sets: {boom: {material: m, beam: {theory: timoshenko, circular_tube: {outer_diameter: 1.0, wall: 0.01}}}}\n"
           "rigid_links: [{name: bracket, reference: E, nodes: boom_inboard}]\n"
           "interfaces:\n  - {name: E, node: E, role: inboard}\n  - {name: W, node: W, role: outboard}\n"
           "mode_sets:\n  - {name: fixed, boundary: {E: fixed}, modes: 2" +
           augmentation + "}\n";
  }
  fs::path dir_;
};

TEST_F(SrmsBadInput, IncludedFileMayHoldOnlyDefinitions) {
  write("common.yaml", "definitions: {x: &x 1.0}\nunits: SI\n");
  const std::string e = error_of(write("a.yaml", spec("include: common.yaml\n", "")));
  EXPECT_THAT(e, HasSubstr("common.yaml:2"));
  EXPECT_THAT(e, HasSubstr("only 'definitions', found 'units'"));
}

TEST_F(SrmsBadInput, MissingIncludeAndUnknownAliasNameTheFile) {
  EXPECT_THAT(error_of(write("a.yaml", spec("include: nowhere.yaml\n", ""))), HasSubstr("include: cannot open"));
  write("common.yaml", "definitions: {x: &x 1.0}\n");
  const std::string e = error_of(write("b.yaml", spec("include: common.yaml\n", ", damping: *nope")));
  EXPECT_THAT(e, HasSubstr("b.yaml:"));
  EXPECT_THAT(e, HasSubstr("not valid YAML"));
}

// Definitions in both the included file and the spec: one key twice in the
// text the loader reads, refused with both places named.
TEST_F(SrmsBadInput, DefinitionsInTheSpecAndItsIncludeAreRefused) {
  write("common.yaml", "definitions: {x: &x 1.0}\n");
  const std::string e = error_of(write("c.yaml", spec("include: common.yaml\ndefinitions: {y: 2.0}\n", "")));
  EXPECT_THAT(e, HasSubstr("c.yaml:"));
  EXPECT_THAT(e, HasSubstr("duplicate key 'definitions' (first given at "));
  EXPECT_THAT(e, HasSubstr("common.yaml:1"));
}

TEST_F(SrmsBadInput, RigidOfMissingSpecUnknownSetAndCycle) {
  EXPECT_THAT(error_of(write("a.yaml", spec("", ", augmentation: {W: {rigid_of: [missing.yaml]}}"))),
              HasSubstr("component spec '"));
  write("c.yaml", spec("", ""));
  EXPECT_THAT(error_of(write("d.yaml", spec("", ", augmentation: {W: {rigid_of: [{spec: c.yaml, mode_set: nope}]}}"))),
              HasSubstr("no mode set named 'nope'"));
  const std::string e = error_of(write("e.yaml", spec("", ", augmentation: {W: {rigid_of: [e.yaml]}}")));
  EXPECT_THAT(e, HasSubstr("cycle"));
  EXPECT_THAT(error_of(write("f.yaml", spec("", ", augmentation: {W: {rigid_of: [c.yaml], mass: 1}}"))),
              HasSubstr("not several"));
}

// Parse, then resolve (issue 16 item 2): parsing names the scene without
// reading it; resolving needs the scene layer (multibody implements
// modes/scene_inertia.hpp), and without it the set and line are named.
TEST_F(SrmsBadInput, FromSceneIsResolvedOnlyByTheSceneLayer) {
  write("s.yaml", "not: a scene the spec parser would understand\n");
  const std::string path = write("g.yaml", spec("", ", augmentation: {W: {from_scene: {scene: s.yaml, body: b}}}"));
  const ComponentSpec parsed = read_component_spec(path);
  const AugmentationSpec& a = parsed.mode_set("fixed").augmentation.at(0);
  EXPECT_FALSE(a.resolved);
  EXPECT_EQ(fs::path(a.scene_path).filename(), "s.yaml");
  const std::string e = error_of(path);
  EXPECT_THAT(e, HasSubstr("g.yaml:"));
  EXPECT_THAT(e, HasSubstr("mode set 'fixed': augmentation at W comes from scene"));
  EXPECT_THAT(e, HasSubstr("only the scene layer can read"));
}

}  // namespace
}  // namespace fmbd::modes
