#include "fem/block_lanczos.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "core/errors.hpp"
#include "fem/huge_pages.hpp"
#include "fem/lanczos_basis.hpp"

// BLAS (OpenBLAS where installed, tools/setup-deps): the basis products below
// are most of the work outside the solves, and Eigen's own kernels, compiled
// for plain x86-64, run them 3-4 times slower.
extern "C" void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
                       const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
                       const double* beta, double* c, const int* ldc);

namespace fmbd::fem {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// The default basis: the cutoff path's (fem/lanczos_basis.hpp) plus
// kBasisBlocksSlack blocks (a block Krylov space grows faster than it
// converges: the tube's 22 pairs at 24 around need 92 vectors with blocks of
// 4, 128 with 8, 192 with 16).
constexpr int kBasisBlocksSlack = 6;
// Cholesky QR of a block only when its Cholesky factor's diagonal spans less
// than this ratio (condition number below 1e7: two passes then orthonormalise
// to rounding); else column by column.
constexpr double kCholQrRatio = 1e-7;

// H = X.leftCols(k)^T W (k x b).
void project(const Eigen::MatrixXd& X, int k, const Eigen::MatrixXd& W, Eigen::MatrixXd& H) {
  H.resize(k, W.cols());
  const int n = static_cast<int>(X.rows()), b = static_cast<int>(W.cols());
  const double one = 1, zero = 0;
  dgemm_("T", "N", &k, &b, &n, &one, X.data(), &n, W.data(), &n, &zero, H.data(), &k);
}

// W -= X.leftCols(k) H.
void subtract(const Eigen::MatrixXd& X, int k, const Eigen::MatrixXd& H, Eigen::MatrixXd& W) {
  const int n = static_cast<int>(X.rows()), b = static_cast<int>(W.cols());
  const double minus_one = -1, one = 1;
  dgemm_("N", "N", &n, &b, &k, &minus_one, X.data(), &n, H.data(), &k, &one, W.data(), &n);
}

class BlockRun {
 public:
  BlockRun(const ShiftInvertBlockSolve& solve, const SparseMatrix& M, const BlockLanczosOptions& opt, int kmax)
      : solve_(solve), M_(M), opt_(opt), b_(opt.block), kmax_(kmax), n_(M.rows()), gen_(opt.seed) {}

  BlockLanczosResult run() {
    BlockLanczosResult out;
    V_.resize(n_, kmax_);
    P_.resize(n_, kmax_);
    advise_huge_pages(V_.data(), sizeof(double) * static_cast<std::size_t>(V_.size()));
    advise_huge_pages(P_.data(), sizeof(double) * static_cast<std::size_t>(P_.size()));
    Eigen::MatrixXd W(n_, b_), MW(n_, b_), R;
    // The first block: random vectors mapped once through A (into its range:
    // nothing along massless DOFs), M-orthonormalised.
    {
      Eigen::MatrixXd Z(n_, b_);
      std::normal_distribution<double> nd;
      for (Eigen::Index i = 0; i < Z.size(); ++i) Z.data()[i] = nd(gen_);
      const Eigen::MatrixXd MZ = M_ * Z;
      solve_(MZ, W);
      solves_ += b_;
      orthonormalise_block(W, MW, 0, R);
    }
    V_.leftCols(b_) = W;
    P_.leftCols(b_) = MW;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
    for (int j = 0;; ++j) {
      const int k = (j + 1) * b_;  // basis vectors, block j included
      solve_(P_.middleCols(j * b_, b_), W);
      solves_ += b_;
      // W - V (V^T M W), twice; the rows of block j are A_j = V_j^T M A V_j.
      Eigen::MatrixXd Aj = Eigen::MatrixXd::Zero(b_, b_);
      Eigen::MatrixXd H;
      for (int pass = 0; pass < 2; ++pass) {
        project(P_, k, W, H);
        subtract(V_, k, H, W);
        Aj += H.bottomRows(b_);
      }
      A_.push_back(0.5 * (Aj + Aj.transpose()));
      orthonormalise_block(W, MW, k, R);  // W_before = W R: B_j = R  // W_before = W R: B_j = R
      B_.push_back(R);
      anorm_ = std::max(anorm_, A_.back().norm() + R.norm() + (j > 0 ? B_[j - 1].norm() : 0.0));
      if (k >= opt_.nev && check(k, es)) {
        finish(k, es, out);
        return out;
      }
      if (k + b_ > kmax_) break;
      V_.middleCols(k, b_) = W;
      P_.middleCols(k, b_) = MW;
    }
    out.solves = solves_;
    out.basis = kmax_ - kmax_ % b_;
    return out;
  }

