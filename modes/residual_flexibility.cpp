// Residual-flexibility shapes; the math is in modes/residual_flexibility.hpp.
#include "modes/residual_flexibility.hpp"

#include <Eigen/Dense>

#include "core/errors.hpp"
#include "modes/geometric_stiffness_cases.hpp"

namespace fmbd::modes {

Eigen::MatrixXd interface_unit_loads(const fem::Model& model, const std::vector<int>& nodes) {
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(model.num_dofs(), 6 * static_cast<int>(nodes.size()));
  for (size_t n = 0; n < nodes.size(); ++n)
    for (int a = 0; a < 6; ++a) F(fem::kDofsPerNode * nodes[n] + a, 6 * n + a) = 1.0;
  return F;
}

Eigen::MatrixXd residual_flexibility_shapes(const fem::Model& model, const BasisOperators& ops,
                                            const std::vector<fem::NodeCondition>& conditions,
                                            const fem::Reduction& red, int q_node, const Eigen::MatrixXd& F,
                                            const Eigen::MatrixXd& Phi, const Eigen::VectorXd& omega2,
                                            const std::string& where) {
  const int k = red.expected_rigid_modes;
  Eigen::MatrixXd R, MR, RtMR;
  fem::Reduction support = red;
  Eigen::MatrixXd load = F;
  if (k > 0) {
    R = admitted_rigid_modes(model, red, q_node, where).full;
    MR = ops.products()->M_times(R);
    RtMR = R.transpose() * MR;
    load -= MR * RtMR.ldlt().solve(R.transpose() * F);  // P F: inertia relief
    std::vector<fem::NodeCondition> c;
    for (const auto& x : conditions)
      if (x.node != q_node) c.push_back(x);
    c.push_back(fem::NodeCondition::fixed(q_node, "q (support for the inertia-relief flexibility)"));
    support = fem::build_reduction(model, c);
    FMBD_CHECK(support.expected_rigid_modes == 0, "q fixed leaves ", support.expected_rigid_modes, " rigid motions");
  }
  fem::StaticFactor Ks = ops.stiffness_factor(support);
  if (!Ks.solver)
    throw NumericalError(msg(where, ": residual_flexibility: the ", k > 0 ? "supported " : "", "stiffness is singular ",
                             Ks.failure, ". Likely cause: a mechanism (a DOF no element resists)"));
  Eigen::MatrixXd U = support.T * Ks.solver->solve(Eigen::MatrixXd(support.T.transpose() * load));
  Ks.solver.reset();
  if (k > 0) U -= R * RtMR.ldlt().solve(MR.transpose() * U);  // P^T G_c P F
  // The kept modes' part of the flexibility, Phi Lambda^{-1} Phi^T F.
  const Eigen::MatrixXd PhiF = Phi.transpose() * F;
  return U - Phi * (omega2.cwiseInverse().asDiagonal() * PhiF);
}

}  // namespace fmbd::modes
