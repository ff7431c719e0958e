// mbsweep on a tiny sweep (issue 7 item 1): the rigid compound pendulum of
// meshes/scenes/pendulum.yaml (no modal file), two integrators x three
// settings. Checks the CSV (one row per run, in order, complete) against the
// sweep description, and two independent expectations on the errors measured
// against the reference run: an adaptive method's error falls as its
// tolerance is tightened, and fixed-step RK4's error falls by at least 2^3
// per halving of the step (order 4, with margin for the asymptotic range).
// Bad input: an unknown field and an unknown signal are named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifndef MBSWEEP_EXE
#define MBSWEEP_EXE FMBD_BINARY_DIR "/tools/mbsweep"
#endif

namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr double kMinRk4HalvingRatio = 8;  // 2^(p-1) for p = 4: order above 3 on halving h

struct Result {
  int status = -1;
  std::string out;
};

Result run(const std::string& args) {
  Result r;
  const std::string cmd = std::string(MBSWEEP_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (p && fgets(buf, sizeof buf, p)) r.out += buf;
  const int st = p ? pclose(p) : -1;
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

fs::path work_dir() {
  const fs::path d = fs::path(FMBD_BINARY_DIR) / "tests" / "tools" / "mbsweep-out";
  fs::create_directories(d);
  return d;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = work_dir() / name;
  std::ofstream(p) << text;
  return p;
}

const std::string kPendulum = std::string(FMBD_SOURCE_DIR) + "/meshes/scenes/pendulum.yaml";

std::string sweep_text(const std::string& extra = "") {
  return "scene: " + kPendulum +
         "\n"
         "t_end: 2\n"
         "interval: 0.04\n"  // a multiple of every fixed step: outputs do not cut the steps
         "repeats: 1\n"
         "signals: [pivot.q, \"bar.tip.position[x]\"]\n"
         "integrators:\n"
         "  - {method: arkode-erk, rtol: [1.0e-3, 1.0e-5, 1.0e-7]}\n"
         "  - {method: fixed-erk, order: 4, step: [0.04, 0.02, 0.01]}\n" +
         extra;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) { f.push_back(cell); cell.clear(); }
      else cell += c;
    }
    f.push_back(cell);
    rows.push_back(f);
  }
  return rows;
}

int column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(Mbsweep, TinySweepRowsAndErrorsFallWithTolerance) {
  const fs::path sweep = write("tiny.yaml", sweep_text());
  const fs::path prefix = work_dir() / "out" / "tiny";  // -o a folder, the files named after the sweep
  fs::remove(prefix.string() + ".csv");
  const Result r = run(sweep.string() + " -o " + (work_dir() / "out").string() + " --no-plot");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("reference: finest variant 'scene'"));
  const auto rows = read_csv(prefix.string() + ".csv");
  ASSERT_EQ(rows.size(), 1u + 6u) << "header + 1 variant x 6 settings";
  const auto& h = rows[0];
  const int method = column(h, "method"), rtol = column(h, "rtol"), step = column(h, "step"),
            err = column(h, "error"), complete = column(h, "complete"), steps = column(h, "steps");
  column(h, "error[pivot.q]");
  column(h, "error[bar.tip.position[x]]");
  const std::vector<std::string> methods = {"arkode-erk", "arkode-erk", "arkode-erk", "fixed-erk", "fixed-erk", "fixed-erk"};
  std::vector<double> e;
  for (int i = 0; i < 6; ++i) {
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), h.size());
    EXPECT_EQ(row[method], methods[i]);
    EXPECT_EQ(row[complete], "1");
    EXPECT_GT(std::stol(row[steps]), 0);
    EXPECT_EQ(row[i < 3 ? step : rtol], "") << "rtol for adaptive rows, step for fixed ones";
    ASSERT_FALSE(row[err].empty());
    e.push_back(std::stod(row[err]));
    EXPECT_GT(e.back(), 0) << "the reference is a different (tighter) run";
  }
  // adaptive: tightening rtol 100x reduces the error
  EXPECT_LT(e[1], e[0]);
  EXPECT_LT(e[2], e[1]);
  // RK4: halving the step reduces the error by about 16
  EXPECT_GT(e[3] / e[4], kMinRk4HalvingRatio);
  EXPECT_GT(e[4] / e[5], kMinRk4HalvingRatio);
  // the markdown has every run and the per-method summary
  std::ifstream md(prefix.string() + ".md");
  std::stringstream ss;
  ss << md.rdbuf();
  EXPECT_THAT(ss.str(), HasSubstr("## Every run"));
  EXPECT_THAT(ss.str(), HasSubstr("## Tightest setting per variant and integrator"));
}

TEST(Mbsweep, UnknownFieldIsNamed) {
  const fs::path sweep = write("bad_field.yaml", sweep_text("repeets: 2\n"));
  const Result r = run(sweep.string() + " -o " + (work_dir() / "bad").string() + " --no-plot");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("bad_field.yaml:9: the sweep: unknown field 'repeets'"));
}

