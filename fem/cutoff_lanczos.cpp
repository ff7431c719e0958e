#include "fem/cutoff_lanczos.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include "core/errors.hpp"
#include "fem/huge_pages.hpp"
#include "fem/lanczos_basis.hpp"

namespace fmbd::fem {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// DGKS: a second Gram-Schmidt pass when the first one removed more than this
// fraction of the vector's norm (cancellation).
constexpr double kReorthRatio = 0.7071067811865476;
// The basis of a run stops at lanczos_basis::kPerPair times the pairs still
// wanted plus kSlack; a run that reaches it hands its converged pairs to the
// next run, which locks them. At most lanczos_basis::kMaxBytes for V and M V
// (then the restarts with locking take over; 670 vectors at 400k DOFs), but
// at least kMinBasis.
constexpr int kMinBasis = 40;
// A run whose every wanted Ritz value has converged, yet fewer than wanted,
// and no new one has appeared for this many steps (or a quarter of the pairs
// wanted) is missing a vector of a multiple eigenvalue: the next run, with
// everything found locked, finds it.
constexpr int kStallMinSteps = 20;

// y -= V.leftCols(k) h, eight columns per sweep over y: 2.3-2.8 times faster
// than Eigen's column-major matrix-vector product here (20k and 100k rows,
// 150 columns, -O3 without -march), and these passes are most of the Lanczos
// work outside the solves.
void subtract_combination(const Eigen::MatrixXd& V, Eigen::Index k, const Eigen::VectorXd& h, Eigen::VectorXd& y) {
  const Eigen::Index n = V.rows();
  const double* v = V.data();
  double* out = y.data();
  Eigen::Index c = 0;
  for (; c + 8 <= k; c += 8) {
    const double* v0 = v + c * n;
    const double *v1 = v0 + n, *v2 = v1 + n, *v3 = v2 + n, *v4 = v3 + n, *v5 = v4 + n, *v6 = v5 + n, *v7 = v6 + n;
    const double h0 = h(c), h1 = h(c + 1), h2 = h(c + 2), h3 = h(c + 3), h4 = h(c + 4), h5 = h(c + 5), h6 = h(c + 6),
                 h7 = h(c + 7);
    for (Eigen::Index i = 0; i < n; ++i)
      out[i] -= ((v0[i] * h0 + v1[i] * h1) + (v2[i] * h2 + v3[i] * h3)) +
                ((v4[i] * h4 + v5[i] * h5) + (v6[i] * h6 + v7[i] * h7));
  }
  for (; c < k; ++c) y.noalias() -= h(c) * V.col(c);
}

struct RunResult {
  std::vector<double> theta;
  Eigen::MatrixXd X;
  int steps = 0;
  int basis = 0;
};

// One Lanczos run for `want` more pairs with the columns of `locked`
// (M-orthonormal) deflated.
class Run {
 public:
  Run(const ShiftInvertSolve& solve, const SparseMatrix& M, const Eigen::MatrixXd& locked,
      const CutoffLanczosOptions& opt, int want, int max_basis, unsigned seed)
      : solve_(solve), M_(M), L_(locked), opt_(opt), want_(want), gen_(seed), n_(M.rows()) {
    const double memory_cap = std::max<double>(kMinBasis, lanczos_basis::kMaxBytes / (2.0 * sizeof(double) * n_));
    kmax_ = static_cast<int>(
        std::min<double>(static_cast<double>(n_ - L_.cols()), std::min<double>(max_basis, memory_cap)));
    stall_window_ = std::max(kStallMinSteps, want / 4);
  }
  bool basis_full() const { return full_; }

