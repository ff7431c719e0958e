// Issue 18: the distributed eigen backend (genmodes --backend slepc under
// mpirun, fem/slepc/slepc_eigensolver.hpp) against the CHOLMOD backend, two
// independent solvers of the same pencil: on the SRMS-like beam and shell
// links (tests/tools/data/slepc) with free, pinned, fixed, augmented and
// cutoff sets, and in Craig-Bampton and residual-flexibility sets
// (beam_link_ritz.yaml, shell_link_ritz.yaml: fixed-interface and free,
// orthogonalised and raw, inertia relief with augmentation; their static
// shapes by MUMPS static solves, K Psi and M_aug Psi by the PETSc matrices,
// the Ritz reduction on rank 0), on 1 and 2 ranks, every modal file agrees on the frequencies to
// kFrequencyTol (relative) and on every modal integral to kIntegralTol
// (relative to the dataset's largest entry). Mode signs and degenerate pairs
// are arbitrary (any rotation Q_I within a cluster I of equal frequencies), so
// what is compared is invariant under them: the Gram matrix of each cluster's
// data linear in the modes (alpha, h, M_i, interface motions), and the
// singular values of each pair of cluster blocks of the bilinear data (modal
// mass, stiffness, damping, Y_ik, P_ik, geometric stiffness). A cutoff set that ran at all
// found exactly the inertia count (the backend's own check); the files of
// both backends having the same number of modes checks the count across them.
// Every set writes the geometric stiffness cases (the
// default), compared too: with the SLEPc backend they come from each rank's
// element masses and K_G and a MUMPS factor of K_r (free sets: shifted, six
// rigid motions relieved; pinned: one; fixed: none). No rank forms the serial K or
// M for any set (genmodes stops with an internal error if a set asks rank 0
// for them): residuals come from the distributed matrices and the
// modal integrals from each rank's own elements, added on rank 0 (their
// partial sums against the serial integrals to 1e-12:
// tests/modes/modal_integral_sums_test.cpp).
// An error on rank 0 while the other rank waits ends both, nonzero, no file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/errors.hpp"
#include "modes/modal_file.hpp"

#ifndef GENMODES_EXE
#define GENMODES_EXE FMBD_BINARY_DIR "/tools/genmodes"
#endif
#ifndef MPIEXEC
#define MPIEXEC "mpirun"
#endif

