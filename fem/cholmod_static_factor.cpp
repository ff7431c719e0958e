// The serial static factor; the contract is in fem/cholmod_static_factor.hpp.
#include "fem/cholmod_static_factor.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "fem/cholmod_factor.hpp"

namespace fmbd::fem {
namespace {

struct CholmodStatic : StaticSolver {
  SparseMatrix Kr, Mr;
  CholmodFactor factor;
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) override { return factor.solve(B); }
  Eigen::MatrixXd K_times(const Eigen::MatrixXd& U) override { return Kr * U; }
  Eigen::MatrixXd M_times(const Eigen::MatrixXd& X) override {
    FMBD_CHECK(Mr.rows() == X.rows(), "static factor formed without M");
    return Mr * X;
  }
  double K_norm1() override {
    double norm = 0;
    for (int j = 0; j < Kr.outerSize(); ++j) {
      double col = 0;
      for (SparseMatrix::InnerIterator it(Kr, j); it; ++it) col += std::abs(it.value());
      norm = std::max(norm, col);
    }
    return norm;
  }
};

}  // namespace

StaticFactor cholmod_static_factor(const Model& model, const SparseMatrix& K, const SparseMatrix* M,
                                   const Reduction& red, double sigma, double min_rcond) {
  FMBD_CHECK(M || sigma == 0, "a shifted static factor needs M");
  auto s = std::make_unique<CholmodStatic>();
  s->Kr = congruence(red.T, K);
  if (M) s->Mr = congruence(red.T, *M);
  const int bad = s->factor.factor(sigma > 0 ? SparseMatrix(s->Kr + sigma * s->Mr) : s->Kr);
  StaticFactor out;
  if (bad >= 0) {
    out.failure = "at " + dof_label(model, red.reduced_to_full[bad]);
  } else if (min_rcond > 0) {
    const double rc = s->factor.rcond();
    if (!(rc > min_rcond)) out.failure = msg("(reciprocal condition estimate ", rc, ")");
  }
  if (out.failure.empty()) out.solver = std::move(s);
  return out;
}

}  // namespace fmbd::fem
