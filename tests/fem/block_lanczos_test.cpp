// block_lanczos against closed forms: the 5-point Laplacian on an N x N grid
// with clamped edges and a uniform mass (M = m I) has
//   lambda_pq = (4 - 2 cos(p pi / (N + 1)) - 2 cos(q pi / (N + 1))) / m,
// each lambda_pq with p != q twice (the square's symmetry): a spectrum of
// pairs like the issue-13 tube's. Checked: the lowest pairs, each double one
// twice, M-orthonormal Ritz vectors with small residuals, for blocks of 2
// and 8 (a block of b holds an eigenspace of multiplicity up to b); a mass matrix with massless DOFs; a basis too
// small reported as not converged; solve_eigen's count path, which now
// runs block Lanczos; and its check and refinement of the pairs where a heavy
// point mass leaves the block run short of convergence.
#include "fem/block_lanczos.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "fem/cholmod_factor.hpp"
#include "fem/eigensolver.hpp"

namespace fmbd::fem {
namespace {

constexpr double kLambdaTol = 1e-9;    // relative
constexpr double kResidualTol = 1e-8;  // ||K x - lambda M x|| / ||K x||
constexpr double kOrthonormalTol = 1e-10;
constexpr double kPi = std::numbers::pi;

struct Grid {
  int N;
  double mass = 2.0;
  SparseMatrix K, M;
  explicit Grid(int N_) : N(N_), K(N_ * N_, N_ * N_), M(N_ * N_, N_ * N_) {
    std::vector<Eigen::Triplet<double, int>> t;
    auto id = [&](int i, int j) { return i * N + j; };
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) {
        t.emplace_back(id(i, j), id(i, j), 4.0);
        if (i + 1 < N) t.emplace_back(id(i, j), id(i + 1, j), -1.0), t.emplace_back(id(i + 1, j), id(i, j), -1.0);
        if (j + 1 < N) t.emplace_back(id(i, j), id(i, j + 1), -1.0), t.emplace_back(id(i, j + 1), id(i, j), -1.0);
      }
    K.setFromTriplets(t.begin(), t.end());
    M.setIdentity();
    M *= mass;
  }
  // The closed-form eigenvalues, ascending.
  std::vector<double> lambdas() const {
    std::vector<double> l;
    for (int p = 1; p <= N; ++p)
      for (int q = 1; q <= N; ++q)
        l.push_back((4 - 2 * std::cos(p * kPi / (N + 1)) - 2 * std::cos(q * kPi / (N + 1))) / mass);
    std::sort(l.begin(), l.end());
    return l;
  }
};

BlockLanczosResult run(const SparseMatrix& K, const SparseMatrix& M, double sigma, int nev, int block,
                       int max_basis = 0) {
  CholmodFactor factor;
  EXPECT_LT(factor.factor(SparseMatrix(K - sigma * M)), 0);
  BlockLanczosOptions opt;
  opt.nev = nev;
  opt.block = block;
  opt.max_basis = max_basis;
  return block_lanczos([&](const Eigen::MatrixXd& P, Eigen::MatrixXd& Y) { Y = factor.solve(P); }, M, opt);
}

void check_pairs(const SparseMatrix& K, const SparseMatrix& M, const BlockLanczosResult& r, double sigma,
                 const std::vector<double>& expected) {
  const int nev = static_cast<int>(expected.size());
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.theta.size(), nev);
  ASSERT_EQ(r.X.cols(), nev);
  for (int k = 0; k < nev; ++k) {
    const double lam = sigma + 1.0 / r.theta(k);
    EXPECT_NEAR(lam, expected[k], kLambdaTol * expected[k]) << "pair " << k;
    const Eigen::VectorXd x = r.X.col(k);
    const Eigen::VectorXd Kx = K * x;
    EXPECT_LT((Kx - lam * (M * x)).norm() / Kx.norm(), kResidualTol) << "pair " << k;
  }
  const Eigen::MatrixXd G = r.X.transpose() * M * r.X;
  EXPECT_LT((G - Eigen::MatrixXd::Identity(nev, nev)).cwiseAbs().maxCoeff(), kOrthonormalTol);
}

