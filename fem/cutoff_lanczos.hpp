#pragma once
// Every eigenpair of a shift-invert operator above a threshold, when their
// number is known (a Sturm count): the cutoff path of fem::solve_eigen.
//
// The operator is A = (K - sigma M)^{-1} M, self-adjoint in the M inner
// product, with eigenvalues theta = 1 / (lambda - sigma) for the pencil's
// lambda; with sigma below the spectrum, lambda < lambda_cut is
// theta > theta_cut = 1 / (lambda_cut - sigma).
//
// Single-vector Lanczos in the M inner product, not restarted: the Krylov
// basis V grows until `count` Ritz pairs above theta_cut have converged.
// Every new vector is reorthogonalised against the whole basis (classical
// Gram-Schmidt, a second pass only on cancellation), because in shift-invert
// the orthogonality to the converged low modes is lost by a factor
// theta_1 / beta_j (~1e4 for the SRMS tube) per step: partial
// reorthogonalisation would reorthogonalise at nearly every step anyway.
// Per step that is one solve, one sparse product with M (M V is kept, P, so
// the coefficients V^T M w are P^T w) and one pass each over P and V; the
// Ritz values of the tridiagonal matrix are computed every few steps once the
// basis holds `count` vectors, the vectors only when the run could stop.
// Convergence: the Ritz estimate |beta_k s_ki| is at most tolerance *
// |theta_i| (Spectra's test).
//
// Multiple eigenvalues: one Krylov space holds one vector of each eigenspace
// in exact arithmetic; the others enter through rounding and converge later
// (they do for the exactly paired modes of an axisymmetric tube). If they do
// not (the run stalls with every wanted Ritz value converged but fewer than
// `count`), or the basis reaches its limit, another run starts from a new
// random vector with every pair found so far locked (each new vector is
// orthogonalised against them too), and finds the rest; a run whose full
// basis converged nothing is repeated with twice the basis.
#include <Eigen/Core>
#include <functional>
#include <string>

#include "fem/assembly.hpp"

namespace fmbd::fem {

/// solve(p, y) sets y = (K - sigma M)^{-1} p.
using ShiftInvertSolve = std::function<void(const Eigen::Ref<const Eigen::VectorXd>&, Eigen::VectorXd&)>;

struct CutoffLanczosOptions {
  double theta_cut = 0;  ///< wanted: theta > theta_cut
  int count = 0;         ///< how many eigenvalues lie above theta_cut (the Sturm count)
  double tolerance = 1e-10;
  int max_runs = 20;  ///< the first run and the restarts with the found pairs locked
  /// Basis vectors per run (0: 3 x the pairs still wanted + 60), doubled after a run
  /// without progress; never more than 4 GiB for the basis and M times it.
  int max_basis = 0;
  std::function<void(const std::string&)> progress;
};

struct CutoffLanczosResult {
  Eigen::VectorXd theta;  ///< found eigenvalues of A above theta_cut, descending
  Eigen::MatrixXd X;      ///< their Ritz vectors (columns), M-orthonormal
  int runs = 0;           ///< Lanczos runs (1 unless restarts with locking were needed)
  int steps = 0;          ///< basis vectors built (each one solve)
  int largest_basis = 0;  ///< vectors in the largest run's basis
};

/// M is n x n, symmetric positive semi-definite. Returns what was found: fewer than opt.count
/// pairs when the runs ran out (the caller reports that against its Sturm
/// count), never a pair at or below theta_cut.
CutoffLanczosResult cutoff_lanczos(const ShiftInvertSolve& solve, const SparseMatrix& M,
                                   const CutoffLanczosOptions& opt);

}  // namespace fmbd::fem
