#pragma once
// Sturm count of the pencil (K, M): the number of eigenvalues of K x = lambda M x
// below a given lambda, for K symmetric and M symmetric positive semi-definite.
//
// By Sylvester's law of inertia K - lambda M = P^T L D L^T P has as many
// negative eigenvalues as D has negative entries, and (M positive
// semi-definite) those are exactly the eigenvalues of the pencil below lambda,
// each counted with its multiplicity; massless DOFs add none.
//
// The factorisation is multifrontal over CHOLMOD's supernodal analysis (its
// fill-reducing ordering and supernodes; CHOLMOD's own supernodal factor is
// LL^T only and its simplicial LDL^T is 4-7 times slower): each supernode's
// dense front is factorised by LDL^T with symmetric pivoting inside the
// supernode (Eigen::LDLT, which leaves the sparsity pattern alone), its signs
// counted, and the Schur complement passed to the parent. L itself is not
// kept, so the memory is the largest front plus a stack of update matrices.
// The count is exact unless lambda lies within rounding of an eigenvalue,
// which shows as a pivot tiny against its diagonal entry.
#include <Eigen/Core>

#include "fem/assembly.hpp"

namespace fmbd::fem {

struct SturmCount {
  int below = 0;  ///< eigenvalues below lambda (negative pivots of D)
  /// min over j of |D_jj| / |A_jj| (A = K - lambda M): about eps or below when
  /// lambda is within rounding of an eigenvalue (the count is then uncertain by
  /// the multiplicity of that eigenvalue).
  double min_relative_pivot = 0;
  double seconds = 0;  ///< wall time of analysis and factorisation
};

/// Sturm count below `lambda` (in the units of K / M, rad^2/s^2 for
/// stiffness and mass). K and M are n x n, symmetric, with both triangles
/// stored. Throws NumericalError when the factorisation breaks down on an
/// exactly zero pivot (lambda is an eigenvalue to working precision), naming
/// the DOF of the pivot.
SturmCount sturm_count(const SparseMatrix& K, const SparseMatrix& M, double lambda);

}  // namespace fmbd::fem
