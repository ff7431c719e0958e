// build_model: mesh + recipe -> Model (see fem/model_builder.hpp).
#include "fem/model_builder.hpp"

#include <algorithm>
#include <set>

#include "core/errors.hpp"

namespace fmbd::fem {

namespace {

const char* dim_word(int dim) {
  static const char* words[] = {"points", "line elements", "surface elements", "volume elements"};
  return dim >= 0 && dim <= 3 ? words[dim] : "elements";
}

const MeshGroup& recipe_group(const Mesh& mesh, const std::string& name, const char* role) {
  auto it = mesh.groups.find(name);
  if (it == mesh.groups.end())
    throw InputError(msg(mesh.source, ": the recipe's ", role, " group '", name,
                         "' is not a Physical group of the mesh (the mesh has: ", mesh.group_names(), ")"));
  return it->second;
}

int resolve_node(const Mesh& mesh, const Model& model, const NodeRef& ref, const std::string& what,
                 std::set<std::string>& used) {
  if (ref.group.empty()) {
    if (ref.node_id < 0)
      throw InputError(msg(mesh.source, ": ", what, ": give a node group or a node id"));
    return model.node_index(ref.node_id);
  }
  const MeshGroup& g = recipe_group(mesh, ref.group, "node");
  used.insert(g.name);
  if (g.nodes.size() != 1)
    throw InputError(msg(mesh.source, ": ", what, ": group '", g.name, "' must hold exactly one node, it holds ",
                         g.nodes.size()));
  return g.nodes.front();
}

}  // namespace

Model build_model(const Mesh& mesh, const ModelRecipe& recipe) {
  Model model;
  model.source = mesh.source;
  model.nodes = mesh.nodes;
  model.node_tags = mesh.node_tags;
  for (const auto& [name, g] : mesh.groups) model.node_sets[name] = g.nodes;

  std::set<std::string> accounted(recipe.node_set_groups.begin(), recipe.node_set_groups.end());
  for (const auto& name : recipe.node_set_groups) recipe_group(mesh, name, "node-set");
  std::set<std::string> sectioned;
  // Group g becomes element set `es` (named after g); returns its index.
  auto add_set = [&](const MeshGroup& g, ElementSet es) {
    if (!sectioned.insert(g.name).second)
      throw InputError(msg(mesh.source, ": group '", g.name, "' is given a section twice in the recipe"));
    accounted.insert(g.name);
    es.name = g.name;
    model.sets.push_back(es);
    return static_cast<int>(model.sets.size()) - 1;
  };

  for (const auto& b : recipe.beams) {
    const MeshGroup& g = recipe_group(mesh, b.group, "beam");
    if (g.dim != 1)
      throw InputError(msg(mesh.source, ": beam group '", g.name, "' holds ", dim_word(g.dim),
                           "; expected 2-node line elements (a Physical Curve)"));
    const int set = add_set(g, ElementSet{.kind = SetKind::Beam, .material = b.material, .beam = b.section});
    for (const auto& e : g.elements) {
      if (e.num_nodes != 2)
        throw InputError(msg(mesh.source, ": beam group '", g.name, "' holds ", e.num_nodes,
                             "-node line elements (e.g. element ", e.tag,
                             "); beams are 2-node elements: mesh the beams at first order"));
      model.beams.push_back(BeamElement{set, {e.nodes[0], e.nodes[1]}, e.tag});
    }
  }

  for (const auto& s : recipe.shells) {
    const MeshGroup& g = recipe_group(mesh, s.group, "shell");
    if (g.dim != 2)
      throw InputError(msg(mesh.source, ": shell group '", g.name, "' holds ", dim_word(g.dim),
                           "; expected triangles or quadrilaterals (a Physical Surface)"));
    if (!(s.thickness > 0))
      throw InputError(msg(mesh.source, ": shell group '", g.name, "': expected thickness > 0, got ", s.thickness));
    const int set = add_set(g, ElementSet{.kind = SetKind::Shell, .material = s.material,
                                          .shell = {s.thickness, s.formulation}});
    const bool mitc9 = s.formulation == ShellFormulation::Mitc9;
    for (const auto& e : g.elements) {
      if (mitc9 ? e.num_nodes != 9 : (e.num_nodes != 3 && e.num_nodes != 4))
        throw InputError(msg(mesh.source, ": shell group '", g.name, "' is a ", mitc9 ? "MITC9" : "MITC4",
                             " set but holds ", e.num_nodes, "-node elements (e.g. element ", e.tag, "); ",
                             mitc9 ? "MITC9 takes 9-node quadrilaterals (complete second-order mesh)"
                                   : "MITC4 takes 3-node triangles and 4-node quadrilaterals (first-order mesh; "
                                     "for a second-order mesh choose element: mitc9)"));
      model.shells.push_back(ShellElement{set, e.num_nodes, e.nodes, e.tag});
    }
  }

  for (const auto& m : recipe.masses) {
    const std::string what = msg("concentrated mass '", m.name, "'");
    PointMass pm{.name = m.name, .node = resolve_node(mesh, model, m.node, what, accounted)};
    try {
      pm.M = point_mass_matrix(m.mass, m.inertia, m.offset);
    } catch (const InputError& e) {
      throw InputError(msg(mesh.source, ": ", what, ": ", e.what()));
    }
    model.masses.push_back(pm);
  }

  for (const auto& r : recipe.rigid_links) {
    const std::string what = msg("rigid link '", r.name, "'");
    RigidLink link{.name = r.name, .reference = resolve_node(mesh, model, r.reference, what + " reference", accounted)};
    const MeshGroup& g = recipe_group(mesh, r.dependents_group, "rigid-link");
    accounted.insert(g.name);
    if (g.nodes.empty())
      throw InputError(msg(mesh.source, ": ", what, ": dependent group '", g.name, "' has no nodes"));
    if (std::binary_search(g.nodes.begin(), g.nodes.end(), link.reference))
      throw InputError(msg(mesh.source, ": ", what, ": dependent group '", g.name,
                           "' contains the link's own reference node (id ", model.node_tags[link.reference], ")"));
    link.dependents = g.nodes;
    model.rigid_links.push_back(link);
  }

  // Points are node sets by nature; element groups must have a stated role.
  for (const auto& [name, g] : mesh.groups) {
    if (g.dim == 0 || accounted.count(name)) continue;
    throw InputError(msg(mesh.source, ": unknown group '", name, "' (", g.elements.size(), " ", dim_word(g.dim),
                         "): the recipe gives it no material and section; add it as a beam or shell set, "
                         "or list it among the node-set groups"));
  }
  return model;
}

}  // namespace fmbd::fem
