#include "modes/modal_layout.hpp"

#include <Eigen/Core>

#include "core/errors.hpp"

namespace fmbd::modes::layout {

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Kind = GeometricStiffnessCase::Kind;

// Every kind, in the order messages list them: its attribute text and the
// prefix of its case names (after "<interface>:" for the interface kinds).
struct KindNames {
  Kind kind;
  const char* text;
  const char* prefix;
};
constexpr KindNames kKinds[] = {{Kind::AngularVelocityProduct, "angular_velocity_product", "omega_"},
                                {Kind::AngularAcceleration, "angular_acceleration", "alpha_"},
                                {Kind::LinearAcceleration, "linear_acceleration", "accel_"},
                                {Kind::InterfaceForce, "interface_force", "force_"},
                                {Kind::InterfaceMoment, "interface_moment", "moment_"}};

bool standard_root_attribute(const std::string& name) {
  if (name == "format" || name == "version") return true;
  for (const auto& [text, member] : kRootTexts)
    if (name == text) return true;
  return false;
}

std::string join_list(const std::vector<std::string>& names, char separator) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : std::string(1, separator)) + name;
  return text;
}

std::vector<std::string> split_list(const std::string& text, char separator) {
  std::vector<std::string> names;
  if (text.empty()) return names;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    names.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return names;
    start = end + 1;
  }
}

std::vector<double> row_major(const MatrixXd& a) {
  std::vector<double> values(static_cast<std::size_t>(a.size()));
  Eigen::Map<RowMajorMatrix>(values.data(), a.rows(), a.cols()) = a;
  return values;
}

MatrixXd from_row_major(const std::vector<double>& values, Eigen::Index rows, Eigen::Index cols,
                        std::size_t offset) {
  return Eigen::Map<const RowMajorMatrix>(values.data() + offset, rows, cols);
}

std::string index_text(const h5::Shape& shape, std::size_t flat) {
  if (shape.empty()) return "";
  std::vector<std::string> index(shape.size());
  for (std::size_t d = shape.size(); d-- > 0;) {
    index[d] = std::to_string(flat % shape[d]);
    flat /= shape[d];
  }
  return msg("[", join_list(index, ','), "]");
}

const char* kind_text(GeometricStiffnessCase::Kind kind) {
  for (const KindNames& k : kKinds)
    if (k.kind == kind) return k.text;
  return "?";
}

bool kind_from_text(const std::string& text, GeometricStiffnessCase::Kind& kind) {
  for (const KindNames& k : kKinds)
    if (text == k.text) {
      kind = k.kind;
      return true;
    }
  return false;
}

std::string kind_texts() {
  return join_names(kKinds, [](const KindNames& k) { return k.text; });
}

namespace {
char axis_letter(int a) { return a >= 0 && a < 3 ? "xyz"[a] : '?'; }
}  // namespace

std::string axes_text(const GeometricStiffnessCase& c) {
  std::string axes(1, axis_letter(c.a));
  if (c.kind == GeometricStiffnessCase::Kind::AngularVelocityProduct) axes += axis_letter(c.b);
  return axes;
}

std::string case_name(const GeometricStiffnessCase& c) {
  const bool at_interface = c.kind == Kind::InterfaceForce || c.kind == Kind::InterfaceMoment;
  for (const KindNames& k : kKinds)
    if (k.kind == c.kind) return (at_interface ? c.interface + ":" : std::string()) + k.prefix + axes_text(c);
  return "?";
}

namespace {

void append(std::vector<double>& out, const MatrixXd& a) {
  const std::vector<double> flat = row_major(a);
  out.insert(out.end(), flat.begin(), flat.end());
}

// [n,3] from a list of 3-vectors (pin axes).
Array vectors(const std::string& path, const std::vector<Vec3>& list) {
  Array array{path, {list.size(), 3}, {}};
  for (const Vec3& v : list) append(array.values, v.transpose());
  return array;
}

// NM = 0 data may leave per-mode matrices 0x0; the file still says [0,3].
Array modes_by(const std::string& path, const MatrixXd& a, hsize_t nm, hsize_t cols) {
  return Array{path, {nm, cols}, row_major(a)};
}

}  // namespace

std::vector<Array> float_arrays(const ModalData& data) {
  const auto nm = static_cast<hsize_t>(data.num_modes());
  std::vector<Array> arrays;
  arrays.push_back({"/rigid/mass", {}, {data.mass}});
  arrays.push_back({"/rigid/r_qc", {3}, row_major(data.r_qc)});
  arrays.push_back({"/rigid/I_q", {3, 3}, row_major(data.I_q)});

  arrays.push_back({"/modes/frequency_hz", {nm}, row_major(data.frequency_hz)});
  arrays.push_back(modes_by("/modes/modal_mass", data.modal_mass, nm, nm));
  arrays.push_back(modes_by("/modes/modal_stiffness", data.modal_stiffness, nm, nm));
  arrays.push_back(modes_by("/modes/modal_damping", data.modal_damping, nm, nm));

  arrays.push_back(modes_by("/zeroth/alpha", data.alpha, nm, 3));
  arrays.push_back(modes_by("/zeroth/h", data.h, nm, 3));

  Array M{"/first/M", {nm, 3, 3}, {}};
  for (const Mat3& Mi : data.M) append(M.values, Mi);
  arrays.push_back(std::move(M));
  Array Y{"/first/Y", {nm, nm, 3}, {}};
  for (const auto& row : data.Y)
    for (const Vec3& Yik : row) append(Y.values, Yik.transpose());
  arrays.push_back(std::move(Y));
  Array P{"/second/P", {nm, nm, 3, 3}, {}};
  for (const auto& row : data.P)
    for (const Mat3& Pik : row) append(P.values, Pik);
  arrays.push_back(std::move(P));

  for (const Interface& f : data.interfaces) {
    const std::string group = "/interfaces/" + f.name;
    arrays.push_back({group + "/position", {3}, row_major(f.position)});
    arrays.push_back(modes_by(group + "/phi", f.phi, nm, 3));
    arrays.push_back(modes_by(group + "/phi_rot", f.phi_rot, nm, 3));
  }
  for (const BoundaryRecord& b : data.boundary) {
    const std::string group = "/boundary/" + b.interface;
    arrays.push_back(vectors(group + "/free_rotations", b.free_rotations));
    arrays.push_back(vectors(group + "/free_translations", b.free_translations));
    arrays.push_back({group + "/augmentation", {6, 6}, row_major(b.augmentation)});
  }

  for (const GeometricStiffnessCase& c : data.geometric_stiffness)
    arrays.push_back(modes_by("/geometric_stiffness/" + c.name, c.K, nm, nm));

  if (data.mesh_nodes.rows() > 0) {
    const auto nn = static_cast<hsize_t>(data.mesh_nodes.rows());
    arrays.push_back({"/mesh/nodes", {nn, 3}, row_major(data.mesh_nodes)});
    if (!data.mesh_shapes.empty()) {
      Array shapes{"/mesh/shapes", {nm, nn, 6}, {}};
      for (const MatrixXd& shape : data.mesh_shapes) append(shapes.values, shape);
      arrays.push_back(std::move(shapes));
    }
  }
  return arrays;
}

}  // namespace fmbd::modes::layout
