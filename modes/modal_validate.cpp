// validate_modal_data: the reader's rules of ../shared/spec/modal-file.md
// applied to data in memory (the reader calls it after reading; the writer
// before writing, so that it never writes a file the reader refuses).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <set>

#include "core/errors.hpp"
#include "modes/modal_file.hpp"
#include "modes/modal_layout.hpp"

namespace fmbd::modes {

namespace {

using h5::Shape;

/// Relative tolerance of the physics checks (frequencies against stiffness).
constexpr double kPhysicsTolerance = 1e-6;

[[noreturn]] void fail(const std::string& where, const std::string& what,
                       const std::string& problem) {
  throw InputError(msg(where, ": ", what, ": ", problem));
}

Shape shape_of(const MatrixXd& a) {
  return {static_cast<hsize_t>(a.rows()), static_cast<hsize_t>(a.cols())};
}

// Empty per-mode data is accepted for NM = 0 (see modal_file.hpp).
void expect_shape_nm(const std::string& where, const std::string& path, const Shape& found,
                     const Shape& expected, hsize_t nm) {
  if (found == expected) return;
  if (h5::element_count(found) == 0 && h5::element_count(expected) == 0) return;
  fail(where, "dataset " + path,
       msg("expected shape ", h5::shape_text(expected), ", found ", h5::shape_text(found),
           " (NM = ", nm, ", the length of /modes/frequency_hz)"));
}

void check_shapes(const ModalData& d, const std::string& where) {
  const auto nm = static_cast<hsize_t>(d.num_modes());
  auto expect_shape = [&](const std::string& path, const Shape& found, const Shape& expected) {
    expect_shape_nm(where, path, found, expected, nm);
  };
  expect_shape("/modes/modal_mass", shape_of(d.modal_mass), {nm, nm});
  expect_shape("/modes/modal_stiffness", shape_of(d.modal_stiffness), {nm, nm});
  expect_shape("/modes/modal_damping", shape_of(d.modal_damping), {nm, nm});
  expect_shape("/zeroth/alpha", shape_of(d.alpha), {nm, 3});
  expect_shape("/zeroth/h", shape_of(d.h), {nm, 3});
  expect_shape("/first/M", {d.M.size(), 3, 3}, {nm, 3, 3});
  expect_shape("/first/Y", {d.Y.size(), nm, 3}, {nm, nm, 3});
  for (const auto& row : d.Y) expect_shape("/first/Y", {nm, row.size(), 3}, {nm, nm, 3});
  expect_shape("/second/P", {d.P.size(), nm, 3, 3}, {nm, nm, 3, 3});
  for (const auto& row : d.P)
    expect_shape("/second/P", {nm, row.size(), 3, 3}, {nm, nm, 3, 3});
  for (const Interface& f : d.interfaces) {
    expect_shape("/interfaces/" + f.name + "/phi", shape_of(f.phi), {nm, 3});
    expect_shape("/interfaces/" + f.name + "/phi_rot", shape_of(f.phi_rot), {nm, 3});
  }
  if (d.mesh_nodes.rows() == 0) {
    if (!d.mesh_shapes.empty())
      fail(where, "dataset /mesh/shapes", "present without /mesh/nodes");
    return;
  }
  const auto nn = static_cast<hsize_t>(d.mesh_nodes.rows());
  expect_shape("/mesh/nodes", shape_of(d.mesh_nodes), {nn, 3});
  if (d.mesh_shapes.empty()) return;
  expect_shape("/mesh/shapes", {d.mesh_shapes.size(), nn, 6}, {nm, nn, 6});
  for (const MatrixXd& s : d.mesh_shapes) {
    const Shape found{nm, static_cast<hsize_t>(s.rows()), static_cast<hsize_t>(s.cols())};
    expect_shape("/mesh/shapes", found, {nm, nn, 6});
  }
}

void check_finite(const layout::Array& array, const std::string& where) {
  for (std::size_t k = 0; k < array.values.size(); ++k) {
    const double v = array.values[k];
    if (std::isfinite(v)) continue;
    fail(where, "dataset " + array.path,
         msg("entry ", array.shape.empty() ? "(scalar)" : layout::index_text(array.shape, k),
             " is ", std::isnan(v) ? "NaN" : "infinite", "; every number must be finite"));
  }
}

void check_symmetric(const MatrixXd& a, const std::string& path, const std::string& where) {
  if (a.size() == 0) return;
  const double scale = a.cwiseAbs().maxCoeff();
  Eigen::Index r = 0, c = 0;
  const double worst = (a - a.transpose()).cwiseAbs().maxCoeff(&r, &c);
  if (worst <= kSymmetryTolerance * scale) return;
  fail(where, "dataset " + path,
       msg("not symmetric: entry [", r, ",", c, "] = ", a(r, c), " but [", c, ",", r,
           "] = ", a(c, r), " (tolerance ", kSymmetryTolerance, " of the largest entry ", scale,
           ")"));
}

void check_rigid(const ModalData& d, const std::string& where) {
  if (!(d.mass > 0)) fail(where, "dataset /rigid/mass", msg("expected a positive mass, found ", d.mass));
  check_symmetric(d.I_q, "/rigid/I_q", where);
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (d.I_q + d.I_q.transpose()),
                                                Eigen::EigenvaluesOnly);
  const Vec3 lambda = eig.eigenvalues();
  if (!(lambda.minCoeff() > 0))
    fail(where, "dataset /rigid/I_q",
         msg("not positive definite: eigenvalues ", lambda(0), ", ", lambda(1), ", ", lambda(2)));
  if (lambda(2) > (lambda(0) + lambda(1)) * (1 + 1e-9))
    fail(where, "dataset /rigid/I_q",
         msg("principal moments ", lambda(0), ", ", lambda(1), ", ", lambda(2),
             " violate the triangle inequality (expected the largest <= the sum of the other two)"));
}

// The physics a reader can check cheaply (issue 14): frequencies >= 0 and
// ascending, modal mass positive definite, modal stiffness positive
// semi-definite and equal to diag((2 pi f)^2) (modes are mass-normalised over
// the mass they were generated with, M_aug for augmented sets, and the
// augmentation adds no stiffness, so Phi^T K Phi = diag(omega^2) for every set).
void check_modal_physics(const ModalData& d, const std::string& where) {
  const int nm = d.num_modes();
  if (nm == 0) return;
  for (int i = 0; i < nm; ++i) {
    if (!(d.frequency_hz(i) >= 0))
      fail(where, "dataset /modes/frequency_hz",
           msg("entry [", i, "] = ", d.frequency_hz(i), ": expected a frequency >= 0 (elastic modes only)"));
    if (i > 0 && d.frequency_hz(i) < d.frequency_hz(i - 1) * (1 - kPhysicsTolerance))
      fail(where, "dataset /modes/frequency_hz",
           msg("expected ascending frequencies, found entry [", i, "] = ", d.frequency_hz(i), " below entry [", i - 1,
               "] = ", d.frequency_hz(i - 1)));
  }
  const Eigen::LLT<MatrixXd> llt(0.5 * (d.modal_mass + d.modal_mass.transpose()));
  if (llt.info() != Eigen::Success) {
    const Eigen::SelfAdjointEigenSolver<MatrixXd> e(0.5 * (d.modal_mass + d.modal_mass.transpose()),
                                                    Eigen::EigenvaluesOnly);
    Eigen::Index k = 0;
    d.modal_mass.diagonal().minCoeff(&k);
    fail(where, "dataset /modes/modal_mass",
         msg("expected a positive definite matrix, found smallest eigenvalue ", e.eigenvalues()(0),
             " (smallest diagonal entry [", k, ",", k, "] = ", d.modal_mass(k, k), ")"));
  }
  const double w2max = std::pow(2 * M_PI * d.frequency_hz.maxCoeff(), 2);
  const double scale = std::max({w2max, d.modal_stiffness.cwiseAbs().maxCoeff(), 1e-300});
  for (int i = 0; i < nm; ++i) {
    const double w2 = std::pow(2 * M_PI * d.frequency_hz(i), 2), k = d.modal_stiffness(i, i);
    if (k < -kPhysicsTolerance * scale)
      fail(where, "dataset /modes/modal_stiffness",
           msg("entry [", i, ",", i, "] = ", k, ": expected a non-negative modal stiffness (a negative one is an ",
               "unstable mode, omega^2 < 0)"));
    if (std::abs(k - w2) > kPhysicsTolerance * scale)
      fail(where, "dataset /modes/modal_stiffness",
           msg("entry [", i, ",", i, "] = ", k, " is not (2 pi f)^2 = ", w2, " of /modes/frequency_hz[", i, "] = ",
               d.frequency_hz(i), " Hz (expected agreement to ", kPhysicsTolerance,
               " of the largest; the file's frequencies and stiffness disagree)"));
  }
  // A raw Craig-Bampton or residual-flexibility basis (root attribute basis =
  // "raw", modes/ritz_basis.hpp) has a full modal stiffness: positive
  // semi-definite, its diagonal the Rayleigh quotients (2 pi f)^2 checked above.
  const auto basis = d.attributes.find("basis");
  if (basis != d.attributes.end() && basis->second == "raw") {
    const Eigen::SelfAdjointEigenSolver<MatrixXd> e(0.5 * (d.modal_stiffness + d.modal_stiffness.transpose()),
                                                    Eigen::EigenvaluesOnly);
    if (e.eigenvalues()(0) < -kPhysicsTolerance * scale)
      fail(where, "dataset /modes/modal_stiffness",
           msg("expected a positive semi-definite matrix (raw basis), found smallest eigenvalue ",
               e.eigenvalues()(0)));
    return;
  }
  for (int i = 0; i < nm; ++i)
    for (int k = 0; k < nm; ++k)
      if (i != k && std::abs(d.modal_stiffness(i, k)) > kPhysicsTolerance * scale)
        fail(where, "dataset /modes/modal_stiffness",
             msg("entry [", i, ",", k, "] = ", d.modal_stiffness(i, k),
                 ": expected a diagonal matrix diag((2 pi f)^2) (mass-normalised modes), to ", kPhysicsTolerance,
                 " of the largest entry"));
}

// A name used as an HDF5 link name under /interfaces or /boundary.
bool usable_name(const std::string& name) {
  return !name.empty() && name != "." && name.find('/') == std::string::npos;
}

void check_interfaces(const ModalData& d, const std::string& where) {
  std::set<std::string> names;
  int inboard = 0;
  double reach = 0;  // largest interface distance from q, the scale of "at q"
  for (const Interface& f : d.interfaces) {
    const std::string group = "group /interfaces/" + f.name;
    if (!usable_name(f.name))
      fail(where, "group /interfaces", msg("interface name '", f.name, "' must be non-empty and contain no '/'"));
    if (!names.insert(f.name).second) fail(where, group, "interface name used twice");
    if (f.role == "inboard") {
      ++inboard;
    } else if (f.role != "outboard") {
      fail(where, group, msg("attribute role: expected 'inboard' or 'outboard', found '", f.role, "'"));
    }
    reach = std::max(reach, f.position.norm());
    if (f.node < 0)
      fail(where, "dataset /interfaces/" + f.name + "/node",
           msg("expected an FE node id >= 0, found ", f.node));
  }
  if (inboard != 1) {
    const std::string list =
        join_names(d.interfaces, [](const Interface& f) { return f.name + " (" + f.role + ")"; });
    fail(where, "group /interfaces",
         msg("expected exactly one interface with role 'inboard' (the node q), found ", inboard,
             "; interfaces: ", list.empty() ? "none" : list));
  }
  // The body frame origin is q, so the inboard interface sits at the origin.
  const Interface& q = d.inboard();
  if (q.position.norm() > kSymmetryTolerance * reach)
    fail(where, "dataset /interfaces/" + q.name + "/position",
         msg("the inboard interface is the body origin and must be at 0, found (", q.position(0), ", ",
             q.position(1), ", ", q.position(2), "); positions are measured from q"));

  std::set<std::string> recorded;
  for (const BoundaryRecord& b : d.boundary) {
    const std::string group = "group /boundary/" + b.interface;
    if (!names.count(b.interface))
      fail(where, group, "names no interface under /interfaces");
    if (!recorded.insert(b.interface).second) fail(where, group, "interface recorded twice");
    if (b.condition != "fixed" && b.condition != "pinned" && b.condition != "free" &&
        b.condition != "general")
      fail(where, group,
           msg("attribute condition: expected 'fixed', 'pinned', 'free' or 'general', found '",
               b.condition, "'"));
  }
}

// /geometric_stiffness: names usable and unique, the attributes known and
// consistent with the name, interfaces existing, shapes [NM,NM].
void check_geometric_stiffness(const ModalData& d, const std::string& where) {
  using Kind = GeometricStiffnessCase::Kind;
  const auto nm = static_cast<hsize_t>(d.num_modes());
  std::set<std::string> names, interfaces;
  for (const Interface& f : d.interfaces) interfaces.insert(f.name);
  for (const GeometricStiffnessCase& c : d.geometric_stiffness) {
    const std::string path = "dataset /geometric_stiffness/" + c.name;
    if (!usable_name(c.name) || c.name.find(',') != std::string::npos)
      fail(where, "group /geometric_stiffness",
           msg("load case name '", c.name, "' must be non-empty and contain no '/' or ','"));
    if (!names.insert(c.name).second) fail(where, path, "load case name used twice");
    const bool product = c.kind == Kind::AngularVelocityProduct;
    const bool at_interface = c.kind == Kind::InterfaceForce || c.kind == Kind::InterfaceMoment;
    if (!product && !at_interface && c.kind != Kind::AngularAcceleration && c.kind != Kind::LinearAcceleration)
      fail(where, path,
           msg("attribute kind: expected one of ", layout::kind_texts(), ", found kind number ",
               static_cast<int>(c.kind)));
    if (c.a < 0 || c.a > 2 || (product && (c.b < c.a || c.b > 2)))
      fail(where, path,
           msg("attribute axes: expected ", product ? "two axes a <= b of x, y, z" : "one of x, y, z", ", found axes (",
               c.a, ", ", c.b, ")"));
    if (at_interface && !interfaces.count(c.interface))
      fail(where, path, msg("attribute interface: '", c.interface, "' names no interface under /interfaces"));
    if (!at_interface && !c.interface.empty())
      fail(
          where, path,
          msg("attribute interface: kind ", layout::kind_text(c.kind), " has no interface, found '", c.interface, "'"));
    const std::string expected = layout::case_name(c);
    if (c.name != expected)
      fail(where, path,
           msg("its attributes (kind ", layout::kind_text(c.kind), ", axes ", layout::axes_text(c),
               at_interface ? ", interface " + c.interface : std::string(), ") name the case '", expected,
               "'; the dataset name must match"));
    expect_shape_nm(where, "/geometric_stiffness/" + c.name, shape_of(c.K), {nm, nm}, nm);
  }
}

void check_attributes(const ModalData& d, const std::string& where) {
  if (d.format != kModalFormat)
    fail(where, "root attribute format", msg("expected '", kModalFormat, "', found '", d.format, "'"));
  if (d.version != kModalVersion)
    fail(where, "root attribute version",
         msg("format version ", d.version, ", this reader reads version ", kModalVersion));
  for (const auto& [name, value] : d.attributes)
    if (layout::standard_root_attribute(name) || name.empty())
      fail(where, "root attribute " + name, "extra attribute names must be non-empty and differ from the standard ones");
}

}  // namespace

