// The paper's Example 1 (assumed-modes-paper.txt, Eqs. 29-33, Tables 1-2): a
// uniform beam (rho = sigma = EI = 1) pinned about b3 at x = 0, elastic in
// the b1-b2 plane, with NM = 1..5 mass-normalised cantilever modes. The
// engine's linearisation (ModalData integrated from the closed-form modes)
// against the continuum result of Eq. 32 computed here with H_i = 2/lambda_i^2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "beam_modes.hpp"
#include "pinned_beam_example.hpp"
#include "multibody/linearize.hpp"
#include "multibody/system.hpp"

namespace mb = fmbd::multibody;
using namespace beamtest;

namespace {

constexpr double kContinuumTolerance = 1e-4;   // relative, issue 5 acceptance
constexpr double kPrintedTable2Tolerance = 1e-4;  // 4-decimal print, relative
constexpr double kDecouplingTolerance = 1e-10;   // relative to the matrix norm
// The closed forms lose cosh(lambda) * eps ~ 1e-10 to cancellation at lambda_5 = 14.1.
constexpr double kQuadratureTolerance = 1e-8;

// Table 2 of the paper (magnitudes of sigma sqrt(rho sigma) Phi^T B), NM = 1..5.
const std::vector<std::vector<double>> kTable2 = {
    {9.9673}, {5.4024, 24.9110}, {5.4005, 9.9712, 44.1209}, {5.4004, 10.0033, 14.2547, 66.9567},
    {5.4004, 10.0074, 14.4031, 18.4274, 92.9127}};
const std::vector<double> kPinnedFreeSlopes = {5.4004, 10.0085, 14.4386, 18.8823, 23.3251};  // Table 2, last column

mb::System pinned_beam(Bc bc, int nm) {
  return mb::build_system(pinned_beam_spec(beam_data(planar_modes(bc, nm), 1.0, 1.0, 1.0)));
}


}  // namespace

TEST(PinnedBeam, HMatchesEq31) {
  auto d = beam_data(planar_modes(Bc::Cantilever, 5), 1.0, 1.0, 1.0);
  for (int i = 0; i < 5; ++i) {
    const double lam = beam_root(Bc::Cantilever, i + 1);
    EXPECT_NEAR(d->h(i, 2), 2.0 / (lam * lam), kQuadratureTolerance * 2.0 / (lam * lam)) << "mode " << i + 1;
  }
}

TEST(PinnedBeam, Table1And2AgainstContinuum) {
  for (int nm = 1; nm <= 5; ++nm) {
    const mb::System sys = pinned_beam(Bc::Cantilever, nm);
    const mb::Linearization lin = mb::linearize(sys, mb::initial_state(sys), {"tau"});
    Eigen::VectorXd g_ref, infl_ref;
    example1_continuum(nm, g_ref, infl_ref);
    ASSERT_EQ(lin.omega2.size(), nm + 1);
    EXPECT_LT(std::abs(lin.omega2(0)), 1e-8) << "rigid mode, NM = " << nm;
    for (int i = 1; i <= nm; ++i) {
      const double gamma = std::sqrt(std::sqrt(lin.omega2(i)));
      EXPECT_NEAR(gamma, g_ref(i), kContinuumTolerance * g_ref(i)) << "Table 1, NM = " << nm << ", i = " << i;
      const double infl = std::abs(lin.influence(i, 0));
      EXPECT_NEAR(infl, infl_ref(i), kContinuumTolerance * infl_ref(i)) << "Table 2, NM = " << nm << ", i = " << i;
      EXPECT_NEAR(infl, kTable2[nm - 1][i - 1], kPrintedTable2Tolerance * kTable2[nm - 1][i - 1])
          << "printed Table 2, NM = " << nm << ", i = " << i;
    }
    // modes mass-normalised
    const Eigen::MatrixXd G = lin.modes.transpose() * lin.M * lin.modes;
    EXPECT_LT((G - Eigen::MatrixXd::Identity(nm + 1, nm + 1)).norm(), 1e-9);
    // Paper Sec. III.A: H H^T -> I0, the mass matrix conditioning grows with NM
    if (nm == 5) {
      std::printf("NM = 5: gamma =");
      for (int i = 0; i <= nm; ++i) std::printf(" %.4f", std::sqrt(std::sqrt(std::max(0.0, lin.omega2(i)))));
      std::printf("; cond(M) = %.4g\n", lin.mass_condition);
    }
  }
}

