#include "fem/eigensolver.hpp"

#include <Eigen/Dense>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>

#include "fem/check.hpp"
#include "fem/cholmod_factor.hpp"

namespace fmbd::fem {
namespace {

constexpr double kTwoPi = 6.283185307179586;
// Rigid-free models: keep the automatic shift unless it lies more than this
// many lambda_1 below zero (then refactorise at -0.01 lambda_1).
constexpr double kFarShift = 1e3;
// Cutoff batches: ask for this many times the predicted count (plus a few),
// in a batch of at least kMinBatch and at most kMaxGrowth times the elastic
// pairs found: the dense Lanczos work grows as the square of the basis, so a
// far overshoot costs more than one more batch.
constexpr double kCountMargin = 1.1;
constexpr int kMaxGrowth = 2;
constexpr int kMinBatch = 20;
// A new pair whose M-inner product with a locked vector exceeds this is a
// locked pair leaking back, not a new one.
constexpr double kLeakLimit = 1e-3;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// y = (K - sigma M)^{-1} x by one CHOLMOD factorisation per shift: the
// operator Spectra's ShiftInvert mode needs. Factorises only when the shift
// changes, so restarts with more vectors reuse the factor.
//
// With locked pairs X (M-orthonormal eigenvectors already found) the result
// is projected, y <- (I - X X^T M) y: Spectra then iterates on
// P (K - sigma M)^{-1} M, which is M-self-adjoint (P commutes with the
// operator on its invariant subspace span X) and has the remaining pairs with
// their own values and X at zero, so a further Lanczos run finds the next
// pairs instead of recomputing the found ones (explicit deflation).
class ShiftInvertOp {
 public:
  using Scalar = double;
  ShiftInvertOp(const SparseMatrix& K, const SparseMatrix& M, const EigenRequest& req, EigenSolution& stats)
      : K_(K), M_(M), req_(req), stats_(stats) {}
  Eigen::Index rows() const { return K_.rows(); }
  Eigen::Index cols() const { return K_.cols(); }
  void set_shift(double sigma) {
    if (factored_ && sigma == sigma_) return;
    sigma_ = sigma;
    if (req_.progress)
      req_.progress(msg("factorising K - sigma M, sigma = ", sigma, " (", K_.rows(), " DOFs, ", K_.nonZeros(),
                        " stiffness nonzeros)"));
    const auto t0 = Clock::now();
    const SparseMatrix A = K_ - sigma * M_;
    const int bad = factor_.factor(A);
    ++stats_.factorizations;
    stats_.seconds_factorization += seconds_since(t0);
    if (bad >= 0) {
      const std::string dof = req_.dof_label ? req_.dof_label(bad) : msg("reduced DOF ", bad);
      throw NumericalError(msg("eigensolver: K - sigma M (sigma = ", sigma,
                               ") is not positive definite; the factorisation failed at ", dof,
                               ". Likely cause: a DOF with neither stiffness nor mass (an unconnected node or "
                               "a rotation no element resists), or a negative stiffness or mass"));
    }
    factored_ = true;
    stats_.factor_nonzeros = factor_.factor_nonzeros();
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, K_.rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, K_.rows());
    const auto t0 = Clock::now();
    y = factor_.solve(x);
    ++stats_.operator_applications;
    stats_.seconds_solves += seconds_since(t0);
    if (locked_ && locked_->cols() > 0) y.noalias() -= *locked_ * (locked_->transpose() * (M_ * y));
  }
  double shift() const { return sigma_; }
  /// Deflate the M-orthonormal columns of X from now on (nullptr: none).
  void lock(const Eigen::MatrixXd* X) { locked_ = X; }

