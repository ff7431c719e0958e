// cutoff_lanczos on a fixed spring chain with a non-uniform mass (M = m I,
// m = 2): lambda_k = (2 - 2 cos(k pi / (n + 1))) / m, so the shift-invert
// operator has theta_k = 1 / (lambda_k - sigma). Checked: every theta above
// the threshold found once, M-orthonormal Ritz vectors with small residuals,
// also when the basis limit forces restarts with the found pairs locked.
#include "fem/cutoff_lanczos.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "fem/cholmod_factor.hpp"

namespace fmbd::fem {
namespace {

constexpr double kThetaTol = 1e-9;     // relative, well-separated chain eigenvalues
constexpr double kResidualTol = 1e-8;  // ||K x - lambda M x|| / ||K x||
constexpr double kOrthonormalTol = 1e-10;
constexpr double kPi = std::numbers::pi;

struct Chain {
  int n;
  double mass = 2.0;
  SparseMatrix K, M;
  explicit Chain(int n_) : n(n_), K(n_, n_), M(n_, n_) {
    std::vector<Eigen::Triplet<double, int>> t;
    for (int i = 0; i < n; ++i) {
      t.emplace_back(i, i, 2.0);
      if (i + 1 < n) {
        t.emplace_back(i, i + 1, -1.0);
        t.emplace_back(i + 1, i, -1.0);
      }
    }
    K.setFromTriplets(t.begin(), t.end());
    M.setIdentity();
    M *= mass;
  }
  double lambda(int k) const { return (2.0 - 2.0 * std::cos(k * kPi / (n + 1))) / mass; }
};

void check_result(const Chain& c, const CutoffLanczosResult& r, double sigma, int count) {
  ASSERT_EQ(r.theta.size(), count);
  for (int k = 0; k < count; ++k) {
    const double theta = 1.0 / (c.lambda(k + 1) - sigma);
    EXPECT_NEAR(r.theta(k), theta, kThetaTol * theta) << "pair " << k;
    const Eigen::VectorXd x = r.X.col(k);
    const Eigen::VectorXd Kx = c.K * x;
    const double lam = sigma + 1.0 / r.theta(k);
    EXPECT_LT((Kx - lam * (c.M * x)).norm() / Kx.norm(), kResidualTol) << "pair " << k;
  }
  const Eigen::MatrixXd G = r.X.transpose() * c.M * r.X;
  EXPECT_LT((G - Eigen::MatrixXd::Identity(count, count)).cwiseAbs().maxCoeff(), kOrthonormalTol);
}

CutoffLanczosResult run(const Chain& c, double sigma, int count, int max_basis) {
  CholmodFactor factor;
  EXPECT_LT(factor.factor(SparseMatrix(c.K - sigma * c.M)), 0);
  CutoffLanczosOptions opt;
  // Threshold halfway (in theta) between pairs `count` and `count + 1`.
  opt.theta_cut = 0.5 * (1.0 / (c.lambda(count) - sigma) + 1.0 / (c.lambda(count + 1) - sigma));
  opt.count = count;
  opt.max_basis = max_basis;
  return cutoff_lanczos([&](const Eigen::Ref<const Eigen::VectorXd>& p, Eigen::VectorXd& y) { y = factor.solve(p); },
                        c.M, opt);
}

TEST(CutoffLanczos, FindsEveryPairAboveTheThresholdInOneRun) {
  const Chain c(400);
  const double sigma = -0.01 * c.lambda(1);
  const CutoffLanczosResult r = run(c, sigma, 40, 0);
  EXPECT_EQ(r.runs, 1);
  EXPECT_EQ(r.steps, r.largest_basis + 1);  // one solve per basis vector, one for the start vector
  check_result(c, r, sigma, 40);
}

TEST(CutoffLanczos, RestartsWithLockedPairsWhenTheBasisIsFull) {
  const Chain c(400);
  const double sigma = -0.01 * c.lambda(1);
  const CutoffLanczosResult r = run(c, sigma, 40, 30);  // too small a basis for 40 pairs
  EXPECT_GE(r.runs, 2);
  check_result(c, r, sigma, 40);
}

TEST(CutoffLanczos, StopsWithoutAPairWhenNoneIsAboveTheThreshold) {
  const Chain c(100);
  const double sigma = -0.01 * c.lambda(1);
  CholmodFactor factor;
  ASSERT_LT(factor.factor(SparseMatrix(c.K - sigma * c.M)), 0);
  CutoffLanczosOptions opt;
  opt.theta_cut = 2.0 / (c.lambda(1) - sigma);  // above every theta
  opt.count = 3;                                // a wrong count: nothing can be found
  opt.max_runs = 5;
  const CutoffLanczosResult r = cutoff_lanczos(
      [&](const Eigen::Ref<const Eigen::VectorXd>& p, Eigen::VectorXd& y) { y = factor.solve(p); }, c.M, opt);
  EXPECT_EQ(r.theta.size(), 0);
  // A second run with twice the basis (here the whole space), then it gives up.
  EXPECT_EQ(r.runs, 2);
}

}  // namespace
}  // namespace fmbd::fem
