// The SRMS locked-joint comparison in CI (issue 6 item 4), the example
// examples/srms_comparison at reduced size: genmodes for every beam-link set,
// then mbsweep on the example's study file (comparison-beam.yaml) with the cuts
// reduced to 100 and 1000 Hz, the plots off: the one-body truth and the four
// three-body families over 0.5 s.
// The truth is the one-body model (free-free modes of the whole arm); the
// paper's claim (Sec. V) is that only augmented component modes let the
// three-body model match it. Gates, on the payload's rotation and position and
// the displacements of E and W:
//   1000 Hz: augmented error < 0.1 %, non-augmented at least 5x larger;
//    100 Hz: augmented error < 2 %,   non-augmented at least 5x larger.
// Issue 15 adds the Craig-Bampton and the free-interface-plus-residual-
// flexibility models (constraint or attachment shapes at each boom's outboard
// interface): at their 1000 Hz cut each error < 0.1 %, like the augmented one.
// The shoulder node's own rotation is reported, not gated (it is dominated by
// the modes near the cut in every truncated model).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/tools/example_study.hpp"
#include "modes/augmentation.hpp"
#include "modes/component_spec.hpp"
#include "scene/outboard_inertia.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSource = FMBD_SOURCE_DIR;
const std::vector<std::string> kGated = {"payload rotation", "payload position", "E displacement", "W displacement"};

class SrmsLocked : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::path(FMBD_BINARY_DIR) / "srms-locked";
    fs::create_directories(dir_);
    const std::string modes = (dir_ / "modes").string();
    for (const char* spec : {"lower_arm_beam", "upper_arm_beam", "arm_beam"})
      ASSERT_EQ(
          run_command(std::string(GENMODES_EXE) + " " + kSource + "/meshes/srms/" + spec + ".yaml -q -o " + modes), 0);
  }
  // The comparison runs only for the test that needs it (CTest runs each test
  // in its own process).
  static const nlohmann::json& report() {
    if (report_.is_null()) {
      const std::string modes = (dir_ / "modes").string();
      // The example's study file, its cuts reduced.
      const fs::path study_path = example_study("srms_comparison/comparison-beam.yaml", dir_ / "comparison.yaml",
                                                {{R"(cut_hz: \[100, 300, 1000\])", "cut_hz: [100, 1000]"}});
      report_ = run_study(study_path, modes, dir_ / "report", "comparison.json");
    }
    return report_;
  }
  static const nlohmann::json& find(const std::string& model, double cut) {
    for (const auto& r : report()["runs"])
      if (r["model"] == model && r["cut_hz"].get<double>() == cut) return r;
    throw std::runtime_error("no run " + model);
  }
  static void check_cut(double cut, double augmented_limit) {
    const auto& aug = find("augmented", cut);
    const auto& non = find("nonaugmented", cut);
    for (const auto& s : kGated) {
      const double ea = aug["error"][s].get<double>(), en = non["error"][s].get<double>();
      std::printf("  cut %6.0f Hz  %-17s augmented %.3e  non-augmented %.3e  ratio %.1f\n", cut, s.c_str(), ea, en,
                  en / ea);
      EXPECT_LT(ea, augmented_limit) << s << " at " << cut << " Hz";
      EXPECT_GT(en, 5 * ea) << s << " at " << cut << " Hz";
    }
    std::printf("  cut %6.0f Hz  S rotation (not gated): augmented %.3e  non-augmented %.3e\n", cut,
                aug["error"]["S rotation"].get<double>(), non["error"]["S rotation"].get<double>());
  }
  static fs::path dir_;
  static nlohmann::json report_;
};
fs::path SrmsLocked::dir_;
nlohmann::json SrmsLocked::report_;

}  // namespace

// Augmentation from the scene (scene/outboard_inertia.hpp: the lower arm's
// modal-file rigid data plus the scene's rigid payload, across the locked elbow
// and wrist) against augmentation from the FE models (the specs' rigid_of:
// R^T M R of the lower arm's mesh plus the payload): two constructions.
TEST_F(SrmsLocked, AugmentationFromTheSceneEqualsTheOneFromTheFeModels) {
  const std::string scene = kSource + "/meshes/srms/scenes/augmented.yaml", modes = (dir_ / "modes").string();
  auto upper = fmbd::modes::read_component_spec(kSource + "/meshes/srms/upper_arm_beam.yaml");
  auto lower = fmbd::modes::read_component_spec(kSource + "/meshes/srms/lower_arm_beam.yaml");
  fmbd::modes::resolve_augmentations(upper);  // rigid_of: the lower arm's FE model
  fmbd::modes::resolve_augmentations(lower);
  const auto at_E = fmbd::multibody::outboard_inertia(scene, "upper_arm", "E", modes);
  const auto at_W = fmbd::multibody::outboard_inertia(scene, "lower_arm", "W", modes);
  const auto& fe_E = upper.mode_set("free-augmented").augmentation.at(0).M;
  const auto& fe_W = lower.mode_set("fixed-augmented").augmentation.at(0).M;
  std::printf("  at E: |scene - FE| / |FE| = %.2e (mass %.4f slug)\n", (at_E.M - fe_E).norm() / fe_E.norm(), at_E.M(0, 0));
  std::printf("  at W: |scene - FE| / |FE| = %.2e\n", (at_W.M - fe_W).norm() / fe_W.norm());
  EXPECT_LT((at_E.M - fe_E).norm(), 1e-9 * fe_E.norm());
  EXPECT_LT((at_W.M - fe_W).norm(), 1e-12 * fe_W.norm());
  EXPECT_EQ(at_E.bodies, (std::vector<std::string>{"lower_arm", "payload"}));
}

TEST_F(SrmsLocked, OnlyAugmentedModesMatchTheTruth) {
  {
    SCOPED_TRACE("modes below 1000 Hz");
    check_cut(1000, 1e-3);
  }
  {
    SCOPED_TRACE("modes below 100 Hz");
    check_cut(100, 2e-2);
  }
}

TEST_F(SrmsLocked, CraigBamptonAndResidualFlexibilityMatchTheTruthAtTheir1000HzCut) {
  constexpr double kLimit = 1e-3;  // issue 15 item 3, the augmented model's gate at 1000 Hz
  for (const std::string model : {"craig_bampton", "residual_flexibility"}) {
    const auto& r = find(model, 1000);
    for (const auto& s : kGated) {
      const double e = r["error"][s].get<double>();
      std::printf("  cut 1000 Hz  %-20s %-17s error %.3e  shapes %d\n", model.c_str(), s.c_str(), e,
                  r["modes_total"].get<int>());
      EXPECT_LT(e, kLimit) << model << ": " << s;
    }
  }
}
