#include "fem/pressure_load.hpp"

#include <vector>

#include "core/errors.hpp"
#include "fem/shell_element.hpp"

namespace fmbd::fem {

Eigen::VectorXd shell_set_pressure_load(const Model& model, const std::string& set_name, double p) {
  const int set = model.set_index(set_name);
  if (model.sets[set].kind != SetKind::Shell)
    throw InputError(msg(model.source, ": pressure on set '", set_name, "': not a shell set"));
  Eigen::VectorXd f = Eigen::VectorXd::Zero(model.num_dofs());
  std::vector<Vec3> x;
  for (const auto& e : model.shells) {
    if (e.set != set) continue;
    x.clear();
    for (int a = 0; a < e.num_nodes; ++a) x.push_back(model.nodes[e.nodes[a]]);
    Eigen::VectorXd fe;
    try {
      fe = shell_pressure_load(x, p, e.tag);
    } catch (const InputError& err) {
      throw InputError(msg(model.source, ": pressure on set '", set_name, "': ", err.what()));
    }
    for (int a = 0; a < e.num_nodes; ++a)
      f.segment<kDofsPerNode>(kDofsPerNode * e.nodes[a]) += fe.segment<kDofsPerNode>(kDofsPerNode * a);
  }
  return f;
}

}  // namespace fmbd::fem
