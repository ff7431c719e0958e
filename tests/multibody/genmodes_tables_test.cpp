// The paper's Example 1 (assumed-modes-paper.txt, Eqs. 29-33, Tables 1-2) from
// genmodes output: the modes/ pipeline (FE beam, eigensolver, modal integrals,
// modal file) writes cantilever and pinned-free mode sets of a uniform beam
// (rho A = 1, L = 1, EI = 1), the multibody reader (modes::read_modal_file)
// reads them, and the engine's linearisation about the pin gives gamma
// (Table 1) and |Phi^T B| (Table 2). Reference: the continuum result of
// Eq. 32 with the closed-form modes (H_i = 2 / lambda_i^2, Eq. 31), computed
// here; trust it over printed Table 1 (its NM = 5 entry 21.2565 vs 21.1301).
//
// The section keeps the in-plane (x-y) bending modes the lowest ones: EI_z = 1
// in plane, EI_y = 1e5 out of plane (first clamped out-of-plane mode at
// 3.52^2 sqrt(1e5) = 1111 rad/s, above the 11th in-plane one), torsion and
// axial modes above 1e4 rad/s; rotary inertia rho I_z = 1e-8 is negligible
// against the Euler-Bernoulli continuum. So "modes: NM" keeps the first NM
// in-plane modes, as in the paper.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "beam_modes.hpp"
#include "pinned_beam_example.hpp"
#include "modes/modal_file.hpp"
#include "multibody/linearize.hpp"
#include "multibody/system.hpp"

namespace mb = fmbd::multibody;
namespace fs = std::filesystem;
using namespace beamtest;

namespace {

constexpr double kContinuumTolerance = 1e-4;       // relative, issue 5 acceptance (fine mesh)
constexpr double kPrintedTable2Tolerance = 1e-4;   // Table 2 as printed (4 decimals)
constexpr double kComponentTolerance = 1e-5;       // FE frequencies vs lambda^2, 100 cubic elements
constexpr double kDecouplingTolerance = 1e-8;      // H = 0 of pinned-free FE modes, relative
constexpr double kRayleighSlack = 1e-9;            // system frequencies bound the FE pinned-free ones from above

const std::vector<double> kTable2PinnedFree = {5.4004, 10.0085, 14.4386, 18.8823, 23.3251};

const std::string kGenmodes = std::string(FMBD_BINARY_DIR) + "/tools/genmodes";

// The spec (EI_z = 1 in the x-y plane, 100 elements), shared with tests/python/test_tables.py.
const std::string kSpecFile = std::string(FMBD_SOURCE_DIR) + "/tests/multibody/data/example1_beam.yaml";

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// genmodes runs once for the whole suite; both files are read back by the
// multibody reader.
class GenmodesTables : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const fs::path dir = fs::temp_directory_path() / ("genmodes_tables_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    fs::copy_file(fs::path(FMBD_SOURCE_DIR) / "meshes/beams/cantilever.geo", dir / "cantilever.geo",
                  fs::copy_options::overwrite_existing);
    fs::copy_file(kSpecFile, dir / "beam.yaml", fs::copy_options::overwrite_existing);
    const std::string err = (dir / "genmodes.err").string();
    const std::string cmd = kGenmodes + " " + (dir / "beam.yaml").string() + " -q -o " + dir.string() + " > " +
                            (dir / "genmodes.out").string() + " 2> " + err;
    status_ = std::system(cmd.c_str());
    if (status_ != 0) {
      message_ = read_text(err);
      return;
    }
    cantilever_ = std::make_shared<fmbd::modes::ModalData>(
        fmbd::modes::read_modal_file((dir / "beam.cantilever.h5").string()));
    pinned_ = std::make_shared<fmbd::modes::ModalData>(fmbd::modes::read_modal_file((dir / "beam.pinned.h5").string()));
  }
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kGenmodes)) << "build the genmodes target first: " << kGenmodes;
    ASSERT_EQ(status_, 0) << message_;
  }
  static int status_;
  static std::string message_;
  static std::shared_ptr<fmbd::modes::ModalData> cantilever_, pinned_;
};
int GenmodesTables::status_ = -1;
std::string GenmodesTables::message_;
std::shared_ptr<fmbd::modes::ModalData> GenmodesTables::cantilever_, GenmodesTables::pinned_;

// The beam pinned about z at its root node, NM modes kept, the pin torque tau.
mb::System pinned_beam(const std::shared_ptr<fmbd::modes::ModalData>& data, int nm) {
  return mb::build_system(pinned_beam_spec(data, nm));
}


// |psi_i'(0)| of the mass-normalised closed-form pinned-free mode (the
// continuum Phi^T B of Table 2's last column, paper Sec. III.A).
double pinned_free_slope(int i) {
  const Shape s{Bc::PinnedFree, beam_root(Bc::PinnedFree, i), 1.0};
  std::vector<double> x, w;
  quadrature(1.0, 40, x, w);
  double m = 0;
  for (size_t k = 0; k < x.size(); ++k) m += w[k] * s.value(x[k]) * s.value(x[k]);
  return std::abs(s.slope(0.0)) / std::sqrt(m);
}

double gamma_of(double omega2) { return std::sqrt(std::sqrt(std::max(0.0, omega2))); }

}  // namespace

