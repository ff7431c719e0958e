#pragma once
// PETSc error codes as exceptions: FMBD_PETSC(call) throws NumericalError
// naming the call and PETSc's text (PETSc itself prints its traceback on the
// failing rank first). Also the rank queries every part of the backend uses.
#include <petscsys.h>

#include "core/errors.hpp"

namespace fmbd::fem::detail {

inline void petsc_check(PetscErrorCode ierr, const char* call) {
  if (ierr == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(ierr, &text, nullptr);
  throw NumericalError(msg("PETSc: ", call, " failed (error ", static_cast<int>(ierr), ": ", text ? text : "?", ")"));
}

/// This process's rank and the number of ranks in PETSC_COMM_WORLD.
inline int world_rank() {
  PetscMPIInt r = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &r);
  return r;
}
inline int world_size() {
  PetscMPIInt s = 1;
  MPI_Comm_size(PETSC_COMM_WORLD, &s);
  return s;
}

}  // namespace fmbd::fem::detail

#define FMBD_PETSC(call) ::fmbd::fem::detail::petsc_check((call), #call)
