// write_modal_file / read_modal_file: the one writer and reader of the modal
// file (../shared/spec/modal-file.md). The flat row-major layout lives in
// modal_layout.cpp, the checks in modal_validate.cpp.
#include "modes/modal_file.hpp"

#include "core/files.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

#include "core/errors.hpp"
#include "core/hdf5_io.hpp"
#include "modes/modal_layout.hpp"

namespace fmbd::modes {

namespace {

namespace fs = std::filesystem;
using h5::Group;
using h5::Shape;

const char* const kRotaryAttribute = "includes_rotary_terms";  // on /first and /second

// ---------------------------------------------------------------- writing

void write_contents(const Group& root, const ModalData& d) {
  root.write_string_attribute("format", d.format);
  root.write_long_attribute("version", d.version);
  for (const auto& [name, member] : layout::kRootTexts) root.write_string_attribute(name, d.*member);
  for (const auto& [name, value] : d.attributes) root.write_string_attribute(name, value);

  // Groups by full path; interfaces and boundary keep the order written.
  std::map<std::string, Group> groups;
  auto make = [&](const std::string& path, const Group& parent, const std::string& name,
                  bool track_order = false) -> const Group& {
    return groups.emplace(path, parent.create_group(name, track_order)).first->second;
  };
  for (const char* name : {"rigid", "modes", "zeroth", "first", "second"})
    make(std::string("/") + name, root, name);
  const Group& interfaces = make("/interfaces", root, "interfaces", true);
  for (const Interface& f : d.interfaces) {
    const Group& g = make("/interfaces/" + f.name, interfaces, f.name);
    g.write_string_attribute("role", f.role);
    g.write_long("node", f.node);
  }
  const Group& boundary = make("/boundary", root, "boundary", true);
  for (const BoundaryRecord& b : d.boundary) {
    const Group& g = make("/boundary/" + b.interface, boundary, b.interface);
    g.write_string_attribute("condition", b.condition);
    g.write_long_attribute("augmented", b.augmented ? 1 : 0);
  }
  if (!d.geometric_stiffness.empty()) {
    const Group& g = make("/geometric_stiffness", root, "geometric_stiffness", true);
    std::vector<std::string> names;
    for (const GeometricStiffnessCase& c : d.geometric_stiffness) names.push_back(c.name);
    g.write_string_attribute("load_cases", layout::join_list(names, ','));
    g.write_string_attribute("relief", d.geometric_stiffness_relief);
  }
  if (d.mesh_nodes.rows() > 0) make("/mesh", root, "mesh");
  groups.at("/first").write_long_attribute(kRotaryAttribute, d.first_includes_rotary ? 1 : 0);
  groups.at("/second").write_long_attribute(kRotaryAttribute, d.second_includes_rotary ? 1 : 0);

  for (const layout::Array& a : layout::float_arrays(d)) {
    const auto slash = a.path.rfind('/');
    groups.at(a.path.substr(0, slash)).write_doubles(a.path.substr(slash + 1), a.values, a.shape);
  }
  for (const GeometricStiffnessCase& c : d.geometric_stiffness) {
    const Group set = groups.at("/geometric_stiffness").open_object(c.name);
    set.write_string_attribute("kind", layout::kind_text(c.kind));
    set.write_string_attribute("axes", layout::axes_text(c));
    if (!c.interface.empty()) set.write_string_attribute("interface", c.interface);  // interface cases only (validated)
  }
}

void check_folder(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
  std::error_code error;
  if (!fs::exists(folder, error))
    throw InputError(msg("cannot write modal file ", path, ": folder ", folder.string(), " does not exist"));
  if (!fs::is_directory(folder, error))
    throw InputError(msg("cannot write modal file ", path, ": ", folder.string(), " is not a folder"));
  if (::access(folder.c_str(), W_OK) != 0)
    throw InputError(msg("cannot write modal file ", path, ": folder ", folder.string(), " is not writable"));
}

// ---------------------------------------------------------------- reading

Vec3 vec3_at(const std::vector<double>& values, std::size_t offset) {
  return Eigen::Map<const Vec3>(values.data() + offset);
}

// Reads `name` of shape [k,3] (any k) as a list of 3-vectors.
std::vector<Vec3> read_vectors(const Group& g, const std::string& name) {
  Shape shape;
  const std::vector<double> values = g.read_doubles_any(name, shape);
  if (shape.size() != 2 || shape[1] != 3)
    throw InputError(msg(g.where(), ": dataset ", g.child_path(name),
                         ": expected shape [k,3], found ", h5::shape_text(shape)));
  std::vector<Vec3> list(shape[0]);
  for (std::size_t k = 0; k < list.size(); ++k) list[k] = vec3_at(values, 3 * k);
  return list;
}

MatrixXd read_matrix(const Group& g, const std::string& name, hsize_t rows, hsize_t cols) {
  return layout::from_row_major(g.read_doubles(name, {rows, cols}), rows, cols);
}

bool read_flag(const Group& g, const std::string& name) {
  const long value = g.read_long_attribute(name);
  if (value != 0 && value != 1)
    throw InputError(msg(g.where(), ": attribute '", name, "' on ", g.path(), ": expected 0 or 1, found ", value));
  return value == 1;
}

void read_header(const Group& root, ModalData& d) {
  if (!root.has_attribute("format"))
    throw InputError(msg(root.where(), ": root attribute format: missing; not a modal file (expected format '",
                         kModalFormat, "')"));
  d.format = root.read_string_attribute("format");
  if (d.format != kModalFormat)
    throw InputError(msg(root.where(), ": root attribute format: expected '", kModalFormat, "', found '",
                         d.format, "'"));
  const long version = root.read_long_attribute("version");
  if (version != kModalVersion)
    throw InputError(msg(root.where(), ": root attribute version: format version ", version,
                         ", this reader reads version ", kModalVersion));
  d.version = static_cast<int>(version);
  for (const auto& [name, member] : layout::kRootTexts) d.*member = root.read_string_attribute(name);
  for (const std::string& name : root.attribute_names())
    if (!layout::standard_root_attribute(name) && root.attribute_is_string(name))
      d.attributes[name] = root.read_string_attribute(name);
}

// /geometric_stiffness: the cases in the order of attribute load_cases. Names,
// shapes, symmetry and the consistency of the attributes with the names are
// checked by validate_modal_data.
void read_geometric_stiffness(const Group& root, hsize_t nm, ModalData& d) {
  using Kind = GeometricStiffnessCase::Kind;
  const Group g = root.open_group("geometric_stiffness");
  d.geometric_stiffness_relief = g.read_string_attribute("relief");
  const std::vector<std::string> names = layout::split_list(g.read_string_attribute("load_cases"), ',');
  const std::set<std::string> listed(names.begin(), names.end());
  for (const std::string& child : g.child_names())
    if (!listed.count(child))
      throw InputError(msg(root.where(), ": dataset ", g.child_path(child),
                           ": not listed in attribute 'load_cases' of /geometric_stiffness (it lists every case)"));
  for (const std::string& name : names) {
    if (name.empty() || !g.has_child(name))
      throw InputError(msg(root.where(), ": dataset ", g.child_path(name), ": listed in attribute 'load_cases' of ",
                           "/geometric_stiffness but missing"));
    GeometricStiffnessCase c;
    c.name = name;
    const Shape shape = g.dataset_shape(name);
    if (shape.size() != 2)
      throw InputError(msg(root.where(), ": dataset ", g.child_path(name), ": expected shape [NM,NM] = [", nm, ",", nm,
                           "], found ", h5::shape_text(shape)));
    // Any 2-d shape is read as found; validate_modal_data names a mismatch with NM.
    c.K = read_matrix(g, name, shape[0], shape[1]);
    const Group set = g.open_object(name);
    const std::string kind = set.read_string_attribute("kind");
    if (!layout::kind_from_text(kind, c.kind))
      throw InputError(msg(root.where(), ": attribute 'kind' on ", set.path(), ": expected one of ",
                           layout::kind_texts(), ", found '", kind, "'"));
    const std::string axes = set.read_string_attribute("axes");
    const std::size_t want = c.kind == Kind::AngularVelocityProduct ? 2 : 1;
    auto axis = [](char ch) { return ch == 'x' ? 0 : ch == 'y' ? 1 : ch == 'z' ? 2 : -1; };
    const bool letters = axes.size() == want && axis(axes[0]) >= 0 && (want == 1 || axis(axes[1]) >= 0);
    if (!letters || (want == 2 && axis(axes[0]) > axis(axes[1])))
      throw InputError(msg(root.where(), ": attribute 'axes' on ", set.path(), ": expected ",
                           want == 2 ? "two of x, y, z in order (xx, xy, ..., zz) for kind " : "x, y or z for kind ",
                           kind, ", found '", axes, "'"));
    c.a = axis(axes[0]);
    c.b = want == 2 ? axis(axes[1]) : 0;
    if (c.kind == Kind::InterfaceForce || c.kind == Kind::InterfaceMoment)
      c.interface = set.read_string_attribute("interface");
    d.geometric_stiffness.push_back(std::move(c));
  }
}

void read_contents(const Group& root, ModalData& d) {
  read_header(root, d);

  const Group modes = root.open_group("modes");
  Shape shape;
  const std::vector<double> frequencies = modes.read_doubles_any("frequency_hz", shape);
  if (shape.size() != 1)
    throw InputError(msg(root.where(), ": dataset /modes/frequency_hz: expected shape [NM], found ",
                         h5::shape_text(shape)));
  const hsize_t nm = shape[0];
  d.frequency_hz = Eigen::Map<const VectorXd>(frequencies.data(), static_cast<Eigen::Index>(nm));
  d.modal_mass = read_matrix(modes, "modal_mass", nm, nm);
  d.modal_stiffness = read_matrix(modes, "modal_stiffness", nm, nm);
  d.modal_damping = read_matrix(modes, "modal_damping", nm, nm);

  const Group rigid = root.open_group("rigid");
  d.mass = rigid.read_doubles("mass", {})[0];
  d.r_qc = vec3_at(rigid.read_doubles("r_qc", {3}), 0);
  d.I_q = read_matrix(rigid, "I_q", 3, 3);

  const Group zeroth = root.open_group("zeroth");
  d.alpha = read_matrix(zeroth, "alpha", nm, 3);
  d.h = read_matrix(zeroth, "h", nm, 3);

  const Group first = root.open_group("first");
  d.first_includes_rotary = read_flag(first, kRotaryAttribute);
  const std::vector<double> M = first.read_doubles("M", {nm, 3, 3});
  d.M.assign(nm, Mat3::Zero());
  for (std::size_t i = 0; i < nm; ++i) d.M[i] = layout::from_row_major(M, 3, 3, 9 * i);
  const std::vector<double> Y = first.read_doubles("Y", {nm, nm, 3});
  d.Y.assign(nm, std::vector<Vec3>(nm, Vec3::Zero()));
  for (std::size_t i = 0; i < nm; ++i)
    for (std::size_t k = 0; k < nm; ++k) d.Y[i][k] = vec3_at(Y, 3 * (nm * i + k));

  const Group second = root.open_group("second");
  d.second_includes_rotary = read_flag(second, kRotaryAttribute);
  const std::vector<double> P = second.read_doubles("P", {nm, nm, 3, 3});
  d.P.assign(nm, std::vector<Mat3>(nm, Mat3::Zero()));
  for (std::size_t i = 0; i < nm; ++i)
    for (std::size_t k = 0; k < nm; ++k) d.P[i][k] = layout::from_row_major(P, 3, 3, 9 * (nm * i + k));

  const Group interfaces = root.open_group("interfaces");
  for (const std::string& name : interfaces.child_names()) {
    const Group g = interfaces.open_group(name);
    // Braced initialisers run left to right: read in the order the file is checked.
    d.interfaces.push_back({.name = name,
                            .role = g.read_string_attribute("role"),
                            .node = g.read_long("node"),
                            .position = vec3_at(g.read_doubles("position", {3}), 0),
                            .phi = read_matrix(g, "phi", nm, 3),
                            .phi_rot = read_matrix(g, "phi_rot", nm, 3)});
  }

  const Group boundary = root.open_group("boundary");
  for (const std::string& name : boundary.child_names()) {
    const Group g = boundary.open_group(name);
    BoundaryRecord b;
    b.interface = name;
    b.condition = g.read_string_attribute("condition");
    b.augmented = read_flag(g, "augmented");
    b.free_rotations = read_vectors(g, "free_rotations");
    b.free_translations = read_vectors(g, "free_translations");
    b.augmentation = read_matrix(g, "augmentation", 6, 6);
    d.boundary.push_back(std::move(b));
  }

  if (root.has_child("geometric_stiffness")) read_geometric_stiffness(root, nm, d);

  if (root.has_child("mesh")) {
    const Group mesh = root.open_group("mesh");
    Shape node_shape = mesh.dataset_shape("nodes");
    if (node_shape.size() != 2 || node_shape[1] != 3)
      throw InputError(msg(root.where(), ": dataset /mesh/nodes: expected shape [NN,3], found ",
                           h5::shape_text(node_shape)));
    const hsize_t nn = node_shape[0];
    d.mesh_nodes = read_matrix(mesh, "nodes", nn, 3);
    if (mesh.has_child("shapes")) {
      const std::vector<double> shapes = mesh.read_doubles("shapes", {nm, nn, 6});
      for (std::size_t i = 0; i < nm; ++i)
        d.mesh_shapes.push_back(layout::from_row_major(shapes, nn, 6, 6 * nn * i));
    }
  }
}

}  // namespace

void write_modal_file(const std::string& path, const ModalData& data) {
  validate_modal_data(data, msg("cannot write modal file ", path));
  check_folder(path);

  core::write_atomically(path, "cannot write modal file", [&](const std::string& temporary) {
    try {
      Group root = h5::create_file(temporary);
      write_contents(root, data);
      root.close();
    } catch (const InputError& e) {
      throw InputError(msg("cannot write modal file ", path, " (writing ", temporary, "): ", e.what()));
    }
  });
}

ModalData read_modal_file(const std::string& path) { return read_modal_root(h5::open_file(path), path); }

ModalData read_modal_root(const Group& root, const std::string& name) {
  ModalData data;
  read_contents(root, data);
  validate_modal_data(data, "modal file " + name);
  return data;
}

ModalData read_modal_file_image(const std::string& bytes, const std::string& name) {
  return read_modal_root(h5::open_file_image(bytes, name), name);
}

}  // namespace fmbd::modes
