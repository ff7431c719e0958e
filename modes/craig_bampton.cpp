// Static constraint modes of Craig-Bampton sets; the math is in modes/craig_bampton.hpp.
#include "modes/craig_bampton.hpp"

#include <algorithm>

#include "core/errors.hpp"

namespace fmbd::modes {

fem::NodeCondition fixed_dofs_condition(int node, const std::vector<int>& dofs, const std::string& name) {
  fem::NodeCondition c;
  c.node = node;
  c.name = name;
  for (int a = 0; a < 3; ++a) {
    if (std::find(dofs.begin(), dofs.end(), a) == dofs.end()) c.free_translations.push_back(fem::Vec3::Unit(a));
    if (std::find(dofs.begin(), dofs.end(), a + 3) == dofs.end()) c.free_rotations.push_back(fem::Vec3::Unit(a));
  }
  return c;
}

Eigen::MatrixXd constraint_modes(const fem::Model& model, const BasisOperators& ops, const fem::Reduction& red_set,
                                 const fem::Reduction& red_fixed, const std::vector<BoundaryDof>& boundary,
                                 const std::string& where) {
  const int nb = static_cast<int>(boundary.size());
  // Unit boundary displacements: the columns of T_set of the boundary DOFs.
  Eigen::MatrixXd Ub = Eigen::MatrixXd::Zero(model.num_dofs(), nb);
  for (int j = 0; j < nb; ++j) {
    const int g = fem::kDofsPerNode * boundary[j].node + boundary[j].dof;
    int r = -1;
    for (int k = 0; k < red_set.num_reduced; ++k)
      if (red_set.reduced_to_full[k] == g) r = k;
    if (r < 0 || red_set.T.coeff(g, r) != 1.0)
      throw InputError(msg(where, ": craig_bampton: DOF ", boundary[j].label, " (", fem::dof_label(model, g),
                           ") is not an independent DOF of the model; expected an interface node that no rigid ",
                           "link makes dependent (put the interface on the link's reference node)"));
    Ub.col(j) = Eigen::VectorXd(red_set.T.col(r));
  }
  // The interior response with the boundary held: K_ii x = -T_fixed^T K U_b.
  const Eigen::MatrixXd KUb = ops.products()->K_times(Ub);  // the products released before the factor
  fem::StaticFactor Kii = ops.stiffness_factor(red_fixed);
  if (!Kii.solver)
    throw NumericalError(msg(where, ": craig_bampton: the stiffness with the boundary DOFs fixed is singular ",
                             Kii.failure, ". Likely cause: the boundary DOFs and the set's boundary conditions ",
                             "together leave a rigid motion or a mechanism free; on a free body give all six DOFs ",
                             "of an interface"));
  const Eigen::MatrixXd X = Kii.solver->solve(-(red_fixed.T.transpose() * KUb));
  return Ub + red_fixed.T * X;
}

}  // namespace fmbd::modes
