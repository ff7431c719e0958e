#include "fem/eigensolver.hpp"

#include <Eigen/Dense>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <numeric>

#include "core/errors.hpp"
#include "fem/block_lanczos.hpp"
#include "fem/cholmod_factor.hpp"
#include "fem/cutoff_lanczos.hpp"
#include "fem/eigen_pairs.hpp"
#include "fem/sturm_count.hpp"

namespace fmbd::fem {
namespace {

constexpr double kTwoPi = 6.283185307179586;
// Cutoff requests: Lanczos runs with the found pairs locked, at most this many
// (the first run finds them all unless a multiple eigenvalue hides a vector).
constexpr int kMaxCutoffRuns = 20;
// |D_jj| / |A_jj| of the Sturm count's factor below this: the cutoff lies
// within rounding of an eigenvalue.
constexpr double kSturmPivotWarning = 1e-12;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
// CPU time of the process (all threads).
double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// y = (K - sigma M)^{-1} x by one CHOLMOD factorisation per shift: the
// operator Spectra's ShiftInvert mode needs, and the solve of cutoff_lanczos.
// Factorises only when the shift changes, so further runs reuse the factor.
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
    const double c0 = cpu_now();
    // The lower triangle only: all the factorisation reads (half the memory of the full difference).
    const SparseMatrix A = (K_ - sigma * M_).triangularView<Eigen::Lower>();
    const int bad = factor_.factor(A);
    ++stats_.factorizations;
    stats_.seconds_factorization += seconds_since(t0);
    stats_.cpu_seconds_factorization += cpu_now() - c0;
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
  }
  // Y = (K - sigma M)^{-1} P for a block of columns (one pass over the factor).
  void solve_block(const Eigen::MatrixXd& P, Eigen::MatrixXd& Y) const {
    const auto t0 = Clock::now();
    Y = factor_.solve(P);
    stats_.operator_applications += static_cast<int>(P.cols());
    stats_.seconds_solves += seconds_since(t0);
  }
  double shift() const { return sigma_; }
  const SparseMatrix& K() const { return K_; }

 private:
  const SparseMatrix& K_;
  const SparseMatrix& M_;
  const EigenRequest& req_;
  EigenSolution& stats_;
  mutable CholmodFactor factor_;
  double sigma_ = 0;
  bool factored_ = false;
};

// Right-hand sides per block Lanczos solve: at 85.5k DOFs (the issue-13 tube)
// 8 columns cost 6.5 ms each against 24 ms for one, 16 columns 5 ms each
// (tools/bench/README.md); 8 keeps the basis, which grows by whole blocks, small.
constexpr int kLanczosBlock = 8;
// Block Lanczos only where its basis is small against the DOFs (below that
// the restarted single-vector solver is as quick and needs less memory).
constexpr int kBlockMinDofsPerBasisVector = 4;
// A block result whose pairs' residual (shifted_residual) exceeds this many
// times the Lanczos tolerance is refined (refine_pairs), at most kRefinements
// steps, then given to the restarted solver. Converged runs sit at 1e-12 to
// 3e-9 for tolerance 1e-10; one step takes the clamped shell link with its
// payload from 8e-7 to 2e-9, and a second gains nothing there (rounding).
constexpr double kRefineAbove = 100;
constexpr int kRefinements = 2;

// Largest relative residual ||K x - lambda M x|| / (|lambda - sigma| ||M x||) of
// the pairs: the shift-inverted equation's own scale, so rigid modes count too.
double shifted_residual(const SparseMatrix& K, const SparseMatrix& M, const RawPairs& p, double sigma) {
  double worst = 0;
  for (int k = 0; k < p.X.cols(); ++k) {
    const Eigen::VectorXd Mx = M * p.X.col(k);
    const double r = (K * p.X.col(k) - p.lambda(k) * Mx).norm();
    worst = std::max(worst, r / std::max(std::abs(p.lambda(k) - sigma) * Mx.norm(), 1e-300));
  }
  return worst;
}