namespace {

using fmbd::msg;
using fmbd::modes::ModalData;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr double kFrequencyTol = 1e-9;  // relative, per mode (issue 18)
constexpr double kIntegralTol = 1e-8;   // relative to the dataset's largest entry (issue 18)
constexpr double kClusterTol = 1e-6;    // relative gap below which frequencies form one cluster
// A geometric-stiffness case below this fraction of the file's largest case
// is zero in exact arithmetic (see expect_same_file).
constexpr double kVanishingCase = 1e-6;

struct RunResult {
  int status = -1;
  std::string err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

RunResult run(const std::string& cmd, const fs::path& dir) {
  const fs::path e = dir / "stderr.txt";
  const int raw = std::system((cmd + " > /dev/null 2> '" + e.string() + "'").c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(e)};
}

std::string genmodes(const fs::path& spec, const fs::path& out) {
  return std::string("'") + GENMODES_EXE + "' '" + spec.string() + "' -o '" + out.string() + "' --force --quiet";
}
std::string mpi(int ranks) {
  // As root OpenMPI refuses to start without --allow-run-as-root; --oversubscribe
  // lets 2 ranks run on a machine with fewer free cores.
  return std::string(MPIEXEC) + " --allow-run-as-root --oversubscribe -n " + std::to_string(ranks) + " ";
}

// Rows: modes; columns: every datum linear in the mode.
Eigen::MatrixXd linear_data(const ModalData& d) {
  const int nm = d.num_modes();
  const int cols = 15 + 6 * static_cast<int>(d.interfaces.size());
  Eigen::MatrixXd F(nm, cols);
  for (int i = 0; i < nm; ++i) {
    F.block(i, 0, 1, 3) = d.alpha.row(i);
    F.block(i, 3, 1, 3) = d.h.row(i);
    F.block(i, 6, 1, 9) = Eigen::Map<const Eigen::RowVectorXd>(d.M[i].data(), 9);
    for (size_t k = 0; k < d.interfaces.size(); ++k) {
      F.block(i, 15 + 6 * k, 1, 3) = d.interfaces[k].phi.row(i);
      F.block(i, 18 + 6 * k, 1, 3) = d.interfaces[k].phi_rot.row(i);
    }
  }
  return F;
}

// Clusters of equal frequency: [first, last) mode ranges.
std::vector<std::pair<int, int>> clusters(const ModalData& d) {
  std::vector<std::pair<int, int>> out;
  for (int a = 0; a < d.num_modes();) {
    int b = a + 1;
    while (b < d.num_modes() && d.frequency_hz(b) - d.frequency_hz(b - 1) <= kClusterTol * d.frequency_hz(b)) ++b;
    out.emplace_back(a, b);
    a = b;
  }
  return out;
}

void expect_close(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want, double scale, const std::string& what) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  EXPECT_LE((got - want).cwiseAbs().maxCoeff(), kIntegralTol * scale) << what << " (largest entry " << scale << ")";
}
double largest(const Eigen::MatrixXd& A) { return std::max(A.cwiseAbs().maxCoeff(), 1e-300); }

// Within a cluster I the modes are X_I Q_I for any orthogonal Q_I (a sign for
// a single mode). Invariant under it: for data linear in the modes (rows F_I)
// the Gram matrix F_I^T F_I; for bilinear data A the singular values of each
// block A_IJ (Q_I^T A_IJ Q_J has the same).
void expect_same_linear(const Eigen::MatrixXd& Fs, const Eigen::MatrixXd& Fc, const std::vector<std::pair<int, int>>& cl,
                        const std::string& what) {
  const double scale = largest(Fc);
  for (const auto& [a, b] : cl) {
    const Eigen::MatrixXd Gs = Fs.middleRows(a, b - a).transpose() * Fs.middleRows(a, b - a);
    const Eigen::MatrixXd Gc = Fc.middleRows(a, b - a).transpose() * Fc.middleRows(a, b - a);
    expect_close(Gs, Gc, scale * scale, msg(what, ", modes ", a + 1, "-", b));
  }
}
void expect_same_bilinear(const Eigen::MatrixXd& As, const Eigen::MatrixXd& Ac,
                          const std::vector<std::pair<int, int>>& cl, const std::string& what, double floor = 0) {
  ASSERT_EQ(As.rows(), Ac.rows()) << what;
  const double scale = std::max(largest(Ac), floor);
  for (const auto& [a, b] : cl)
    for (const auto& [c, d] : cl) {
      const Eigen::VectorXd ss = As.block(a, c, b - a, d - c).jacobiSvd().singularValues();
      const Eigen::VectorXd sc = Ac.block(a, c, b - a, d - c).jacobiSvd().singularValues();
      expect_close(ss, sc, scale, msg(what, ", block of modes ", a + 1, "-", b, " x ", c + 1, "-", d));
    }
}

// One NM x NM matrix per component of a [NM][NM] table of vectors or 3x3s.
template <class Table>
Eigen::MatrixXd component(const Table& t, int comp) {
  const int nm = static_cast<int>(t.size());
  Eigen::MatrixXd A(nm, nm);
  for (int i = 0; i < nm; ++i)
    for (int k = 0; k < nm; ++k) A(i, k) = t[i][k].data()[comp];
  return A;
}

void expect_same_file(const fs::path& cholmod, const fs::path& slepc) {
  SCOPED_TRACE(slepc.string());
  const ModalData c = fmbd::modes::read_modal_file(cholmod.string());
  const ModalData s = fmbd::modes::read_modal_file(slepc.string());
  const int nm = c.num_modes();
  ASSERT_EQ(s.num_modes(), nm);
  for (int i = 0; i < nm; ++i)
    EXPECT_NEAR(s.frequency_hz(i), c.frequency_hz(i), kFrequencyTol * c.frequency_hz(i)) << "mode " << i + 1;
  EXPECT_NEAR(s.mass, c.mass, kIntegralTol * c.mass);
  expect_close(s.I_q, c.I_q, largest(c.I_q), "I_q");
  const auto cl = clusters(c);
  expect_same_linear(linear_data(s), linear_data(c), cl, "alpha, h, M_i, interface phi");
  expect_same_bilinear(s.modal_mass, c.modal_mass, cl, "modal_mass");
  expect_same_bilinear(s.modal_stiffness, c.modal_stiffness, cl, "modal_stiffness");
  expect_same_bilinear(s.modal_damping, c.modal_damping, cl, "modal_damping");
  for (int comp = 0; comp < 3; ++comp) expect_same_bilinear(component(s.Y, comp), component(c.Y, comp), cl, "Y_ik");
  for (int comp = 0; comp < 9; ++comp) expect_same_bilinear(component(s.P, comp), component(c.P, comp), cl, "P_ik");
  // The geometric stiffness cases, computed by each backend from its own
  // static solves (MUMPS against CHOLMOD) and K_G projections (per rank
  // against assembled). A case that vanishes in exact arithmetic (a transverse
  // force or a bending moment on a straight beam: no axial force, K_G = 0)
  // holds round-off of either solve (1e-17 to 1e-15 against 27 for the beam
  // link's largest case); such cases are compared on the floor
  // kVanishingCase x the file's largest case instead of their own round-off.
  ASSERT_EQ(s.geometric_stiffness.size(), c.geometric_stiffness.size());
  double all_cases = 0;
  for (const auto& g : c.geometric_stiffness) all_cases = std::max(all_cases, g.K.cwiseAbs().maxCoeff());
  for (size_t k = 0; k < c.geometric_stiffness.size(); ++k)
    expect_same_bilinear(s.geometric_stiffness[k].K, c.geometric_stiffness[k].K, cl,
                         "geometric stiffness " + c.geometric_stiffness[k].name, kVanishingCase * all_cases);
}

struct Case {
  const char* spec;
  int ranks;
};

class SlepcBackend : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
#ifndef FMBD_HAVE_SLEPC
    GTEST_SKIP() << "genmodes built without the SLEPc backend";
#endif
    dir_ = fs::temp_directory_path() / ("fmbd-slepc-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(GetParam().ranks));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_P(SlepcBackend, AgreesWithCholmodOnEveryModalFile) {
  const fs::path spec = fs::path(FMBD_SOURCE_DIR) / "tests/tools/data/slepc" / GetParam().spec;
  // The shell link asks for slepc in its spec (eigen_backend), the beam link on the command line.
  const bool by_spec = std::string(GetParam().spec) == "shell_link.yaml";
  const RunResult c = run(genmodes(spec, dir_ / "cholmod") + (by_spec ? " --backend cholmod" : ""), dir_);
  ASSERT_EQ(c.status, 0) << c.err;
  const RunResult s =
      run(mpi(GetParam().ranks) + genmodes(spec, dir_ / "slepc") + (by_spec ? "" : " --backend slepc"), dir_);
  ASSERT_EQ(s.status, 0) << s.err;
  int files = 0;
  for (const auto& f : fs::directory_iterator(dir_ / "cholmod")) {
    expect_same_file(f.path(), dir_ / "slepc" / f.path().filename());
    ++files;
  }
  EXPECT_GE(files, 2);
}

INSTANTIATE_TEST_SUITE_P(Links, SlepcBackend,
                         ::testing::Values(Case{"beam_link.yaml", 1}, Case{"beam_link.yaml", 2},
                                           Case{"shell_link.yaml", 1}, Case{"shell_link.yaml", 2},
                                           Case{"beam_link_ritz.yaml", 1}, Case{"beam_link_ritz.yaml", 2},
                                           Case{"shell_link_ritz.yaml", 1}, Case{"shell_link_ritz.yaml", 2}),
                         [](const auto& info) {
                           const std::string spec = info.param.spec;
                           return std::string(spec[0] == 'b' ? "Beam" : "Shell") +
                                  (spec.find("ritz") != std::string::npos ? "Ritz" : "") + "Link" +
                                  std::to_string(info.param.ranks) + "Ranks";
                         });

// Runs `spec` (under tests/tools/data) on 2 ranks of the SLEPc backend, which
// must fail: a nonzero status and no file. Returns stderr.
std::string failing_run_on_two_ranks(const std::string& spec) {
  const fs::path dir = fs::temp_directory_path() / ("fmbd-slepc-error-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const RunResult r =
      run(mpi(2) + genmodes(fs::path(FMBD_SOURCE_DIR) / "tests/tools/data" / spec, dir / "out") + " --backend slepc",
          dir);
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(!fs::exists(dir / "out") || fs::is_empty(dir / "out"));
  fs::remove_all(dir);
  return r.err;
}

// bad_cutoff.yaml keeps no mode: rank 0 fails after the solve while rank 1
// waits for its next job; both must end, nonzero, with the message and no file.
TEST(SlepcBackendErrors, ErrorOnRankZeroEndsEveryRank) {
#ifndef FMBD_HAVE_SLEPC
  GTEST_SKIP() << "genmodes built without the SLEPc backend";
#endif
  const std::string err = failing_run_on_two_ranks("bad_cutoff.yaml");
  EXPECT_THAT(err, HasSubstr("error on MPI rank 0 of 2"));
  EXPECT_THAT(err, HasSubstr("no elastic mode below the cutoff"));
}

// A Craig-Bampton set whose boundary DOFs leave rigid motions free: the
// distributed factor of K_ii is refused by its inertia (CHOLMOD's by a
// pivot), on every rank, with the set named and no file.
TEST(SlepcBackendErrors, SingularConstraintModeStiffnessIsReported) {
#ifndef FMBD_HAVE_SLEPC
  GTEST_SKIP() << "genmodes built without the SLEPc backend";
#endif
  const std::string err = failing_run_on_two_ranks("slepc/bad_craig_bampton.yaml");
  EXPECT_THAT(err, HasSubstr("mode set 'one-dof': craig_bampton: the stiffness with the boundary DOFs fixed is "
                             "singular (MUMPS LDL^T on 2 ranks"));
  EXPECT_THAT(err, HasSubstr("leave a rigid motion or a mechanism free"));
  const fs::path dir = fs::temp_directory_path() / ("fmbd-slepc-cb-cholmod-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const RunResult c =
      run(genmodes(fs::path(FMBD_SOURCE_DIR) / "tests/tools/data/slepc/bad_craig_bampton.yaml", dir / "out"), dir);
  EXPECT_NE(c.status, 0);
  EXPECT_THAT(c.err, HasSubstr("the stiffness with the boundary DOFs fixed is singular at node"));
  // The spec includes srms_common.yaml (29 lines): the set's own line in the
  // spec, not its line in the included-plus-spec text.
  EXPECT_THAT(c.err, HasSubstr("bad_craig_bampton.yaml:19: mode set 'one-dof'"));
  fs::remove_all(dir);
}

}  // namespace

namespace {

TEST(SlepcBackendErrors, UnknownBackendInTheSpecNamesTheLine) {
  const fs::path dir = fs::temp_directory_path() / ("fmbd-slepc-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path spec = fs::path(FMBD_SOURCE_DIR) / "tests/tools/data/slepc/bad_backend.yaml";
  const RunResult r = run(genmodes(spec, dir / "out"), dir);
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.err, HasSubstr("bad_backend.yaml:5"));
  EXPECT_THAT(r.err, HasSubstr("eigen_backend: expected 'cholmod' or 'slepc', got 'petsc'"));
  const RunResult f = run(genmodes(fs::path(FMBD_SOURCE_DIR) / "tests/tools/data/beam.yaml", dir / "out") +
                              " --backend petsc", dir);
  EXPECT_NE(f.status, 0);
  EXPECT_THAT(f.err, HasSubstr("--backend"));
  fs::remove_all(dir);
}

}  // namespace
