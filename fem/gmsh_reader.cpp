// read_mesh through the gmsh 4.8 SDK API (see fem/mesh.hpp for the contract).
#include <gmsh.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <unordered_map>

#include "core/validate.hpp"
#include "core/errors.hpp"
#include "fem/mesh.hpp"

namespace fmbd::fem {

const MeshGroup& Mesh::group(const std::string& name) const {
  auto it = groups.find(name);
  if (it != groups.end()) return it->second;
  throw InputError(msg(source, ": no Physical group named '", name, "' (the mesh has: ", group_names(), ")"));
}

std::string Mesh::group_names() const {
  const std::string names = join_names(groups, [](const auto& named) { return named.first; });
  return names.empty() ? std::string("none") : names;
}

namespace {

// gmsh keeps one global model and option set: one reader at a time.
std::mutex& gmsh_mutex() {
  static std::mutex m;
  return m;
}

// Runs one API call; gmsh 4.8 reports errors by throwing the message (a
// std::string) or, for some paths, only in its log. Both become InputError.
template <class F>
void gmsh_call(const std::string& path, const char* what, F&& f) {
  std::string error;
  try {
    f();
  } catch (const std::string& s) {
    error = s;
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "unknown gmsh error";
  }
  if (error.empty()) {
    std::vector<std::string> log;
    gmsh::logger::get(log);
    for (const auto& line : log)
      if (line.rfind("Error", 0) == 0) error = line;
  }
  if (!error.empty()) throw InputError(msg(path, ": gmsh could not ", what, ": ", error));
}

// initialize .. finalize, under the lock, finalised on every path out.
class GmshSession {
 public:
  explicit GmshSession(const std::string& path) : lock_(gmsh_mutex()) {
    try {
      gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
      gmsh::option::setNumber("General.Terminal", 0);
      gmsh::logger::start();
      gmsh::onelab::clear();  // parameters of an earlier read must not leak into this one
    } catch (...) {
      finalize_quietly();
      throw InputError(msg(path, ": gmsh could not be initialised"));
    }
  }
  ~GmshSession() { finalize_quietly(); }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  static void quietly(void (*step)()) {
    try {
      step();
    } catch (...) {
    }
  }
  static void finalize_quietly() {
    quietly([] { gmsh::onelab::clear(); });  // ONELAB outlives finalize in gmsh 4.8
    quietly([] { gmsh::logger::stop(); });
    quietly([] { gmsh::finalize(); });
  }
  std::lock_guard<std::mutex> lock_;
};

const char* order_word(int order) {
  static const char* words[] = {"zeroth", "first", "second", "third", "fourth", "fifth"};
  return order >= 0 && order <= 5 ? words[order] : "high";
}

// e.g. "second-order triangle (type 9, gmsh 'Triangle 6')".
std::string element_type_description(int type) {
  std::string name;
  int dim = 0, order = 0, num_nodes = 0, num_primary = 0;
  std::vector<double> local;
  try {
    gmsh::model::mesh::getElementProperties(type, name, dim, order, num_nodes, local, num_primary);
  } catch (...) {
    return msg("element type ", type);
  }
  std::string family = name.substr(0, name.find(' '));
  std::transform(family.begin(), family.end(), family.begin(), [](unsigned char c) { return std::tolower(c); });
  return msg(order_word(order), "-order ", family, " (type ", type, ", gmsh '", name, "')");
}

// gmsh MSH element types the solver takes, and their node counts.
int supported_num_nodes(int type) {
  switch (type) {
    case 15: return 1;  // point
    case 1: return 2;   // 2-node line
    case 8: return 3;   // 3-node line (edges of second-order meshes: node sets)
    case 2: return 3;   // 3-node triangle
    case 3: return 4;   // 4-node quadrangle
    case 10: return 9;  // 9-node quadrangle (MITC9)
    default: return 0;
  }
}

// What to do instead, for the element types that come close.
std::string unsupported_hint(int type) {
  switch (type) {
    case 16:
      return "the incomplete 8-node quadrilateral is not implemented (use complete second order: "
             "Mesh.SecondOrderIncomplete = 0 gives 9-node quadrilaterals, the MITC9 shell)";
    case 9:
      return "6-node triangles are not implemented (mesh second-order shells with quadrilaterals: "
             "Recombine / Mesh.RecombineAll = 1, or use first order)";
    default:
      return "use 1-node points, 2-node lines, 3-node triangles, 4-node quadrilaterals (first order) or "
             "9-node quadrilaterals (complete second order)";
  }
}

// Refuses, before gmsh meshes (and allocates), an element_size that would make
// more elements than kMaxElements. Each entity of the model's dimension d
// counts (product of its d largest bounding-box extents) / h^d: roughly its
// length, area or volume over one element's, without meshing.
void refuse_tiny_element_size(const std::string& path, const MeshOptions& options) {
  const double h = options.element_size;
  if (!(h > 0)) return;
  int dim = 0;
  double estimate = 0, x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0;
  gmsh_call(path, "measure the geometry", [&] {
    dim = gmsh::model::getDimension();
    gmsh::vectorpair entities;
    gmsh::model::getEntities(entities, dim);
    for (const auto& entity : entities) {
      double a0, b0, c0, a1, b1, c1;
      gmsh::model::getBoundingBox(entity.first, entity.second, a0, b0, c0, a1, b1, c1);
      double e[3] = {a1 - a0, b1 - b0, c1 - c0};
      std::sort(e, e + 3, [](double a, double b) { return a > b; });
      double n = 1;
      for (int k = 0; k < dim; ++k) n *= std::max(e[k], 0.0) / h;
      estimate += n;
    }
    if (dim > 0) gmsh::model::getBoundingBox(-1, -1, x0, y0, z0, x1, y1, z1);
  });
  if (dim < 1) return;
  const std::string where = options.element_size_origin.empty() ? path : options.element_size_origin;
  core::check_limit(estimate, core::kMaxElements,
                    msg(where, ": mesh_options.element_size ", h, " is too small for ", path, " (a ", dim,
                        "-dimensional geometry of extent ", x1 - x0, " x ", y1 - y0, " x ", z1 - z0,
                        "); estimated from its size / element_size before meshing"));
}

const char* physical_keyword(int dim) {
  static const char* words[] = {"Physical Point", "Physical Curve", "Physical Surface", "Physical Volume"};
  return dim >= 0 && dim <= 3 ? words[dim] : "Physical";
}

}  // namespace

Mesh read_mesh(const std::string& path, const MeshOptions& options) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext != ".msh" && ext != ".geo")
    throw InputError(msg(path, ": expected a gmsh mesh (.msh, format 4) or geometry (.geo) file, got extension '",
                         ext, "'"));
  // gmsh::open silently makes an empty model for a missing file.
  if (std::error_code ec; !std::filesystem::is_regular_file(path, ec) || !std::ifstream(path).good())
    throw InputError(msg(path, ": cannot open mesh file (missing or unreadable)"));

  GmshSession session(path);
  // DefineConstant[x = {default, Name "Parameters/x"}] takes its value from
  // ONELAB when the parameter is there (the API form of -setnumber, which in
  // gmsh 4.8 would persist across initialize/finalize).
  gmsh_call(path, "set the parameters", [&] {
    for (const auto& [name, value] : options.parameters) gmsh::onelab::setNumber("Parameters/" + name, {value});
  });
  gmsh_call(path, "read the file", [&] { gmsh::open(path); });
  for (const auto& parameter : options.parameters) {
    // Named copies, not structured bindings: clang 14 (the fuzz build) cannot capture those.
    const std::string& name = parameter.first;
    const double value = parameter.second;
    std::string json;
    gmsh_call(path, "read the parameters", [&] { gmsh::onelab::get(json, "Parameters/" + name); });
    if (json.find("\"clients\"") == std::string::npos)
      throw InputError(msg(path, ": parameter '", name, "' = ", value, " is not used by the file; it defines ",
                           "parameters as DefineConstant[", name, " = {default, Name \"Parameters/", name, "\"}]"));
  }
  if (options.element_order != 1 && options.element_order != 2)
    throw InputError(msg(path, ": expected element order 1 or 2, got ", options.element_order));
  if (ext == ".geo") {
    refuse_tiny_element_size(path, options);
    gmsh_call(path, "mesh the geometry", [&] {
      if (options.element_size > 0) gmsh::option::setNumber("Mesh.MeshSizeMax", options.element_size);
      if (options.recombine) gmsh::option::setNumber("Mesh.RecombineAll", 1);
      gmsh::model::mesh::generate(gmsh::model::getDimension());
      if (options.element_order == 2) {
        gmsh::option::setNumber("Mesh.SecondOrderIncomplete", 0);
        gmsh::model::mesh::setOrder(2);
      }
    });
  }

  Mesh mesh;
  mesh.source = path;
  gmsh::vectorpair physicals;
  gmsh_call(path, "list the Physical groups", [&] { gmsh::model::getPhysicalGroups(physicals); });
  if (physicals.empty())
    throw InputError(msg(path, ": no Physical groups; the solver reads only Physical groups, e.g. ",
                         "Physical Curve(\"beam\") = {1}; Physical Point(\"root\") = {1};"));

  // Elements hold gmsh node tags until the dense numbering is known.
  std::set<std::size_t> used_tags;
  std::map<std::string, std::vector<std::array<std::size_t, 9>>> element_node_tags;
  for (const auto& physical : physicals) {
    const int dim = physical.first, tag = physical.second;
    std::string name;
    gmsh_call(path, "read a Physical group name", [&] { gmsh::model::getPhysicalName(dim, tag, name); });
    if (name.empty())
      throw InputError(msg(path, ": Physical group ", tag, " of dimension ", dim,
                           " has no name; name it, e.g. ", physical_keyword(dim), "(\"name\") = {...};"));
    if (auto it = mesh.groups.find(name); it != mesh.groups.end())
      throw InputError(msg(path, ": the name '", name, "' is used by two Physical groups (dimensions ",
                           it->second.dim, " and ", dim, "); give each group its own name"));
    MeshGroup& group = mesh.groups[name];
    group.name = name;
    group.dim = dim;
    auto& tags_of = element_node_tags[name];

    std::vector<int> entities;
    gmsh_call(path, "read a Physical group", [&] { gmsh::model::getEntitiesForPhysicalGroup(dim, tag, entities); });
    for (int entity : entities) {
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> element_tags, node_tags;
      gmsh_call(path, "read elements",
                [&] { gmsh::model::mesh::getElements(types, element_tags, node_tags, dim, entity); });
      for (size_t t = 0; t < types.size(); ++t) {
        const int n = supported_num_nodes(types[t]);
        if (n == 0)
          throw InputError(msg(path, ": Physical group '", name, "' holds ", element_type_description(types[t]),
                               " elements (e.g. element ", element_tags[t].front(),
                               "), which the solver does not support; ", unsupported_hint(types[t])));
        FMBD_CHECK(node_tags[t].size() == n * element_tags[t].size());
        for (size_t e = 0; e < element_tags[t].size(); ++e) {
          group.elements.push_back(MeshElement{.num_nodes = n, .tag = static_cast<long>(element_tags[t][e])});
          std::array<std::size_t, 9> nt{};
          for (int k = 0; k < n; ++k) {
            nt[k] = node_tags[t][n * e + k];
            used_tags.insert(nt[k]);
          }
          tags_of.push_back(nt);
        }
      }
    }
  }

  {
    std::size_t elements = 0;
    for (const auto& [name, group] : mesh.groups) elements += group.elements.size();
    core::check_limit(static_cast<double>(elements), core::kMaxElements, msg(path, ": the mesh"));
  }
  // Coordinates of every node, then keep those the groups use, in tag order.
  std::vector<std::size_t> all_tags;
  std::vector<double> coords, parametric;
  gmsh_call(path, "read nodes", [&] {
    gmsh::model::mesh::getNodes(all_tags, coords, parametric, -1, -1, /*includeBoundary=*/false,
                                /*returnParametricCoord=*/false);
  });
  std::unordered_map<std::size_t, size_t> position;
  position.reserve(all_tags.size());
  for (size_t i = 0; i < all_tags.size(); ++i) position.emplace(all_tags[i], i);

  std::unordered_map<std::size_t, int> index;
  index.reserve(used_tags.size());
  mesh.nodes.reserve(used_tags.size());
  mesh.node_tags.reserve(used_tags.size());
  for (std::size_t tag : used_tags) {
    auto it = position.find(tag);
    if (it == position.end())
      throw InputError(msg(path, ": an element refers to node ", tag, ", which the file does not define"));
    const size_t p = it->second;
    index.emplace(tag, static_cast<int>(mesh.nodes.size()));
    mesh.nodes.emplace_back(coords[3 * p], coords[3 * p + 1], coords[3 * p + 2]);
    if (!mesh.nodes.back().allFinite())
      throw InputError(msg(path, ": node ", tag, " has a coordinate that is not a finite number (", coords[3 * p], ", ",
                           coords[3 * p + 1], ", ", coords[3 * p + 2], "); expected finite coordinates"));
    mesh.node_tags.push_back(static_cast<long>(tag));
  }

  for (auto& [name, group] : mesh.groups) {
    const auto& tags_of = element_node_tags.at(name);
    for (size_t e = 0; e < group.elements.size(); ++e) {
      MeshElement& el = group.elements[e];
      for (int k = 0; k < el.num_nodes; ++k) {
        el.nodes[k] = index.at(tags_of[e][k]);
        group.nodes.push_back(el.nodes[k]);
      }
    }
    std::sort(group.nodes.begin(), group.nodes.end());
    group.nodes.erase(std::unique(group.nodes.begin(), group.nodes.end()), group.nodes.end());
  }
  return mesh;
}

}  // namespace fmbd::fem
