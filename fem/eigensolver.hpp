#pragma once
// Lowest modes of K x = w^2 M x by shift-invert Lanczos over a CHOLMOD
// factorisation of K - sigma M with sigma < 0, so the factor is positive
// definite for free-free and pinned sets as well. Modes are mass-normalised
// (x^T M x = 1).
//
// A number of modes: block Lanczos (fem/block_lanczos.hpp, blocks of right-hand
// sides per solve, so the factor is read once per block); Spectra's
// SymGEigsShiftSolver (ShiftInvert mode) for small models, for the probe that
// places the shift, and as the fallback when the block basis fills unconverged.
// The block pairs' residuals are checked; where a heavy mass left them short of
// convergence they are refined by Rayleigh-Ritz steps (or handed to Spectra).
// All modes below a cutoff: first the Sturm count of K - lambda_cut M (the
// number of eigenvalues below the cutoff, fem/sturm_count.hpp), then one
// Lanczos run that stops when exactly that many pairs have converged
// (fem/cutoff_lanczos.hpp); finding a different number is an error, so no
// mode below the cutoff is missed or duplicated.
//
// The distributed backend (PETSc/SLEPc over MPI, fem/slepc/slepc_eigensolver.hpp)
// takes the same request and gives the same answer; the shift policy and the
// classification of the pairs are shared (fem/eigen_pairs.hpp).
#include <functional>
#include <string>
#include <vector>

#include "fem/assembly.hpp"

namespace fmbd::fem {

struct EigenRequest {
  int num_modes = 0;         ///< elastic modes wanted (0: use cutoff only)
  double cutoff_hz = 0;      ///< all elastic modes below this (0: use num_modes only)
  int expected_rigid = 0;    ///< rigid-body modes the constraints imply
  double shift = 0;          ///< sigma (< 0); 0 selects it automatically
  double tolerance = 1e-10;  ///< Lanczos relative tolerance
  int max_iterations = 2000; ///< Lanczos restarts (cutoff path: runs with the found pairs locked, at most 20)
  /// |f| below this times the first elastic f counts as rigid, or below the
  /// roundoff floor sqrt(100 eps max K_ii/M_ii) when that is larger (it is for
  /// most refined meshes: rigid eigenvalues are computed to about eps lambda_max).
  double rigid_tolerance = 1e-6;
  std::function<void(const std::string&)> progress;  ///< optional progress lines
  std::function<std::string(int)> dof_label;         ///< optional labels for diagnostics
};

struct EigenSolution {
  Eigen::VectorXd omega2;          ///< elastic eigenvalues w^2, ascending
  Eigen::MatrixXd modes;           ///< elastic modes (columns), mass-normalised
  Eigen::VectorXd residual;        ///< ||K x - w^2 M x|| / ||K x|| per elastic mode
  Eigen::VectorXd rigid_omega2;    ///< eigenvalues classed as rigid (see refine_rigid_eigenvalues)
  Eigen::VectorXd rigid_omega2_lanczos;  ///< the Lanczos values, when refined
  Eigen::MatrixXd rigid_modes;     ///< rigid modes (mass-normalised)
  double shift = 0;                ///< sigma used
  double rigid_limit_omega2 = 0;   ///< |w^2| below this counted as rigid (tolerance or roundoff floor)
  int lanczos_iterations = 0;      ///< Spectra restarts (a block run counts 1); on the cutoff path, Lanczos runs
  int operator_applications = 0;   ///< right-hand sides solved (= Lanczos basis vectors built)
  int sturm_count = -1;            ///< eigenvalues below the cutoff by inertia, rigid included (-1: not computed)
  int factorizations = 0;
  long factor_nonzeros = 0;        ///< nonzeros of the (last) Cholesky factor L
  // Wall and CPU (process) time of the stage's parts (for benchmarks and progress reports).
  double seconds_factorization = 0;  ///< CHOLMOD analysis and factorisation(s)
  double seconds_lanczos = 0;        ///< Lanczos iterations, forward-backward solves included
  double seconds_solves = 0;         ///< the part of seconds_lanczos spent in forward-backward solves
  double seconds_sturm = 0;          ///< the Sturm count's LDL^T analysis and factorisation
  double cpu_seconds_factorization = 0;
  double cpu_seconds_lanczos = 0;
  double cpu_seconds_sturm = 0;
  std::vector<std::string> warnings;
  Eigen::VectorXd frequency_hz() const;
};

/// Throws NumericalError when the factorisation fails (naming the DOF where the
/// pivot failed), Lanczos does not converge, a cutoff request finds another
/// number of modes than the Sturm count, or when more near-zero modes are
/// found than `expected_rigid` (a mechanism; the DOFs that move most are named).
/// Fewer near-zero modes than expected is a loud warning in `warnings`.
EigenSolution solve_eigen(const SparseMatrix& K, const SparseMatrix& M, const EigenRequest& request);

}  // namespace fmbd::fem