 private:
  const SparseMatrix& K_;
  const SparseMatrix& M_;
  const EigenRequest& req_;
  EigenSolution& stats_;
  mutable CholmodFactor factor_;
  double sigma_ = 0;
  bool factored_ = false;
  const Eigen::MatrixXd* locked_ = nullptr;
};

struct RawPairs {
  Eigen::VectorXd lambda;
  Eigen::MatrixXd X;
};

// Lowest `nev` eigenpairs at shift sigma, ascending.
RawPairs lanczos(ShiftInvertOp& op, const SparseMatrix& M, int nev, double sigma, double tol, int maxit,
                 EigenSolution& stats, const EigenRequest& req) {
  const auto t0 = Clock::now();
  const double factor_before = stats.seconds_factorization;
  using BOp = Spectra::SparseSymMatProd<double>;
  BOp bop(M);
  const int n = static_cast<int>(M.rows());
  // Basis of about twice the pairs wanted (ARPACK's advice); halving or
  // doubling it changed neither the solve count nor the time (shell_bench).
  const int ncv = std::min(n, std::max(2 * nev + 1, nev + 20));
  if (req.progress) req.progress(msg("Lanczos: ", nev, " eigenpairs, ", ncv, " basis vectors"));
  Spectra::SymGEigsShiftSolver<ShiftInvertOp, BOp, Spectra::GEigsMode::ShiftInvert> solver(op, bop, nev, ncv, sigma);
  solver.init();
  solver.compute(Spectra::SortRule::LargestMagn, maxit, tol, Spectra::SortRule::SmallestAlge);
  stats.lanczos_iterations += static_cast<int>(solver.num_iterations());
  if (solver.info() != Spectra::CompInfo::Successful) {
    throw NumericalError(msg("eigensolver: shift-invert Lanczos did not converge (", nev, " eigenpairs, ", ncv,
                             " basis vectors, ", solver.num_iterations(), " restarts, tolerance ", tol,
                             "). Likely causes: many repeated or clustered frequencies near the highest "
                             "requested mode, or too tight a tolerance; ask for a few more modes"));
  }
  RawPairs out{solver.eigenvalues(), solver.eigenvectors()};
  stats.seconds_lanczos += seconds_since(t0) - (stats.seconds_factorization - factor_before);
  // Ascending order (SmallestAlge sort already ascends; keep it explicit).
  std::vector<int> idx(out.lambda.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return out.lambda(a) < out.lambda(b); });
  RawPairs sorted{Eigen::VectorXd(idx.size()), Eigen::MatrixXd(n, idx.size())};
  for (size_t k = 0; k < idx.size(); ++k) {
    sorted.lambda(k) = out.lambda(idx[k]);
    sorted.X.col(k) = out.X.col(idx[k]);
  }
  return sorted;
}

// Elastic modes below lambda_cut predicted from the ascending pairs found
// (the first `rigid` are rigid): the counting function N(lambda) = c lambda^p,
// fitted by least squares in log-log over the upper half of the elastic pairs,
// extrapolated to lambda_cut. Weyl's law gives p = 1/4 for beam bending, 1/2
// for plate bending, 1 for membranes; shells mix them, so p is measured and
// clamped. The density of a shell's spectrum grows with frequency (ovalling
// modes join the beam-like ones), so the local slope of the upper pairs is
// used; far from the cutoff it overshoots, so the caller limits each growth.
int predicted_count_below(const Eigen::VectorXd& lambda, int rigid, double lambda_cut) {
  const int m = static_cast<int>(lambda.size()) - rigid;
  if (m < 4 || lambda(rigid) <= 0) return 2 * std::max(m, 1);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int cnt = 0;
  for (int j = m / 2; j < m; ++j) {
    const double x = std::log(lambda(rigid + j)), y = std::log(j + 1.0);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    ++cnt;
  }
  const double var = sxx - sx * sx / cnt;
  double p = var > 0 ? (sxy - sx * sy / cnt) / var : 1.0;
  if (!std::isfinite(p)) p = 1.0;
  p = std::clamp(p, 0.25, 1.5);
  const double predicted = m * std::pow(lambda_cut / lambda(rigid + m - 1), p);
  return static_cast<int>(std::ceil(std::min(predicted, 1e9)));
}

