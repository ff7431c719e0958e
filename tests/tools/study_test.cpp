// The study driver's parts (tools/study/, issue 16 item 4) against closed forms:
// the RMS and max-relative errors of sampled sines, shared against
// per-component scales, a point on a rotated frame, the work-energy balance of
// a motion whose work is known, interpolation of a linear reference; and the
// study file's messages for bad input ("FILE:LINE: field: expected ..., found ...").
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/errors.hpp"
#include "tools/study/derived_signals.hpp"
#include "tools/study/energy_balance.hpp"
#include "tools/study/metrics.hpp"
#include "tools/study/study_file.hpp"

namespace {

namespace st = fmbd::tools::study;
namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr double kTol = 1e-12;  // relative: sums of a few hundred rounded terms

// N samples per period over P whole periods of sin(2 pi t), t_i = i / N (endpoint excluded).
st::Series sampled(int N, int P, const std::function<std::vector<double>(double)>& f, std::vector<std::string> cols) {
  st::Series s;
  s.columns = std::move(cols);
  for (int i = 0; i < N * P; ++i) {
    const double t = static_cast<double>(i) / N;
    s.t.push_back(t);
    for (double v : f(t)) s.x.push_back(v);
  }
  return s;
}

TEST(StudyMetrics, RmsOfAnOffsetSineIsTheOffsetOverOneOverRootTwo) {
  // sum_i sin^2(2 pi i / N) = N/2 per period (N > 2): rms(sin) = 1/sqrt(2) exactly
  // on the samples, so rms(c) / rms(sin) = c sqrt(2).
  const double c = 0.03;
  const auto ref = sampled(64, 3, [](double t) { return std::vector<double>{std::sin(2 * M_PI * t)}; }, {"y"});
  const auto run = sampled(64, 3, [&](double t) { return std::vector<double>{std::sin(2 * M_PI * t) + c}; }, {"y"});
  const double e = st::signal_error(run, ref, 0, 3, st::Metric::Rms, st::Scale::Shared);
  EXPECT_NEAR(e, c * std::sqrt(2.0), kTol * c);
}

TEST(StudyMetrics, SharedScaleAgainstPerComponent) {
  // components sin and 0.01 sin, both off by 1e-3: on the shared scale the
  // larger peak (1, sampled at t = 1/4) divides, per component each its own.
  const double d = 1e-3;
  auto f = [](double t) { return std::vector<double>{std::sin(2 * M_PI * t), 0.01 * std::sin(2 * M_PI * t)}; };
  const auto ref = sampled(64, 1, f, {"a", "b"});
  const auto run = sampled(64, 1, [&](double t) { auto v = f(t); v[0] += d; v[1] += d; return v; }, {"a", "b"});
  EXPECT_NEAR(st::signal_error(run, ref, 0, 1, st::Metric::MaxRelative, st::Scale::Shared), d, kTol);
  EXPECT_NEAR(st::signal_error(run, ref, 0, 1, st::Metric::MaxRelative, st::Scale::PerComponent), d / 0.01, 1e-9);
  // rms per component: the second component's rms is 0.01 / sqrt(2)
  EXPECT_NEAR(st::signal_error(run, ref, 0, 1, st::Metric::Rms, st::Scale::PerComponent), d * std::sqrt(2.0) / 0.01, 1e-9);
  // rms shared: sqrt(2 d^2 / ((1 + 1e-4) / 2))
  EXPECT_NEAR(st::signal_error(run, ref, 0, 1, st::Metric::Rms, st::Scale::Shared), std::sqrt(4 * d * d / (1 + 1e-4)), 1e-12);
}

TEST(StudyMetrics, LinearReferenceIsInterpolatedExactlyAndTheWindowCuts) {
  st::Series ref{{0, 1, 2}, {0, 2, 4}, {"x"}};              // x = 2 t
  st::Series run{{0.25, 0.5, 1.5, 1.9}, {0.5, 1.0, 3.0, 10}, {"x"}};  // on the line, but the last sample
  EXPECT_DOUBLE_EQ(st::interpolate(ref, 0, 1.5), 3.0);
  EXPECT_NEAR(st::signal_error(run, ref, 0, 1.6, st::Metric::MaxRelative, st::Scale::Shared), 0, kTol);
  EXPECT_NEAR(st::signal_error(run, ref, 0, 2, st::Metric::MaxRelative, st::Scale::Shared), (10 - 3.8) / 4, kTol);
  EXPECT_TRUE(std::isnan(st::signal_error(run, ref, 1.95, 2, st::Metric::Rms, st::Scale::Shared)));
}

TEST(StudyDerivedSignals, PointOnARotatedFrameAndChangeFromStart) {
  // frame N at p = (1, 2, 3), rotated by 90 deg about z at the second sample:
  // the point at (1.5, 0, 0) in N is p + (1.5, 0, 0), then p + (0, 1.5, 0).
  fmbd::multibody::TimeHistory h;
  h.time = {0, 1};
  h.signals = {{"B.N.position", {"x", "y", "z"}, ""}, {"B.N.quaternion", {"w", "x", "y", "z"}, ""}};
  const double c = std::cos(M_PI / 4), s = std::sin(M_PI / 4);
  h.values = {{1, 2, 3, 1, 2, 3}, {1, 0, 0, 0, c, 0, 0, s}};
  st::SignalDef d;
  d.name = "tip";
  d.frame = "B.N";
  d.offset = {1.5, 0, 0};
  const st::Series p = st::derive(h, d, "test");
  ASSERT_EQ(p.width(), 3);
  const std::vector<double> expected = {2.5, 2, 3, 1, 3.5, 3};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(p.x[k], expected[k], kTol) << k;
  d.change_from_start = true;
  d.components = {"y", "0"};  // by name and by index
  const st::Series q = st::derive(h, d, "test");
  EXPECT_EQ(q.columns, (std::vector<std::string>{"y", "x"}));
  const std::vector<double> moved = {0, 0, 1.5, -1.5};
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(q.x[k], moved[k], kTol) << k;
  d.components = {"q"};
  try {
    st::derive(h, d, "study.yaml");
    ADD_FAILURE() << "no error for column q";
  } catch (const fmbd::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("study.yaml: signals: 'tip': no column 'q' (columns: x, y, z)"));
  }
  EXPECT_EQ(st::renamed(d, {{"B", "arm"}}).frame, "arm.N");
}

