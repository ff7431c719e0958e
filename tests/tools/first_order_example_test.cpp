// SRMS Example 2 in CI (issue 6 item 5): the arm on a rigid spherical base,
// pitch joints at S and E, pinned-about-y mode sets augmented from the scene,
// the example examples/first_order at reduced size: mbsweep on its study file
// (first-order on, off, and on at 1/100 of the tolerances) at a modal cut of
// 20 Hz (3 + 5 modes) to keep CI short, sampled every 2 ms, the plots off.
// Independent checks of every run:
//   - the work-energy balance E(t) - E(0) = work of the joint torques (the
//     model is exactly Lagrangian whatever terms it keeps);
//   - the integration's own share of the on/off difference (the same model at
//     1/100 of the tolerances) is small against that difference, so the
//     difference is the terms' and not the integrator's;
//   - the validity monitor accepts every run.
// And the paper's finding for the large maneuver (Sec. V, Fig. 5): with the
// base turning by thousands of degrees the first-order terms change the upper
// arm's y deflection at E by more than 10 % RMS. The small case is reported,
// not gated (see docs/reports/srms/first-order.md for why its relative
// difference is not small in this model).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "tests/tools/example_study.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSource = FMBD_SOURCE_DIR;

// One test: CTest runs each gtest case in its own process, and the study (six
// 90 s runs) should run once.
TEST(FirstOrderExample, Example2TermsEnergyAndNoise) {
  const fs::path dir = fs::path(FMBD_BINARY_DIR) / "first-order-example";
  fs::create_directories(dir);
  const std::string modes = (dir / "modes").string();
  for (const char* spec : {"lower_arm_pitch_beam", "upper_arm_pitch_beam"})  // lower first: E's augmentation needs it
    ASSERT_EQ(run_command(std::string(GENMODES_EXE) + " " + kSource + "/meshes/srms/" + spec + ".yaml -q -o " + modes),
              0);
  // The example's study file at a 20 Hz cut, sampled every 2 ms.
  const fs::path study_path = example_study("first_order/first-order.yaml", dir / "first-order.yaml",
                                            {{R"(\ncut_hz: 100\n)", "\ncut_hz: 20\ninterval: 0.002\n"}});
  const nlohmann::json report = run_study(study_path, modes, dir / "report", "first-order.json");
  ASSERT_FALSE(report.is_null());
  std::map<std::pair<std::string, std::string>, nlohmann::json> runs;
  for (const auto& r : report["runs"]) runs[{r["case"].get<std::string>(), r["model"].get<std::string>()}] = r;
  ASSERT_EQ(runs.size(), 6u);

  // Every run: work-energy balance and validity.
  for (const char* c : {"large", "small"})
    for (const char* r : {"on", "off", "noise_floor"}) {
      const auto& one = runs.at({c, r});
      std::printf("  %-5s %-12s energy balance %.2e  base turn %7.1f deg  elbow %6.1f deg  max deflection %.3f L\n", c,
                  r, one["energy_balance"].get<double>(), one["summary"]["base turn"].get<double>(),
                  one["summary"]["elbow"].get<double>(), one["max_deflection_ratio"].get<double>());
      // The work is the trapezoidal rule on the 2 ms samples (interval): at
      // 10 ms the large case's balance is 2.3e-5 at both tolerances, the
      // quadrature's h^2 error; 2 ms divides that by 25.
      EXPECT_LT(one["energy_balance"].get<double>(), 5e-6) << c << " " << r;
      EXPECT_TRUE(one["valid"].get<bool>()) << c << " " << r;
    }
  // The on/off difference is the terms', not the integrator's.
  for (const char* c : {"large", "small"}) {
    const double diff = runs.at({c, "off"})["error"]["y at E"].get<double>();
    const double noise = runs.at({c, "noise_floor"})["error"]["y at E"].get<double>();
    std::printf("  %-5s relative RMS difference %.3e  noise floor %.2e\n", c, diff, noise);
    EXPECT_LT(noise, 0.1 * diff) << c;
    EXPECT_EQ(runs.at({c, "on"})["error"]["y at E"].get<double>(), 0.0) << "the reference against itself";
  }
  // Large rotations make the first-order terms matter (paper Fig. 5).
  EXPECT_GT(runs.at({"large", "on"})["summary"]["base turn"].get<double>(), 1000.0);
  EXPECT_GT(runs.at({"large", "off"})["error"]["y at E"].get<double>(), 0.10);
}

}  // namespace