// The pairs of a and b, ascending; a pair of b that is not M-orthogonal to
// a's vectors (a found pair leaking back through the deflation) is dropped.
RawPairs merged(const RawPairs& a, const RawPairs& b, const SparseMatrix& M) {
  std::vector<std::pair<double, const double*>> all;
  for (int k = 0; k < a.lambda.size(); ++k) all.emplace_back(a.lambda(k), a.X.col(k).data());
  for (int k = 0; k < b.lambda.size(); ++k) {
    const Eigen::VectorXd Mx = M * b.X.col(k);
    if ((a.X.transpose() * Mx).cwiseAbs().maxCoeff() < kLeakLimit) all.emplace_back(b.lambda(k), b.X.col(k).data());
  }
  std::sort(all.begin(), all.end(), [](const auto& p, const auto& q) { return p.first < q.first; });
  const Eigen::Index n = a.X.rows();
  RawPairs out{Eigen::VectorXd(all.size()), Eigen::MatrixXd(n, all.size())};
  for (size_t k = 0; k < all.size(); ++k) {
    out.lambda(k) = all[k].first;
    out.X.col(k) = Eigen::Map<const Eigen::VectorXd>(all[k].second, n);
  }
  return out;
}

// Dense fallback for tiny problems where Lanczos needs more vectors than DOFs.
RawPairs dense_pairs(const SparseMatrix& K, const SparseMatrix& M) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(K), Eigen::MatrixXd(M)};
  if (es.info() != Eigen::Success)
    throw NumericalError("eigensolver: dense generalised eigensolve failed (mass matrix not positive definite?)");
  return {es.eigenvalues(), es.eigenvectors()};
}

// Upper estimate of the spectrum's scale: max K_ii / M_ii over DOFs with mass.
double diagonal_ratio_max(const SparseMatrix& K, const SparseMatrix& M) {
  const Eigen::VectorXd kd = K.diagonal(), md = M.diagonal();
  const double mmax = md.cwiseAbs().maxCoeff();
  double r = 0;
  for (int i = 0; i < kd.size(); ++i)
    if (md(i) > 1e-12 * mmax) r = std::max(r, kd(i) / md(i));
  return r > 0 ? r : 1.0;
}

std::string top_dofs(const Eigen::VectorXd& x, const EigenRequest& req, int count) {
  std::vector<int> idx(x.size());
  std::iota(idx.begin(), idx.end(), 0);
  count = std::min<int>(count, x.size());
  std::partial_sort(idx.begin(), idx.begin() + count, idx.end(),
                    [&](int a, int b) { return std::abs(x(a)) > std::abs(x(b)); });
  std::string s;
  for (int k = 0; k < count; ++k)
    s += (k ? ", " : "") + (req.dof_label ? req.dof_label(idx[k]) : msg("DOF ", idx[k]));
  return s;
}

}  // namespace

Eigen::VectorXd EigenSolution::frequency_hz() const {
  return omega2.array().max(0.0).sqrt() / kTwoPi;
}