TEST(BlockLanczos, FindsTheLowestPairsOfTheGridWithEveryDoubleEigenvalueTwice) {
  const Grid g(30);  // 900 DOFs
  const std::vector<double> all = g.lambdas();
  const int nev = 22;
  const std::vector<double> expected(all.begin(), all.begin() + nev);
  ASSERT_NEAR(expected[1], expected[2], 1e-12);  // lambda_12 = lambda_21: the spectrum has pairs
  const double sigma = -0.01 * expected[0];
  for (const int block : {2, 8}) {
    SCOPED_TRACE(testing::Message() << "block " << block);
    const BlockLanczosResult r = run(g.K, g.M, sigma, nev, block);
    check_pairs(g.K, g.M, r, sigma, expected);
    EXPECT_EQ(r.solves, r.basis + block);  // one solve per basis vector, one block for the start
  }
}

TEST(BlockLanczos, ShiftFarBelowTheSpectrumStillConverges) {
  // As in solve_eigen without rigid modes: sigma some tens of lambda_1 below
  // zero. The wanted theta then crowd together, and this grid's spectrum is
  // denser than a shell's: the default basis (144 vectors) does not suffice
  // (solve_eigen then falls back to restarted Lanczos), 400 do.
  const Grid g(30);
  const std::vector<double> all = g.lambdas();
  const std::vector<double> expected(all.begin(), all.begin() + 12);
  const double sigma = -50 * expected[0];
  EXPECT_FALSE(run(g.K, g.M, sigma, 12, 8).converged);
  check_pairs(g.K, g.M, run(g.K, g.M, sigma, 12, 8, 400), sigma, expected);
}

TEST(BlockLanczos, MasslessDofsGetNoRitzPair) {
  // A chain of 600 springs with every third mass zero: static condensation of
  // the massless DOFs is the independent answer (dense, on the 400 with mass).
  const int n = 600;
  SparseMatrix K(n, n), M(n, n);
  std::vector<Eigen::Triplet<double, int>> tk, tm;
  for (int i = 0; i < n; ++i) {
    tk.emplace_back(i, i, 2.0);
    if (i + 1 < n) tk.emplace_back(i, i + 1, -1.0), tk.emplace_back(i + 1, i, -1.0);
    if (i % 3 != 2) tm.emplace_back(i, i, 1.0 + 0.5 * (i % 3));
  }
  K.setFromTriplets(tk.begin(), tk.end());
  M.setFromTriplets(tm.begin(), tm.end());
  std::vector<int> m_dofs, z_dofs;
  for (int i = 0; i < n; ++i) (i % 3 != 2 ? m_dofs : z_dofs).push_back(i);
  const Eigen::MatrixXd Kd(K), Md(M);
  auto sub = [](const Eigen::MatrixXd& A, const std::vector<int>& r, const std::vector<int>& c) {
    Eigen::MatrixXd S(r.size(), c.size());
    for (size_t i = 0; i < r.size(); ++i)
      for (size_t j = 0; j < c.size(); ++j) S(i, j) = A(r[i], c[j]);
    return S;
  };
  const Eigen::MatrixXd Kc = sub(Kd, m_dofs, m_dofs) -
                             sub(Kd, m_dofs, z_dofs) * sub(Kd, z_dofs, z_dofs).ldlt().solve(sub(Kd, z_dofs, m_dofs));
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kc, sub(Md, m_dofs, m_dofs));
  const int nev = 10;
  std::vector<double> expected(es.eigenvalues().data(), es.eigenvalues().data() + nev);
  const double sigma = -0.01 * expected[0];
  const BlockLanczosResult r = run(K, M, sigma, nev, 4);
  check_pairs(K, M, r, sigma, expected);
}

