// Issue 14, the tools as a careless or hostile user runs them: an output
// named after an input is refused and the input left as it was; a file as
// -o (always a folder) is refused before the work; a full disk (a 64 KiB tmpfs) gives a clear
// error and a nonzero exit, never a crash or a partial final file; a run
// killed with SIGKILL while it writes never leaves a half-written final file,
// and the next run removes the temporaries it left; an older CSV never stays
// beside a new .h5.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "core/errors.hpp"
#include "modes/modal_file.hpp"
#include "scene/output.hpp"

#ifndef GENMODES_EXE
#define GENMODES_EXE FMBD_BINARY_DIR "/tools/genmodes"
#endif
#ifndef MBRUN_EXE
#define MBRUN_EXE FMBD_BINARY_DIR "/tools/mbrun"
#endif

namespace fmbd {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Result {
  int status = -1;  // exit status, or 128 + signal
  std::string err;
};

class HostileTools : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           msg("fmbd-hostile-", ::getpid(), "-", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(std::string(FMBD_SOURCE_DIR) + "/meshes/scenes/pendulum.yaml", dir_ / "pendulum.yaml");
    fs::copy_file(std::string(FMBD_SOURCE_DIR) + "/tests/tools/data/beam.yaml", dir_ / "beam.yaml");
    fs::copy_file(std::string(FMBD_SOURCE_DIR) + "/tests/tools/data/beam.geo", dir_ / "beam.geo");
  }
  void TearDown() override {
    if (!mounted_.empty()) ::umount2(mounted_.c_str(), MNT_DETACH);
    fs::remove_all(dir_);
  }
  Result run(const std::string& exe, const std::string& args) const {
    const fs::path err = dir_ / "stderr.txt";
    const std::string cmd = "cd '" + dir_.string() + "' && '" + exe + "' " + args + " > /dev/null 2> '" + err.string() + "'";
    const int raw = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.err = read_all(err);
    return r;
  }
  std::vector<std::string> temporaries(const fs::path& folder) const {
    std::vector<std::string> t;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().filename().string().find(".tmp") != std::string::npos) t.push_back(e.path().string());
    return t;
  }
  // A 64 KiB tmpfs, or the reason there is none (not root, no CAP_SYS_ADMIN in a container).
  std::string mount_small_disk(const fs::path& where) {
    fs::create_directories(where);
    if (::mount("tmpfs", where.c_str(), "tmpfs", 0, "size=64k") != 0)
      return msg("cannot mount a tmpfs at ", where.string(), " (", std::strerror(errno), ")");
    mounted_ = where.string();
    return "";
  }
  fs::path dir_;
  std::string mounted_;
};

TEST_F(HostileTools, MbrunRefusesToWriteOverItsSceneAndLeavesItAlone) {
  // A scene whose output name (DIR/<scene stem>.h5) is the scene itself.
  fs::copy_file(dir_ / "pendulum.yaml", dir_ / "run.h5");
  const std::string before = read_all(dir_ / "run.h5");
  const Result r = run(MBRUN_EXE, "run.h5 -q");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("-o run.h5: is the input run.h5"));
  EXPECT_EQ(read_all(dir_ / "run.h5"), before);
  // Through another spelling of the same folder, too.
  fs::create_directories(dir_ / "sub");
  EXPECT_EQ(run(MBRUN_EXE, "run.h5 -o sub/.. -q").status, 1);
  EXPECT_EQ(read_all(dir_ / "run.h5"), before);
}

TEST_F(HostileTools, MbrunRefusesToWriteOverAModalFileItReads) {
  ASSERT_EQ(run(GENMODES_EXE, "beam.yaml --set pinned -q").status, 0);
  // The scene named after the modal file: its output beam.pinned.h5 would replace it.
  std::ofstream(dir_ / "beam.pinned.yaml")
      << "units: SI\nbodies:\n  - {name: beam, type: flexible, modal_file: beam.pinned.h5}\n"
         "joints:\n  - {name: pin, type: revolute, child: beam, axis: [0, 0, 1]}\nt_end: 0.01\n";
  const std::string before = read_all(dir_ / "beam.pinned.h5");
  const Result r = run(MBRUN_EXE, "beam.pinned.yaml -o . -q");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("-o beam.pinned.h5: is the input"));
  EXPECT_EQ(read_all(dir_ / "beam.pinned.h5"), before);
}