// The FE modes are the in-plane ones the paper uses: frequencies lambda_i^2.
TEST_F(GenmodesTables, ModeSetsAreTheInPlaneBeamModes) {
  ASSERT_GE(cantilever_->num_modes(), 8);
  ASSERT_GE(pinned_->num_modes(), 8);
  for (int i = 1; i <= 8; ++i) {
    const double fc = std::pow(beam_root(Bc::Cantilever, i), 2) / (2 * M_PI);
    const double fp = std::pow(beam_root(Bc::PinnedFree, i), 2) / (2 * M_PI);
    EXPECT_NEAR(cantilever_->frequency_hz(i - 1), fc, kComponentTolerance * fc) << "cantilever mode " << i;
    EXPECT_NEAR(pinned_->frequency_hz(i - 1), fp, kComponentTolerance * fp) << "pinned-free mode " << i;
  }
}

TEST_F(GenmodesTables, Table1And2AgainstContinuum) {
  for (int nm = 1; nm <= 5; ++nm) {
    const mb::System sys = pinned_beam(cantilever_, nm);
    const mb::Linearization lin = mb::linearize(sys, mb::initial_state(sys), {"tau"});
    Eigen::VectorXd g_ref, infl_ref;
    example1_continuum(nm, g_ref, infl_ref);
    ASSERT_EQ(lin.omega2.size(), nm + 1);
    EXPECT_LT(std::abs(lin.omega2(0)), 1e-8) << "rigid mode, NM = " << nm;
    std::printf("NM = %d: gamma", nm);
    for (int i = 1; i <= nm; ++i) std::printf(" %.4f", gamma_of(lin.omega2(i)));
    std::printf("; |Phi^T B|");
    for (int i = 1; i <= nm; ++i) std::printf(" %.4f", std::abs(lin.influence(i, 0)));
    std::printf("\n");
    double worst_g = 0, worst_b = 0;
    for (int i = 1; i <= nm; ++i) {
      const double gamma = gamma_of(lin.omega2(i)), infl = std::abs(lin.influence(i, 0));
      worst_g = std::max(worst_g, std::abs(gamma - g_ref(i)) / g_ref(i));
      worst_b = std::max(worst_b, std::abs(infl - infl_ref(i)) / infl_ref(i));
      EXPECT_NEAR(gamma, g_ref(i), kContinuumTolerance * g_ref(i)) << "Table 1, NM = " << nm << ", i = " << i;
      EXPECT_NEAR(infl, infl_ref(i), kContinuumTolerance * infl_ref(i)) << "Table 2, NM = " << nm << ", i = " << i;
    }
    std::printf("  worst relative difference from the continuum: gamma %.2e, |Phi^T B| %.2e\n", worst_g, worst_b);
  }
}

// Pinned-free modes: H = 0 (Eq. 28). In body-frame coordinates (theta_B =
// theta_node - phi_rot(root) . eta: the joint acts at the rotating node) the
// rigid and modal equations decouple, the system frequencies are the file's
// and Phi^T B = psi'(0) (Table 2, last column).
TEST_F(GenmodesTables, PinnedFreeModesDecouple) {
  const int nm = 5;
  const mb::System sys = pinned_beam(pinned_, nm);
  const auto& body = sys.bodies[0];
  const double scale = std::sqrt(body.I_qR(2, 2));  // |h_i| <= sqrt(I_zz) for mass-normalised modes
  for (int i = 0; i < nm; ++i) EXPECT_LT(std::abs(body.h(i, 2)), kDecouplingTolerance * scale) << "l . h_i, mode " << i + 1;
  const mb::Linearization lin = mb::linearize(sys, mb::initial_state(sys), {"tau"});
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(nm + 1, nm + 1);
  for (int i = 0; i < nm; ++i) T(0, 1 + i) = body.interfaces[body.inboard].phi_rot(i, 2);
  const Eigen::MatrixXd Mb = T.transpose() * lin.M * T;
  EXPECT_LT(Mb.block(0, 1, 1, nm).norm(), kDecouplingTolerance * Mb.norm());
  for (int i = 1; i <= nm; ++i) {
    const double f_file = pinned_->frequency_hz(i - 1);
    EXPECT_NEAR(lin.frequencies_hz(i), f_file, 1e-6 * f_file) << "mode " << i;
    const double slope = pinned_free_slope(i), infl = std::abs(lin.influence(i, 0));
    EXPECT_NEAR(infl, slope, kContinuumTolerance * slope) << "mode " << i;
    EXPECT_NEAR(infl, kTable2PinnedFree[i - 1], kPrintedTable2Tolerance * kTable2PinnedFree[i - 1]) << "mode " << i;
  }
}

// With cantilever modes the system frequencies converge to the pinned-free
// ones as NM grows, from above (Rayleigh-Ritz: rigid rotation + cantilever
// modes span a subspace of the same FE space as the pinned-free modes).
TEST_F(GenmodesTables, CantileverFrequenciesConvergeToPinnedFree) {
  std::vector<double> err_prev(2, INFINITY);
  for (int nm = 1; nm <= 8; ++nm) {
    const mb::System sys = pinned_beam(cantilever_, nm);
    const mb::Linearization lin = mb::linearize(sys, mb::initial_state(sys), {"tau"});
    for (int i = 1; i <= std::min(nm, 2); ++i) {
      const double f = lin.frequencies_hz(i), f_fe = pinned_->frequency_hz(i - 1);
      EXPECT_GE(f, f_fe * (1 - kRayleighSlack)) << "from above, NM = " << nm << ", i = " << i;
      const double err = (f - f_fe) / f_fe;
      EXPECT_LT(err, err_prev[i - 1]) << "NM = " << nm << ", i = " << i;
      err_prev[i - 1] = err;
    }
  }
  std::printf("NM = 8: first two system frequencies above the pinned-free ones by %.2e, %.2e (relative)\n",
              err_prev[0], err_prev[1]);
  EXPECT_LT(err_prev[0], 1e-4);
  EXPECT_LT(err_prev[1], 1e-3);
}
