#include "scene/run_views.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "core/hdf5_io.hpp"

namespace fmbd::multibody {
namespace {

// XDMF Mixed topology cell codes (XDMF 2 specification).
constexpr long kXdmfPolyvertex = 1, kXdmfPolyline = 2, kXdmfTriangle = 4, kXdmfQuadrilateral = 5;
constexpr double kTriadFraction = 0.25;  // triad length / the body's characteristic length
constexpr double kPositionTolerance = 1e-9;  // interface positions, relative to the body's size

// One body's drawing: its cells (Mixed topology), and per sample its points.
struct BodyDrawing {
  std::string name;
  std::vector<long> topology;
  int num_cells = 0;
  int num_points = 0;
  std::vector<double> axis;  // rigid: per cell
  bool flexible = false;
};

BodyDrawing flexible_drawing(const std::string& name, const modes::ViewMesh& m) {
  BodyDrawing d{name, {}, m.num_cells(), m.num_nodes(), {}, true};
  for (int c = 0; c < m.num_cells(); ++c) {
    const long* n = m.connectivity.data() + m.offsets[c];
    switch (m.types[c]) {
      case modes::ViewCell::Vertex: d.topology.insert(d.topology.end(), {kXdmfPolyvertex, 1, n[0]}); break;
      case modes::ViewCell::Line: d.topology.insert(d.topology.end(), {kXdmfPolyline, 2, n[0], n[1]}); break;
      case modes::ViewCell::Triangle: d.topology.insert(d.topology.end(), {kXdmfTriangle, n[0], n[1], n[2]}); break;
      case modes::ViewCell::Quad:
      case modes::ViewCell::Quad9:  // corners first in gmsh and VTK order
        d.topology.insert(d.topology.end(), {kXdmfQuadrilateral, n[0], n[1], n[2], n[3]});
        break;
    }
  }
  return d;
}

// Points of a rigid body in body axes: q, then per interface its node and the
// tips of its triad; cells: q to each node, and the triad lines.
BodyDrawing rigid_drawing(const BodyModel& b, std::vector<Vec3>& points_B) {
  BodyDrawing d{b.name, {}, 0, 0, {}, false};
  const double L = kTriadFraction * (b.characteristic_length > 0 ? b.characteristic_length : 1.0);
  points_B = {Vec3::Zero()};
  for (const auto& i : b.interfaces) {
    const long node = static_cast<long>(points_B.size());
    points_B.push_back(i.position);
    if (i.position.norm() > 0) {
      d.topology.insert(d.topology.end(), {kXdmfPolyline, 2, 0, node});
      d.axis.push_back(-1);
    }
    for (int a = 0; a < 3; ++a) {
      points_B.push_back(i.position + L * Vec3::Unit(a));
      d.topology.insert(d.topology.end(), {kXdmfPolyline, 2, node, static_cast<long>(points_B.size()) - 1});
      d.axis.push_back(a);
    }
  }
  d.num_cells = static_cast<int>(d.axis.size());
  d.num_points = static_cast<int>(points_B.size());
  return d;
}

std::string data_item(const std::string& h5_name, const std::string& path, const std::string& dims,
                      const std::string& type = "Float") {
  return msg("<DataItem Dimensions=\"", dims, "\" NumberType=\"", type, "\" Precision=\"8\" Format=\"HDF\">", h5_name,
             ":", path, "</DataItem>");
}

}  // namespace

void request_view_signals(Scene& scene) {
  // Adds the body's signal of that kind unless the scene samples it already.
  auto request = [&](SignalSpec::Kind kind, const std::string& body, const std::string& euler) {
    for (const auto& s : scene.output.signals)
      if (s.kind == kind && s.body == body) return;
    SignalSpec s;
    s.kind = kind;
    s.body = body;
    s.euler = euler;
    scene.output.signals.push_back(s);
  };
  for (const auto& b : scene.spec.bodies) {
    request(SignalSpec::Kind::Body, b.name, scene.output.euler);
    if (b.data && b.data->num_modes() > 0 && b.modes_kept != 0) request(SignalSpec::Kind::Modal, b.name, "");
  }
}

std::vector<std::optional<modes::ModeViews>> load_body_views(const Scene& scene, const System& sys) {
  std::vector<std::optional<modes::ModeViews>> out(sys.bodies.size());
  for (const auto& spec : scene.spec.bodies) {
    const int b = sys.body_index(spec.name);
    FMBD_CHECK(b >= 0, spec.name);
    const BodyModel& body = sys.bodies[b];
    if (body.nm == 0) continue;  // drawn by its interface frames
    const std::string path = modes::mode_views_path(spec.source);
    const std::string where = msg("--views: body '", spec.name, "' (", spec.source, ")");
    if (!std::filesystem::exists(path))
      throw InputError(msg(where, ": no mode views ", path,
                           "; the modal file holds the interface nodes only: write the mesh and shapes with "
                           "genmodes --views (beside the modal file)"));
    modes::ModeViews v = modes::read_mode_views(path);
    const modes::ModalData& d = *spec.data;
    if (v.source_sha256 != d.source_sha256)
      throw InputError(msg(where, ": mode views ", path, " come from another source (source_sha256 ", v.source_sha256,
                           ", the modal file has ", d.source_sha256, "); rerun genmodes --views"));
    if (v.num_modes() < body.nm)
      throw InputError(msg(where, ": mode views ", path, " hold ", v.num_modes(), " modes, the scene keeps ", body.nm));
    const double size = std::max(1.0, (v.mesh.nodes.rowwise() - v.mesh.origin.transpose()).rowwise().norm().maxCoeff());
    for (int i = 0; i < body.nm; ++i)
      if (std::abs(v.frequency_hz(i) - d.frequency_hz(i)) > 1e-9 * std::abs(d.frequency_hz(i)))
        throw InputError(msg(where, ": mode views ", path, ": mode ", i + 1, " at ", v.frequency_hz(i),
                             " Hz, the modal file has ", d.frequency_hz(i), " Hz"));
    for (const auto& itf : d.interfaces) {
      const auto at = std::find(v.mesh.node_tags.begin(), v.mesh.node_tags.end(), itf.node);
      if (at == v.mesh.node_tags.end())
        throw InputError(msg(where, ": mode views ", path, " have no node ", itf.node, " (interface '", itf.name, "')"));
      const int n = static_cast<int>(at - v.mesh.node_tags.begin());
      const Vec3 rho = v.mesh.nodes.row(n).transpose() - v.mesh.origin;
      if ((rho - itf.position).norm() > kPositionTolerance * size)
        throw InputError(msg(where, ": mode views ", path, ": interface '", itf.name, "' at ", rho.transpose(),
                             " from q, the modal file has ", itf.position.transpose()));
    }
    v.shapes.resize(body.nm);
    out[b] = std::move(v);
  }
  return out;
}

std::string run_views_path(const std::string& output) {
  std::filesystem::path p(output);
  return p.replace_extension("").string() + ".views.xdmf";
}

void write_run_views(const std::string& xdmf_path, const System& sys, const TimeHistory& h,
                     const std::vector<std::optional<modes::ModeViews>>& views) {
  namespace h5 = modes::h5;
  const std::string h5_path = std::filesystem::path(xdmf_path).replace_extension(".h5").string();
  const std::string h5_name = std::filesystem::path(h5_path).filename().string();
  const int nt = h.samples();
  std::vector<BodyDrawing> drawings;
  std::vector<std::vector<Vec3>> rigid_points(sys.bodies.size());
  for (size_t b = 0; b < sys.bodies.size(); ++b)
    drawings.push_back(views[b] ? flexible_drawing(sys.bodies[b].name, views[b]->mesh)
                                : rigid_drawing(sys.bodies[b], rigid_points[b]));

  core::write_atomically(h5_path, "run views", [&](const std::string& tmp) {
    h5::Group f = h5::create_file(tmp);
    f.write_string_attribute("format", "fmbd-run-views");
    f.write_doubles("time", h.time, {static_cast<hsize_t>(nt)});
    h5::Group bodies = f.create_group("bodies", true);
    for (const BodyDrawing& d : drawings) {
      h5::Group g = bodies.create_group(d.name);
      g.write_longs("topology", d.topology, {d.topology.size()});
      if (!d.flexible) g.write_doubles("axis", d.axis, {d.axis.size()});
    }
    h5::Group steps = f.create_group("steps", true);
    std::vector<const std::vector<double>*> pos(sys.bodies.size()), quat(sys.bodies.size()), eta(sys.bodies.size());
    for (size_t b = 0; b < sys.bodies.size(); ++b) {
      int w = 0;
      pos[b] = &h.values_of(sys.bodies[b].name + ".position", w);
      quat[b] = &h.values_of(sys.bodies[b].name + ".quaternion", w);
      if (views[b]) eta[b] = &h.values_of(sys.bodies[b].name + ".eta", w);
    }
    for (int k = 0; k < nt; ++k) {
      h5::Group s = steps.create_group(std::to_string(k));
      for (size_t b = 0; b < sys.bodies.size(); ++b) {
        const double* p = pos[b]->data() + 3 * k;
        const double* qt = quat[b]->data() + 4 * k;
        const Vec3 p_WB(p[0], p[1], p[2]);
        const Mat3 R_WB = Eigen::Quaterniond(qt[0], qt[1], qt[2], qt[3]).normalized().toRotationMatrix();
        h5::Group g = s.create_group(sys.bodies[b].name);
        std::vector<double> points;
        if (views[b]) {
          const modes::ViewMesh& m = views[b]->mesh;
          const int nm = sys.bodies[b].nm;
          const Eigen::Map<const VectorXd> e(eta[b]->data() + static_cast<long>(nm) * k, nm);
          std::vector<double> elastic, elastic_W;
          for (int n = 0; n < m.num_nodes(); ++n) {
            Vec3 u = Vec3::Zero();
            for (int i = 0; i < nm; ++i) u += e(i) * views[b]->shapes[i].row(n).head<3>().transpose();
            const Vec3 x = p_WB + R_WB * (m.nodes.row(n).transpose() - m.origin + u);
            points.insert(points.end(), {x.x(), x.y(), x.z()});
            const Vec3 u_W = R_WB * u;
            elastic.insert(elastic.end(), {u.x(), u.y(), u.z()});
            elastic_W.insert(elastic_W.end(), {u_W.x(), u_W.y(), u_W.z()});
          }
          g.write_doubles("elastic_displacement", elastic, {static_cast<hsize_t>(m.num_nodes()), 3});
          g.write_doubles("elastic_displacement_W", elastic_W, {static_cast<hsize_t>(m.num_nodes()), 3});
        } else {
          for (const Vec3& r : rigid_points[b]) {
            const Vec3 x = p_WB + R_WB * r;
            points.insert(points.end(), {x.x(), x.y(), x.z()});
          }
        }
        g.write_doubles("points", points, {points.size() / 3, 3});
      }
    }
    f.close();
  });

  core::write_atomically(xdmf_path, "run views", [&](const std::string& tmp) {
    std::ofstream os(tmp);
    if (!os) throw InputError(msg("run views ", xdmf_path, ": cannot create ", tmp));
    os << std::setprecision(17);
    os << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n<Domain>\n"
       << "<Grid Name=\"run\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (int k = 0; k < nt; ++k) {
      os << " <Grid Name=\"step " << k << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
         << "  <Time Value=\"" << h.time[k] << "\"/>\n";
      for (const BodyDrawing& d : drawings) {
        const std::string step = msg("/steps/", k, "/", d.name);
        os << "  <Grid Name=\"" << d.name << "\" GridType=\"Uniform\">\n"
           << "   <Topology TopologyType=\"Mixed\" NumberOfElements=\"" << d.num_cells << "\">"
           << data_item(h5_name, "/bodies/" + d.name + "/topology", std::to_string(d.topology.size()), "Int")
           << "</Topology>\n"
           << "   <Geometry GeometryType=\"XYZ\">" << data_item(h5_name, step + "/points", msg(d.num_points, " 3"))
           << "</Geometry>\n";
        if (d.flexible)
          for (const char* field : {"elastic_displacement", "elastic_displacement_W"})
            os << "   <Attribute Name=\"" << field << "\" AttributeType=\"Vector\" Center=\"Node\">"
               << data_item(h5_name, step + "/" + field, msg(d.num_points, " 3")) << "</Attribute>\n";
        else
          os << "   <Attribute Name=\"axis\" AttributeType=\"Scalar\" Center=\"Cell\">"
             << data_item(h5_name, "/bodies/" + d.name + "/axis", std::to_string(d.num_cells)) << "</Attribute>\n";
        os << "  </Grid>\n";
      }
      os << " </Grid>\n";
    }
    os << "</Grid>\n</Domain>\n</Xdmf>\n";
    os.close();
    if (!os) throw InputError(msg("run views ", xdmf_path, ": cannot write ", tmp, " (disk full?)"));
  });
}

}  // namespace fmbd::multibody