 private:
  // W <- W R^{-1} with W^T M W = I, MW = M W, W_before = W R. Cholesky QR
  // twice (the Gram matrix W^T M W by BLAS; stable while W's condition number
  // is below about 1e7); a nearly dependent block goes to orthonormalise_columns.
  void orthonormalise_block(Eigen::MatrixXd& W, Eigen::MatrixXd& MW, int k, Eigen::MatrixXd& R) {
    MW.noalias() = M_ * W;
    const Eigen::MatrixXd W0 = W, MW0 = MW;
    R = Eigen::MatrixXd::Identity(b_, b_);
    Eigen::MatrixXd G;
    for (int pass = 0; pass < 2; ++pass) {
      project(W, b_, MW, G);
      const Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (G + G.transpose()));
      const Eigen::VectorXd d = llt.matrixL().toDenseMatrix().diagonal();
      const double dmax = d.maxCoeff(), dmin = d.minCoeff();
      if (llt.info() != Eigen::Success || !(dmin > kCholQrRatio * dmax) ||
          !(dmin > tiny() * std::max(anorm_, dmax))) {
        W = W0;
        MW = MW0;
        orthonormalise_columns(W, MW, k, R);
        return;
      }
      const Eigen::MatrixXd U = llt.matrixU();
      U.triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(W);
      U.triangularView<Eigen::Upper>().solveInPlace<Eigen::OnTheRight>(MW);
      R = U * R;
    }
  }

  double tiny() const { return 10 * std::sqrt(static_cast<double>(n_)) * kEps; }

  // The same column by column (modified Gram-Schmidt, two passes; MW follows
  // W linearly). A column the earlier ones (and the basis) already span,
  // within rounding, is replaced by a new random direction orthogonal to
  // both, with its diagonal entry of R zero: the block tridiagonal matrix then
  // decouples there, as after an exhausted Krylov space.
  void orthonormalise_columns(Eigen::MatrixXd& W, Eigen::MatrixXd& MW, int k, Eigen::MatrixXd& R) {
    R = Eigen::MatrixXd::Zero(b_, b_);
    for (int c = 0; c < b_; ++c) {
      const double before = std::sqrt(std::max(0.0, W.col(c).dot(MW.col(c))));
      for (int pass = 0; pass < 2; ++pass)
        for (int i = 0; i < c; ++i) {
          const double r = MW.col(i).dot(W.col(c));
          W.col(c) -= r * W.col(i);
          MW.col(c) -= r * MW.col(i);
          R(i, c) += r;
        }
      const double norm = std::sqrt(std::max(0.0, W.col(c).dot(MW.col(c))));
      if (norm > tiny() * std::max(anorm_, before) && norm > 0) {
        W.col(c) /= norm;
        MW.col(c) /= norm;
        R(c, c) = norm;
      } else {
        new_direction(W, MW, k, c);
      }
    }
  }

  // Column c of W: a random vector through A, M-orthogonal to the first k
  // basis vectors and the block's columns before c, M-normalised.
  void new_direction(Eigen::MatrixXd& W, Eigen::MatrixXd& MW, int k, int c) {
    std::normal_distribution<double> nd;
    for (int attempt = 0; attempt < 5; ++attempt) {
      Eigen::MatrixXd z(n_, 1), w(n_, 1);
      for (Eigen::Index i = 0; i < n_; ++i) z(i, 0) = nd(gen_);
      const Eigen::MatrixXd Mz = M_ * z;
      solve_(Mz, w);
      ++solves_;
      Eigen::VectorXd Mw = M_ * w.col(0);
      const double b0 = std::sqrt(std::max(0.0, w.col(0).dot(Mw)));
      for (int pass = 0; pass < 2; ++pass) {
        if (k > 0) {
          const Eigen::VectorXd h = P_.leftCols(k).transpose() * w.col(0);
          w.col(0).noalias() -= V_.leftCols(k) * h;
        }
        for (int i = 0; i < c; ++i) w.col(0) -= MW.col(i).dot(w.col(0)) * W.col(i);
      }
      Mw.noalias() = M_ * w.col(0);
      const double norm = std::sqrt(std::max(0.0, w.col(0).dot(Mw)));
      if (norm > 1e-8 * b0) {
        W.col(c) = w.col(0) / norm;
        MW.col(c) = Mw / norm;
        return;
      }
    }
    throw NumericalError(
        "eigensolver: block Lanczos cannot find a new direction orthogonal to the basis "
        "(the mass matrix has too few positive directions for the modes asked)");
  }

