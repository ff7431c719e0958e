// Shift-invert Lanczos eigensolver against closed-form spectra of spring-mass
// chains, which need no elements: fixed-fixed lambda_k = 2 - 2 cos(k pi/(n+1)),
// free-free lambda_k = 2 - 2 cos(k pi/n) (k = 0 is the rigid mode).
#include "fem/eigensolver.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"

namespace fmbd::fem {
namespace {

constexpr double kFreqTol = 1e-9;      // relative, eigenvalues of well-separated chains
constexpr double kResidualTol = 1e-8;  // ||Kx - w^2 Mx|| / ||Kx||
const double kPi = std::acos(-1.0);

SparseMatrix chain_stiffness(int n, bool fixed_ends, double k = 1.0) {
  std::vector<Eigen::Triplet<double, int>> t;
  for (int i = 0; i < n; ++i) {
    const bool end = (i == 0 || i == n - 1);
    t.emplace_back(i, i, k * ((fixed_ends || !end) ? 2.0 : 1.0));
    if (i + 1 < n) {
      t.emplace_back(i, i + 1, -k);
      t.emplace_back(i + 1, i, -k);
    }
  }
  SparseMatrix K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

SparseMatrix identity(int n, double m = 1.0) {
  SparseMatrix M(n, n);
  M.setIdentity();
  return M * m;
}

TEST(Eigensolver, FixedChainMatchesClosedForm) {
  const int n = 400;
  EigenRequest req;
  req.num_modes = 8;
  const auto sol = solve_eigen(chain_stiffness(n, true), identity(n, 2.0), req);
  ASSERT_EQ(sol.omega2.size(), 8);
  EXPECT_EQ(sol.rigid_omega2.size(), 0);
  for (int k = 1; k <= 8; ++k) {
    const double exact = (2.0 - 2.0 * std::cos(k * kPi / (n + 1))) / 2.0;
    EXPECT_NEAR(sol.omega2(k - 1), exact, kFreqTol * exact) << "mode " << k;
    EXPECT_LT(sol.residual(k - 1), kResidualTol);
  }
  // Mass-normalised: x^T M x = 1.
  EXPECT_NEAR((sol.modes.transpose() * identity(n, 2.0) * sol.modes - Eigen::MatrixXd::Identity(8, 8)).norm(), 0,
              1e-10);
}

TEST(Eigensolver, FreeChainSeparatesTheRigidMode) {
  const int n = 300;
  EigenRequest req;
  req.num_modes = 5;
  req.expected_rigid = 1;
  const auto sol = solve_eigen(chain_stiffness(n, false), identity(n), req);
  ASSERT_EQ(sol.rigid_omega2.size(), 1);
  ASSERT_EQ(sol.omega2.size(), 5);
  const double f1 = std::sqrt(sol.omega2(0));
  EXPECT_LT(std::sqrt(std::abs(sol.rigid_omega2(0))), 1e-6 * f1);
  for (int k = 1; k <= 5; ++k) {
    const double exact = 2.0 - 2.0 * std::cos(k * kPi / n);
    EXPECT_NEAR(sol.omega2(k - 1), exact, kFreqTol * exact) << "mode " << k;
  }
  EXPECT_LT(sol.shift, 0.0);
}

TEST(Eigensolver, CutoffKeepsEveryModeBelowIt) {
  const int n = 200;
  EigenRequest req;
  const double cut_omega2 = 2.0 - 2.0 * std::cos(30.5 * kPi / (n + 1));  // between modes 30 and 31
  req.cutoff_hz = std::sqrt(cut_omega2) / (2 * kPi);
  const auto sol = solve_eigen(chain_stiffness(n, true), identity(n), req);
  EXPECT_EQ(sol.sturm_count, 30);
  ASSERT_EQ(sol.omega2.size(), 30);
  for (int k = 1; k <= 30; ++k) {
    const double exact = 2.0 - 2.0 * std::cos(k * kPi / (n + 1));
    EXPECT_NEAR(sol.omega2(k - 1), exact, kFreqTol * exact) << "mode " << k;
    EXPECT_LT(sol.residual(k - 1), kResidualTol);
  }
}

// `copies` identical, unconnected fixed chains: every eigenvalue has that
// multiplicity.
SparseMatrix repeated_chains(int n, int copies) {
  const SparseMatrix Kc = chain_stiffness(n, true);
  std::vector<Eigen::Triplet<double, int>> t;
  for (int c = 0; c < copies; ++c)
    for (int j = 0; j < Kc.outerSize(); ++j)
      for (SparseMatrix::InnerIterator it(Kc, j); it; ++it)
        t.emplace_back(it.row() + c * n, it.col() + c * n, it.value());
  SparseMatrix K(copies * n, copies * n);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

TEST(Eigensolver, CutoffFindsEveryCopyOfATripleEigenvalue) {
  // One Krylov space holds one vector per eigenspace in exact arithmetic; the
  // other copies enter through rounding (or, failing that, are found by the
  // restarts with the found pairs locked): every copy must be there, once.
  const int n = 150, copies = 3, below = 12;
  EigenRequest req;
  const double cut_omega2 = 2.0 - 2.0 * std::cos((below + 0.5) * kPi / (n + 1));
  req.cutoff_hz = std::sqrt(cut_omega2) / (2 * kPi);
  const SparseMatrix M = identity(copies * n);
  const auto sol = solve_eigen(repeated_chains(n, copies), M, req);
  EXPECT_EQ(sol.sturm_count, copies * below);
  ASSERT_EQ(sol.omega2.size(), copies * below);
  for (int k = 0; k < copies * below; ++k) {
    const int mode = k / copies + 1;
    const double exact = 2.0 - 2.0 * std::cos(mode * kPi / (n + 1));
    EXPECT_NEAR(sol.omega2(k), exact, kFreqTol * exact) << "pair " << k;
    EXPECT_LT(sol.residual(k), kResidualTol);
  }
  const Eigen::MatrixXd G = sol.modes.transpose() * M * sol.modes;
  EXPECT_LT((G - Eigen::MatrixXd::Identity(G.rows(), G.cols())).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Eigensolver, CutoffCountsTheRigidModeAndReportsTheElasticOnes) {
  const int n = 300;
  EigenRequest req;
  req.expected_rigid = 1;
  const double cut_omega2 = 2.0 - 2.0 * std::cos(20.5 * kPi / n);  // between elastic modes 20 and 21
  req.cutoff_hz = std::sqrt(cut_omega2) / (2 * kPi);
  const auto sol = solve_eigen(chain_stiffness(n, false), identity(n), req);
  EXPECT_EQ(sol.sturm_count, 21);
  ASSERT_EQ(sol.rigid_omega2.size(), 1);
  ASSERT_EQ(sol.omega2.size(), 20);
  for (int k = 1; k <= 20; ++k) {
    const double exact = 2.0 - 2.0 * std::cos(k * kPi / n);
    EXPECT_NEAR(sol.omega2(k - 1), exact, kFreqTol * exact) << "mode " << k;
  }
}

TEST(Eigensolver, CutoffWithABindingCountCapKeepsTheLowest) {
  const int n = 200;
  EigenRequest req;
  req.num_modes = 10;
  req.cutoff_hz = std::sqrt(2.0 - 2.0 * std::cos(30.5 * kPi / (n + 1))) / (2 * kPi);  // 30 below
  const auto sol = solve_eigen(chain_stiffness(n, true), identity(n), req);
  EXPECT_EQ(sol.sturm_count, 30);
  ASSERT_EQ(sol.omega2.size(), 10);
  for (int k = 1; k <= 10; ++k) {
    const double exact = 2.0 - 2.0 * std::cos(k * kPi / (n + 1));
    EXPECT_NEAR(sol.omega2(k - 1), exact, kFreqTol * exact) << "mode " << k;
  }
}

TEST(Eigensolver, CutoffBelowTheFirstModeIsAnError) {
  EigenRequest req;
  req.cutoff_hz = 1e-6;
  try {
    solve_eigen(chain_stiffness(100, true), identity(100), req);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("no elastic mode below the cutoff"));
  }
}

TEST(Eigensolver, MechanismIsReportedWithItsDofs) {
  // Two unconnected free chains: two rigid modes, one expected.
  const int n = 100;
  SparseMatrix K(2 * n, 2 * n);
  const SparseMatrix Kc = chain_stiffness(n, false);
  std::vector<Eigen::Triplet<double, int>> t;
  for (int o : {0, n})
    for (int j = 0; j < Kc.outerSize(); ++j)
      for (SparseMatrix::InnerIterator it(Kc, j); it; ++it) t.emplace_back(it.row() + o, it.col() + o, it.value());
  K.setFromTriplets(t.begin(), t.end());
  EigenRequest req;
  req.num_modes = 3;
  req.expected_rigid = 1;
  req.dof_label = [](int i) { return msg("dof#", i); };
  try {
    solve_eigen(K, identity(2 * n), req);
    FAIL() << "expected a mechanism error";
  } catch (const NumericalError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("found 2 near-zero"));
    EXPECT_THAT(e.what(), testing::HasSubstr("mechanism"));
    EXPECT_THAT(e.what(), testing::HasSubstr("dof#"));
  }
}

TEST(Eigensolver, DofWithoutStiffnessOrMassFailsTheFactorisation) {
  const int n = 50;
  SparseMatrix K = chain_stiffness(n, true);
  SparseMatrix M = identity(n);
  K.coeffRef(7, 7) = 0;  // detach DOF 7 entirely
  K.coeffRef(7, 6) = K.coeffRef(6, 7) = K.coeffRef(7, 8) = K.coeffRef(8, 7) = 0;
  M.coeffRef(7, 7) = 0;
  EigenRequest req;
  req.num_modes = 3;
  req.dof_label = [](int i) { return msg("dof#", i); };
  try {
    solve_eigen(K, M, req);
    FAIL() << "expected a factorisation error";
  } catch (const NumericalError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("not positive definite"));
    EXPECT_THAT(e.what(), testing::HasSubstr("dof#7"));
  }
}

TEST(Eigensolver, NonConvergenceIsReported) {
  // Many clustered eigenvalues, one restart allowed, a tolerance near eps.
  // 1000 DOFs: below the size at which the count path runs block Lanczos
  // first (4 DOFs per basis vector, 296 vectors for 62 pairs), so this is
  // Spectra's failure; a block run that does not converge hands over to
  // Spectra, and its failure is reported the same way (block_lanczos_test).
  const int n = 1000;
  EigenRequest req;
  req.num_modes = 60;
  req.max_iterations = 1;
  req.tolerance = 1e-15;
  try {
    solve_eigen(chain_stiffness(n, true), identity(n), req);
    FAIL() << "expected non-convergence";
  } catch (const NumericalError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("did not converge"));
  }
}

TEST(Eigensolver, BadRequestsAreRefused) {
  EigenRequest req;  // neither count nor cutoff
  EXPECT_THROW(solve_eigen(chain_stiffness(20, true), identity(20), req), InputError);
  req.num_modes = 2;
  req.shift = 1.0;
  EXPECT_THROW(solve_eigen(chain_stiffness(20, true), identity(20), req), InputError);
}

}  // namespace
}  // namespace fmbd::fem