TEST(PinnedBeam, MassConditionGrowsWithCantileverModes) {
  double prev = 0;
  for (int nm = 1; nm <= 5; ++nm) {
    const mb::System sys = pinned_beam(Bc::Cantilever, nm);
    const mb::Linearization lin = mb::linearize(sys, mb::initial_state(sys), {"tau"});
    EXPECT_GT(lin.mass_condition, prev) << "NM = " << nm;
    prev = lin.mass_condition;
  }
}

// Pinned-free modes: H = 0 (Eq. 28); in body-frame coordinates (theta_B =
// theta_node - psi'(0) . eta, the joint acting at the rotating node) the rigid
// and modal equations decouple, the system frequencies are the component
// ones and Phi^T B = psi'(0) (Table 2, last column).
TEST(PinnedBeam, PinnedFreeModesDecouple) {
  const int nm = 5;
  const mb::System sys = pinned_beam(Bc::PinnedFree, nm);
  const auto& body = sys.bodies[0];
  for (int i = 0; i < nm; ++i) EXPECT_LT(std::abs(body.h(i, 2)), 1e-10) << "l . h_i, mode " << i + 1;
  const mb::Linearization lin = mb::linearize(sys, mb::initial_state(sys), {"tau"});
  // body-frame coordinates: (theta_node, eta) = T (theta_B, eta)
  Eigen::MatrixXd T = Eigen::MatrixXd::Identity(nm + 1, nm + 1);
  for (int i = 0; i < nm; ++i) T(0, 1 + i) = body.interfaces[body.inboard].phi_rot(i, 2);
  const Eigen::MatrixXd Mb = T.transpose() * lin.M * T;
  EXPECT_LT(Mb.block(0, 1, 1, nm).norm(), kDecouplingTolerance * Mb.norm());
  EXPECT_LT((Mb.bottomRightCorner(nm, nm) - Eigen::MatrixXd::Identity(nm, nm)).norm(), 1e-9);
  for (int i = 1; i <= nm; ++i) {
    const double lam = beam_root(Bc::PinnedFree, i);
    EXPECT_NEAR(std::sqrt(std::sqrt(lin.omega2(i))), lam, 1e-9 * lam) << "mode " << i;
    EXPECT_NEAR(std::abs(lin.influence(i, 0)), kPinnedFreeSlopes[i - 1], kPrintedTable2Tolerance * kPinnedFreeSlopes[i - 1])
        << "mode " << i;
  }
}

// With cantilever modes the system frequencies converge (from above) to the
// pinned-free ones as NM grows.
TEST(PinnedBeam, CantileverFrequenciesConvergeToPinnedFree) {
  std::vector<double> err_prev(2, INFINITY);
  for (int nm = 2; nm <= 8; ++nm) {
    const mb::System sys = pinned_beam(Bc::Cantilever, nm);
    const mb::Linearization lin = mb::linearize(sys, mb::initial_state(sys), {"tau"});
    for (int i = 1; i <= 2; ++i) {
      const double g = std::sqrt(std::sqrt(lin.omega2(i))), ref = beam_root(Bc::PinnedFree, i);
      EXPECT_GE(g, ref * (1 - 1e-9)) << "from above, NM = " << nm;
      const double err = (g - ref) / ref;
      EXPECT_LT(err, err_prev[i - 1]) << "NM = " << nm << ", i = " << i;
      err_prev[i - 1] = err;
    }
  }
  EXPECT_LT(err_prev[0], 1e-4);
  EXPECT_LT(err_prev[1], 1e-3);
}
