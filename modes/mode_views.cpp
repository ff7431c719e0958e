#include "modes/mode_views.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <utility>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "core/hdf5_io.hpp"
#include "modes/modal_layout.hpp"

namespace fmbd::modes {
namespace {

constexpr const char* kViewsFormat = "fmbd-mode-views";
constexpr char kFieldSeparator = '|';

// The /fmbd string attributes copied from the modal file, written and read alike.
constexpr std::pair<const char*, std::string ModeViews::*> kTexts[] = {{"body", &ModeViews::body},
                                                                     {"mode_set", &ModeViews::mode_set},
                                                                     {"units", &ModeViews::units},
                                                                     {"source_sha256", &ModeViews::source_sha256}};

}  // namespace

std::string mode_views_path(const std::string& modal_file) {
  std::string stem = modal_file;
  if (stem.size() > 3 && stem.compare(stem.size() - 3, 3, ".h5") == 0) stem.resize(stem.size() - 3);
  return stem + ".modes.hdf";
}

std::string mode_field_name(int i, double frequency_hz, const std::string& what) {
  std::ostringstream os;
  os << "mode " << i + 1 << " (" << std::setprecision(5) << frequency_hz << " Hz) " << what;
  return os.str();
}

void write_mode_views(const std::string& path, const ModeViews& v) {
  const ViewMesh& m = v.mesh;
  const auto nn = static_cast<hsize_t>(m.num_nodes()), nc = static_cast<hsize_t>(m.num_cells());
  core::write_atomically(path, "mode views", [&](const std::string& tmp) {
    h5::Group f = h5::create_file(tmp);
    h5::Group g = f.create_group("VTKHDF", true);
    g.write_longs_attribute("Version", {1, 0});
    g.write_ascii_attribute("Type", "UnstructuredGrid");
    g.write_longs("NumberOfPoints", {static_cast<long>(nn)}, {1});
    g.write_longs("NumberOfCells", {static_cast<long>(nc)}, {1});
    g.write_longs("NumberOfConnectivityIds", {static_cast<long>(m.connectivity.size())}, {1});
    g.write_doubles("Points", layout::row_major(m.nodes), {nn, 3});
    std::vector<unsigned char> types;
    for (ViewCell t : m.types) types.push_back(static_cast<unsigned char>(t));
    g.write_bytes("Types", types, {nc});
    g.write_longs("Connectivity", m.connectivity, {m.connectivity.size()});
    g.write_longs("Offsets", m.offsets, {m.offsets.size()});
    h5::Group pd = g.create_group("PointData", true);
    std::vector<std::string> disp, rot;
    for (int i = 0; i < v.num_modes(); ++i) {
      disp.push_back(mode_field_name(i, v.frequency_hz(i), "displacement"));
      rot.push_back(mode_field_name(i, v.frequency_hz(i), "rotation"));
      pd.write_doubles(disp.back(), layout::row_major(v.shapes[i].leftCols(3)), {nn, 3});
      pd.write_doubles(rot.back(), layout::row_major(v.shapes[i].rightCols(3)), {nn, 3});
    }
    h5::Group cd = g.create_group("CellData", true);
    cd.write_doubles("section_radius", m.section_radius, {nc});
    cd.write_doubles("thickness", m.thickness, {nc});
    cd.write_doubles("kind", std::vector<double>(m.kind.begin(), m.kind.end()), {nc});
    h5::Group fd = g.create_group("FieldData", true);
    fd.write_doubles("frequency_hz", layout::row_major(v.frequency_hz), {static_cast<hsize_t>(v.num_modes())});
    h5::Group x = f.create_group("fmbd", true);
    x.write_string_attribute("format", kViewsFormat);
    x.write_long_attribute("version", 1);
    for (const auto& [name, member] : kTexts) x.write_string_attribute(name, v.*member);
    x.write_string_attribute("displacement_fields", layout::join_list(disp, kFieldSeparator));
    x.write_string_attribute("rotation_fields", layout::join_list(rot, kFieldSeparator));
    x.write_longs("node_tags", m.node_tags, {nn});
    x.write_doubles("origin", layout::row_major(m.origin), {3});
    f.close();
  });
}

ModeViews read_mode_views(const std::string& path) {
  ModeViews v;
  try {
    const h5::Group f = h5::open_file(path);
    const h5::Group x = f.open_group("fmbd");
    if (!x.has_attribute("format") || x.read_string_attribute("format") != kViewsFormat)
      throw InputError(msg("group /fmbd: attribute format: expected \"", kViewsFormat, "\""));
    for (const auto& [name, member] : kTexts) v.*member = x.read_string_attribute(name);
    const h5::Group g = f.open_group("VTKHDF");
    h5::Shape shape;
    const std::vector<double> pts = g.read_doubles_any("Points", shape);
    if (shape.size() != 2 || shape[1] != 3)
      throw InputError(msg("dataset /VTKHDF/Points: expected shape [NN,3], found ", h5::shape_text(shape)));
    const auto nn = static_cast<int>(shape[0]);
    ViewMesh& m = v.mesh;
    m.nodes = layout::from_row_major(pts, nn, 3);
    m.node_tags = x.read_longs_any("node_tags", shape);
    if (static_cast<int>(m.node_tags.size()) != nn)
      throw InputError(msg("dataset /fmbd/node_tags: expected ", nn, " ids, found ", m.node_tags.size()));
    m.origin = layout::from_row_major(x.read_doubles("origin", {3}), 3, 1);
    for (long t : g.read_longs_any("Types", shape)) m.types.push_back(static_cast<ViewCell>(t));
    m.connectivity = g.read_longs_any("Connectivity", shape);
    m.offsets = g.read_longs_any("Offsets", shape);
    if (m.offsets.size() != m.types.size() + 1 || m.offsets.back() != static_cast<long>(m.connectivity.size()))
      throw InputError(msg("dataset /VTKHDF/Offsets: expected ", m.types.size() + 1, " offsets ending at ",
                           m.connectivity.size(), ", found ", m.offsets.size()));
    for (long c : m.connectivity)
      if (c < 0 || c >= nn) throw InputError(msg("dataset /VTKHDF/Connectivity: node index ", c, " outside 0..", nn - 1));
    const h5::Group cd = g.open_group("CellData");
    m.section_radius = cd.read_doubles("section_radius", {m.types.size()});
    m.thickness = cd.read_doubles("thickness", {m.types.size()});
    for (double k : cd.read_doubles("kind", {m.types.size()})) m.kind.push_back(static_cast<int>(k));
    const std::vector<double> f_hz = g.open_group("FieldData").read_doubles_any("frequency_hz", shape);
    v.frequency_hz = Eigen::Map<const VectorXd>(f_hz.data(), static_cast<Eigen::Index>(f_hz.size()));
    auto fields = [&](const char* name) { return layout::split_list(x.read_string_attribute(name), kFieldSeparator); };
    const std::vector<std::string> disp = fields("displacement_fields"), rot = fields("rotation_fields");
    if (disp.size() != f_hz.size() || rot.size() != f_hz.size())
      throw InputError(msg("group /fmbd: ", disp.size(), " displacement and ", rot.size(), " rotation fields for ",
                           f_hz.size(), " frequencies"));
    const h5::Group pd = g.open_group("PointData");
    const auto n3 = static_cast<hsize_t>(nn);
    for (size_t i = 0; i < disp.size(); ++i) {
      const std::vector<double> d = pd.read_doubles(disp[i], {n3, 3}), r = pd.read_doubles(rot[i], {n3, 3});
      MatrixXd s(nn, 6);
      s << layout::from_row_major(d, nn, 3), layout::from_row_major(r, nn, 3);
      v.shapes.push_back(std::move(s));
    }
  } catch (const InputError& e) {
    throw InputError(msg("mode views ", path, " (written by genmodes --views): ", e.what()));
  }
  return v;
}

}  // namespace fmbd::modes
