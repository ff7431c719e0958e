#include "fem/strain_energy.hpp"

#include <Eigen/Geometry>

#include "fem/line_element.hpp"
#include "fem/shell_element.hpp"

namespace fmbd::fem {
namespace {

// Element displacements minus the rigid motion (t, theta) of its first node:
// node j moves t + theta x (x_j - x_1) and turns theta.
Eigen::VectorXd deformation(const Model& model, const Eigen::VectorXd& u, const int* nodes, int n) {
  const Vec3 x1 = model.nodes[nodes[0]];
  const Vec3 t = u.segment<3>(kDofsPerNode * nodes[0]);
  const Vec3 th = u.segment<3>(kDofsPerNode * nodes[0] + 3);
  Eigen::VectorXd d(kDofsPerNode * n);
  for (int j = 0; j < n; ++j) {
    const int g = kDofsPerNode * nodes[j];
    d.segment<3>(6 * j) = u.segment<3>(g) - t - th.cross(model.nodes[nodes[j]] - x1);
    d.segment<3>(6 * j + 3) = u.segment<3>(g + 3) - th;
  }
  return d;
}

}  // namespace

double strain_energy(const Model& model, const Eigen::VectorXd& u) {
  double two_u = 0;
  for (const auto& e : model.beams) {
    const ElementSet& set = model.sets[e.set];
    const Eigen::VectorXd d = deformation(model, u, e.nodes.data(), 2);
    two_u += d.dot(line_element_stiffness(model.nodes[e.nodes[0]], model.nodes[e.nodes[1]], set) * d);
  }
  const std::vector<std::array<Vec3, 9>> directors = shell_directors(model);
  std::vector<Vec3> xs;
  for (size_t k = 0; k < model.shells.size(); ++k) {
    const ShellElement& e = model.shells[k];
    const ElementSet& set = model.sets[e.set];
    xs.clear();
    for (int a = 0; a < e.num_nodes; ++a) xs.push_back(model.nodes[e.nodes[a]]);
    const Eigen::VectorXd d = deformation(model, u, e.nodes.data(), e.num_nodes);
    two_u += d.dot(shell_matrices(xs, set.material, set.shell.thickness, MassFormulation::Lumped, e.tag, &directors[k]).K * d);
  }
  return 0.5 * two_u;
}

void refine_rigid_eigenvalues(const Model& model, const Reduction& red, const SparseMatrix& Mr, EigenSolution& sol) {
  sol.rigid_omega2_lanczos = sol.rigid_omega2;
  for (int k = 0; k < sol.rigid_modes.cols(); ++k) {
    const Eigen::VectorXd x = sol.rigid_modes.col(k);
    sol.rigid_omega2(k) = 2 * strain_energy(model, red.T * x) / x.dot(Mr * x);
  }
}

}  // namespace fmbd::fem
