#include "modes/component_spec.hpp"

#include <openssl/evp.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

#include "core/files.hpp"
#include "core/validate.hpp"
#include "core/yaml_fields.hpp"
#include "core/errors.hpp"

namespace fmbd::modes {
namespace {

/// Largest magnitude of a mesh parameter that is not a count (gmsh takes it as given).
constexpr double kMaxMeshParameter = 1e9;

// The component spec's field reader: core::YamlFields and the spec's own value kinds.
class Spec : public core::YamlFields {
 public:
  using YamlFields::YamlFields;

  Mat6 mat6(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence() || n.size() != 6) fail(n, msg(what, ": expected a 6x6 matrix (6 rows of 6 numbers)"));
    Mat6 M;
    for (int i = 0; i < 6; ++i) {
      if (!n[i].IsSequence() || n[i].size() != 6) fail(n[i], msg(what, ": row ", i + 1, " must hold 6 numbers"));
      for (int j = 0; j < 6; ++j) M(i, j) = number(n[i][j], what);
    }
    return M;
  }
  fem::NodeRef node_ref(const YAML::Node& n, const std::string& what) const {
    fem::NodeRef r;
    if (!n.IsScalar()) fail(n, msg(what, ": expected a Physical group name or a node id"));
    try {
      r.node_id = n.as<long>();
    } catch (const YAML::Exception&) {
      r.group = n.as<std::string>();
    }
    return r;
  }
  /// A text that is `a` or `b`: "WHAT: expected 'a' or 'b', got 'x'" otherwise.
  std::string one_of(const YAML::Node& n, const std::string& what, const char* a, const char* b) const {
    const std::string v = text(n, what);
    if (v != a && v != b) fail(n, msg(what, ": expected '", a, "' or '", b, "', got '", v, "'"));
    return v;
  }
  /// A list item of `kind` (e.g. "rigid link") holding only `allowed`: its
  /// `name`, and "KIND 'NAME'" for the messages about its other fields.
  std::pair<std::string, std::string> named(const YAML::Node& item, const std::string& kind,
                                            std::initializer_list<const char*> allowed) const {
    only(item, kind, allowed);
    const std::string name = text(required(item, "name", kind), kind + ".name");
    return {name, kind + " '" + name + "'"};
  }
  /// An entry `KEY: {...}` of the map `field` holding only `allowed`: KEY, and "KIND 'KEY'".
  std::pair<std::string, std::string> entry(const YAML::Node& k, const YAML::Node& v, const std::string& field,
                                            const std::string& kind, std::initializer_list<const char*> allowed) const {
    const std::string name = key(k, field);
    only(v, kind + " '" + name + "'", allowed);
    return {name, kind + " '" + name + "'"};
  }
  /// A path written in the spec, resolved against the spec's folder.
  std::string beside(const std::string& path) const {
    return (std::filesystem::path(file()).parent_path() / path).string();
  }
};

fem::BeamSection beam_section(const Spec& s, const YAML::Node& n, const std::string& what, double nu) {
  s.only(n, what, {"theory", "A", "Iy", "Iz", "J", "shear_factor", "shear_factor_y", "shear_factor_z",
                   "circular_tube", "rectangle", "orientation"});
  fem::BeamSection sec;
  if (n["circular_tube"]) {
    const YAML::Node t = n["circular_tube"];
    s.only(t, what + ".circular_tube", {"outer_diameter", "wall"});
    sec = fem::BeamSection::circular_tube(s.positive(s.required(t, "outer_diameter", what), what + ".outer_diameter"),
                                          s.positive(s.required(t, "wall", what), what + ".wall"), nu);
  } else if (n["rectangle"]) {
    const YAML::Node t = n["rectangle"];
    s.only(t, what + ".rectangle", {"width", "height"});
    sec = fem::BeamSection::rectangle(s.positive(s.required(t, "width", what), what + ".width"),
                                      s.positive(s.required(t, "height", what), what + ".height"), nu);
  } else {
    sec.A = s.positive(s.required(n, "A", what), what + ".A");
    sec.Iy = s.positive(s.required(n, "Iy", what), what + ".Iy");
    sec.Iz = s.positive(s.required(n, "Iz", what), what + ".Iz");
    sec.J = s.positive(s.required(n, "J", what), what + ".J");
  }
  const bool timoshenko =
      n["theory"] && s.one_of(n["theory"], what + ".theory", "euler-bernoulli", "timoshenko") == "timoshenko";
  sec.theory = timoshenko ? fem::BeamTheory::Timoshenko : fem::BeamTheory::EulerBernoulli;
  if (n["shear_factor"]) sec.ky = sec.kz = s.positive(n["shear_factor"], what + ".shear_factor");
  if (n["shear_factor_y"]) sec.ky = s.positive(n["shear_factor_y"], what + ".shear_factor_y");
  if (n["shear_factor_z"]) sec.kz = s.positive(n["shear_factor_z"], what + ".shear_factor_z");
  if (sec.theory == fem::BeamTheory::Timoshenko && !(sec.ky > 0 && sec.kz > 0))
    s.fail(n, msg(what, ": a Timoshenko section needs shear_factor (or a circular_tube/rectangle shape)"));
  if (n["orientation"]) sec.orientation = s.vec3(n["orientation"], what + ".orientation");
  return sec;
}

BoundarySpec boundary(const Spec& s, const YAML::Node& n, const std::string& what) {
  BoundarySpec b;
  if (n.IsScalar()) {
    b.condition = n.as<std::string>();
    if (b.condition == "free") {
      b.free_translations = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
      b.free_rotations = b.free_translations;
    } else if (b.condition != "fixed") {
      s.fail(n, msg(what, ": expected fixed, free, {pinned: [axes]} or {free_rotations, free_translations}, got '",
                    b.condition, "'"));
    }
    return b;
  }
  s.only(n, what, {"pinned", "free_rotations", "free_translations"});
  auto axes = [&](const YAML::Node& list, const std::string& w) {
    std::vector<Vec3> out;
    if (!list.IsSequence()) s.fail(list, w + ": expected a list of axes [[x,y,z], ...]");
    if (list.size() > 0 && list[0].IsScalar()) {
      out.push_back(s.vec3(list, w));
    } else {
      for (const auto& a : list) out.push_back(s.vec3(a, w));
    }
    for (const auto& a : out)
      if (!(a.norm() > 0)) s.fail(list, w + ": an axis is zero");
    return out;
  };
  if (n["pinned"]) {
    b.condition = "pinned";
    b.free_rotations = axes(n["pinned"], what + ".pinned");
  } else {
    b.condition = "general";
    if (n["free_rotations"]) b.free_rotations = axes(n["free_rotations"], what + ".free_rotations");
    if (n["free_translations"]) b.free_translations = axes(n["free_translations"], what + ".free_translations");
  }
  return b;
}

// {mass, inertia about the centre, centre offset from the node} as a 6x6 about the node.
Mat6 rigid_point_mass(const Spec& s, const YAML::Node& n, const std::string& what, std::string& description) {
  const double m = s.number(s.required(n, "mass", what), what + ".mass");
  if (!(m > 0)) s.fail(n["mass"], msg(what, ".mass: expected a value > 0, got ", m));
  const Mat3 I = n["inertia"] ? s.inertia(n["inertia"], what + ".inertia", true) : Mat3::Zero();
  const Vec3 c = n["offset"] ? s.vec3(n["offset"], what + ".offset") : Vec3::Zero();
  description = msg("mass ", m, ", inertia about centre diag(", I.diagonal().transpose(), "), offset (",
                    c.transpose(), ")");
  return fem::point_mass_matrix(m, I, c);
}

// {rigid_of: [...], masses: [...]}: the rigid mass of other components (kept
// as sources, resolved later) plus rigid masses at this node.
AugmentationSpec augmentation_from_sources(const Spec& s, const YAML::Node& n, const std::string& name,
                                           const std::string& what, std::vector<std::string>& sources) {
  AugmentationSpec a;
  a.interface = name;
  a.at = s.at(n);
  if (const YAML::Node list = n["rigid_of"]) {
    if (!list.IsSequence() || list.size() == 0)
      s.fail(list, what + ".rigid_of: expected a list of component specs [SPEC.yaml | {spec, mode_set, about}]");
    for (const auto& e : list) {
      RigidSource src;
      src.at = s.at(e);
      if (e.IsScalar()) {
        src.spec_path = e.as<std::string>();
      } else {
        s.only(e, what + ".rigid_of", {"spec", "mode_set", "about"});
        src.spec_path = s.text(s.required(e, "spec", what + ".rigid_of"), what + ".rigid_of.spec");
        if (e["mode_set"]) src.mode_set = s.text(e["mode_set"], what + ".rigid_of.mode_set");
        if (e["about"]) src.about = s.text(e["about"], what + ".rigid_of.about");
      }
      src.spec_path = s.beside(src.spec_path);
      if (!std::filesystem::exists(src.spec_path))
        s.fail(e, msg(what, ".rigid_of: component spec '", src.spec_path, "' does not exist"));
      sources.push_back(src.spec_path);
      a.rigid_of.push_back(src);
    }
  }
  if (const YAML::Node list = n["masses"]) {
    if (!list.IsSequence() || list.size() == 0)
      s.fail(list, what + ".masses: expected a list of {mass, inertia, offset}");
    for (const auto& e : list) {
      s.only(e, what + ".masses", {"mass", "inertia", "offset"});
      std::string d;
      a.M += rigid_point_mass(s, e, what + ".masses", d);
      a.description += (a.description.empty() ? "" : "; ") + ("rigid " + d);
    }
  }
  a.M = 0.5 * (a.M + a.M.transpose());
  a.resolved = a.rigid_of.empty();
  if (a.resolved) {
    Eigen::SelfAdjointEigenSolver<Mat6> es(a.M);
    if (!(es.eigenvalues().minCoeff() > 0))
      s.fail(n, msg(what, ": the summed augmentation is not positive definite (eigenvalues ",
                    es.eigenvalues().transpose(), "); add a body with rotary inertia"));
  }
  return a;
}

AugmentationSpec augmentation(const Spec& s, const YAML::Node& n, const std::string& name, const std::string& what,
                              std::vector<std::string>& sources) {
  s.only(n, what, {"mass", "inertia", "offset", "matrix", "rigid_of", "masses", "from_scene"});
  if (n["from_scene"]) {
    if (n["mass"] || n["inertia"] || n["offset"] || n["matrix"] || n["rigid_of"] || n["masses"])
      s.fail(n, what + ": give from_scene alone, not with rigid_of/masses/matrix/mass");
    const YAML::Node f = n["from_scene"];
    s.only(f, what + ".from_scene", {"scene", "body"});
    AugmentationSpec a;
    a.interface = name;
    a.at = s.at(f);
    a.scene_path = s.beside(s.text(s.required(f, "scene", what + ".from_scene"), what + ".from_scene.scene"));
    a.scene_body = s.text(s.required(f, "body", what + ".from_scene"), what + ".from_scene.body");
    if (!std::filesystem::exists(a.scene_path))
      s.fail(f, msg(what, ".from_scene: scene '", a.scene_path, "' does not exist"));
    sources.push_back(a.scene_path);
    a.description = msg("from scene ", a.scene_path, ", body ", a.scene_body, " (not yet resolved)");
    a.resolved = false;
    return a;
  }
  if (n["rigid_of"] || n["masses"]) {
    if (n["mass"] || n["inertia"] || n["offset"] || n["matrix"])
      s.fail(n, what + ": give rigid_of/masses, or matrix (6x6), or mass/inertia/offset, not several");
    return augmentation_from_sources(s, n, name, what, sources);
  }
  AugmentationSpec a;
  a.interface = name;
  if (n["matrix"]) {
    if (n["mass"] || n["inertia"] || n["offset"])
      s.fail(n, what + ": give either matrix (6x6) or mass/inertia/offset, not both");
    a.M = s.mat6(n["matrix"], what + ".matrix");
    if ((a.M - a.M.transpose()).norm() > 1e-9 * a.M.norm()) s.fail(n["matrix"], what + ".matrix: not symmetric");
    Eigen::SelfAdjointEigenSolver<Mat6> es(a.M);
    if (!(es.eigenvalues().minCoeff() > 0))
      s.fail(n["matrix"], msg(what, ".matrix: not positive definite (eigenvalues ", es.eigenvalues().transpose(), ")"));
    a.description = "6x6 matrix from the spec";
    return a;
  }
  a.M = rigid_point_mass(s, n, what, a.description);
  return a;
}

// `mesh: FILE` or `mesh: {file: FILE, format: gmsh|nastran|abaqus}`; a deck's INCLUDEs become sources.
void read_mesh_field(const Spec& s, const YAML::Node& n, const std::filesystem::path& dir, ComponentSpec& spec) {
  std::string file, format;
  if (n.IsMap()) {
    s.only(n, "mesh", {"file", "format"});
    file = s.text(s.required(n, "file", "mesh"), "mesh.file");
    if (n["format"]) format = s.text(n["format"], "mesh.format");
  } else {
    file = s.text(n, "mesh");
  }
  spec.mesh_path = (dir / file).string();
  try {
    spec.mesh_format = fem::mesh_format(spec.mesh_path, format);
    if (spec.mesh_format != fem::MeshFormat::Gmsh) {
      const auto files = fem::fe_deck_files(spec.mesh_path, spec.mesh_format);
      spec.sources.insert(spec.sources.end(), files.begin() + 1, files.end());
    }
  } catch (const InputError& e) {
    s.fail(n, msg("mesh: ", e.what()));
  }
}

bool has_interface(const ComponentSpec& spec, const std::string& name) {
  return std::any_of(spec.interfaces.begin(), spec.interfaces.end(),
                     [&](const InterfaceSpec& i) { return i.name == name; });
}

// The text of a top-level `include: FILE` line, or empty.
std::string include_line(const std::string& text) {
  static const std::regex re(R"(^include:[ \t]*["']?([^"'#\r\n]*?)["']?[ \t]*(#.*)?$)");
  std::istringstream in(text);
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_match(line, m, re)) return m[1].str();
  return {};
}

}  // namespace