// One Rayleigh-Ritz step over span[X, (K - sigma M)^-1 M X] (X's inverse
// iterate M-orthogonalised against X): each pair's error along mode j shrinks
// by at least |lambda - sigma| / |lambda_j - sigma|. Keeps the nev pairs
// nearest above sigma, as block Lanczos picks them.
void refine_pairs(ShiftInvertOp& op, const SparseMatrix& M, double sigma, RawPairs& p) {
  const Eigen::Index nev = p.X.cols();
  Eigen::MatrixXd Z;
  op.solve_block(M * p.X, Z);
  for (int pass = 0; pass < 2; ++pass) Z -= p.X * (p.X.transpose() * (M * Z));
  Eigen::MatrixXd Q(p.X.rows(), 2 * nev);
  Q << p.X, Z;
  const Eigen::MatrixXd MQ = M * Q, KQ = op.K() * Q;
  const Eigen::MatrixXd Mq = Q.transpose() * MQ, Kq = Q.transpose() * KQ;
  // Scale to a unit diagonal so the small problem's Cholesky sees Z's columns
  // (nearly in span X for converged pairs) at their own size.
  const Eigen::VectorXd d = Mq.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(d.asDiagonal() * Kq * d.asDiagonal(),
                                                               d.asDiagonal() * Mq * d.asDiagonal());
  if (es.info() != Eigen::Success) return;  // the basis is dependent: X is already as good as it gets
  std::vector<int> order;
  for (int i = 0; i < es.eigenvalues().size(); ++i)
    if (es.eigenvalues()(i) > sigma) order.push_back(i);
  if (static_cast<Eigen::Index>(order.size()) < nev) return;
  // Ascending lambda above sigma is descending theta = 1 / (lambda - sigma).
  const Eigen::MatrixXd S = d.asDiagonal() * es.eigenvectors();
  for (Eigen::Index c = 0; c < nev; ++c) {
    p.X.col(c) = Q * S.col(order[c]);
    p.lambda(c) = es.eigenvalues()(order[c]);
  }
}

// Lowest `nev` eigenpairs at shift sigma by block Lanczos (fem/block_lanczos.hpp);
// false when it is not used or does not converge within its basis. The count
// path (a number of modes) runs it first; Spectra's SymGEigsShiftSolver stays
// for small models, for the probe that places the shift, and as the fallback.
// With it EigenSolution::lanczos_iterations counts the block run as 1 and
// operator_applications counts right-hand sides (basis vectors built).
bool block_lanczos_pairs(ShiftInvertOp& op, const SparseMatrix& M, int nev, double sigma, double tol,
                         const EigenRequest& req, RawPairs& out) {
  BlockLanczosOptions opt;
  opt.nev = nev;
  opt.block = kLanczosBlock;
  opt.tolerance = tol;
  opt.progress = req.progress;
  const int limit = block_lanczos_basis_limit(M.rows(), opt);
  if (limit == 0 || M.rows() < kBlockMinDofsPerBasisVector * static_cast<Eigen::Index>(limit)) return false;
  op.set_shift(sigma);
  if (req.progress) req.progress(msg("block Lanczos: ", nev, " eigenpairs, blocks of ", opt.block, ", at most ", limit,
                                     " basis vectors"));
  const ShiftInvertBlockSolve solve = [&](const Eigen::MatrixXd& P, Eigen::MatrixXd& Y) { op.solve_block(P, Y); };
  BlockLanczosResult res = block_lanczos(solve, M, opt);
  if (!res.converged) {
    if (req.progress)
      req.progress(msg("block Lanczos: not converged within ", res.basis, " basis vectors; restarted Lanczos instead"));
    return false;
  }
  out.lambda = (sigma + res.theta.array().inverse()).matrix();  // ascending: theta descends
  out.X = std::move(res.X);
  // The block run's residual estimates hold while its basis stays
  // M-orthogonal; a heavy augmentation mass (M_aug far from the structure's
  // scale) erodes that, and the run stops with pairs that are not converged
  // (the 0.6 Hz pair of a clamped shell link with its payload: 8e-7). Check
  // the pairs themselves and refine those runs.
  double worst = shifted_residual(op.K(), M, out, sigma);
  for (int step = 0; step < kRefinements && worst > kRefineAbove * tol; ++step) {
    refine_pairs(op, M, sigma, out);
    const double before = worst;
    worst = shifted_residual(op.K(), M, out, sigma);
    if (req.progress)
      req.progress(msg("block Lanczos: largest residual ", before, " above ", kRefineAbove * tol,
                       "; one Rayleigh-Ritz refinement step: ", worst));
  }
  if (worst > kRefineAbove * tol) {
    if (req.progress) req.progress(msg("block Lanczos: residual ", worst, " after refinement; restarted Lanczos instead"));
    return false;
  }
  return true;
}

