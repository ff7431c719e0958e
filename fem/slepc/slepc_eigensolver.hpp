#pragma once
// The distributed eigen backend: the same request and the same answer as
// fem::solve_eigen (fem/eigensolver.hpp), with the pencil assembled across the
// ranks of MPI (fem/slepc/petsc_assembly.hpp) and solved by SLEPc's
// Krylov-Schur in shift-and-invert mode, K - sigma M factorised by MUMPS
// (LDL^T, sym = 2) across the ranks.
//
// - Shift: the CHOLMOD backend's policy (fem/eigen_pairs.hpp shift_policy):
//   sigma from the diagonal scale estimate, moved after a cheap probe of the
//   lowest rigid + 1 pairs when the set has rigid modes, or moved to
//   -0.01 lambda_1 when a rigid-free set's estimate lies far below.
// - Cutoff requests: the number of eigenvalues below lambda_cut is the number
//   of negative pivots of the MUMPS LDL^T factorisation of K - lambda_cut M
//   (Sylvester's law of inertia, MatGetInertia; ICNTL(13) = 1 so that the
//   root front is not factorised by ScaLAPACK, whose pivots MUMPS cannot count,
//   and ICNTL(24) = 1 so that null pivots are counted as zero eigenvalues).
//   Krylov-Schur then computes that many pairs and two more, and exactly that
//   many must lie below the cutoff: a missed or duplicated mode is an error.
// - The eigenvectors are mass-normalised and their residuals computed with
//   the distributed matrices (MatMult), then gathered on rank 0 (n_r x pairs
//   doubles there, as the CHOLMOD backend holds them), which classifies them
//   with the CHOLMOD backend's code (classify_normalised_eigenpairs: rigid
//   modes and mechanisms, cap and cutoff) and refines the rigid eigenvalues
//   from the strain energy. No rank holds the serial K or M.
#include <vector>

#include "fem/assembly.hpp"
#include "fem/eigensolver.hpp"

namespace fmbd::fem {

/// PETSc and SLEPc (and MPI, when mpirun has not started it) for the scope of
/// the object. PETSc options come from the PETSC_OPTIONS environment variable
/// (e.g. "-mat_mumps_icntl_14 60" for more MUMPS workspace).
class SlepcSession {
 public:
  SlepcSession();
  ~SlepcSession();
  SlepcSession(const SlepcSession&) = delete;
  SlepcSession& operator=(const SlepcSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Ends every rank at once with exit status 1 (MPI_Abort): for an error on
  /// one rank while the others wait in a collective call.
  [[noreturn]] static void abort_all();

 private:
  int rank_ = 0, size_ = 1;
};

/// Collective over PETSC_COMM_WORLD. Every rank passes the same model, mass
/// formulation, elimination map T (num_dofs x n_r; constraints.hpp), extra
/// masses (augmentation) and request fields. Rank 0 gets the solution, rigid
/// eigenvalues refined (fem::refine_rigid_eigenvalues); the others an empty
/// one. Errors as fem::solve_eigen, thrown on every rank when they follow
/// from the distributed results.
EigenSolution solve_eigen_slepc(const Model& model, MassFormulation form, const SparseMatrix& T,
                                const std::vector<PointMass>& extra_masses, const EigenRequest& req);

}  // namespace fmbd::fem
