#include "fem/slepc/shifted_factor.hpp"

#include "fem/slepc/petsc_check.hpp"

namespace fmbd::fem {
namespace {
constexpr int kMumpsNoScalapackRoot = 13;
constexpr int kMumpsNullPivots = 24;
}  // namespace

ShiftedFactor::ShiftedFactor(const DistributedPencil& p, double lambda) {
  Mat a;
  FMBD_PETSC(MatDuplicate(p.K.get(), MAT_COPY_VALUES, &a));
  A_ = PetscMatrix(a);
  if (lambda != 0) FMBD_PETSC(MatAXPY(A_.get(), -lambda, p.M.get(), DIFFERENT_NONZERO_PATTERN));
  FMBD_PETSC(MatSetOption(A_.get(), MAT_SYMMETRIC, PETSC_TRUE));
  FMBD_PETSC(KSPCreate(PETSC_COMM_WORLD, ksp_.out()));
  FMBD_PETSC(KSPSetOperators(ksp_.get(), A_.get(), A_.get()));
  PC pc;
  FMBD_PETSC(KSPSetType(ksp_.get(), KSPPREONLY));
  FMBD_PETSC(KSPGetPC(ksp_.get(), &pc));
  FMBD_PETSC(PCSetType(pc, PCCHOLESKY));
  FMBD_PETSC(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS));
  FMBD_PETSC(PCFactorSetUpMatSolverType(pc));
  FMBD_PETSC(PCFactorGetMatrix(pc, &F_));
  FMBD_PETSC(MatMumpsSetIcntl(F_, kMumpsNoScalapackRoot, 1));
  FMBD_PETSC(MatMumpsSetIcntl(F_, kMumpsNullPivots, 1));
  FMBD_PETSC(KSPSetUp(ksp_.get()));
}

ShiftedFactor::Inertia ShiftedFactor::inertia() const {
  Inertia in;
  PetscInt positive = 0;
  FMBD_PETSC(MatGetInertia(F_, &in.negative, &in.zero, &positive));
  return in;
}

}  // namespace fmbd::fem