TEST_F(HostileTools, GenmodesRefusesToWriteOverItsSpec) {
  fs::create_directories(dir_ / "out");
  fs::copy_file(dir_ / "beam.yaml", dir_ / "out" / "beam.pinned.h5");  // the spec under an output's name
  fs::copy_file(dir_ / "beam.geo", dir_ / "out" / "beam.geo");
  const std::string before = read_all(dir_ / "out" / "beam.pinned.h5");
  const Result r = run(GENMODES_EXE, "out/beam.pinned.h5 -o out -q");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("output out/beam.pinned.h5: is the input out/beam.pinned.h5"));
  EXPECT_EQ(read_all(dir_ / "out" / "beam.pinned.h5"), before);
  EXPECT_FALSE(fs::exists(dir_ / "out" / "beam.pinned-augmented.h5"));  // checked before any work
}

TEST_F(HostileTools, GenmodesRefusesATinyElementSizeBeforeMeshing) {
  std::string spec = read_all(dir_ / "beam.yaml");
  spec.replace(spec.find("mesh: beam.geo"), 14, "mesh: beam.geo\nmesh_options: {element_size: 1.0e-9}");
  std::ofstream(dir_ / "tiny.yaml") << spec;
  const int line = 1 + static_cast<int>(std::count(spec.begin(), spec.begin() + spec.find("mesh_options"), '\n'));
  const Result r = run(GENMODES_EXE, "tiny.yaml -o out -q");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(msg("tiny.yaml:", line, ": mesh_options.element_size 1e-09 is too small for")));
  EXPECT_THAT(r.err, HasSubstr("1000000000 mesh elements exceed the limit of 2000000 (set FMBD_MAX_ELEMENTS"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / "beam.pinned.h5"));
}

TEST_F(HostileTools, MbrunFileAsOutputRefusedBeforeTheRun) {
  std::ofstream(dir_ / "results.h5") << "a file, not a folder";
  const Result r = run(MBRUN_EXE, "pendulum.yaml -o results.h5");
  EXPECT_EQ(r.status, 1);
  EXPECT_THAT(r.err, HasSubstr("-o results.h5: is a file; expected a folder"));
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("complete to t")));
  EXPECT_EQ(read_all(dir_ / "results.h5"), "a file, not a folder");
  // A missing folder is created, and the run is written into it under the scene's name.
  ASSERT_EQ(run(MBRUN_EXE, "pendulum.yaml -o results/a -t 0.1 --csv -q").status, 0);
  EXPECT_TRUE(multibody::read_history_info((dir_ / "results/a/pendulum.h5").string()).complete);
  EXPECT_TRUE(fs::exists(dir_ / "results/a/pendulum.csv"));
}

TEST_F(HostileTools, FullDiskGivesAnErrorNeverACrashOrAPartialFile) {
  const std::string why = mount_small_disk(dir_ / "disk");
  if (!why.empty()) GTEST_SKIP() << "full-disk case skipped: " << why;
  // genmodes: the first set (44 KB) fits, the second does not.
  const Result g = run(GENMODES_EXE, "beam.yaml -o disk -q");
  EXPECT_EQ(g.status, 1) << g.err;  // 139 was the segfault at exit
  EXPECT_THAT(g.err, HasSubstr("cannot write modal file disk/beam.pinned-augmented.h5"));
  EXPECT_THAT(temporaries(dir_ / "disk"), ::testing::IsEmpty());
  EXPECT_FALSE(fs::exists(dir_ / "disk" / "beam.pinned-augmented.h5"));
  for (const auto& e : fs::directory_iterator(dir_ / "disk"))
    EXPECT_NO_THROW(modes::read_modal_file(e.path().string())) << e.path();
  for (const auto& e : fs::directory_iterator(dir_ / "disk")) fs::remove(e.path());
  // mbrun: 500 samples of 30 columns do not fit in 64 KiB.
  const Result m = run(MBRUN_EXE, "pendulum.yaml -o disk -q");
  EXPECT_EQ(m.status, 1) << m.err;
  EXPECT_THAT(m.err, HasSubstr("output disk/pendulum.h5: cannot be written"));
  EXPECT_FALSE(fs::exists(dir_ / "disk" / "pendulum.h5"));
  EXPECT_THAT(temporaries(dir_ / "disk"), ::testing::IsEmpty());
}

