// The shared validation layer (core/validate.hpp, core/files.hpp): a table of
// bad inputs per rule with the message fragment each must give, and the
// good inputs each must let through.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include "core/files.hpp"
#include "core/validate.hpp"

namespace fmbd::core {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

struct Case {
  const char* name;
  std::function<void()> call;
  const char* fragment;
};

class Refused : public ::testing::TestWithParam<Case> {};

TEST_P(Refused, WithItsMessage) {
  EXPECT_THAT(error_of(GetParam().call), HasSubstr(GetParam().fragment)) << GetParam().name;
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

Eigen::Matrix3d diag(double a, double b, double c) { return Eigen::Vector3d(a, b, c).asDiagonal(); }
std::string line_of(int l) { return msg("f.yaml:", l + 1); }

INSTANTIATE_TEST_SUITE_P(
    Rules, Refused,
    ::testing::Values(
        Case{"nan", [] { require_finite(kNaN, "E"); }, "E: expected a finite number, found nan"},
        Case{"inf", [] { require_positive(kInf, "t_end"); }, "t_end: expected a finite number > 0, found inf"},
        Case{"zero", [] { require_positive(0, "t_end"); }, "found 0"},
        Case{"range", [] { require_in_range(10, 0, 0.5, "rtol", "a tolerance in (0, 0.5]"); },
             "rtol: expected a tolerance in (0, 0.5], found 10"},
        Case{"fraction", [] { require_count(2.5, 1, 100, "n"); }, "n: expected a whole number from 1 to 100, found 2.5"},
        Case{"negative count", [] { require_count(-5, 1, 100, "n"); }, "found -5"},
        Case{"overflow", [] { require_count(1e30, 1, 1000, "--max-steps"); }, "found 1e+30"},
        Case{"nan count", [] { require_count(kNaN, 1, 1000, "n"); }, "found nan"},
        Case{"limit", [] { check_limit(5e12, kMaxSamples, "output"); },
             "output: 5e+12 output samples exceed the limit of 10000000 (set FMBD_MAX_SAMPLES=N"},
        Case{"nan limit", [] { check_limit(kNaN, kMaxElements, "mesh"); }, "set FMBD_MAX_ELEMENTS"},
        Case{"escape", [] { require_file_name_safe("../../escape", "body"); }, "body: expected a name usable in a file name"},
        Case{"slash", [] { require_file_name_safe("a/b", "body"); }, "path separator"},
        Case{"empty", [] { require_file_name_safe("", "body"); }, "it is empty"},
        Case{"hidden", [] { require_file_name_safe(".x", "mode set.name"); }, "starts with '.'"},
        Case{"control", [] { require_file_name_safe("a\nb", "body"); }, "control character"},
        Case{"units", [] { require_known_units("furlongs", "units"); }, "found 'furlongs'"},
        Case{"triangle", [] { require_physical_inertia(diag(1, 1, 5), "inertia", false); },
             "violate the triangle inequality"},
        Case{"negative inertia", [] { require_physical_inertia(diag(-1, 1, 1), "inertia", false); },
             "positive semi-definite"},
        Case{"asymmetric inertia",
             [] {
               Eigen::Matrix3d I = diag(1, 1, 1);
               I(0, 1) = 0.5;
               require_physical_inertia(I, "inertia", false);
             },
             "expected a symmetric inertia"},
        Case{"duplicate key", [] { refuse_duplicate_keys("a: 1\nm: {E: 5, E: 1.0e8}\n", line_of); },
             "f.yaml:2: duplicate key 'E' (first given at f.yaml:2)"},
        Case{"duplicate block key", [] { refuse_duplicate_keys("x:\n  y: 1\n  z: 2\n  y: 3\n", line_of); },
             "f.yaml:4: duplicate key 'y' (first given at f.yaml:2)"},
        Case{"duplicate top key", [] { refuse_duplicate_keys("body: a\nunits: SI\nbody: b\n", line_of); },
             "duplicate key 'body'"},
        Case{"duplicate in list item", [] { refuse_duplicate_keys("l:\n  - {name: a, name: b}\n", line_of); },
             "duplicate key 'name'"}),
    [](const auto& info) {
      std::string n = info.param.name;
      for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return n;
    });

TEST(Validate, AcceptsWhatIsLegal) {
  EXPECT_EQ(require_count(80, 1, 100, "n"), 80);
  EXPECT_EQ(require_in_range(0.5, 0, 0.5, "rtol"), 0.5);
  EXPECT_NO_THROW(check_limit(1e7, kMaxSamples, "output"));
  EXPECT_NO_THROW(require_file_name_safe("pinned-augmented.v2", "set"));
  EXPECT_NO_THROW(require_known_units("slug-ft-s", "units"));
  EXPECT_NO_THROW(require_physical_inertia(diag(1, 1, 2), "thin plate", false));  // the triangle's edge
  EXPECT_NO_THROW(require_physical_inertia(diag(0, 1, 1), "slender rod", false));
  // The same key in different maps, and keys repeated only across list items, are fine.
  EXPECT_NO_THROW(refuse_duplicate_keys("a: {E: 1}\nb: {E: 2}\nl: [{name: x}, {name: y}]\n", line_of));
  // Syntax errors are the loader's to report.
  EXPECT_NO_THROW(refuse_duplicate_keys("a: [1, 2\n", line_of));
}

TEST(Validate, LimitRaisedByItsEnvironmentVariable) {
  ::setenv("FMBD_MAX_SAMPLES", "1e13", 1);
  EXPECT_NO_THROW(check_limit(5e12, kMaxSamples, "output"));
  ::setenv("FMBD_MAX_SAMPLES", "garbage", 1);  // ignored: the default holds
  EXPECT_THAT(error_of([] { check_limit(5e12, kMaxSamples, "output"); }), HasSubstr("limit of 10000000"));
  ::unsetenv("FMBD_MAX_SAMPLES");
}

class Files : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / msg("fmbd-core-files-", ::getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(p("scene.yaml")) << "units: SI\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string p(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(Files, OutputOntoAnInputIsRefusedThroughAnyPath) {
  fs::create_directories(dir_ / "sub");
  fs::create_symlink(p("scene.yaml"), p("link.yaml"));
  fs::create_hard_link(p("scene.yaml"), p("hard.yaml"));
  for (const std::string& out : {p("scene.yaml"), p("sub/../scene.yaml"), p("link.yaml"), p("hard.yaml")})
    EXPECT_THAT(error_of([&] { refuse_output_onto_inputs(out, {p("scene.yaml")}, "-o"); }),
                HasSubstr("is the input " + p("scene.yaml")))
        << out;
  EXPECT_NO_THROW(refuse_output_onto_inputs(p("run.h5"), {p("scene.yaml")}, "-o"));
}

TEST_F(Files, OutputFileChecks) {
  EXPECT_THAT(error_of([&] { require_output_file(dir_.string(), "-o"); }), HasSubstr(": is a folder; give a file name"));
  EXPECT_THAT(error_of([&] { require_output_file(p("missing/run.h5"), "-o"); }), HasSubstr("does not exist"));
  EXPECT_NO_THROW(require_output_file(p("made/run.h5"), "-o", true));
  EXPECT_TRUE(fs::is_directory(dir_ / "made"));
}

TEST_F(Files, TextInputsAreRegularBoundedFiles) {
  EXPECT_THAT(error_of([&] { read_text_file(dir_.string(), "scene"); }), HasSubstr("is a folder, not a file"));
  EXPECT_THAT(error_of([&] { read_text_file("/dev/zero", "include"); }), HasSubstr("is not a regular file"));
  EXPECT_THAT(error_of([&] { read_text_file(p("absent.yaml"), "scene"); }), HasSubstr("absent.yaml: no such file"));
  fs::create_symlink(p("loop1"), p("loop2"));
  fs::create_symlink(p("loop2"), p("loop1"));
  EXPECT_THAT(error_of([&] { read_text_file(p("loop1"), "scene"); }), HasSubstr("Too many levels of symbolic links"));
  ::setenv("FMBD_MAX_INPUT_BYTES", "4", 1);
  EXPECT_THAT(error_of([&] { read_text_file(p("scene.yaml"), "scene"); }),
              HasSubstr("exceed the limit of 4 (set FMBD_MAX_INPUT_BYTES"));
  ::unsetenv("FMBD_MAX_INPUT_BYTES");
  EXPECT_EQ(read_text_file(p("scene.yaml"), "scene"), "units: SI\n");
}

TEST_F(Files, StaleTemporariesOfDeadProcessesAreRemovedLiveOnesKept) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // now a pid that no longer runs
  const std::string dead = msg(p("run.h5"), ".tmp-", child);
  const std::string live = msg(p("run.h5"), ".tmp-", ::getppid());  // the parent runs
  const std::string other = msg(p("other.h5"), ".tmp-", child);     // another output's
  for (const auto& f : {dead, live, other}) std::ofstream(f) << "x";
  const auto removed = remove_stale_temporaries(p("run.h5"));
  ASSERT_EQ(removed.size(), 1u);
  EXPECT_EQ(removed[0], dead);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
}

}  // namespace
}  // namespace fmbd::core