const InterfaceSpec& ComponentSpec::inboard() const {
  for (const auto& i : interfaces)
    if (i.role == "inboard") return i;
  throw InputError(msg(path, ": no inboard interface"));
}

const ModeSetSpec& ComponentSpec::mode_set(const std::string& name) const {
  for (const auto& m : mode_sets)
    if (m.name == name) return m;
  throw InputError(msg(path, ": no mode set named '", name, "' (mode sets: ",
                       join_names(mode_sets, [](const ModeSetSpec& m) { return m.name; }), ")"));
}

// `craig_bampton`, `residual_flexibility` and `basis` of a mode set: interfaces
// that exist and that the set's boundary leaves free (static shapes of a DOF
// the set already fixes would be zero), DOF names known and given once.
void component_modes(const Spec& s, const YAML::Node& m, const std::string& w, const ComponentSpec& spec,
                     ModeSetSpec& ms) {
  static const char* kDofNames[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  auto declared_free = [&](const YAML::Node& at, const std::string& iname, const std::string& field) {
    if (!has_interface(spec, iname))
      s.fail(at, msg(w, ".", field, ": '", iname, "' is not a declared interface (expected one of: ",
                     join_names(spec.interfaces, [](const InterfaceSpec& i) { return i.name; }), ")"));
    for (const auto& [name, b] : ms.boundary)
      if (name == iname && b.condition != "free")
        s.fail(at, msg(w, ".", field, ": interface '", iname, "' is ", b.condition,
                       " in this set's boundary; expected an interface the boundary leaves free (static shapes of ",
                       "DOFs the set already fixes are zero)"));
  };
  if (const YAML::Node c = m["craig_bampton"]) {
    if (!c.IsMap() || c.size() == 0)
      s.fail(c, msg(w, ".craig_bampton: expected a map interface: all | [ux, uy, uz, rx, ry, rz], found '", Spec::dump(c),
                    "'"));
    for (const auto& kv : c) {
      const std::string iname = s.key(kv.first, w + ".craig_bampton");
      declared_free(kv.first, iname, "craig_bampton");
      const std::string wi = w + ".craig_bampton." + iname;
      ConstraintModeSpec cm;
      cm.interface = iname;
      if (kv.second.IsScalar() && kv.second.Scalar() == "all") {
        cm.dofs = {0, 1, 2, 3, 4, 5};
      } else if (kv.second.IsSequence() && kv.second.size() > 0) {
        for (const auto& d : kv.second) {
          const std::string name = d.IsScalar() ? d.Scalar() : Spec::dump(d);
          const int k = static_cast<int>(std::find(kDofNames, kDofNames + 6, name) - kDofNames);
          if (k == 6) s.fail(d, msg(wi, ": expected DOF names ux, uy, uz, rx, ry, rz, found '", name, "'"));
          if (std::find(cm.dofs.begin(), cm.dofs.end(), k) != cm.dofs.end())
            s.fail(d, msg(wi, ": DOF '", name, "' is given twice; expected each DOF once"));
          cm.dofs.push_back(k);
        }
        std::sort(cm.dofs.begin(), cm.dofs.end());
      } else {
        s.fail(kv.second, msg(wi, ": expected all or a non-empty list of DOFs [ux, uy, uz, rx, ry, rz], found '",
                              Spec::dump(kv.second), "'"));
      }
      ms.craig_bampton.push_back(cm);
    }
  }
  if (const YAML::Node r = m["residual_flexibility"]) {
    if (m["craig_bampton"])
      s.fail(r, msg(w, ": expected either craig_bampton (fixed-interface modes) or residual_flexibility ",
                    "(free-interface modes), found both"));
    if (!r.IsSequence() || r.size() == 0)
      s.fail(r, msg(w, ".residual_flexibility: expected a non-empty list of interfaces, found '", Spec::dump(r), "'"));
    for (const auto& e : r) {
      const std::string iname = s.text(e, w + ".residual_flexibility");
      declared_free(e, iname, "residual_flexibility");
      if (std::find(ms.residual_flexibility.begin(), ms.residual_flexibility.end(), iname) !=
          ms.residual_flexibility.end())
        s.fail(e, msg(w, ".residual_flexibility: interface '", iname, "' is given twice; expected each once"));
      ms.residual_flexibility.push_back(iname);
    }
  }
  if (const YAML::Node b = m["basis"]) {
    const std::string v = s.text(b, w + ".basis");
    if (v != "orthogonal" && v != "raw")
      s.fail(b, msg(w, ".basis: expected orthogonal or raw, found '", v, "'"));
    if (!m["craig_bampton"] && !m["residual_flexibility"])
      s.fail(b, msg(w, ".basis: applies to craig_bampton or residual_flexibility sets; this set has neither"));
    ms.raw_basis = v == "raw";
  }
}

ComponentSpec read_component_spec(const std::string& path) {
  // `include: FILE`: FILE's text goes first so that its anchors are defined.
  std::string included, included_text;
  int included_lines = 0;
  const std::string text = core::read_text_file(path, "component spec");
  {
    const std::string inc = include_line(text);
    if (!inc.empty()) {
      included = (std::filesystem::path(path).parent_path() / inc).string();
      try {
        included_text = core::read_text_file(included, "file");
      } catch (const InputError& e) {
        throw InputError(msg(path, ": include: cannot open ", e.what()));
      }
      if (included_text.empty())
        throw InputError(msg(path, ": include: '", included, "' is empty"));
      if (!include_line(included_text).empty())
        throw InputError(msg(included, ": an included file cannot include another (found 'include:')"));
      if (included_text.back() != '\n') included_text += '\n';
      included_lines = static_cast<int>(std::count(included_text.begin(), included_text.end(), '\n'));
    }
  }
  const Spec s = included.empty() ? Spec(path) : Spec(path, included, included_lines);
  if (!included.empty()) {
    // The include alone first, so that a field it may not hold is named as such
    // (not as a duplicate of the spec's own field).
    core::refuse_duplicate_keys(included_text, [&](int line0) { return s.at_line(line0); });
    try {
      const YAML::Node inc = YAML::Load(included_text);
      if (inc.IsMap())
        for (const auto& kv : inc)
          if (!kv.first.IsScalar() || kv.first.Scalar() != "definitions")
            s.fail(kv.first, msg("an included file may hold only 'definitions', found '", Spec::dump(kv.first), "'"));
    } catch (const YAML::Exception&) {
      // its syntax errors are reported below, with the spec's lines
    }
  }
  const YAML::Node root = s.load(included_text + text);
  ComponentSpec spec;
  spec.path = path;
  if (!included.empty()) spec.sources.push_back(included);
  s.only(root, "the component spec",
         {"body", "units", "mesh", "mesh_options", "mass_matrix", "eigen_backend", "materials", "sets", "masses", "rigid_links",
          "node_sets", "interfaces", "mode_sets", "include", "definitions"});
  // (Both giving `definitions` is a duplicate key, refused by s.load.)
  if (!included.empty())
    for (const auto& kv : root)
      if (s.from_included(kv.first) && kv.first.Scalar() != "definitions")
        s.fail(kv.first, msg("an included file may hold only 'definitions', found '", kv.first.Scalar(), "'"));
  // The body and set names make the output file names <body>.<set>.h5.
  spec.body = s.file_name_part(s.required(root, "body", "the component spec"), "body");
  spec.units = s.text(s.required(root, "units", "the component spec"), "units");
  s.check(root["units"], [&] { return core::require_known_units(spec.units, "units"); });
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  read_mesh_field(s, s.required(root, "mesh", "the component spec"), dir, spec);
  const bool deck = spec.mesh_format != fem::MeshFormat::Gmsh;
  for (const char* field : {"materials", "sets", "mesh_options", "node_sets"})
    if (deck && root[field])
      s.fail(root[field], msg(field, ": the deck ", spec.mesh_path, " defines the materials, sections and sets; ",
                              "expected no '", field, "' in the spec (see fem/fe_deck.hpp)"));
  if (const YAML::Node mo = root["mesh_options"]) {
    s.only(mo, "mesh_options", {"element_size", "recombine", "parameters"});
    if (mo["element_size"]) {
      spec.mesh_options.element_size = s.positive(mo["element_size"], "mesh_options.element_size");
      spec.mesh_options.element_size_origin = s.at(mo["element_size"]);
    }
    if (mo["recombine"]) spec.mesh_options.recombine = s.flag(mo["recombine"], "mesh_options.recombine");
    if (const YAML::Node p = mo["parameters"]) {
      if (!p.IsMap()) s.fail(p, "mesh_options.parameters: expected a map name: value");
      // gmsh takes these as they are (a NaN or 1e300 crashed it inside meshing), so
      // each is checked here: finite and of a sane size; a name n_* is a count.
      for (const auto& kv : p) {
        const std::string name = s.key(kv.first, "mesh_options.parameters");
        const std::string w = "mesh_options.parameters." + name;
        const double v = s.number(kv.second, w);
        if (name.rfind("n_", 0) == 0) {
          s.check(kv.second, [&] {
            core::check_limit(static_cast<double>(core::require_count(v, 1, 1000000000L, w)), core::kMaxElements, w);
          });
        } else if (!(std::abs(v) <= kMaxMeshParameter)) {
          s.fail(kv.second, msg(w, ": expected a finite number of magnitude at most ", kMaxMeshParameter,
                                " (gmsh would mesh with it), got ", v));
        }
        spec.mesh_options.parameters[name] = v;
      }
    }
  }
  if (const YAML::Node mm = root["mass_matrix"])
    if (s.one_of(mm, "mass_matrix", "consistent", "lumped") == "lumped") spec.mass = fem::MassFormulation::Lumped;
  if (const YAML::Node eb = root["eigen_backend"]) spec.eigen_backend = s.one_of(eb, "eigen_backend", "cholmod", "slepc");

  // Materials.
  std::map<std::string, fem::Material> materials;
  const YAML::Node mats = deck ? YAML::Node(YAML::NodeType::Map) : s.required(root, "materials", "the component spec");
  if (!mats.IsMap()) s.fail(mats, "materials: expected a map name: {E, nu, density}");
  for (const auto& kv : mats) {
    const auto [name, what] = s.entry(kv.first, kv.second, "materials", "material", {"E", "nu", "density"});
    fem::Material m;
    m.name = name;
    m.E = s.positive(s.required(kv.second, "E", what), what + ".E");
    m.nu = s.number(s.required(kv.second, "nu", what), what + ".nu");
    if (!(m.nu > -1 && m.nu < 0.5)) s.fail(kv.second["nu"], msg(what, ".nu: expected -1 < nu < 0.5, got ", m.nu));
    m.rho = s.positive(s.required(kv.second, "density", what), what + ".density");
    materials[name] = m;
  }

  // Element sets by Physical group.
  const YAML::Node sets = deck ? YAML::Node(YAML::NodeType::Map) : s.required(root, "sets", "the component spec");
  if (!sets.IsMap()) s.fail(sets, "sets: expected a map group: {material, beam|shell}");
  for (const auto& kv : sets) {
    const auto [group, what] = s.entry(kv.first, kv.second, "sets", "set", {"material", "beam", "shell"});
    const std::string mname = s.text(s.required(kv.second, "material", what), what + ".material");
    if (!materials.count(mname)) s.fail(kv.second["material"], msg(what, ": unknown material '", mname, "'"));
    const fem::Material& mat = materials[mname];
    if (kv.second["beam"] && kv.second["shell"]) s.fail(kv.second, what + ": give beam or shell, not both");
    if (kv.second["beam"]) {
      spec.recipe.beams.push_back({group, mat, beam_section(s, kv.second["beam"], what + ".beam", mat.nu)});
    } else if (kv.second["shell"]) {
      const YAML::Node sh = kv.second["shell"];
      s.only(sh, what + ".shell", {"thickness", "element"});
      fem::ShellFormulation form = fem::ShellFormulation::Mitc4;
      if (const YAML::Node el = sh["element"])
        if (s.one_of(el, what + ".shell.element", "mitc4", "mitc9") == "mitc9") form = fem::ShellFormulation::Mitc9;
      if (!spec.recipe.shells.empty() && spec.recipe.shells.front().formulation != form)
        s.fail(sh, msg(what, ".shell.element: every shell set of one mesh must use the same element (set '",
                       spec.recipe.shells.front().group, "' uses the other one); gmsh meshes at one order"));
      spec.recipe.shells.push_back(
          {group, mat, s.positive(s.required(sh, "thickness", what), what + ".shell.thickness"), form});
      if (form == fem::ShellFormulation::Mitc9) spec.mesh_options.element_order = 2;
    } else {
      s.fail(kv.second, what + ": missing field 'beam' or 'shell'");
    }
  }

  if (const YAML::Node ms = root["masses"]) {
    if (!ms.IsSequence()) s.fail(ms, "masses: expected a list");
    for (const auto& m : ms) {
      const auto [name, w] = s.named(m, "concentrated mass", {"name", "node", "mass", "inertia", "offset"});
      fem::ConcentratedMassRecipe r;
      r.name = name;
      r.node = s.node_ref(s.required(m, "node", w), w + ".node");
      r.mass = s.positive(s.required(m, "mass", w), w + ".mass");
      if (m["inertia"]) r.inertia = s.inertia(m["inertia"], w + ".inertia");
      if (m["offset"]) r.offset = s.vec3(m["offset"], w + ".offset");
      spec.recipe.masses.push_back(r);
    }
  }
  if (const YAML::Node rl = root["rigid_links"]) {
    if (!rl.IsSequence()) s.fail(rl, "rigid_links: expected a list");
    for (const auto& l : rl) {
      const auto [name, w] = s.named(l, "rigid link", {"name", "reference", "nodes"});
      fem::RigidLinkRecipe r;
      r.name = name;
      r.reference = s.node_ref(s.required(l, "reference", w), w + ".reference");
      r.dependents_group = s.text(s.required(l, "nodes", w), w + ".nodes");
      spec.recipe.rigid_links.push_back(r);
    }
  }
  if (const YAML::Node ns = root["node_sets"]) {
    if (!ns.IsSequence()) s.fail(ns, "node_sets: expected a list of group names");
    for (const auto& g : ns) spec.recipe.node_set_groups.push_back(s.text(g, "node_sets"));
  }

  // Interfaces.
  const YAML::Node ifs = s.required(root, "interfaces", "the component spec");
  if (!ifs.IsSequence() || ifs.size() == 0) s.fail(ifs, "interfaces: expected a list with one inboard interface");
  int inboard = 0;
  for (const auto& i : ifs) {
    const auto [name, w] = s.named(i, "interface", {"name", "node", "role", "joint"});
    InterfaceSpec is;
    is.at = s.at(i);
    is.name = name;
    is.node = s.node_ref(s.required(i, "node", w), w + ".node");
    is.role = s.one_of(s.required(i, "role", w), w + ".role", "inboard", "outboard");
    inboard += is.role == "inboard";
    if (const YAML::Node j = i["joint"]) {
      s.only(j, w + ".joint", {"type", "axis", "axes"});
      is.joint.type = s.text(s.required(j, "type", w + ".joint"), w + ".joint.type");
      static const std::set<std::string> types{"free", "fixed", "locked", "revolute", "spherical", "unspecified"};
      if (!types.count(is.joint.type))
        s.fail(j["type"], msg(w, ".joint.type: expected free, fixed, locked, revolute or spherical, got '",
                              is.joint.type, "'"));
      if (j["axis"]) is.joint.axes.push_back(s.axis(j["axis"], w + ".joint.axis"));
      if (is.joint.type == "revolute" && is.joint.axes.empty())
        s.fail(j, w + ".joint: a revolute joint needs an axis");
    }
    for (const auto& other : spec.interfaces) {
      if (other.name == is.name) s.fail(i, msg("interface '", is.name, "' is declared twice"));
      const bool same_node = other.node.group.empty() ? other.node.node_id == is.node.node_id && is.node.group.empty()
                                                      : other.node.group == is.node.group;
      if (same_node)
        s.fail(i["node"], msg(w, ".node: the node of interface '", other.name, "' (", other.at,
                              "); two interfaces cannot share a node (expected a different node, found the same)"));
    }
    spec.interfaces.push_back(is);
  }
  if (inboard != 1)
    s.fail(ifs, msg("interfaces: expected exactly one with role inboard (the body frame origin q), found ", inboard));

  // Mode sets.
  const YAML::Node sets_node = s.required(root, "mode_sets", "the component spec");
  if (!sets_node.IsSequence() || sets_node.size() == 0) s.fail(sets_node, "mode_sets: expected a non-empty list");
  for (const auto& m : sets_node) {
    s.only(m, "mode set", {"name", "boundary", "augmentation", "modes", "cutoff_hz", "damping", "geometric_stiffness",
                           "craig_bampton", "residual_flexibility", "basis", "spc"});
    ModeSetSpec ms;
    ms.at = s.at(m);
    ms.name = s.file_name_part(s.required(m, "name", "mode set"), "mode set.name");
    const std::string w = "mode set '" + ms.name + "'";
    for (const auto& other : spec.mode_sets)
      if (other.name == ms.name) s.fail(m, w + " is declared twice");
    if (const YAML::Node b = m["boundary"]) {
      if (!b.IsMap()) s.fail(b, w + ".boundary: expected a map interface: condition");
      for (const auto& kv : b) {
        const std::string iname = s.key(kv.first, w + ".boundary");
        if (!has_interface(spec, iname)) s.fail(kv.first, msg(w, ".boundary: '", iname, "' is not a declared interface"));
        ms.boundary.emplace_back(iname, boundary(s, kv.second, w + ".boundary." + iname));
      }
    }
    if (const YAML::Node a = m["augmentation"]) {
      if (!a.IsMap()) s.fail(a, w + ".augmentation: expected a map interface: {mass, inertia, offset} or {matrix}");
      for (const auto& kv : a) {
        const std::string iname = s.key(kv.first, w + ".augmentation");
        if (!has_interface(spec, iname))
          s.fail(kv.first, msg(w, ".augmentation: '", iname, "' is not a declared interface"));
        if (spec.inboard().name == iname)
          s.fail(kv.first, msg(w, ".augmentation: '", iname, "' is the inboard interface q; augmentation stands for ",
                               "the outboard bodies and belongs at an outboard interface (expected one of the ",
                               "outboard interfaces, found the inboard one)"));
        ms.augmentation.push_back(augmentation(s, kv.second, iname, w + ".augmentation." + iname, spec.sources));
      }
    }
    if (m["modes"]) {
      const long n = s.integer(m["modes"], w + ".modes");
      if (n <= 0 || n > std::numeric_limits<int>::max())
        s.fail(m["modes"], msg(w, ".modes: expected a count > 0, got ", n));
      ms.num_modes = static_cast<int>(n);
    }
    if (m["cutoff_hz"]) ms.cutoff_hz = s.positive(m["cutoff_hz"], w + ".cutoff_hz");
    if (ms.num_modes == 0 && ms.cutoff_hz == 0) s.fail(m, w + ": give modes (a count) or cutoff_hz (or both)");
    if (const YAML::Node d = m["damping"]) {
      ms.damping = s.numbers(d, w + ".damping");
      for (double z : ms.damping)
        if (!(z >= 0 && z < 1)) s.fail(d, msg(w, ".damping: ratios must lie in [0, 1), got ", z));
    }
    if (const YAML::Node g = m["geometric_stiffness"]) ms.geometric_stiffness = s.flag(g, w + ".geometric_stiffness");
    if (const YAML::Node c = m["spc"]) {
      if (!deck) s.fail(c, w + ".spc: constraint sets come from a NASTRAN or Abaqus deck; this spec's mesh is gmsh's");
      ms.spc = s.text(c, w + ".spc");
    }
    component_modes(s, m, w, spec, ms);
    spec.mode_sets.push_back(ms);
  }
  return spec;
}

std::string source_sha256(const ComponentSpec& spec) {
  // The hash of the files' bytes one after the other.
  std::vector<std::string> files{spec.path, spec.mesh_path};
  files.insert(files.end(), spec.sources.begin(), spec.sources.end());
  std::string bytes;
  for (const std::string& file : files) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(msg(file, ": cannot open (needed for the source hash)"));
    bytes.append(std::istreambuf_iterator<char>(in), {});
  }
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  FMBD_CHECK(EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr) == 1);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned i = 0; i < len; ++i) {
    out += hex[md[i] >> 4];
    out += hex[md[i] & 15];
  }
  return out;
}

}  // namespace fmbd::modes
