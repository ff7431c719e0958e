#include "fem/sturm_count.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "core/errors.hpp"
#include "fem/huge_pages.hpp"

namespace fmbd::fem {
namespace {

// The supernodal structure of L from CHOLMOD's symbolic analysis of A
// (fill-reducing permutation, supernodes in postorder, each with its sorted
// row pattern whose first entries are the supernode's own columns).
struct Symbolic {
  int n = 0, nsuper = 0;
  std::vector<int> perm, iperm;  // permuted index j is original perm[j]
  std::vector<int> super;        // supernode s has columns super[s] .. super[s+1]-1
  std::vector<int> pi;           // and rows rows[pi[s]] .. rows[pi[s+1]-1]
  std::vector<int> rows;
};

// True if every column of M has its row indices among K's (both sorted).
bool pattern_within(const SparseMatrix& M, const SparseMatrix& K) {
  for (int c = 0; c < M.outerSize(); ++c) {
    SparseMatrix::InnerIterator k(K, c);
    for (SparseMatrix::InnerIterator m(M, c); m; ++m) {
      while (k && k.row() < m.row()) ++k;
      if (!k || k.row() != m.row()) return false;
    }
  }
  return true;
}

Symbolic analyse(const SparseMatrix& K, const SparseMatrix& M) {
  cholmod_common cc;
  cholmod_start(&cc);
  cc.print = 0;
  cc.supernodal = CHOLMOD_SUPERNODAL;
  // Only the pattern is analysed: K's when it holds M's (the usual case),
  // else that of K + M.
  SparseMatrix KM;
  const SparseMatrix* pattern = &K;
  if (!pattern_within(M, K) || !K.isCompressed()) {
    KM = K + M;
    KM.makeCompressed();
    pattern = &KM;
  }
  cholmod_sparse As = Eigen::viewAsCholmod(const_cast<SparseMatrix&>(*pattern));
  As.stype = -1;
  As.xtype = CHOLMOD_PATTERN;
  cholmod_factor* L = cholmod_analyze(&As, &cc);
  if (!L || cc.status < CHOLMOD_OK || !L->is_super) {
    cholmod_free_factor(&L, &cc);
    cholmod_finish(&cc);
    throw NumericalError(msg("sturm_count: CHOLMOD supernodal analysis failed (status ", cc.status, ")"));
  }
  Symbolic sym;
  sym.n = static_cast<int>(L->n);
  sym.nsuper = static_cast<int>(L->nsuper);
  const int* perm = static_cast<const int*>(L->Perm);
  const int* super = static_cast<const int*>(L->super);
  const int* pi = static_cast<const int*>(L->pi);
  const int* s = static_cast<const int*>(L->s);
  sym.perm.assign(perm, perm + sym.n);
  sym.super.assign(super, super + sym.nsuper + 1);
  sym.pi.assign(pi, pi + sym.nsuper + 1);
  sym.rows.assign(s, s + pi[sym.nsuper]);
  cholmod_free_factor(&L, &cc);
  cholmod_finish(&cc);
  sym.iperm.resize(sym.n);
  for (int j = 0; j < sym.n; ++j) sym.iperm[sym.perm[j]] = j;
  return sym;
}

}  // namespace

// The multifrontal LDL^T of the header: each front F (its rows x its rows)
// passes F22 - F21 F11^{-1} F21^T to its parent; with the supernodes in
// postorder the pending update matrices form a stack.
SturmCount sturm_count(const SparseMatrix& K, const SparseMatrix& M, double lambda) {
  const auto t0 = std::chrono::steady_clock::now();
  if (K.rows() != K.cols() || M.rows() != K.rows() || M.cols() != K.cols())
    throw InputError(msg("sturm_count: K is ", K.rows(), "x", K.cols(), " and M is ", M.rows(), "x", M.cols()));
  SturmCount out;
  if (K.rows() == 0) return out;
  const Symbolic sym = analyse(K, M);
  const int ns = sym.nsuper;
  auto ncols = [&](int s) { return sym.super[s + 1] - sym.super[s]; };
  auto nrows = [&](int s) { return sym.pi[s + 1] - sym.pi[s]; };

  // Tree and memory plan.
  std::vector<int> col_super(sym.n), nchild(ns, 0);
  for (int s = 0; s < ns; ++s)
    for (int j = sym.super[s]; j < sym.super[s + 1]; ++j) col_super[j] = s;
  size_t max_front = 0, stack_size = 0, stack_peak = 0;
  {
    std::vector<size_t> pending;
    for (int s = 0; s < ns; ++s) {
      const int m = nrows(s) - ncols(s);
      if (m > 0) {
        const int parent = col_super[sym.rows[sym.pi[s] + ncols(s)]];
        FMBD_CHECK(parent > s, "supernodes not in postorder: ", s, " has parent ", parent);
        ++nchild[parent];
      }
      max_front = std::max(max_front, static_cast<size_t>(nrows(s)) * nrows(s));
    }
    for (int s = 0; s < ns; ++s) {
      for (int c = 0; c < nchild[s]; ++c) {
        stack_size -= pending.back();
        pending.pop_back();
      }
      const size_t m = nrows(s) - ncols(s);
      if (m > 0) {
        pending.push_back(m * m);
        stack_size += m * m;
        stack_peak = std::max(stack_peak, stack_size);
      }
    }
  }
  Eigen::VectorXd front_buf(static_cast<Eigen::Index>(max_front));
  Eigen::VectorXd stack(static_cast<Eigen::Index>(std::max<size_t>(stack_peak, 1)));
  advise_huge_pages(front_buf.data(), sizeof(double) * max_front);
  advise_huge_pages(stack.data(), sizeof(double) * stack_peak);
  struct Pending {
    size_t offset;
    int s;
  };
  std::vector<Pending> pending;
  size_t top = 0;
  std::vector<int> relpos(sym.n, -1);

  int below = 0;
  double min_rel = std::numeric_limits<double>::infinity();
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
  Eigen::MatrixXd W;
  std::vector<double> adiag;
  for (int s = 0; s < ns; ++s) {
    const int nc = ncols(s), nr = nrows(s), m = nr - nc, k1 = sym.super[s];
    const int* rows = &sym.rows[sym.pi[s]];
    for (int q = 0; q < nr; ++q) relpos[rows[q]] = q;
    Eigen::Map<Eigen::MatrixXd> F(front_buf.data(), nr, nr);
    for (int c = 0; c < nr; ++c) F.col(c).tail(nr - c).setZero();  // lower triangle

    // A = K - lambda M in the supernode's columns, rows at or below the diagonal.
    adiag.assign(nc, 0.0);
    auto add_column = [&](const SparseMatrix& X, double scale, int j) {
      for (SparseMatrix::InnerIterator it(X, sym.perm[j]); it; ++it) {
        const int i = sym.iperm[it.row()];
        if (i < j) continue;
        const int r = relpos[i];
        FMBD_CHECK(r >= 0 && rows[r] == i, "entry outside the symbolic pattern");
        F(r, j - k1) += scale * it.value();
      }
    };
    for (int j = k1; j < k1 + nc; ++j) {
      add_column(K, 1.0, j);
      add_column(M, -lambda, j);
      adiag[j - k1] = F(j - k1, j - k1);
    }
    // The children's update matrices (the top of the stack), extend-added.
    for (int c = 0; c < nchild[s]; ++c) {
      const Pending p = pending.back();
      pending.pop_back();
      const int mc = nrows(p.s) - ncols(p.s);
      const int* crow = &sym.rows[sym.pi[p.s] + ncols(p.s)];
      const Eigen::Map<const Eigen::MatrixXd> C(stack.data() + p.offset, mc, mc);
      for (int jj = 0; jj < mc; ++jj) {
        const int pj = relpos[crow[jj]];
        for (int ii = jj; ii < mc; ++ii) F(relpos[crow[ii]], pj) += C(ii, jj);
      }
      top = p.offset;
    }

    // Factorise the supernode's columns.
    ldlt.compute(F.topLeftCorner(nc, nc));
    const auto D = ldlt.vectorD();
    std::vector<int> order(nc);
    for (int q = 0; q < nc; ++q) order[q] = q;
    for (int q = 0; q < nc; ++q) std::swap(order[q], order[ldlt.transpositionsP().coeff(q)]);
    for (int q = 0; q < nc; ++q) {
      if (D(q) < 0) ++below;
      const double scale = std::abs(adiag[order[q]]);
      min_rel = std::min(min_rel, std::abs(D(q)) / std::max(scale, std::numeric_limits<double>::min()));
      if (D(q) == 0 || !std::isfinite(D(q))) {
        throw NumericalError(msg("sturm_count: K - lambda M (lambda = ", lambda, ") has a zero pivot at reduced DOF ",
                                 sym.perm[k1 + order[q]],
                                 ": lambda is an eigenvalue to working precision; move it slightly"));
      }
    }
    if (m > 0) {
      // W = L11^{-1} P F21^T, update = F22 - W^T D^{-1} W, pushed for the parent.
      W = ldlt.transpositionsP() * F.block(nc, 0, m, nc).transpose();
      ldlt.matrixL().solveInPlace(W);
      const Eigen::MatrixXd Y = D.cwiseInverse().asDiagonal() * W;
      auto F22 = F.bottomRightCorner(m, m);
      F22.triangularView<Eigen::Lower>() -= W.transpose() * Y;
      Eigen::Map<Eigen::MatrixXd> C(stack.data() + top, m, m);
      for (int c = 0; c < m; ++c) C.col(c).tail(m - c) = F22.col(c).tail(m - c);
      pending.push_back({top, s});
      top += static_cast<size_t>(m) * m;
    }
    for (int q = 0; q < nr; ++q) relpos[rows[q]] = -1;
  }
  out.below = below;
  out.min_relative_pivot = min_rel;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace fmbd::fem
