#include "fem/assembly.hpp"

#include <vector>

#include "fem/beam_element.hpp"
#include "core/errors.hpp"
#include "fem/element_scatter.hpp"
#include "fem/shell_element.hpp"

namespace fmbd::fem {
namespace {

using detail::element_where;
using detail::scatter;
using detail::Triplets;

}  // namespace

SystemMatrices assemble(const Model& model, MassFormulation form) {
  const int n = model.num_dofs();
  Triplets tk, tm;
  tk.reserve(model.beams.size() * 144 + model.shells.size() * 2916);
  tm.reserve(tk.capacity() + model.masses.size() * 36);

  for (const auto& e : model.beams) {
    FMBD_CHECK(e.set >= 0 && e.set < static_cast<int>(model.sets.size()));
    const ElementSet& set = model.sets[e.set];
    if (set.kind != SetKind::Beam)
      throw InputError(element_where(model, "beam", e.tag, e.set) + "its set is not a beam set");
    const Vec3& x1 = model.nodes[e.nodes[0]];
    const Vec3& x2 = model.nodes[e.nodes[1]];
    try {
      scatter(tk, beam_stiffness(x1, x2, set.material, set.beam), e.nodes.data(), 2);
      scatter(tm, beam_mass(x1, x2, set.material, set.beam, form), e.nodes.data(), 2);
    } catch (const InputError& err) {
      throw InputError(element_where(model, "beam", e.tag, e.set) + err.what());
    }
  }

  const std::vector<std::array<Vec3, 9>> directors = shell_directors(model);
  std::vector<Vec3> xs;
  for (size_t k = 0; k < model.shells.size(); ++k) {
    const ShellElement& e = model.shells[k];
    FMBD_CHECK(e.set >= 0 && e.set < static_cast<int>(model.sets.size()));
    const ElementSet& set = model.sets[e.set];
    if (set.kind != SetKind::Shell)
      throw InputError(element_where(model, "shell", e.tag, e.set) + "its set is not a shell set");
    xs.clear();
    for (int a = 0; a < e.num_nodes; ++a) xs.push_back(model.nodes[e.nodes[a]]);
    try {
      const ShellMatrices sm = shell_matrices(xs, set.material, set.shell.thickness, form, e.tag, &directors[k]);
      scatter(tk, sm.K, e.nodes.data(), e.num_nodes);
      scatter(tm, sm.M, e.nodes.data(), e.num_nodes);
    } catch (const InputError& err) {
      throw InputError(element_where(model, "shell", e.tag, e.set) + err.what());
    }
  }

  for (const auto& pm : model.masses) {
    FMBD_CHECK(pm.node >= 0 && pm.node < model.num_nodes(), "concentrated mass ", pm.name);
    scatter(tm, pm.M, &pm.node, 1);
  }

  SystemMatrices out;
  out.K.resize(n, n);
  out.M.resize(n, n);
  out.K.setFromTriplets(tk.begin(), tk.end());
  out.M.setFromTriplets(tm.begin(), tm.end());
  out.K.makeCompressed();
  out.M.makeCompressed();
  return out;
}

SparseMatrix assemble_point_masses(const Model& model, const std::vector<PointMass>& masses) {
  Triplets t;
  for (const auto& pm : masses) {
    FMBD_CHECK(pm.node >= 0 && pm.node < model.num_nodes(), "concentrated mass ", pm.name);
    scatter(t, pm.M, &pm.node, 1);
  }
  SparseMatrix M(model.num_dofs(), model.num_dofs());
  M.setFromTriplets(t.begin(), t.end());
  return M;
}

}  // namespace fmbd::fem