  // Rayleigh-Ritz on the block tridiagonal T_k (diagonal blocks A_j,
  // subdiagonal B_j); true when the nev largest Ritz values have converged.
  bool check(int k, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& es) {
    const int blocks = k / b_;
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(k, k);
    for (int j = 0; j < blocks; ++j) {
      T.block(j * b_, j * b_, b_, b_) = A_[j];
      if (j + 1 < blocks) {
        T.block((j + 1) * b_, j * b_, b_, b_) = B_[j];
        T.block(j * b_, (j + 1) * b_, b_, b_) = B_[j].transpose();
      }
    }
    es.compute(T);
    if (es.info() != Eigen::Success)
      throw NumericalError(msg("eigensolver: the ", k, " x ", k, " block Lanczos matrix has no eigen decomposition"));
    const double eps23 = std::pow(kEps, 2.0 / 3.0);
    const Eigen::MatrixXd& S = es.eigenvectors();
    int conv = 0;
    for (int i = k - 1; i >= k - opt_.nev; --i) {
      const double th = es.eigenvalues()(i);
      const double est = (B_.back() * S.block(k - b_, i, b_, 1)).norm();
      if (est <= opt_.tolerance * std::max(eps23, std::abs(th))) ++conv;
    }
    if (opt_.progress)
      opt_.progress(msg("block Lanczos: ", k, " basis vectors, ", conv, " of ", opt_.nev, " wanted pairs converged"));
    return conv == opt_.nev;
  }

  // The Ritz vectors V_k S (nev largest theta, descending) written over the
  // first columns of V, row block by row block, so the basis's memory becomes
  // the result's.
  void finish(int k, const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& es, BlockLanczosResult& out) {
    const int nev = opt_.nev;
    Eigen::MatrixXd S(k, nev);
    out.theta.resize(nev);
    for (int c = 0; c < nev; ++c) {
      S.col(c) = es.eigenvectors().col(k - 1 - c);
      out.theta(c) = es.eigenvalues()(k - 1 - c);
    }
    P_.resize(0, 0);
    constexpr Eigen::Index kRowBlock = 512;
    Eigen::MatrixXd tmp(std::min(kRowBlock, n_), nev);
    const int n = static_cast<int>(n_), ldt = static_cast<int>(tmp.rows());
    const double one = 1, zero = 0;
    for (Eigen::Index r0 = 0; r0 < n_; r0 += kRowBlock) {
      const int rb = static_cast<int>(std::min(kRowBlock, n_ - r0));
      dgemm_("N", "N", &rb, &nev, &k, &one, V_.data() + r0, &n, S.data(), &k, &zero, tmp.data(), &ldt);
      V_.block(r0, 0, rb, nev) = tmp.topRows(rb);
    }
    V_.conservativeResize(n_, nev);
    out.X = std::move(V_);
    out.converged = true;
    out.solves = solves_;
    out.basis = k;
  }

  const ShiftInvertBlockSolve& solve_;
  const SparseMatrix& M_;
  const BlockLanczosOptions& opt_;
  const int b_;
  const int kmax_;
  const Eigen::Index n_;
  std::mt19937 gen_;
  Eigen::MatrixXd V_, P_;  // the basis and M times it
  std::vector<Eigen::MatrixXd> A_, B_;
  double anorm_ = 0;
  int solves_ = 0;
};

}  // namespace

int block_lanczos_basis_limit(Eigen::Index n, const BlockLanczosOptions& opt) {
  const int b = opt.block;
  if (b < 1 || opt.nev < 1) return 0;
  const double wanted =
      opt.max_basis > 0 ? opt.max_basis
                        : lanczos_basis::kPerPair * opt.nev + lanczos_basis::kSlack + kBasisBlocksSlack * b;
  const double memory_cap = lanczos_basis::kMaxBytes / (2.0 * sizeof(double) * static_cast<double>(std::max<Eigen::Index>(n, 1)));
  const double limit = std::min({std::ceil(wanted / b) * b, std::floor(memory_cap / b) * b,
                                 std::floor(static_cast<double>(n) / b) * b});
  return limit >= opt.nev + b ? static_cast<int>(limit) : 0;
}

BlockLanczosResult block_lanczos(const ShiftInvertBlockSolve& solve, const SparseMatrix& M,
                                 const BlockLanczosOptions& opt) {
  FMBD_CHECK(M.rows() == M.cols(), "M is ", M.rows(), "x", M.cols());
  const int kmax = block_lanczos_basis_limit(M.rows(), opt);
  if (kmax == 0) return {};
  BlockRun run(solve, M, opt, kmax);
  return run.run();
}

}  // namespace fmbd::fem
