#include "modes/mode_views_from_model.hpp"

#include <cmath>
#include <numbers>

#include "core/errors.hpp"

namespace fmbd::modes {
namespace {

void add_cell(ViewMesh& m, ViewCell type, const std::vector<long>& nodes, ViewCellKind kind, double radius,
              double thickness) {
  m.types.push_back(type);
  m.connectivity.insert(m.connectivity.end(), nodes.begin(), nodes.end());
  m.offsets.push_back(static_cast<long>(m.connectivity.size()));
  m.kind.push_back(static_cast<int>(kind));
  m.section_radius.push_back(radius);
  m.thickness.push_back(thickness);
}

}  // namespace

ModeViews make_mode_views(const fem::Model& model, const MatrixXd& Phi, const ModalData& data) {
  const int nn = model.num_nodes();
  FMBD_CHECK(Phi.rows() == model.num_dofs() && Phi.cols() == data.num_modes());
  ModeViews v{.body = data.body, .mode_set = data.mode_set, .units = data.units, .source_sha256 = data.source_sha256,
              .mesh = {}, .frequency_hz = data.frequency_hz, .shapes = {}};  // mesh and shapes filled below
  ViewMesh& m = v.mesh;
  m.nodes.resize(nn, 3);
  for (int n = 0; n < nn; ++n) m.nodes.row(n) = model.nodes[n].transpose();
  m.node_tags = model.node_tags;
  m.origin = model.nodes[model.node_index(data.inboard().node)];
  m.offsets.push_back(0);
  for (const auto& b : model.beams) {
    // Rods: the radius of a round rod of the same area; beams: the polar radius of gyration.
    const fem::ElementSet& set = model.sets[b.set];
    const bool rod = set.kind == fem::SetKind::Rod;
    const fem::BeamSection& s = set.beam;
    const double radius = rod ? std::sqrt(set.rod.A / std::numbers::pi) : s.A > 0 ? std::sqrt((s.Iy + s.Iz) / s.A) : 0.0;
    add_cell(m, ViewCell::Line, {b.nodes[0], b.nodes[1]}, rod ? ViewCellKind::Rod : ViewCellKind::Beam, radius, 0.0);
  }
  for (const auto& sh : model.shells) {
    const double t = model.sets[sh.set].shell.thickness;
    const ViewCell type = sh.num_nodes == 3 ? ViewCell::Triangle : sh.num_nodes == 4 ? ViewCell::Quad : ViewCell::Quad9;
    add_cell(m, type, std::vector<long>(sh.nodes.begin(), sh.nodes.begin() + sh.num_nodes), ViewCellKind::Shell, 0.0, t);
  }
  for (const auto& l : model.rigid_links)
    for (int d : l.dependents) add_cell(m, ViewCell::Line, {l.reference, d}, ViewCellKind::RigidLink, 0.0, 0.0);
  for (const auto& pm : model.masses) add_cell(m, ViewCell::Vertex, {pm.node}, ViewCellKind::PointMass, 0.0, 0.0);
  for (int i = 0; i < data.num_modes(); ++i) {
    MatrixXd s(nn, 6);
    for (int n = 0; n < nn; ++n) s.row(n) = Phi.block(fem::kDofsPerNode * n, i, 6, 1).transpose();
    v.shapes.push_back(std::move(s));
  }
  return v;
}

}  // namespace fmbd::modes
