#pragma once
// K - lambda M of a distributed pencil factorised by MUMPS LDL^T across the
// ranks (PCCHOLESKY, symmetric indefinite allowed), with its inertia: the
// Sturm count of the eigen backend's cutoff requests and the static solves of
// the geometric-stiffness load cases (fem/slepc/static_solve.hpp).
// ICNTL(13) = 1 keeps ScaLAPACK off the root front, so that the negative
// pivots (INFOG(12), MatGetInertia) are counted on every front; ICNTL(24) = 1
// detects and counts null pivots (the zero part of the inertia).
#include <petscksp.h>

#include "fem/slepc/petsc_assembly.hpp"
#include "fem/slepc/petsc_owned.hpp"

namespace fmbd::fem {

class ShiftedFactor {
 public:
  /// Collective: A = K - lambda M, factorised.
  ShiftedFactor(const DistributedPencil& p, double lambda);
  struct Inertia {
    PetscInt negative = 0, zero = 0;
  };
  Inertia inertia() const;
  KSP ksp() const { return ksp_.get(); }

 private:
  PetscMatrix A_;
  detail::OwnedKsp ksp_;
  Mat F_ = nullptr;
};

}  // namespace fmbd::fem
