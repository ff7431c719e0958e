#include "modes/gmsh_views.hpp"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <map>

#include "core/errors.hpp"
#include "core/files.hpp"

namespace fmbd::modes {
namespace {

// gmsh element types (MSH format): 15 point, 1 line, 2 triangle, 3 quadrangle, 10 9-node quadrangle.
int gmsh_type(ViewCell t) {
  switch (t) {
    case ViewCell::Vertex: return 15;
    case ViewCell::Line: return 1;
    case ViewCell::Triangle: return 2;
    case ViewCell::Quad: return 3;
    case ViewCell::Quad9: return 10;
  }
  return 0;
}

int entity_dim(ViewCell t) { return t == ViewCell::Vertex ? 0 : t == ViewCell::Line ? 1 : 2; }

}  // namespace

std::string mode_views_msh_path(const std::string& modal_file) {
  std::string p = mode_views_path(modal_file);
  return p.substr(0, p.size() - 4) + ".msh";
}

void write_mode_views_msh(const std::string& path, const ModeViews& v) {
  const ViewMesh& m = v.mesh;
  core::write_atomically(path, "gmsh mode views", [&](const std::string& tmp) {
    std::ofstream os(tmp);
    if (!os) throw InputError(msg("gmsh mode views ", path, ": cannot create ", tmp));
    os << std::setprecision(17);
    const Eigen::Vector3d lo = m.nodes.colwise().minCoeff().transpose(), hi = m.nodes.colwise().maxCoeff().transpose();
    // Blocks of elements by (entity dimension, type): one entity per dimension.
    std::map<std::pair<int, int>, std::vector<int>> blocks;
    for (int c = 0; c < m.num_cells(); ++c) blocks[{entity_dim(m.types[c]), gmsh_type(m.types[c])}].push_back(c);
    bool has[3] = {false, false, false};
    for (const auto& [key, cells] : blocks) has[key.first] = true;
    os << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n" << has[0] << " " << has[1] << " " << has[2] << " 0\n";
    if (has[0]) os << "1 " << lo.x() << " " << lo.y() << " " << lo.z() << " 0\n";
    auto box = [&] { os << " " << lo.x() << " " << lo.y() << " " << lo.z() << " " << hi.x() << " " << hi.y() << " " << hi.z(); };
    for (int dim = 1; dim < 3; ++dim)
      if (has[dim]) { os << "1"; box(); os << " 0 0\n"; }
    os << "$EndEntities\n";
    // Every node in one block on the highest-dimensional entity (classification only).
    const int node_dim = has[2] ? 2 : has[1] ? 1 : 0;
    const long min_tag = *std::min_element(m.node_tags.begin(), m.node_tags.end());
    const long max_tag = *std::max_element(m.node_tags.begin(), m.node_tags.end());
    os << "$Nodes\n1 " << m.num_nodes() << " " << min_tag << " " << max_tag << "\n"
       << node_dim << " 1 0 " << m.num_nodes() << "\n";
    for (long t : m.node_tags) os << t << "\n";
    for (int n = 0; n < m.num_nodes(); ++n) os << m.nodes(n, 0) << " " << m.nodes(n, 1) << " " << m.nodes(n, 2) << "\n";
    os << "$EndNodes\n$Elements\n" << blocks.size() << " " << m.num_cells() << " 1 " << m.num_cells() << "\n";
    long tag = 1;
    for (const auto& [key, cells] : blocks) {
      os << key.first << " 1 " << key.second << " " << cells.size() << "\n";
      for (int c : cells) {
        os << tag++;
        for (long k = m.offsets[c]; k < m.offsets[c + 1]; ++k) os << " " << m.node_tags[m.connectivity[k]];
        os << "\n";
      }
    }
    os << "$EndElements\n";
    for (int i = 0; i < v.num_modes(); ++i) {
      os << "$NodeData\n1\n\"" << mode_field_name(i, v.frequency_hz(i), "displacement") << "\"\n1\n"
         << v.frequency_hz(i) << "\n3\n0\n3\n" << m.num_nodes() << "\n";
      for (int n = 0; n < m.num_nodes(); ++n)
        os << m.node_tags[n] << " " << v.shapes[i](n, 0) << " " << v.shapes[i](n, 1) << " " << v.shapes[i](n, 2) << "\n";
      os << "$EndNodeData\n";
    }
    os.close();
    if (!os) throw InputError(msg("gmsh mode views ", path, ": cannot write ", tmp, " (disk full?)"));
  });
}

}  // namespace fmbd::modes
