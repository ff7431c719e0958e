#pragma once
// A factorised A = K_r + sigma M_r (the reduced stiffness, shifted by the
// reduced mass where rigid motions are free) and the products the static
// load cases need (modes/geometric_stiffness_cases.hpp): one interface for the
// serial CHOLMOD factor on the assembled matrices and the distributed MUMPS
// factor on the PETSc matrices (fem/slepc/static_solve.hpp). Reduced vectors
// are columns of n_r x c matrices held by the caller (rank 0).
#include <Eigen/Core>
#include <memory>
#include <string>

namespace fmbd::fem {

class StaticSolver {
 public:
  virtual ~StaticSolver() = default;
  virtual Eigen::MatrixXd solve(const Eigen::MatrixXd& B) = 0;       ///< A^-1 B
  virtual Eigen::MatrixXd K_times(const Eigen::MatrixXd& U) = 0;     ///< K_r U
  virtual Eigen::MatrixXd M_times(const Eigen::MatrixXd& X) = 0;     ///< M_r X
  virtual double K_norm1() = 0;                                      ///< ||K_r||_1
};

/// Products with the body's K and M over every DOF (no elimination), for
/// the Ritz bases of Craig-Bampton and residual-flexibility sets
/// (modes/basis_operators.hpp): the assembled matrices, or the PETSc ones
/// across the ranks (fem/slepc/static_solve.hpp). Full-DOF vectors are
/// columns of num_dofs x c matrices held by the caller (rank 0).
class MatrixProducts {
 public:
  virtual ~MatrixProducts() = default;
  virtual Eigen::MatrixXd K_times(const Eigen::MatrixXd& B) = 0;  ///< K B
  virtual Eigen::MatrixXd M_times(const Eigen::MatrixXd& B) = 0;  ///< M B (M with any extra masses)
};

/// A factorisation, or why there is none: `failure` says where it failed
/// (e.g. "at node 12 uz", "with 1 negative and 0 zero pivots"), empty when
/// `solver` is set.
struct StaticFactor {
  std::unique_ptr<StaticSolver> solver;
  std::string failure;
};

}  // namespace fmbd::fem
