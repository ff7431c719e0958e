#pragma once
// What the eigen backends share (fem/eigensolver.hpp with CHOLMOD,
// fem/slepc/slepc_eigensolver.hpp with PETSc/SLEPc): the shift policy and the
// classification of the computed pairs into rigid and elastic modes, so both
// give the same modes for the same request.
#include <Eigen/Core>
#include <cmath>

#include "fem/eigensolver.hpp"

namespace fmbd::fem {

/// Pairs beyond the request: to see the gap after the rigid modes and to find
/// mechanisms (more near-zero modes than the constraints imply).
constexpr int kExtraPairs = 2;

/// Eigenpairs as a solver returns them: ascending lambda, columns of X.
struct RawPairs {
  Eigen::VectorXd lambda;
  Eigen::MatrixXd X;
};

/// The shift: small against the lowest elastic eigenvalue (accuracy of the
/// rigid eigenvalues, convergence), yet far enough from zero that K - sigma M
/// is safely positive definite.
namespace shift_policy {
/// Before anything is known: a fraction of the spectrum's scale estimate
/// (max K_ii / M_ii over DOFs with mass).
inline double initial(double scale) { return -1e-9 * scale; }
/// With rigid modes, after a probe found the lowest elastic eigenvalue lam1.
inline double after_probe(double sigma, double lam1) { return lam1 > 1e3 * std::abs(sigma) ? -1e-3 * lam1 : sigma; }
/// Without rigid modes: moving the shift costs a factorisation, so only when it
/// lies more than 1e3 lambda_1 below zero (then -0.01 lambda_1); 0 keeps it.
inline double rigid_free_move(double sigma, double lam1) {
  return lam1 > 0 && std::abs(sigma) > 1e3 * lam1 ? -0.01 * lam1 : 0.0;
}
}  // namespace shift_policy

/// Mass-normalises the pairs, computes their residuals, classes the near-zero
/// ones as rigid (a mechanism when more than req.expected_rigid: NumericalError
/// naming the DOFs that move most), drops `guard` pairs found beyond the
/// request, applies the count cap and the cutoff, and fills sol (omega2, modes,
/// residual, rigid_*). K and M are the reduced matrices (n x n, both triangles).
void classify_eigenpairs(const SparseMatrix& K, const SparseMatrix& M, const EigenRequest& req, RawPairs raw,
                         int guard, bool tiny, EigenSolution& sol);

/// The same after the normalisation and residuals, for a backend that
/// computes them itself (the distributed one, from its own matrix products):
/// raw.X mass-normalised, residual_all per pair, `scale` max K_ii / M_ii (1 for
/// tiny problems), n the reduced size.
void classify_normalised_eigenpairs(int n, double scale, const EigenRequest& req, RawPairs raw,
                                    const Eigen::VectorXd& residual_all, int guard, EigenSolution& sol);

/// max K_ii / M_ii over DOFs with M_ii above 1e-12 max M_ii (1 when none).
double diagonal_ratio_max(const SparseMatrix& K, const SparseMatrix& M);

}  // namespace fmbd::fem
