#pragma once
// Linear static solve K u = f over the reduced DOFs (CHOLMOD), loads given on
// full DOFs; returns the full displacement vector.
#include <Eigen/Core>

#include "fem/constraints.hpp"

namespace fmbd::fem {

struct StaticSolution {
  Eigen::VectorXd u;         ///< full DOFs (6 per node)
  double residual = 0;       ///< ||K_r u_r - f_r|| / ||f_r||
};

/// Throws NumericalError naming the DOF when K_r is singular (a mechanism).
StaticSolution solve_static(const Model& model, const SparseMatrix& K, const Reduction& red,
                            const Eigen::VectorXd& f_full);

}  // namespace fmbd::fem