TEST(Mbsweep, UnknownSignalIsNamed) {
  std::string text = sweep_text();
  text.replace(text.find("pivot.q"), 7, "pivot.x");
  const fs::path sweep = write("bad_signal.yaml", text);
  const Result r = run(sweep.string() + " -o " + (work_dir() / "bad").string() + " --no-plot");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("'pivot.x' is not an output of the scene"));
  EXPECT_THAT(r.out, HasSubstr("pivot.q"));  // the list of what there is
}

TEST(Mbsweep, TwoVariantsOfOneNameAreRefused) {
  // Issue 14 item 5: their rows and plot curves would be indistinguishable.
  const fs::path sweep = write("twice.yaml", sweep_text("variants:\n  - {name: a, scene: " + kPendulum +
                                                       "}\n  - {name: a, scene: " + kPendulum + "}\n"));
  const Result r = run(sweep.string() + " -o " + (work_dir() / "twice").string() + " --no-plot");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("twice.yaml:11: variants[1]: name: variant 'a' is named twice"));
  EXPECT_FALSE(fs::exists(work_dir() / "twice" / "twice.csv"));
}

TEST(Mbsweep, FileAsOutputIsRefusedBeforeAnyRun) {
  const fs::path sweep = write("to_file.yaml", sweep_text());
  const fs::path file = write("not_a_folder.txt", "a file\n");
  const Result r = run(sweep.string() + " -o " + file.string() + " --no-plot");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("-o " + file.string() + ": is a file; expected a folder"));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("[1/")));  // no run started
}

// Bad study files (issue 14, formerly first_order_study's and srms_compare's
// flags): refused by file, line and field before any run, nothing written.
TEST(Mbsweep, MissingCaseSceneIsNamedAndNothingWritten) {
  const fs::path sweep = write("missing_case.yaml", "cases:\n  - {name: huge, scene: huge.yaml}\nsignals: [pivot.q]\n");
  const fs::path out = work_dir() / "missing_case";
  fs::remove_all(out);
  const Result r = run(sweep.string() + " -o " + out.string() + " --no-plot");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("huge.yaml"));
  EXPECT_FALSE(fs::exists(out / "missing_case.csv"));
}

TEST(Mbsweep, NegativeCutIsRefusedWithItsLine) {
  const fs::path sweep = write("negative_cut.yaml", sweep_text("cut_hz: [100, -5]\n"));
  const fs::path out = work_dir() / "negative_cut";
  fs::remove_all(out);
  const Result r = run(sweep.string() + " -o " + out.string() + " --no-plot");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("negative_cut.yaml:9: cut_hz: expected a positive number, found"));
  EXPECT_FALSE(fs::exists(out / "negative_cut.csv"));
}

TEST(Mbsweep, UnknownReferenceVariantIsNamed) {
  const fs::path sweep = write("ref_variant.yaml", "scene: " + kPendulum + "\nt_end: 0.1\nsignals: [pivot.q]\n"
                               "variants: [{name: a}]\nreference: {variant: b}\n");
  const Result r = run(sweep.string() + " -o " + (work_dir() / "ref_variant").string() + " --no-plot");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.out, HasSubstr("ref_variant.yaml:5: reference.variant: expected the name of a variant, found 'b'"));
}

// A variant as the reference, the scene's own integrator, a derived signal and
// the energy balance: a run compared with itself has error 0, the same model
// at 1/100 of the tolerances a small nonzero one; with no loads the work is 0,
// so the balance is the energy drift over itself (1 where E moves at all).
TEST(Mbsweep, VariantReferenceAndDerivedSignals) {
  const fs::path sweep = write("variant_ref.yaml", "scene: " + kPendulum + "\nt_end: 1\nrepeats: 1\n"
                               "signals:\n  - {name: tip, point: {frame: bar, offset: [1, 0, 0]}, change_from_start: true,"
                               " metric: rms}\n  - {name: swing, dataset: pivot.q, compare: false, summary: peak}\n"
                               "variants:\n  - {name: own}\n  - {name: tight, tolerance_scale: 0.01}\n"
                               "reference: {variant: own}\n");
  const fs::path out = work_dir() / "variant_ref";
  const Result r = run(sweep.string() + " -o " + out.string() + " --no-plot -q");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto rows = read_csv(out / "variant_ref.csv");
  ASSERT_EQ(rows.size(), 3u);
  const int err = column(rows[0], "error[tip]"), peak = column(rows[0], "peak[swing]");
  EXPECT_EQ(std::stod(rows[1][err]), 0.0);
  EXPECT_GT(std::stod(rows[2][err]), 0.0);
  EXPECT_LT(std::stod(rows[2][err]), 1e-6);
  // the pendulum swings from 5 degrees (0.0873 rad) through the bottom: its peak |q| is its amplitude
  EXPECT_NEAR(std::stod(rows[1][peak]), 5 * M_PI / 180, 1e-6);
}

TEST(Mbsweep, BadFlagPrintsUsage) {
  const Result r = run("--bogus");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.out, HasSubstr("sage"));
}

}  // namespace