TEST_F(HostileTools, KillMidWriteLeavesNoHalfFileAndTheNextRunCleansUp) {
  // A run with 50 MB of history, killed with SIGKILL while it writes its
  // temporary: the final name is absent (or, had the rename come first, a
  // complete file), never partial.
  std::ofstream(dir_ / "long.yaml") << read_all(dir_ / "pendulum.yaml") << "\n";
  {
    std::string t = read_all(dir_ / "long.yaml");
    t.replace(t.find("t_end: 5"), 8, "t_end: 200");
    t.replace(t.find("interval: 0.01"), 14, "interval: 0.001");
    std::ofstream(dir_ / "long.yaml") << t;
  }
  const std::string out = (dir_ / "long.h5").string();
  int killed = 0, left = 0;
  for (int k = 0; k < 3; ++k) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::execl(MBRUN_EXE, MBRUN_EXE, (dir_ / "long.yaml").c_str(), "-o", dir_.c_str(), "-q", nullptr);
      ::_exit(127);
    }
    // Kill it once its temporary appears: while it writes.
    const std::string tmp = msg(out, ".tmp-", pid);
    const auto start = std::chrono::steady_clock::now();
    while (!fs::exists(tmp) && std::chrono::steady_clock::now() - start < std::chrono::seconds(120))
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    std::this_thread::sleep_for(std::chrono::milliseconds(2 * k));
    killed += ::kill(pid, SIGKILL) == 0;
    int status = 0;
    ::waitpid(pid, &status, 0);
    left += fs::exists(tmp);
    if (fs::exists(out)) {  // only if the rename came first: then complete
      const auto info = multibody::read_history_info(out);
      EXPECT_TRUE(info.complete);
      EXPECT_EQ(info.samples, 200000);
      fs::remove(out);
    }
  }
  EXPECT_GT(left, 0) << "no kill landed while the file was written";
  EXPECT_GT(killed, 0);
  // What the killed runs left is named after their (dead) pids; the next run removes it.
  const Result r = run(MBRUN_EXE, "long.yaml -t 0.5");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(temporaries(dir_), ::testing::IsEmpty());
  EXPECT_TRUE(multibody::read_history_info(out).complete);
}

TEST_F(HostileTools, AnOlderCsvNeverStaysBesideANewH5) {
  std::ofstream(dir_ / "pendulum.csv") << "# complete = true\ntime\n0\n";
  std::ofstream(dir_ / (std::string("pendulum.h5.tmp-") + std::to_string(0x7ffffff0))) << "left by a dead run";
  const Result r = run(MBRUN_EXE, "pendulum.yaml -t 0.1");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "pendulum.csv"));
  EXPECT_THAT(r.err, HasSubstr("removed pendulum.csv, the CSV of an earlier run"));
  EXPECT_THAT(r.err, HasSubstr("left by a run that no longer runs"));
  EXPECT_THAT(temporaries(dir_), ::testing::IsEmpty());
  // With --csv the new pair is written together.
  ASSERT_EQ(run(MBRUN_EXE, "pendulum.yaml -o . -t 0.1 --csv -q").status, 0);
  EXPECT_THAT(read_all(dir_ / "pendulum.csv"), HasSubstr("# complete = true"));
}

TEST_F(HostileTools, FlagsThatWouldRunForeverOrOverflowAreRefused) {
  for (const char* args : {"-t inf", "-t 1e308", "--max-steps 1e30", "--rtol 10", "--atol nan", "--rtol nan", "-t nan",
                           "-i fixed-bdf", "--jacobian exact", "-m absent"}) {
    const Result r = run(MBRUN_EXE, std::string("pendulum.yaml -q ") + args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_THAT(r.err, HasSubstr("mbrun: error: ")) << args;
  }
  ASSERT_EQ(run(MBRUN_EXE, "--help > help.txt; true").status, 0);
  const std::string help = read_all(dir_ / "help.txt");
  EXPECT_THAT(help, HasSubstr("fixed-dirk"));
  EXPECT_THAT(help, ::testing::Not(HasSubstr("fixed-bdf")));
}

}  // namespace
}  // namespace fmbd
