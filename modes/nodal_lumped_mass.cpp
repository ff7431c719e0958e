#include "modes/nodal_lumped_mass.hpp"

#include <algorithm>
#include <cmath>

#include "fem/assembly.hpp"

namespace fmbd::modes {

NodalLumpedMass nodal_lumped_mass(const fem::Model& model) {
  const int nn = model.num_nodes();
  std::vector<fem::Mat6> block(nn, fem::Mat6::Zero());
  fem::visit_elements(model, fem::MassFormulation::Lumped, 0, fem::num_element_items(model),
                      [&](const int* nodes, int num_nodes, const Eigen::MatrixXd*, const Eigen::MatrixXd& M) {
                        for (int a = 0; a < num_nodes; ++a) block[nodes[a]] += M.block<6, 6>(6 * a, 6 * a);
                      });
  NodalLumpedMass out;
  out.translational.resize(nn, 3);
  out.rotary.resize(nn, 3);
  double m = 0, J = 0, products = 0, coupling = 0;
  for (int n = 0; n < nn; ++n) {
    const fem::Mat6& B = block[n];
    out.translational.row(n) = B.diagonal().head<3>().transpose();
    out.rotary.row(n) = B.diagonal().tail<3>().transpose();
    m = std::max(m, out.translational.row(n).maxCoeff());
    J = std::max(J, out.rotary.row(n).maxCoeff());
    const Mat3 R = B.block<3, 3>(3, 3);
    products = std::max(products, (R - Mat3(R.diagonal().asDiagonal())).cwiseAbs().maxCoeff());
    coupling = std::max(coupling, B.block<3, 3>(0, 3).cwiseAbs().maxCoeff());
  }
  out.dropped_products = J > 0 ? products / J : 0.0;
  out.dropped_coupling = m * J > 0 ? coupling / std::sqrt(m * J) : 0.0;
  return out;
}

}  // namespace fmbd::modes
