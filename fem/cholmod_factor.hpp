#pragma once
// Supernodal Cholesky factor of a sparse symmetric positive definite matrix
// through Eigen's CHOLMOD wrapper, with the failing pivot exposed so that a
// singular or indefinite matrix can be reported by DOF.
#include <Eigen/CholmodSupport>

#include "fem/assembly.hpp"

namespace fmbd::fem {

class CholmodFactor : public Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> {
 public:
  // Failures are reported by the caller with the DOF; CHOLMOD stays silent.
  CholmodFactor() { this->cholmod().print = 0; }

  /// Factorises A (lower triangle used). Returns -1 on success, else the
  /// original (unpermuted) index of the column where the factorisation failed.
  int factor(const SparseMatrix& A) {
    if (!analysed_) {
      analyzePattern(A);
      analysed_ = true;
    }
    factorize(A);
    if (info() == Eigen::Success) return -1;
    if (!m_cholmodFactor) return 0;
    const int k = static_cast<int>(m_cholmodFactor->minor);
    const int* perm = static_cast<const int*>(m_cholmodFactor->Perm);
    return perm ? perm[k] : k;
  }
  /// CHOLMOD's cheap reciprocal condition estimate (min/max diagonal of L, squared).
  double rcond() { return m_cholmodFactor ? cholmod_rcond(m_cholmodFactor, &this->cholmod()) : 0.0; }
  /// Nonzeros of the factor L (for reports).
  long factor_nonzeros() {
    if (!m_cholmodFactor) return 0;
    if (m_cholmodFactor->is_super) return static_cast<long>(m_cholmodFactor->xsize);
    return static_cast<long>(m_cholmodFactor->nzmax);
  }

 private:
  bool analysed_ = false;
};

}  // namespace fmbd::fem
