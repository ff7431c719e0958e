#include "fem/static_solve.hpp"

#include <limits>

#include "core/errors.hpp"
#include "fem/cholmod_factor.hpp"

namespace fmbd::fem {

StaticSolution solve_static(const Model& model, const SparseMatrix& K, const Reduction& red,
                            const Eigen::VectorXd& f_full) {
  if (f_full.size() != model.num_dofs())
    throw InputError(msg("static solve: load vector has ", f_full.size(), " entries, the model has ",
                         model.num_dofs(), " DOFs"));
  const SparseMatrix Kr = red.T.transpose() * K * red.T;
  const Eigen::VectorXd fr = red.T.transpose() * f_full;
  CholmodFactor factor;
  const int bad = factor.factor(Kr);
  if (bad >= 0)
    throw NumericalError(msg("static solve: the constrained stiffness is singular or indefinite; the factorisation "
                             "failed at ", dof_label(model, red.reduced_to_full[bad]),
                             ". Likely cause: a mechanism (missing boundary condition, or a DOF no element "
                             "resists)"));
  // A mechanism can survive the factorisation with a roundoff-sized pivot.
  const double rc = factor.rcond();
  if (!(rc > 1e3 * std::numeric_limits<double>::epsilon()))
    throw NumericalError(msg("static solve: the constrained stiffness is numerically singular (reciprocal "
                             "condition estimate ", rc, "). Likely cause: a mechanism (missing boundary "
                             "condition, or a DOF no element resists)"));
  const Eigen::VectorXd ur = factor.solve(fr);
  StaticSolution out;
  out.u = red.T * ur;
  out.residual = (Kr * ur - fr).norm() / std::max(fr.norm(), 1e-300);
  return out;
}

}  // namespace fmbd::fem