  RunResult run() {
    RunResult out;
    if (kmax_ <= 0) return out;
    V_.resize(n_, kmax_);
    P_.resize(n_, kmax_);
    advise_huge_pages(V_.data(), sizeof(double) * static_cast<std::size_t>(V_.size()));
    advise_huge_pages(P_.data(), sizeof(double) * static_cast<std::size_t>(P_.size()));
    if (L_.cols() > 0) ML_ = M_ * L_;
    alpha_.reserve(kmax_);
    beta_.reserve(kmax_);
    Eigen::VectorXd w(n_), Mw(n_);
    double b = start_vector(w, Mw);
    V_.col(0) = w / b;
    P_.col(0) = Mw / b;
    int k = 1;  // vectors in the basis
    int next_check = want_;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
    std::vector<int> done;
    for (;;) {
      // w = A v_j - beta_{j-1} v_{j-1} - alpha_j v_j, then against everything.
      const int j = k - 1;
      solve_(P_.col(j), w);
      ++steps_;
      if (j > 0) w.noalias() -= beta_[j - 1] * V_.col(j - 1);
      double a = P_.col(j).dot(w);
      w.noalias() -= a * V_.col(j);
      a += orthogonalise(w, Mw, k, b);
      alpha_.push_back(a);
      anorm_ = std::max(anorm_, std::abs(a) + b + (j > 0 ? beta_[j - 1] : 0.0));

      if (k >= next_check || k == kmax_) {
        const int conv = check(k, b, es, done);
        full_ = k == kmax_;
        if (conv >= want_ || k == kmax_) break;
        // Every wanted Ritz value converged and none new for a while: the rest
        // are not in this Krylov space (see the header).
        if (conv == wanted_ritz_ && conv > 0 && k - last_growth_ >= stall_window_) break;
        next_check = k + std::max(5, k / 25);
      }
      // Next basis vector; an exhausted Krylov space (b ~ 0) continues with a
      // new random direction, decoupled in T (beta_j = 0).
      if (b <= 10 * std::sqrt(static_cast<double>(n_)) * kEps * anorm_) {
        beta_.push_back(0.0);
        b = start_vector(w, Mw, k);
      } else {
        beta_.push_back(b);
      }
      V_.col(k) = w / b;
      P_.col(k) = Mw / b;
      ++k;
    }
    // The converged wanted pairs of the last check (descending theta), their
    // vectors V_k S written over the first columns of V, row block by row
    // block, so the basis's memory becomes the result's.
    const int nconv = static_cast<int>(done.size());
    Eigen::MatrixXd S(k, nconv);
    for (int c = 0; c < nconv; ++c) {
      S.col(c) = es.eigenvectors().col(done[c]);
      out.theta.push_back(scale_ * es.eigenvalues()(done[c]));
    }
    constexpr Eigen::Index kRowBlock = 512;
    Eigen::MatrixXd tmp(std::min(kRowBlock, n_), nconv);
    for (Eigen::Index r0 = 0; r0 < n_; r0 += kRowBlock) {
      const Eigen::Index rb = std::min(kRowBlock, n_ - r0);
      tmp.topRows(rb).noalias() = V_.block(r0, 0, rb, k) * S;
      V_.block(r0, 0, rb, nconv) = tmp.topRows(rb);
    }
    P_.resize(0, 0);
    V_.conservativeResize(n_, nconv);
    out.X = std::move(V_);
    out.steps = steps_;
    out.basis = k;
    return out;
  }

 private:
  // w <- w - [L V_k] [L V_k]^T M w (classical Gram-Schmidt, twice on
  // cancellation), Mw kept equal to M w; b <- ||w||_M. Returns the
  // correction to alpha_j (the v_j coefficient removed).
  double orthogonalise(Eigen::VectorXd& w, Eigen::VectorXd& Mw, int k, double& b) {
    double da = 0;
    for (int pass = 0; pass < 2; ++pass) {
      // [L V]^T M w as (M [L V])^T w: the products with M are kept (P = M V).
      const Eigen::VectorXd h = P_.leftCols(k).transpose() * w;
      subtract_combination(V_, k, h, w);
      double removed2 = h.squaredNorm();
      if (L_.cols() > 0) {
        const Eigen::VectorXd hl = ML_.transpose() * w;
        subtract_combination(L_, L_.cols(), hl, w);
        removed2 += hl.squaredNorm();
      }
      da += h(k - 1);
      Mw.noalias() = M_ * w;
      b = std::sqrt(std::max(0.0, w.dot(Mw)));
      if (b >= kReorthRatio * std::sqrt(b * b + removed2)) break;
    }
    return da;
  }

