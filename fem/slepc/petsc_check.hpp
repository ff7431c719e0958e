#pragma once
// PETSc error codes as exceptions: FMBD_PETSC(call) throws NumericalError
// naming the call and PETSc's text (PETSc itself prints its traceback on the
// failing rank first).
#include <petscsys.h>

#include "core/errors.hpp"

namespace fmbd::fem::detail {

inline void petsc_check(PetscErrorCode ierr, const char* call) {
  if (ierr == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(ierr, &text, nullptr);
  throw NumericalError(msg("PETSc: ", call, " failed (error ", static_cast<int>(ierr), ": ", text ? text : "?", ")"));
}

}  // namespace fmbd::fem::detail

#define FMBD_PETSC(call) ::fmbd::fem::detail::petsc_check((call), #call)