TEST(BlockLanczos, ReportsABasisTooSmallAsNotConverged) {
  const Grid g(30);
  const BlockLanczosResult r = run(g.K, g.M, -1e-3, 20, 8, 32);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.theta.size(), 0);
  BlockLanczosOptions opt;
  opt.nev = 20;
  opt.block = 8;
  EXPECT_EQ(block_lanczos_basis_limit(100, opt), 96);  // 3 nev + 60 + 6 blocks, cut to whole blocks of the DOFs
  EXPECT_EQ(block_lanczos_basis_limit(20, opt), 0);    // no room for nev pairs and a block
}

TEST(BlockLanczos, SolveEigenCountPathFindsTheGridsPairs) {
  // Large enough for solve_eigen to take the block path (at least 4 DOFs per
  // basis vector): 1600 DOFs, 20 modes.
  const Grid g(40);
  EigenRequest req;
  req.num_modes = 20;
  const EigenSolution sol = solve_eigen(g.K, g.M, req);
  EXPECT_EQ(sol.lanczos_iterations, 1);         // one block Lanczos run, no fallback
  EXPECT_EQ(sol.operator_applications % 8, 0);  // whole blocks of 8
  const std::vector<double> expected = g.lambdas();
  ASSERT_EQ(sol.omega2.size(), 20);
  for (int k = 0; k < 20; ++k) {
    EXPECT_NEAR(sol.omega2(k), expected[k], kLambdaTol * expected[k]) << "mode " << k;
    EXPECT_LT(sol.residual(k), kResidualTol) << "mode " << k;
  }
  const Eigen::MatrixXd G = sol.modes.transpose() * g.M * sol.modes;
  EXPECT_LT((G - Eigen::MatrixXd::Identity(20, 20)).cwiseAbs().maxCoeff(), kOrthonormalTol);
}

// A heavy point mass (a payload on a structure: M far from one scale) erodes
// the block basis's M-orthogonality, and the run may stop with pairs that are
// not converged; solve_eigen checks every pair and refines. Reference: a
// dense generalised eigen solver (a second algorithm) on the same matrices.
TEST(BlockLanczos, SolveEigenPairsAreConvergedWithAHeavyPointMass) {
  Grid g(40);
  const int heavy = 20 * 40 + 20;
  g.M.coeffRef(heavy, heavy) = 1e6 * g.mass;  // the block run alone stops at 6e-7
  constexpr int nev = 20;
  const BlockLanczosResult raw = run(g.K, g.M, 0.0, nev, 8);
  double raw_worst = 0;
  for (int k = 0; k < nev; ++k) {
    const Eigen::VectorXd x = raw.X.col(k), Kx = g.K * x;
    raw_worst = std::max(raw_worst, (Kx - (1.0 / raw.theta(k)) * (g.M * x)).norm() / Kx.norm());
  }
  std::printf("  block run alone: largest residual %.2e\n", raw_worst);
  EigenRequest req;
  req.num_modes = nev;
  const EigenSolution sol = solve_eigen(g.K, g.M, req);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense{Eigen::MatrixXd(g.K), Eigen::MatrixXd(g.M)};
  // The dense solver's eigenvalues are good to about eps times the largest
  // (backward stable), which at the heavy mass's 6.7e-7 is 1e-9 relative: the
  // floor. The residuals certify solve_eigen's pairs on their own.
  const double dense_floor = 100 * std::numeric_limits<double>::epsilon() * dense.eigenvalues().maxCoeff();
  ASSERT_EQ(sol.omega2.size(), nev);
  for (int k = 0; k < nev; ++k) {
    EXPECT_NEAR(sol.omega2(k), dense.eigenvalues()(k), kLambdaTol * dense.eigenvalues()(k) + dense_floor)
        << "mode " << k;
    EXPECT_LT(sol.residual(k), kResidualTol) << "mode " << k;
  }
  std::printf("  solve_eigen: largest residual %.2e\n", sol.residual.maxCoeff());
}

}  // namespace
}  // namespace fmbd::fem