  // A random vector mapped once through A (so it lies in A's range: no
  // component along massless DOFs' infinite eigenvalues), orthogonalised
  // against the locked pairs and the first k basis vectors. Returns ||w||_M.
  double start_vector(Eigen::VectorXd& w, Eigen::VectorXd& Mw, int k = 0) {
    std::normal_distribution<double> nd;
    for (int attempt = 0; attempt < 5; ++attempt) {
      Eigen::VectorXd r(n_);
      for (Eigen::Index i = 0; i < n_; ++i) r(i) = nd(gen_);
      solve_(M_ * r, w);
      ++steps_;
      Mw.noalias() = M_ * w;
      const double b0 = std::sqrt(std::max(0.0, w.dot(Mw)));
      double b = b0;
      for (int pass = 0; pass < 2; ++pass) {
        if (k > 0) {
          const Eigen::VectorXd h = V_.leftCols(k).transpose() * Mw;
          subtract_combination(V_, k, h, w);
        }
        if (L_.cols() > 0) {
          const Eigen::VectorXd hl = L_.transpose() * Mw;
          subtract_combination(L_, L_.cols(), hl, w);
        }
        Mw.noalias() = M_ * w;
        b = std::sqrt(std::max(0.0, w.dot(Mw)));
      }
      if (b > 1e-8 * b0) return b;
    }
    throw NumericalError(
        "eigensolver: Lanczos cannot find a new direction orthogonal to the basis "
        "(the mass matrix has too few positive directions for the modes asked)");
  }

  // Ritz values of T_k: the indices (descending theta) of the wanted
  // (theta > theta_cut) that have converged, in `done`; returns their number.
  int check(int k, double b, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& es, std::vector<int>& done) {
    // Scaled to entries of at most 1: Eigen's tridiagonal QR deflates when
    // |e_i| <= eps sqrt(|d_i| + |d_i+1|), which large entries never reach
    // (it then reports NoConvergence; its dense compute() scales likewise).
    const Eigen::Map<const Eigen::VectorXd> d(alpha_.data(), k);
    const Eigen::Map<const Eigen::VectorXd> e(beta_.data(), k - 1);
    const double scale = std::max(d.cwiseAbs().maxCoeff(), k > 1 ? e.cwiseAbs().maxCoeff() : 0.0);
    FMBD_CHECK(scale > 0 && std::isfinite(scale), "Lanczos tridiagonal matrix is zero or not finite");
    scale_ = scale;
    auto solve_tridiagonal = [&](int options) {
      es.computeFromTridiagonal(d / scale, e / scale, options);
      if (es.info() != Eigen::Success)
        throw NumericalError(
            msg("eigensolver: the QR iteration on the ", k, " x ", k, " Lanczos tridiagonal matrix did not converge"));
    };
    // The Ritz values first (O(k^2)); the vectors (O(k^3)), for the
    // convergence estimates, only when the run could stop here.
    solve_tridiagonal(Eigen::EigenvaluesOnly);
    const double theta_cut_scaled = opt_.theta_cut / scale;
    wanted_ritz_ = 0;
    for (int i = k - 1; i >= 0 && es.eigenvalues()(i) > theta_cut_scaled; --i) ++wanted_ritz_;
    if (wanted_ritz_ > wanted_before_) last_growth_ = k;
    wanted_before_ = wanted_ritz_;
    done.clear();
    const bool may_stop = wanted_ritz_ >= want_ || k == kmax_ || k - last_growth_ >= stall_window_;
    if (may_stop) {
      solve_tridiagonal(Eigen::ComputeEigenvectors);
      const double eps23 = std::pow(kEps, 2.0 / 3.0);
      for (int i = k - 1; i >= 0; --i) {
        const double th = scale * es.eigenvalues()(i);
        if (!(th > opt_.theta_cut)) break;
        const double est = std::abs(b * es.eigenvectors()(k - 1, i));  // vectors unchanged by the scaling
        if (est <= opt_.tolerance * std::max(eps23, std::abs(th))) done.push_back(i);
      }
    }
    const int conv = static_cast<int>(done.size());
    if (opt_.progress)
      opt_.progress(
          msg("Lanczos: ", k, " basis vectors, ", wanted_ritz_, " Ritz values above the cutoff, ",
              may_stop ? msg(conv, " of ", want_, " wanted pairs converged") : std::string("not yet checked")));
    return conv;
  }

