#include "fem/model.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "core/errors.hpp"
#include "core/so3.hpp"

namespace fmbd::fem {

using core::skew;

int Model::node_index(long tag) const {
  // Tags are usually 1..N in order; fall back to a search.
  if (tag >= 1 && tag <= static_cast<long>(node_tags.size()) && node_tags[tag - 1] == tag)
    return static_cast<int>(tag - 1);
  for (size_t i = 0; i < node_tags.size(); ++i)
    if (node_tags[i] == tag) return static_cast<int>(i);
  throw InputError(msg(source, ": node id ", tag, " is not in the mesh (", node_tags.size(), " nodes)"));
}

int Model::set_index(const std::string& name) const {
  for (size_t i = 0; i < sets.size(); ++i)
    if (sets[i].name == name) return static_cast<int>(i);
  throw InputError(msg(source, ": no element set named '", name, "' (sets: ",
                       join_names(sets, [](const ElementSet& s) { return s.name; }), ")"));
}

const std::vector<int>& Model::node_set(const std::string& name) const {
  auto it = node_sets.find(name);
  if (it != node_sets.end()) return it->second;
  throw InputError(msg(source, ": no node set (Physical group) named '", name, "' (node sets: ",
                       join_names(node_sets, [](const auto& named) { return named.first; }),
                       "); define it as a Physical group in the mesh"));
}

int Model::add_node(const Vec3& x, long tag) {
  nodes.push_back(x);
  node_tags.push_back(tag >= 0 ? tag : static_cast<long>(nodes.size()));
  return static_cast<int>(nodes.size()) - 1;
}

Mat6 point_mass_matrix(double m, const Mat3& I_c, const Vec3& offset) {
  if (!(m > 0) || !std::isfinite(m)) throw InputError(msg("concentrated mass: expected mass > 0, got ", m));
  if ((I_c - I_c.transpose()).norm() > 1e-12 * (1.0 + I_c.norm()))
    throw InputError("concentrated mass: inertia about its centre is not symmetric");
  Eigen::SelfAdjointEigenSolver<Mat3> es(I_c);
  if (es.eigenvalues().minCoeff() < -1e-12 * (1.0 + I_c.norm()))
    throw InputError(msg("concentrated mass: inertia about its centre is not positive semi-definite (eigenvalues ",
                         es.eigenvalues().transpose(), ")"));
  // Velocity of the centre: v_c = v_n + w x c = v_n - [c]x w.
  // T = 1/2 m v_c.v_c + 1/2 w.I_c.w  =>  M = [m I, -m[c]x; m[c]x, I_c - m[c]x[c]x].
  const Mat3 C = skew(offset);
  Mat6 M = Mat6::Zero();
  M.topLeftCorner<3, 3>() = m * Mat3::Identity();
  M.topRightCorner<3, 3>() = -m * C;
  M.bottomLeftCorner<3, 3>() = m * C;
  M.bottomRightCorner<3, 3>() = I_c - m * C * C;
  return M;
}

std::string dof_label(const Model& model, int global_dof) {
  static const char* names[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  const int n = global_dof / kDofsPerNode;
  const long tag = n < static_cast<int>(model.node_tags.size()) ? model.node_tags[n] : n + 1;
  return msg("node id ", tag, " ", names[global_dof % kDofsPerNode]);
}

}  // namespace fmbd::fem