TEST(StudyDerivedSignals, SummariesOfAKnownMotion) {
  // |w| = 2 on [0, 3]: turned 6; peak of (t - 0) with t in [0, 3]: 3
  st::Series w{{0, 1, 2, 3}, {0, 2, 0, 0, 0, 2, 2, 0, 0, 0, 0, 2}, {"wx", "wy", "wz"}};
  EXPECT_NEAR(st::summarise(w, st::Summary::IntegralOfNorm), 6, kTol);
  st::Series q{{0, 1, 2, 3}, {0, -1, 3, 2}, {"r1"}};
  EXPECT_NEAR(st::summarise(q, st::Summary::Peak), 3, kTol);
}

TEST(StudyEnergyBalance, BalancedAndUnbalancedMotions) {
  // power P = 2t does the work W = t^2 (the trapezoidal rule is exact for a linear power)
  std::vector<double> t, E, E2, P;
  for (int i = 0; i <= 50; ++i) {
    t.push_back(0.1 * i);
    E.push_back(t.back() * t.back() + 7);  // E0 = 7
    E2.push_back(1.1 * t.back() * t.back());
    P.push_back(2 * t.back());
  }
  EXPECT_LT(st::energy_balance(t, E, P), 1e-13);
  // E - E0 = 1.1 t^2 against W = t^2: max |0.1 t^2| / max |1.1 t^2|
  EXPECT_NEAR(st::energy_balance(t, E2, P), 0.1 / 1.1, kTol);
}

// ------------------------------------------------------------ bad study files

const std::string kPendulum = std::string(FMBD_SOURCE_DIR) + "/meshes/scenes/pendulum.yaml";

// The message read_study gives for the study file `name` holding `text`.
std::string read_error(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(FMBD_BINARY_DIR) / "tests" / "tools" / "study-files";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  try {
    st::read_study(p.string(), "");
  } catch (const fmbd::InputError& e) {
    return e.what();
  }
  return "no error";
}

// The pendulum study with one signal and `text` after it (from line 3).
std::string study_error(const std::string& name, const std::string& text) {
  return read_error(name, "scene: " + kPendulum + "\nsignals: [pivot.q]\n" + text);
}

TEST(StudyFile, BadFieldsAreNamedWithTheirLine) {
  EXPECT_THAT(study_error("metric.yaml", "metric: rmss\n"),
              HasSubstr("metric.yaml:3: metric: expected one of max_relative, rms, found 'rmss'"));
  EXPECT_THAT(study_error("refvariant.yaml", "t_end: 1\nreference: {variant: nope}\n"),
              HasSubstr("refvariant.yaml:4: reference.variant: expected the name of a variant, found 'nope'"));
  EXPECT_THAT(study_error("percut.yaml", "variants:\n  - {name: a, per_cut_files: true}\n"),
              HasSubstr("percut.yaml:4: variants[0]: per_cut_files needs cut_hz"));
  EXPECT_THAT(study_error("plot.yaml", "plots:\n  - {script: " + kPendulum + ", output: out.pdf}\n"),
              HasSubstr("plot.yaml:4: plots[0].output: expected a file name NAME.png in the output folder, found 'out.pdf'"));
  EXPECT_THAT(study_error("cases.yaml", "cases: [{name: a, scene: x.yaml}]\n"),
              HasSubstr("cases.yaml:3: cases: give either 'scene' or 'cases', not both"));
}

TEST(StudyFile, BadSignalsAreNamedWithTheirLine) {
  // the signal on line 3
  const auto bad = [](const std::string& name, const std::string& signal) {
    return read_error(name, "scene: " + kPendulum + "\nsignals:\n  - " + signal + "\n");
  };
  EXPECT_THAT(bad("point.yaml", "{name: tip, point: {frame: bar.tip, offset: [1, 0]}}"),
              HasSubstr("point.yaml:3: signals[0].point.offset: expected 3 numbers, found a list of 2"));
  EXPECT_THAT(bad("scale2.yaml", "{dataset: pivot.q, scale: both}"),
              HasSubstr("scale2.yaml:3: signals[0].scale: expected one of shared, per_component, found 'both'"));
  EXPECT_THAT(bad("summary.yaml", "{dataset: pivot.q, compare: false}"),
              HasSubstr("summary.yaml:3: signals[0]: a signal with compare: false needs a 'summary'"));
  EXPECT_THAT(bad("both.yaml", "{dataset: pivot.q, point: {frame: bar, offset: [0, 0, 0]}}"),
              HasSubstr("both.yaml:3: signals[0]: give either 'dataset' or 'point', not both"));
}

}  // namespace
