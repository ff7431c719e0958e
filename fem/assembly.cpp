#include "fem/assembly.hpp"

#include <algorithm>
#include <vector>

#include "fem/line_element.hpp"
#include "core/errors.hpp"
#include "fem/element_scatter.hpp"
#include "fem/shell_element.hpp"

namespace fmbd::fem {
namespace {

using detail::element_where;
using detail::scatter;
using detail::Triplets;

}  // namespace

int num_element_items(const Model& model) {
  return static_cast<int>(model.beams.size() + model.shells.size() + model.masses.size());
}

void visit_elements(const Model& model, MassFormulation form, int first, int last, const ElementVisitor& visit) {
  const int nb = static_cast<int>(model.beams.size()), ns = static_cast<int>(model.shells.size());
  first = std::max(first, 0);
  last = std::min(last, num_element_items(model));
  for (int k = first; k < std::min(last, nb); ++k) {
    const BeamElement& e = model.beams[k];
    FMBD_CHECK(e.set >= 0 && e.set < static_cast<int>(model.sets.size()));
    const ElementSet& set = model.sets[e.set];
    const Vec3& x1 = model.nodes[e.nodes[0]];
    const Vec3& x2 = model.nodes[e.nodes[1]];
    try {
      const Eigen::MatrixXd Ke = line_element_stiffness(x1, x2, set);
      const Eigen::MatrixXd Me = line_element_mass(x1, x2, set, form);
      visit(e.nodes.data(), 2, &Ke, Me);
    } catch (const InputError& err) {
      throw InputError(element_where(model, line_element_kind(set), e.tag, e.set) + err.what());
    }
  }

  if (last > nb && first < nb + ns) {
    const std::vector<std::array<Vec3, 9>> directors = shell_directors(model);
    std::vector<Vec3> xs;
    for (int k = std::max(first - nb, 0); k < std::min(last - nb, ns); ++k) {
      const ShellElement& e = model.shells[k];
      FMBD_CHECK(e.set >= 0 && e.set < static_cast<int>(model.sets.size()));
      const ElementSet& set = model.sets[e.set];
      if (set.kind != SetKind::Shell)
        throw InputError(element_where(model, "shell", e.tag, e.set) + "its set is not a shell set");
      xs.clear();
      for (int a = 0; a < e.num_nodes; ++a) xs.push_back(model.nodes[e.nodes[a]]);
      try {
        const ShellMatrices sm = shell_matrices(xs, set.material, set.shell.thickness, form, e.tag, &directors[k]);
        visit(e.nodes.data(), e.num_nodes, &sm.K, sm.M);
      } catch (const InputError& err) {
        throw InputError(element_where(model, "shell", e.tag, e.set) + err.what());
      }
    }
  }

  for (int k = std::max(first - nb - ns, 0); k < last - nb - ns; ++k) {
    const PointMass& pm = model.masses[k];
    FMBD_CHECK(pm.node >= 0 && pm.node < model.num_nodes(), "concentrated mass ", pm.name);
    visit(&pm.node, 1, nullptr, pm.M);
  }
}

SystemMatrices assemble(const Model& model, MassFormulation form) {
  const int n = model.num_dofs();
  Triplets tk, tm;
  tk.reserve(model.beams.size() * 144 + model.shells.size() * 2916);
  tm.reserve(tk.capacity() + model.masses.size() * 36);
  visit_elements(model, form, 0, num_element_items(model),
                 [&](const int* nodes, int num_nodes, const Eigen::MatrixXd* Ke, const Eigen::MatrixXd& Me) {
                   if (Ke) scatter(tk, *Ke, nodes, num_nodes);
                   scatter(tm, Me, nodes, num_nodes);
                 });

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