// Lowest `nev` eigenpairs at shift sigma, ascending: by block Lanczos when
// `block` (and it converges), else Spectra's restarted Lanczos.
RawPairs lanczos(ShiftInvertOp& op, const SparseMatrix& M, int nev, double sigma, double tol, int maxit,
                 EigenSolution& stats, const EigenRequest& req, bool block = false) {
  const auto t0 = Clock::now();
  const double c0 = cpu_now();
  const double factor_before = stats.seconds_factorization, cpu_factor_before = stats.cpu_seconds_factorization;
  if (block) {
    RawPairs out;
    const bool done = block_lanczos_pairs(op, M, nev, sigma, tol, req, out);
    stats.seconds_lanczos += seconds_since(t0) - (stats.seconds_factorization - factor_before);
    stats.cpu_seconds_lanczos += cpu_now() - c0 - (stats.cpu_seconds_factorization - cpu_factor_before);
    if (done) {
      ++stats.lanczos_iterations;
      return out;
    }
  }
  const auto t1 = Clock::now();
  const double c1 = cpu_now();
  const double factor_before1 = stats.seconds_factorization, cpu_factor_before1 = stats.cpu_seconds_factorization;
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
  stats.seconds_lanczos += seconds_since(t1) - (stats.seconds_factorization - factor_before1);
  stats.cpu_seconds_lanczos += cpu_now() - c1 - (stats.cpu_seconds_factorization - cpu_factor_before1);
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

// Dense fallback for tiny problems where Lanczos needs more vectors than DOFs.
RawPairs dense_pairs(const SparseMatrix& K, const SparseMatrix& M) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(K), Eigen::MatrixXd(M)};
  if (es.info() != Eigen::Success)
    throw NumericalError("eigensolver: dense generalised eigensolve failed (mass matrix not positive definite?)");
  return {es.eigenvalues(), es.eigenvectors()};
}

std::string top_dofs(const Eigen::VectorXd& x, const EigenRequest& req, int count) {
  std::vector<int> idx(x.size());
  std::iota(idx.begin(), idx.end(), 0);
  count = std::min<int>(count, x.size());
  std::partial_sort(idx.begin(), idx.begin() + count, idx.end(),
                    [&](int a, int b) { return std::abs(x(a)) > std::abs(x(b)); });
  idx.resize(count);
  return join_names(idx, [&](int i) { return req.dof_label ? req.dof_label(i) : msg("DOF ", i); });
}

}  // namespace

