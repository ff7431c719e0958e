#pragma once
// What the static shapes and the Ritz reduction of Craig-Bampton and
// residual-flexibility sets (modes/craig_bampton.hpp,
// modes/residual_flexibility.hpp, modes/ritz_basis.hpp) need of the body's
// matrices, so that the same steps run on the assembled K and M (CHOLMOD) or
// across the ranks of the distributed backend (genmodes --backend slepc: the
// PETSc K and M_aug over every DOF, MUMPS factors of T^T K T; fem/slepc).
// Shapes are full-DOF columns (num_dofs x c) held by the caller (rank 0).
#include <functional>
#include <memory>

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/model.hpp"
#include "fem/static_solver.hpp"

namespace fmbd::modes {

/// Reciprocal condition estimate (CHOLMOD) below which the serial factor of
/// a static shape's stiffness counts as singular. The distributed factor
/// relies on MUMPS' inertia instead: no negative and no null pivot
/// (fem/slepc/shifted_factor.hpp).
inline constexpr double kStaticShapeRcond = 1e3 * 2.220446049250313e-16;

struct BasisOperators {
  /// K B and M_aug B (the set's augmentation included). While the object
  /// lives no other operator may be called: the other ranks serve it.
  std::function<std::unique_ptr<fem::MatrixProducts>()> products;
  /// T^T K T of a reduction factorised (no shift); `failure` set when it is
  /// singular or indefinite.
  std::function<fem::StaticFactor(const fem::Reduction& red)> stiffness_factor;
};

/// The operators on the assembled matrices; they refer to their arguments,
/// which must outlive them.
BasisOperators serial_basis_operators(const fem::Model& model, const fem::SparseMatrix& K,
                                      const fem::SparseMatrix& M_aug);

}  // namespace fmbd::modes
