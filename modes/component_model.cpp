// build_component_model: gmsh route or imported deck (see modes/component_model.hpp).
#include "modes/component_model.hpp"

#include <algorithm>

#include "core/errors.hpp"
#include "fem/fe_deck.hpp"
#include "fem/model_builder.hpp"
#include "modes/mode_set.hpp"

namespace fmbd::modes {
namespace {

// `where` is "SPEC" or "SPEC:LINE".
int deck_node(const ComponentSpec& spec, const fem::Model& model, const fem::NodeRef& ref, const std::string& where,
              const std::string& what) {
  if (ref.group.empty()) {
    try {
      return model.node_index(ref.node_id);
    } catch (const InputError&) {
      throw InputError(msg(where, ": ", what, ": node id ", ref.node_id, " is not a node of the deck ",
                           spec.mesh_path));
    }
  }
  auto it = model.node_sets.find(ref.group);
  if (it == model.node_sets.end() || it->second.size() != 1) {
    std::vector<std::string> single;
    for (const auto& [n, nodes] : model.node_sets)
      if (nodes.size() == 1) single.push_back(n);
    const std::string sets = join_names(single);
    throw InputError(msg(where, ": ", what, ": '", ref.group, "' is not a node set of one node in the deck ",
                         spec.mesh_path, " (expected a node id or one of: ", sets.empty() ? "none" : sets, ")"));
  }
  return it->second.front();
}

}  // namespace

fem::Model build_component_model(const ComponentSpec& spec) {
  if (spec.mesh_format == fem::MeshFormat::Gmsh)
    return fem::build_model(fem::read_mesh(spec.mesh_path, spec.mesh_options), spec.recipe);

  fem::Model model = fem::read_fe_deck(spec.mesh_path, spec.mesh_format);
  for (const auto& m : spec.recipe.masses)
    model.masses.push_back({m.name, deck_node(spec, model, m.node, spec.path, msg("concentrated mass '", m.name, "'")),
                            fem::point_mass_matrix(m.mass, m.inertia, m.offset)});
  for (const auto& r : spec.recipe.rigid_links) {
    const std::string what = msg("rigid link '", r.name, "'");
    const int reference = deck_node(spec, model, r.reference, spec.path, what + " reference");
    const auto it = model.node_sets.find(r.dependents_group);
    if (it == model.node_sets.end())
      throw InputError(msg(spec.path, ": ", what, ": '", r.dependents_group, "' is not a node set of the deck ",
                           spec.mesh_path));
    model.rigid_links.push_back({r.name, reference, it->second});
  }

  // Interfaces: deck nodes; with an ASET, exactly the ASET grids.
  std::vector<int> nodes;
  for (const auto& i : spec.interfaces)
    nodes.push_back(deck_node(spec, model, i.node, msg(i.at), msg("interface '", i.name, "'")));
  if (auto a = model.node_sets.find("ASET"); a != model.node_sets.end()) {
    std::vector<int> sorted = nodes;
    std::sort(sorted.begin(), sorted.end());
    if (sorted != a->second) {
      auto tag = [&](int n) { return std::to_string(model.node_tags[n]); };
      const std::string aset = join_names(a->second, tag), ifs = join_names(sorted, tag);
      throw InputError(msg(spec.path, ": interfaces: the deck ", spec.mesh_path, " lists ASET grids ", aset,
                           "; expected the interfaces to be exactly these grids, found ", ifs));
    }
  }
  for (const auto& set : spec.mode_sets) {
    if (set.spc.empty()) continue;
    if (!model.spc_sets.count(set.spc)) {
      const std::string names = join_names(model.spc_sets, [](const auto& set) { return set.first; });
      throw InputError(msg(set.at, ": mode set '", set.name, "': spc '", set.spc,
                           "' is not a constraint set of the deck ", spec.mesh_path, " (it has: ",
                           names.empty() ? "none" : names, ")"));
    }
  }
  return model;
}

}  // namespace fmbd::modes