// Upper estimate of the spectrum's scale: max K_ii / M_ii over DOFs with mass.
double diagonal_ratio_max(const SparseMatrix& K, const SparseMatrix& M) {
  const Eigen::VectorXd kd = K.diagonal(), md = M.diagonal();
  const double mmax = md.cwiseAbs().maxCoeff();
  double r = 0;
  for (int i = 0; i < kd.size(); ++i)
    if (md(i) > 1e-12 * mmax) r = std::max(r, kd(i) / md(i));
  return r > 0 ? r : 1.0;
}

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
  // A few extra pairs beyond the request: to see the gap after the rigid modes
  // and to find mechanisms (more near-zero modes than the constraints imply).
  const int extra = kExtraPairs;
  int nev = rigid + (req.num_modes > 0 ? req.num_modes : 20) + extra;

  ShiftInvertOp op(K, M, req, sol);
  RawPairs raw;
  const bool tiny = n <= 12;
  double sigma = req.shift;
  // Pairs found beyond the request and not reported (see `extra`); none when
  // the cutoff path finds exactly the Sturm count.
  int guard = 0;
  if (tiny) {
    raw = dense_pairs(K, M);
    sigma = 0;
  } else {
    // Cutoff: the Sturm count of K - lambda_cut M says how many eigenvalues
    // (rigid ones included) lie below the cutoff. Computed first, so its
    // factor is freed before the operator's is made.
    int below_cut = -1;
    if (lambda_cut > 0) {
      if (req.progress) req.progress(msg("Sturm count below ", req.cutoff_hz, " Hz: LDL^T of K - lambda_cut M"));
      const double c0 = cpu_now();
      const SturmCount sc = sturm_count(K, M, lambda_cut);
      sol.cpu_seconds_sturm = cpu_now() - c0;
      below_cut = sc.below;
      sol.sturm_count = sc.below;
      sol.seconds_sturm = sc.seconds;
      if (sc.min_relative_pivot < kSturmPivotWarning)
        sol.warnings.push_back(msg("WARNING: the cutoff ", req.cutoff_hz, " Hz lies within rounding of an eigenvalue "
                                   "(smallest relative pivot of K - lambda_cut M ", sc.min_relative_pivot,
                                   "); a mode at the cutoff may be kept or dropped; move the cutoff slightly"));
      if (req.progress) req.progress(msg("Sturm count: ", below_cut, " eigenvalues below the cutoff"));
    }
    // By count when there is no cutoff, when the count cap binds before the
    // cutoff does, or when no elastic mode lies below it (the error below
    // then names the lowest one).
    const bool by_count = lambda_cut <= 0 || below_cut <= rigid ||
                          (req.num_modes > 0 && below_cut - rigid > req.num_modes);
    if (lambda_cut > 0 && below_cut <= rigid) nev = rigid + 1 + extra;

    // The shift: small against the lowest elastic eigenvalue (accuracy of the
    // rigid eigenvalues, convergence), yet far enough from zero that K - sigma M
    // is safely positive definite. Without a user shift, start from a scale
    // estimate and move the shift once the lowest elastic eigenvalue is known.
    const double scale = diagonal_ratio_max(K, M);
    if (sigma == 0) sigma = shift_policy::initial(scale);
    if (req.shift == 0 && rigid > 0) {
      // Cheap first look at the bottom of the spectrum to place the shift.
      RawPairs probe = lanczos(op, M, std::min(rigid + 1, n - 1), sigma, 1e-6, req.max_iterations, sol, req);
      sigma = shift_policy::after_probe(sigma, probe.lambda(probe.lambda.size() - 1));
    }
    auto run = [&](int want) {
      if (by_count) {
        want = std::min(want, n - 1);
        raw = lanczos(op, M, want, sigma, req.tolerance, req.max_iterations, sol, req, true);
        return;
      }
      op.set_shift(sigma);
      const auto t0 = Clock::now();
      const double c0 = cpu_now();
      CutoffLanczosOptions opt;
      opt.theta_cut = 1.0 / (lambda_cut - sigma);
      opt.count = below_cut;
      opt.tolerance = req.tolerance;
      opt.max_runs = std::clamp(req.max_iterations, 1, kMaxCutoffRuns);
      opt.progress = req.progress;
      const ShiftInvertSolve solve = [&](const Eigen::Ref<const Eigen::VectorXd>& p, Eigen::VectorXd& y) {
        op.perform_op(p.data(), y.data());
      };
      CutoffLanczosResult res = cutoff_lanczos(solve, M, opt);
      sol.lanczos_iterations += res.runs;
      sol.seconds_lanczos += seconds_since(t0);
      sol.cpu_seconds_lanczos += cpu_now() - c0;
      raw.lambda = (sigma + res.theta.array().inverse()).matrix();  // ascending: theta descends
      raw.X = std::move(res.X);
      if (raw.lambda.size() != static_cast<Eigen::Index>(below_cut)) {
        std::string nearest;
        if (raw.lambda.size() > 0)
          nearest = msg("; the highest found is ", std::sqrt(std::max(0.0, raw.lambda(raw.lambda.size() - 1))) / kTwoPi,
                        " Hz");
        throw NumericalError(msg(
            "eigensolver: shift-invert Lanczos found ", raw.lambda.size(), " eigenvalues below the cutoff of ",
            req.cutoff_hz, " Hz but the Sturm count of K - lambda_cut M gives ", below_cut, " (rigid included; ",
            res.runs, " Lanczos runs, ", res.steps, " basis vectors, tolerance ", req.tolerance, nearest,
            "). Likely causes: an eigenvalue within the tolerance of the cutoff (move the cutoff slightly) or an "
            "eigenvalue of high multiplicity"));
      }
    };
    run(nev);
    // Without rigid modes the scale estimate usually puts sigma some tens of
    // lambda_1 below zero. That costs Lanczos nothing measurable (the 20 lowest
    // modes of the SRMS shell tube converge in the same number of solves at
    // sigma = -38 lambda_1 as at -0.01 lambda_1; tools/bench/README.md), while
    // moving it costs a second factorisation: move it only when it is far off.
    if (req.shift == 0 && rigid == 0 && shift_policy::rigid_free_move(sigma, raw.lambda(0)) != 0) {
      sigma = shift_policy::rigid_free_move(sigma, raw.lambda(0));
      run(nev);
    }
    if (by_count) guard = extra;
  }
  sol.shift = sigma;
  classify_eigenpairs(K, M, req, std::move(raw), guard, tiny, sol);
  return sol;
}