EigenSolution solve_eigen(const SparseMatrix& K, const SparseMatrix& M, const EigenRequest& req) {
  const int n = static_cast<int>(K.rows());
  if (K.rows() != K.cols() || M.rows() != n || M.cols() != n)
    throw InputError(msg("eigensolver: K is ", K.rows(), "x", K.cols(), " and M is ", M.rows(), "x", M.cols()));
  if (req.num_modes <= 0 && req.cutoff_hz <= 0)
    throw InputError("eigensolver: ask for a number of modes or a cutoff frequency (both are zero)");
  if (req.shift > 0) throw InputError(msg("eigensolver: the shift must be below zero, got ", req.shift));
  if (n == 0) throw InputError("eigensolver: the constrained model has no free DOFs");

  EigenSolution sol;
  const int rigid = std::max(0, req.expected_rigid);
  const double lambda_cut = req.cutoff_hz > 0 ? std::pow(kTwoPi * req.cutoff_hz, 2) : 0.0;
  const int cap = req.num_modes > 0 ? req.num_modes : n;
  // A few extra pairs beyond the request: to see the gap after the rigid modes
  // and to find mechanisms (more near-zero modes than the constraints imply).
  const int extra = 2;
  int nev = rigid + (req.num_modes > 0 ? req.num_modes : 20) + extra;

  ShiftInvertOp op(K, M, req, sol);
  RawPairs raw;
  const bool tiny = n <= 12;
  double sigma = req.shift;
  if (tiny) {
    raw = dense_pairs(K, M);
    sigma = 0;
  } else {
    // The shift: small against the lowest elastic eigenvalue (accuracy of the
    // rigid eigenvalues, convergence), yet far enough from zero that K - sigma M
    // is safely positive definite. Without a user shift, start from a scale
    // estimate and move the shift once the lowest elastic eigenvalue is known.
    const double scale = diagonal_ratio_max(K, M);
    if (sigma == 0) sigma = -1e-9 * scale;
    auto run = [&](int want) {
      want = std::min(want, n - 1);
      raw = lanczos(op, M, want, sigma, req.tolerance, req.max_iterations, sol, req);
    };
    if (req.shift == 0 && rigid > 0) {
      // Cheap first look at the bottom of the spectrum to place the shift.
      RawPairs probe = lanczos(op, M, std::min(rigid + 1, n - 1), sigma, 1e-6, req.max_iterations, sol, req);
      const double lam1 = probe.lambda(probe.lambda.size() - 1);
      if (lam1 > 1e3 * std::abs(sigma)) {
        sigma = -1e-3 * lam1;
      }
    }
    run(nev);
    // Without rigid modes the scale estimate usually puts sigma some tens of
    // lambda_1 below zero. That costs Lanczos nothing measurable (the 20 lowest
    // modes of the SRMS shell tube converge in the same number of solves at
    // sigma = -38 lambda_1 as at -0.01 lambda_1; tools/bench/README.md), while
    // moving it costs a second factorisation: move it only when it is far off.
    if (req.shift == 0 && rigid == 0 && raw.lambda(0) > 0 && std::abs(sigma) > kFarShift * raw.lambda(0)) {
      sigma = -0.01 * raw.lambda(0);
      run(nev);
    }
    // Cutoff: while the highest pair found lies below it, find the next batch
    // of pairs with the found ones locked (deflated), so no Lanczos work is
    // redone and the factor is reused. Each batch is sized by the count the
    // pairs found so far predict.
    while (lambda_cut > 0 && raw.lambda(raw.lambda.size() - 1) < lambda_cut &&
           raw.lambda.size() - rigid - extra < cap) {
      const int found = static_cast<int>(raw.lambda.size());
      const int predicted = predicted_count_below(raw.lambda, rigid, lambda_cut);
      const int wanted = rigid + extra + static_cast<int>(std::ceil(kCountMargin * predicted)) + 5 - found;
      int batch = std::clamp(wanted, kMinBatch, std::max(kMinBatch, kMaxGrowth * (found - rigid)));
      // The deflated operator has rank n - found; Lanczos needs about 2 batch + 1 of it.
      batch = std::min(batch, (n - found) / 2 - 1);
      if (batch < 1) break;
      if (req.progress)
        req.progress(msg("cutoff ", req.cutoff_hz, " Hz not reached (highest pair ",
                         std::sqrt(std::max(0.0, raw.lambda(found - 1))) / kTwoPi, " Hz); ", predicted,
                         " elastic modes predicted below it; ", found, " pairs found, asking for ", batch, " more"));
      op.lock(&raw.X);
      RawPairs next = lanczos(op, M, batch, sigma, req.tolerance, req.max_iterations, sol, req);
      op.lock(nullptr);
      raw = merged(raw, next, M);
      nev = static_cast<int>(raw.lambda.size());
    }
  }
  sol.shift = sigma;

  // Mass-normalise (Spectra returns M-orthonormal vectors; make it exact).
  for (int k = 0; k < raw.X.cols(); ++k) {
    const double mk = raw.X.col(k).dot(M * raw.X.col(k));
    FMBD_CHECK(mk > 0, "mode ", k, " has non-positive modal mass ", mk);
    raw.X.col(k) /= std::sqrt(mk);
  }

  // Rigid against elastic. A rigid mode's computed eigenvalue is not zero but
  // sits at the roundoff floor of the stored matrices, about eps * lambda_max
  // (lambda_max ~ max K_ii / M_ii): for a refined mesh that floor is far above
  // (1e-6 f1)^2. Near-zero therefore means |lambda| below the larger of
  // rigid_tolerance^2 * lambda_ref and 100 * eps * lambda_max, with lambda_ref
  // the lowest pair that is not itself near zero against the pairs above it.
  const int found = static_cast<int>(raw.lambda.size());
  const double zero_lam = std::pow(req.rigid_tolerance, 2);
  const double floor_lam = 100.0 * std::numeric_limits<double>::epsilon() * (tiny ? 1.0 : diagonal_ratio_max(K, M));
  const int window = std::min(found, rigid + extra + 1);
  double lam_ref = 0;
  for (int k = 0; k < found && lam_ref == 0; ++k) {
    if (raw.lambda(k) <= floor_lam) continue;
    bool near_zero = false;
    for (int j = k + 1; j < window; ++j) near_zero = near_zero || std::abs(raw.lambda(k)) < zero_lam * raw.lambda(j);
    if (!near_zero) lam_ref = raw.lambda(k);
  }
  const double zero_limit = std::max(zero_lam * lam_ref, floor_lam);
  sol.rigid_limit_omega2 = zero_limit;
  int num_zero = 0;
  for (int k = 0; k < found; ++k)
    if (std::abs(raw.lambda(k)) < zero_limit) ++num_zero;

  if (num_zero > rigid) {
    std::string detail;
    for (int k = rigid; k < num_zero && k < rigid + 3; ++k)
      detail += msg("\n  near-zero mode ", k + 1, " (f = ", std::sqrt(std::max(0.0, raw.lambda(k))) / kTwoPi,
                    " Hz) moves most: ", top_dofs(raw.X.col(k), req, 5));
    throw NumericalError(msg("eigensolver: found ", num_zero, " near-zero (rigid-body or mechanism) modes but the "
                             "constraints imply ", rigid, ": the model has a mechanism (singular stiffness). "
                             "Likely causes: a missing boundary condition, an unconnected part, or a hinge "
                             "the elements do not resist.",
                             detail));
  }
  if (num_zero < rigid) {
    sol.warnings.push_back(msg("WARNING: the constraints imply ", rigid, " rigid-body modes but only ", num_zero,
                               " modes have |f| below ", std::sqrt(zero_limit) / kTwoPi,
                               " Hz (the larger of ", req.rigid_tolerance,
                               " x the first elastic frequency and the roundoff floor); the lowest modes are kept as rigid by count, "
                               "check the boundary conditions and the mesh connectivity"));
    num_zero = rigid;
  }

  sol.rigid_omega2 = raw.lambda.head(num_zero);
  sol.rigid_modes = raw.X.leftCols(num_zero);
  int num_elastic = found - num_zero;
  if (!tiny) num_elastic = std::max(0, num_elastic - extra);  // the guard pairs are not reported
  // Apply cap and cutoff.
  int keep = 0;
  for (int k = 0; k < num_elastic && keep < cap; ++k) {
    if (lambda_cut > 0 && raw.lambda(num_zero + k) > lambda_cut) break;
    ++keep;
  }
  if (req.num_modes > 0 && lambda_cut <= 0 && keep < req.num_modes)
    sol.warnings.push_back(msg("WARNING: asked for ", req.num_modes, " elastic modes, the model has only ", keep));
  if (keep == 0)
    throw InputError(msg("eigensolver: no elastic mode below the cutoff of ", req.cutoff_hz,
                         " Hz (the lowest elastic mode is ",
                         num_elastic > 0 ? std::sqrt(raw.lambda(num_zero)) / kTwoPi : 0.0,
                         " Hz); raise the cutoff"));
  sol.omega2 = raw.lambda.segment(num_zero, keep);
  sol.modes = raw.X.middleCols(num_zero, keep);
  sol.residual.resize(keep);
  for (int k = 0; k < keep; ++k) {
    const Eigen::VectorXd Kx = K * sol.modes.col(k);
    const Eigen::VectorXd r = Kx - sol.omega2(k) * (M * sol.modes.col(k));
    sol.residual(k) = r.norm() / std::max(Kx.norm(), 1e-300);
  }
  if (req.progress)
    req.progress(msg("eigensolver: ", num_zero, " rigid and ", keep, " elastic modes, max residual ",
                     keep ? sol.residual.maxCoeff() : 0.0));
  return sol;
}

}  // namespace fmbd::fem
