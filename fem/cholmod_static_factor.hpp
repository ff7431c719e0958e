#pragma once
// The serial StaticSolver (fem/static_solver.hpp): K_r + sigma M_r of a
// reduction (K_r = T^T K T, M_r = T^T M T, fem::congruence) factorised by
// CHOLMOD, for the geometric-stiffness load cases and the static shapes of
// Craig-Bampton and residual-flexibility sets.
#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/model.hpp"
#include "fem/static_solver.hpp"

namespace fmbd::fem {

/// `M` may be null when sigma = 0 (then M_times is not available). The factor
/// fails "at <DOF>" where CHOLMOD meets a non-positive pivot, or "(reciprocal
/// condition estimate r)" when r = CholmodFactor::rcond() is not above
/// `min_rcond` (0: no such check).
StaticFactor cholmod_static_factor(const Model& model, const SparseMatrix& K, const SparseMatrix* M,
                                   const Reduction& red, double sigma, double min_rcond = 0);

}  // namespace fmbd::fem