void classify_eigenpairs(const SparseMatrix& K, const SparseMatrix& M, const EigenRequest& req, RawPairs raw,
                         int guard, bool tiny, EigenSolution& sol) {
  const int n = static_cast<int>(K.rows());

  // Mass-normalise (the Lanczos vectors are M-orthonormal; make it exact),
  // and the residual ||K x - lambda M x|| / ||K x|| of every pair, which the
  // scaling leaves alone.
  Eigen::VectorXd residual_all(raw.X.cols()), Mx(n), Kx(n);
  for (int k = 0; k < raw.X.cols(); ++k) {
    Mx.noalias() = M * raw.X.col(k);
    Kx.noalias() = K * raw.X.col(k);
    const double mk = raw.X.col(k).dot(Mx);
    FMBD_CHECK(mk > 0, "mode ", k, " has non-positive modal mass ", mk);
    residual_all(k) = (Kx - raw.lambda(k) * Mx).norm() / std::max(Kx.norm(), 1e-300);
    raw.X.col(k) /= std::sqrt(mk);
  }
  classify_normalised_eigenpairs(n, tiny ? 1.0 : diagonal_ratio_max(K, M), req, std::move(raw), residual_all, guard,
                                 sol);
}

void classify_normalised_eigenpairs(int n, double scale, const EigenRequest& req, RawPairs raw,
                                    const Eigen::VectorXd& residual_all, int guard, EigenSolution& sol) {
  const int rigid = std::max(0, req.expected_rigid);
  const int extra = kExtraPairs;
  const double lambda_cut = req.cutoff_hz > 0 ? std::pow(kTwoPi * req.cutoff_hz, 2) : 0.0;
  const int cap = req.num_modes > 0 ? req.num_modes : n;

  // Rigid against elastic. A rigid mode's computed eigenvalue is not zero but
  // sits at the roundoff floor of the stored matrices, about eps * lambda_max
  // (lambda_max ~ max K_ii / M_ii): for a refined mesh that floor is far above
  // (1e-6 f1)^2. Near-zero therefore means |lambda| below the larger of
  // rigid_tolerance^2 * lambda_ref and 100 * eps * lambda_max, with lambda_ref
  // the lowest pair that is not itself near zero against the pairs above it.
  const int found = static_cast<int>(raw.lambda.size());
  const double zero_lam = std::pow(req.rigid_tolerance, 2);
  const double floor_lam = 100.0 * std::numeric_limits<double>::epsilon() * scale;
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
  num_elastic = std::max(0, num_elastic - guard);  // the guard pairs are not reported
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
  // The elastic columns moved to the front of raw.X, which then becomes
  // sol.modes: no copy of the largest matrix of the stage.
  for (int k = 0; k < keep; ++k)
    if (num_zero > 0) raw.X.col(k) = raw.X.col(num_zero + k);
  raw.X.conservativeResize(raw.X.rows(), keep);
  sol.modes = std::move(raw.X);
  sol.residual = residual_all.segment(num_zero, keep);
  if (req.progress)
    req.progress(msg("eigensolver: ", num_zero, " rigid and ", keep, " elastic modes, max residual ",
                     keep ? sol.residual.maxCoeff() : 0.0));
}

}  // namespace fmbd::fem
