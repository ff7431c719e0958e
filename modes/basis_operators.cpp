// The serial basis operators; the contract is in modes/basis_operators.hpp.
#include "modes/basis_operators.hpp"

#include "fem/cholmod_static_factor.hpp"

namespace fmbd::modes {

BasisOperators serial_basis_operators(const fem::Model& model, const fem::SparseMatrix& K,
                                      const fem::SparseMatrix& M_aug) {
  struct Assembled : fem::MatrixProducts {
    const fem::SparseMatrix &K, &M;
    Assembled(const fem::SparseMatrix& k, const fem::SparseMatrix& m) : K(k), M(m) {}
    Eigen::MatrixXd K_times(const Eigen::MatrixXd& B) override { return K * B; }
    Eigen::MatrixXd M_times(const Eigen::MatrixXd& B) override { return M * B; }
  };
  BasisOperators ops;
  ops.products = [&K, &M_aug]() -> std::unique_ptr<fem::MatrixProducts> {
    return std::make_unique<Assembled>(K, M_aug);
  };
  ops.stiffness_factor = [&model, &K](const fem::Reduction& red) {
    return fem::cholmod_static_factor(model, K, nullptr, red, 0.0, kStaticShapeRcond);
  };
  return ops;
}

}  // namespace fmbd::modes
