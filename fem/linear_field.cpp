// Linear fields' DOFs and their mass products (fem/linear_field.hpp).
#include "fem/linear_field.hpp"

namespace fmbd::fem {

Eigen::Matrix<double, 6, 1> linear_field_node_dofs(const Model& model, int n, const Vec3& x_q, const LinearField& f) {
  const Mat3 W = 0.5 * (f.G - f.G.transpose());
  Eigen::Matrix<double, 6, 1> d;
  d.head<3>() = f.b0 + f.G * (model.nodes[n] - x_q);
  d.tail<3>() = Vec3(W(2, 1), W(0, 2), W(1, 0));
  return d;
}

Eigen::VectorXd linear_field_dofs(const Model& model, const Vec3& x_q, const LinearField& f) {
  Eigen::VectorXd d(model.num_dofs());
  for (int n = 0; n < model.num_nodes(); ++n) d.segment<kDofsPerNode>(kDofsPerNode * n) = linear_field_node_dofs(model, n, x_q, f);
  return d;
}

Eigen::MatrixXd element_mass_times_fields(const Model& model, MassFormulation form, const Vec3& x_q,
                                          const std::vector<LinearField>& fields, int first, int last) {
  const int nf = static_cast<int>(fields.size());
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(model.num_dofs(), nf);
  Eigen::MatrixXd De;
  visit_elements(model, form, first, last,
                 [&](const int* nodes, int num_nodes, const Eigen::MatrixXd*, const Eigen::MatrixXd& Me) {
                   De.resize(kDofsPerNode * num_nodes, nf);
                   for (int a = 0; a < num_nodes; ++a)
                     for (int f = 0; f < nf; ++f)
                       De.col(f).segment<kDofsPerNode>(kDofsPerNode * a) = linear_field_node_dofs(model, nodes[a], x_q, fields[f]);
                   const Eigen::MatrixXd MD = Me * De;
                   for (int a = 0; a < num_nodes; ++a)
                     out.middleRows(kDofsPerNode * nodes[a], kDofsPerNode) += MD.middleRows(kDofsPerNode * a, kDofsPerNode);
                 });
  return out;
}

}  // namespace fmbd::fem