void validate_modal_data(const ModalData& data, const std::string& where) {
  check_attributes(data, where);
  check_shapes(data, where);
  check_interfaces(data, where);  // names first: they become dataset paths below
  check_geometric_stiffness(data, where);
  for (const layout::Array& array : layout::float_arrays(data)) check_finite(array, where);
  check_symmetric(data.modal_mass, "/modes/modal_mass", where);
  check_symmetric(data.modal_stiffness, "/modes/modal_stiffness", where);
  for (const GeometricStiffnessCase& c : data.geometric_stiffness)
    check_symmetric(c.K, "/geometric_stiffness/" + c.name, where);
  check_rigid(data, where);
  check_modal_physics(data, where);
}

const Interface& ModalData::interface(const std::string& name) const {
  for (const Interface& f : interfaces)
    if (f.name == name) return f;
  const std::string list = join_names(interfaces, [](const Interface& f) { return f.name; });
  throw InputError(msg("modal data of body '", body, "': no interface '", name,
                       "'; interfaces: ", list.empty() ? "none" : list));
}

const Interface& ModalData::inboard() const {
  for (const Interface& f : interfaces)
    if (f.role == "inboard") return f;
  throw InputError(msg("modal data of body '", body, "': no interface with role 'inboard'"));
}

}  // namespace fmbd::modes
