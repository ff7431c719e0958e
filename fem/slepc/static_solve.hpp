#pragma once
// The static solves of the geometric-stiffness load cases and of the static
// shapes of Craig-Bampton and residual-flexibility sets on the distributed
// backend (modes/geometric_stiffness_cases.hpp, LoadCaseOperators::factor):
// the reduced K_r and M_r assembled across the ranks (fem/slepc/petsc_assembly.hpp,
// no extra masses: the body alone), A = K_r + sigma M_r factorised by MUMPS
// LDL^T (fem/slepc/shifted_factor.hpp), and A^-1 B, K_r U, M_r X for
// right-hand sides held on rank 0 (scattered to the ranks column by column,
// the results gathered back). The factorisation is accepted when its inertia
// has no negative and no zero pivot (A positive definite, as CHOLMOD's
// Cholesky factor of the serial path requires).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/static_solver.hpp"

namespace fmbd::fem {

/// Collective. Rank 0 gets the solver (or the failure); its calls are
/// collective too: every other rank must be in serve_static_solve with the
/// same arguments, until rank 0 destroys the solver.
StaticFactor factor_static_distributed(const Model& model, MassFormulation form, const SparseMatrix& T, double sigma);

/// Ranks > 0: the other side of factor_static_distributed and the calls of
/// its solver; returns when rank 0 destroys it (or the factorisation failed).
void serve_static_solve(const Model& model, MassFormulation form, const SparseMatrix& T, double sigma);

/// The Ritz bases of Craig-Bampton and residual-flexibility sets
/// (modes/basis_operators.hpp): K and M + `extra_masses` over every DOF (the
/// elimination map T = I) assembled across the ranks, and K B, M B for
/// full-DOF columns held on rank 0, scattered and gathered as above.
/// Collective; rank 0 gets the products, the other ranks must be in
/// serve_full_products with the same arguments until rank 0 destroys them.
std::unique_ptr<MatrixProducts> full_products_distributed(const Model& model, MassFormulation form,
                                                          const std::vector<PointMass>& extra_masses);
/// Ranks > 0: the other side of full_products_distributed.
void serve_full_products(const Model& model, MassFormulation form, const std::vector<PointMass>& extra_masses);

/// The identity num_dofs x num_dofs: the elimination map of full-DOF vectors.
SparseMatrix identity_map(const Model& model);

}  // namespace fmbd::fem