  const ShiftInvertSolve& solve_;
  const SparseMatrix& M_;
  const Eigen::MatrixXd& L_;
  const CutoffLanczosOptions& opt_;
  const int want_;
  std::mt19937 gen_;
  const Eigen::Index n_;
  int kmax_ = 0;
  bool full_ = false;
  Eigen::MatrixXd V_, P_;  // the basis and M times it
  Eigen::MatrixXd ML_;     // M times the locked vectors
  std::vector<double> alpha_, beta_;
  double anorm_ = 0;
  double scale_ = 1;  // of T at the last check
  int steps_ = 0;
  int wanted_ritz_ = 0;  // Ritz values above theta_cut at the last check
  int wanted_before_ = 0;
  int last_growth_ = 0;  // basis size at the last check where wanted_ritz_ grew
  int stall_window_ = 0;
};

}  // namespace

CutoffLanczosResult cutoff_lanczos(const ShiftInvertSolve& solve, const SparseMatrix& M,
                                   const CutoffLanczosOptions& opt) {
  FMBD_CHECK(M.rows() == M.cols(), "M is ", M.rows(), "x", M.cols());
  const Eigen::Index n = M.rows();
  CutoffLanczosResult res;
  res.X.resize(n, 0);
  std::vector<double> theta;
  int doublings = 0, failed_basis = 0;
  while (static_cast<int>(theta.size()) < opt.count && res.runs < opt.max_runs) {
    const int want = opt.count - static_cast<int>(theta.size());
    if (opt.progress && res.runs > 0)
      opt.progress(msg("Lanczos: restart ", res.runs, " with the ", theta.size(), " pairs found locked, ", want,
                       " still wanted"));
    const double default_basis = std::ceil(lanczos_basis::kPerPair * want + lanczos_basis::kSlack);
    const int basis = opt.max_basis > 0 ? opt.max_basis : static_cast<int>(default_basis);
    const int limit = static_cast<int>(std::min<long>(static_cast<long>(basis) << doublings, n));
    Run lanczos(solve, M, res.X, opt, want, limit, 1u + static_cast<unsigned>(res.runs));
    RunResult r = lanczos.run();
    ++res.runs;
    res.steps += r.steps;
    res.largest_basis = std::max(res.largest_basis, r.basis);
    if (r.theta.empty()) {
      // Nothing converged: with the basis full, try again with twice the
      // basis; otherwise (a stall with nothing wanted) give up, and the
      // caller reports the shortfall.
      if (!lanczos.basis_full() || r.basis >= n - res.X.cols() || r.basis <= failed_basis) break;
      failed_basis = r.basis;  // the next may not be larger (memory cap): then give up
      ++doublings;
      continue;
    }
    if (res.X.cols() == 0) {
      res.X = std::move(r.X);
    } else {
      const Eigen::Index old = res.X.cols();
      res.X.conservativeResize(n, old + r.X.cols());
      res.X.rightCols(r.X.cols()) = r.X;
    }
    theta.insert(theta.end(), r.theta.begin(), r.theta.end());
  }
  // Descending theta (ascending lambda), the vectors with them: each run's
  // pairs already are; after restarts they are merged.
  res.theta = Eigen::Map<const Eigen::VectorXd>(theta.data(), static_cast<Eigen::Index>(theta.size()));
  if (!std::is_sorted(theta.begin(), theta.end(), std::greater<double>())) {
    std::vector<int> idx(theta.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](int a, int b) { return theta[a] > theta[b]; });
    Eigen::MatrixXd X(n, idx.size());
    for (size_t c = 0; c < idx.size(); ++c) {
      res.theta(c) = theta[idx[c]];
      X.col(c) = res.X.col(idx[c]);
    }
    res.X = std::move(X);
  }
  return res;
}

}  // namespace fmbd::fem
