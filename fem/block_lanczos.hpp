#pragma once
// The lowest eigenpairs of a shift-invert operator by block Lanczos: the
// count path of fem::solve_eigen (a number of modes, no cutoff).
//
// The operator is A = (K - sigma M)^{-1} M, self-adjoint in the M inner
// product, with eigenvalues theta = 1 / (lambda - sigma); the wanted pairs are
// the nev largest theta (the lowest lambda above sigma).
//
// Why blocks: a forward-backward solve through a supernodal Cholesky factor
// reads the whole factor for one right-hand side (memory-bound triangular
// solves); with b right-hand sides CHOLMOD reads it once for all b (BLAS-3).
// Issue-13 tube, 24 elements around (85.5k DOFs, 21M factor entries): 24 ms
// CPU for one vector, 6.5 ms per vector in a block of 8 (tools/bench/README.md).
// A block Krylov space also holds every vector of an eigenspace of
// multiplicity up to b (the paired modes of a symmetric structure).
//
// Not restarted: the basis V grows by b vectors per step until the nev
// wanted Ritz pairs have converged; every new block is reorthogonalised
// against the whole basis (block classical Gram-Schmidt, two passes, as
// fem/cutoff_lanczos does with single vectors, and for the same reason:
// shift-invert loses orthogonality to the converged modes at every step).
// M V is kept (P), so the coefficients V^T M W are P^T W, one product with M
// per block. Convergence: the Ritz estimate ||B_j s_i|| (B_j the block that
// couples the next block, s_i the last b rows of the Ritz vector in the basis)
// at most tolerance * max(eps^(2/3), |theta_i|), Spectra's test. When the basis
// reaches its limit first, `converged` is false and the caller uses the
// restarted single-vector solver instead.
#include <Eigen/Core>
#include <functional>
#include <string>

#include "fem/assembly.hpp"

namespace fmbd::fem {

/// solve(P, Y) sets Y = (K - sigma M)^{-1} P for a block of columns.
using ShiftInvertBlockSolve = std::function<void(const Eigen::MatrixXd&, Eigen::MatrixXd&)>;

struct BlockLanczosOptions {
  int nev = 0;    ///< pairs wanted (largest theta)
  int block = 8;  ///< right-hand sides per solve
  double tolerance = 1e-10;
  /// Basis vectors at most (0: 3 nev + 60 + 6 blocks, in whole blocks); never
  /// more than 4 GiB for V and M V together, nor more than the DOFs.
  int max_basis = 0;
  unsigned seed = 1;
  std::function<void(const std::string&)> progress;
};

struct BlockLanczosResult {
  Eigen::VectorXd theta;  ///< the nev largest eigenvalues of A, descending (empty unless converged)
  Eigen::MatrixXd X;      ///< their Ritz vectors (columns), M-orthonormal
  bool converged = false;
  int solves = 0;  ///< right-hand sides solved (block columns and new random directions)
  int basis = 0;   ///< basis vectors at the end
};

/// M is n x n, symmetric positive semi-definite.
BlockLanczosResult block_lanczos(const ShiftInvertBlockSolve& solve, const SparseMatrix& M,
                                 const BlockLanczosOptions& opt);

/// The basis limit block_lanczos uses for n DOFs (0 when it cannot hold nev
/// pairs and a further block): for the caller's choice of solver.
int block_lanczos_basis_limit(Eigen::Index n, const BlockLanczosOptions& opt);

}  // namespace fmbd::fem
