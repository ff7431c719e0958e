// Issue-4 acceptance of the genmodes program on a tiny beam (tests/tools/data):
// --json names each set with its file and frequencies_hz; a second run with
// the same sources leaves the files as they are ("up to date"); --force and a
// changed source recompute; a bad flag exits nonzero with the usage; an output
// folder that cannot be written exits nonzero and leaves no file behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "modes/component_spec.hpp"
#include "modes/modal_file.hpp"

#ifndef GENMODES_EXE
#define GENMODES_EXE FMBD_BINARY_DIR "/tools/genmodes"
#endif

namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr double kJsonDigitsTol = 1e-12;  // frequencies printed by the JSON writer, relative

struct Result {
  int status = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class GenmodesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fmbd-genmodes-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const fs::path data = fs::path(FMBD_SOURCE_DIR) / "tests/tools/data";
    for (const char* f : {"beam.geo", "beam.yaml", "bad_cutoff.yaml"}) fs::copy_file(data / f, dir_ / f);
    spec_ = (dir_ / "beam.yaml").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result run(const std::string& args) {
    const fs::path o = dir_ / "stdout.txt", e = dir_ / "stderr.txt";
    const std::string cmd = std::string("'") + GENMODES_EXE + "' " + args + " > '" + o.string() + "' 2> '" +
                            e.string() + "'";
    const int raw = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(o);
    r.err = slurp(e);
    fs::remove(o);
    fs::remove(e);
    return r;
  }
  nlohmann::json run_json(const std::string& args) {
    const Result r = run(args + " --json");
    EXPECT_EQ(r.status, 0) << r.err;
    try {
      return nlohmann::json::parse(r.out);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "stdout is not JSON: " << e.what() << "\n" << r.out;
      return {};
    }
  }

  fs::path dir_;
  std::string spec_;
};

TEST_F(GenmodesTest, JsonNamesEverySetWithItsFileAndFrequencies) {
  const fs::path out = dir_ / "out";
  const nlohmann::json j = run_json("'" + spec_ + "' -o '" + out.string() + "'");
  ASSERT_TRUE(j.contains("sets"));
  ASSERT_EQ(j["sets"].size(), 2u);
  const std::string hash = fmbd::modes::source_sha256(fmbd::modes::read_component_spec(spec_));
  EXPECT_EQ(j["source_sha256"], hash);
  const char* names[2] = {"pinned", "pinned-augmented"};
  for (int s = 0; s < 2; ++s) {
    const auto& set = j["sets"][s];
    EXPECT_EQ(set["name"], names[s]);
    ASSERT_TRUE(set["file"].is_string());
    EXPECT_EQ(fs::path(set["file"].get<std::string>()), out / (std::string("beam.") + names[s] + ".h5"));
    EXPECT_EQ(set["skipped"], false);
    ASSERT_EQ(set["frequencies_hz"].size(), 4u);
    const fmbd::modes::ModalData d = fmbd::modes::read_modal_file(set["file"]);
    EXPECT_EQ(d.mode_set, names[s]);
    EXPECT_EQ(d.source_sha256, hash);
    ASSERT_EQ(d.num_modes(), 4);
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(set["frequencies_hz"][i].get<double>(), d.frequency_hz(i), kJsonDigitsTol * d.frequency_hz(i));
  }
  // Nothing but the two modal files (no temporaries).
  int files = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    ++files;
    EXPECT_EQ(e.path().extension(), ".h5") << e.path();
  }
  EXPECT_EQ(files, 2);
}

TEST_F(GenmodesTest, SecondRunSkipsUpToDateSetsAndForceRecomputes) {
  const fs::path out = dir_ / "out";
  const std::string args = "'" + spec_ + "' -o '" + out.string() + "'";
  ASSERT_EQ(run(args).status, 0);
  const fs::path file = out / "beam.pinned.h5";
  const std::string bytes = slurp(file);
  const auto stamp = fs::last_write_time(file);

  const Result again = run(args + " --json");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("up to date"));
  const nlohmann::json j = nlohmann::json::parse(again.out);
  for (const auto& set : j["sets"]) {
    EXPECT_EQ(set["skipped"], true) << set["name"];
    EXPECT_EQ(set["frequencies_hz"].size(), 4u) << set["name"];
  }
  EXPECT_EQ(slurp(file), bytes);
  EXPECT_EQ(fs::last_write_time(file), stamp);

  const nlohmann::json forced = run_json(args + " --force");
  for (const auto& set : forced["sets"]) EXPECT_EQ(set["skipped"], false) << set["name"];
  EXPECT_NE(fs::last_write_time(file), stamp);

  // A changed source (the spec's damping) recomputes without --force.
  std::ofstream(spec_, std::ios::app) << "# edited\n";
  const nlohmann::json changed = run_json(args);
  for (const auto& set : changed["sets"]) EXPECT_EQ(set["skipped"], false) << set["name"];
}

TEST_F(GenmodesTest, BadFlagExitsNonzeroWithUsage) {
  const Result r = run("'" + spec_ + "' --bogus");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.out + r.err, HasSubstr("--bogus"));
  EXPECT_THAT(r.out + r.err, ::testing::ContainsRegex("[Uu]sage"));
  const Result none = run("");
  EXPECT_NE(none.status, 0) << "no spec given";
}

TEST_F(GenmodesTest, OutputFolderThatCannotBeWrittenLeavesNoFile) {
  // Under a regular file: the folder cannot be created.
  std::ofstream(dir_ / "plain.txt") << "not a folder\n";
  Result r = run("'" + spec_ + "' -o '" + (dir_ / "plain.txt" / "out").string() + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.err, HasSubstr("plain.txt"));
  EXPECT_THAT(r.err, HasSubstr("genmodes: error:"));
  // A file as -o (always a folder): refused, the file left as it was.
  r = run("'" + spec_ + "' -o '" + (dir_ / "plain.txt").string() + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("plain.txt: is a file; expected a folder"));
  // The final name taken by a folder: the rename fails; no temporary is left.
  const fs::path out = dir_ / "out";
  fs::create_directories(out / "beam.pinned.h5" / "occupied");
  r = run("'" + spec_ + "' --set pinned -o '" + out.string() + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.err, HasSubstr("beam.pinned.h5"));
  for (const auto& e : fs::directory_iterator(out)) EXPECT_EQ(e.path().filename(), "beam.pinned.h5") << e.path();
  EXPECT_TRUE(fs::is_directory(out / "beam.pinned.h5" / "occupied"));
}

TEST_F(GenmodesTest, CutoffThatKeepsNoModeExitsNonzeroWithoutFile) {
  const fs::path out = dir_ / "out";
  const Result r = run("'" + (dir_ / "bad_cutoff.yaml").string() + "' -o '" + out.string() + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.err, HasSubstr("no elastic mode below the cutoff"));
  if (fs::exists(out)) {
    EXPECT_TRUE(fs::is_empty(out));
  }
}

}  // namespace
