#pragma once
// Mode-shape files for viewers (issue 17 item 2): the FE mesh of a component
// with every retained mode's displacement and rotation at every node, written
// by `genmodes --views` beside the modal file.
//
// <body>.<set>.modes.hdf is a VTKHDF 1.0 UnstructuredGrid (HDF5), which
// ParaView (5.10 and later) and VTK's vtkHDFReader open directly:
//   /VTKHDF  attributes Version [1,0], Type "UnstructuredGrid"
//     Points [NN,3] undeformed positions in model axes (the mesh's own
//       coordinates, not moved to q), NumberOfPoints, NumberOfCells,
//       NumberOfConnectivityIds, Types (uint8, VTK cell types), Connectivity,
//       Offsets [NC+1]
//     PointData/"mode <i> (<f> Hz) displacement" [NN,3] and
//       ".. rotation" [NN,3] (small rotation vector), i = 1..NM
//     CellData/section_radius [NC]: beams sqrt((Iy + Iz) / A), the polar
//       radius of gyration (a thin tube's radius); rods sqrt(A / pi), the
//       radius of a round rod of their area; 0 for other cells
//     CellData/thickness [NC]: shells, 0 for other cells
//     CellData/kind [NC]: 0 beam, 1 shell, 2 rigid link (reference to a
//       dependent node), 3 point mass, 4 rod
//     FieldData/frequency_hz [NM]
//   /fmbd  attributes format "fmbd-mode-views", version 1, body, mode_set,
//     units, source_sha256 (the modal file's), displacement_fields and
//     rotation_fields (the PointData names in mode order, '|'-separated);
//     datasets node_tags [NN] (int64, the mesh's node ids), origin [3] (the
//     inboard node q: the body frame origin; rho = Points - origin).
// Cells: beams as 2-node lines, shells as triangles, quadrilaterals or
// 9-node biquadratic quadrilaterals (gmsh and VTK order their nodes alike),
// rigid links as lines, point masses as vertices. Every FE node is a point, and
// rigid-link dependents move as the constraint transformation makes them
// (ModeSetResult::Phi), so interface and slave nodes show our constraints'
// motion.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "modes/modal_file.hpp"

namespace fmbd::modes {

/// VTK cell type numbers used by the views.
enum class ViewCell : unsigned char { Vertex = 1, Line = 3, Triangle = 5, Quad = 9, Quad9 = 28 };
enum class ViewCellKind : int { Beam = 0, Shell = 1, RigidLink = 2, PointMass = 3, Rod = 4 };

struct ViewMesh {
  MatrixXd nodes;               ///< [NN,3] undeformed, model axes
  std::vector<long> node_tags;  ///< [NN] mesh node ids
  Vec3 origin = Vec3::Zero();   ///< the inboard node q (body frame origin), model axes
  std::vector<ViewCell> types;  ///< [NC]
  std::vector<long> connectivity;
  std::vector<long> offsets;    ///< [NC+1] into connectivity
  std::vector<double> section_radius, thickness;  ///< [NC]
  std::vector<int> kind;        ///< [NC] ViewCellKind
  int num_cells() const { return static_cast<int>(types.size()); }
  int num_nodes() const { return static_cast<int>(nodes.rows()); }
};

struct ModeViews {
  std::string body, mode_set, units, source_sha256;
  ViewMesh mesh;
  VectorXd frequency_hz;        ///< [NM]
  std::vector<MatrixXd> shapes; ///< [NM] of [NN,6]: (ux, uy, uz, rx, ry, rz) in body (= model) axes
  int num_modes() const { return static_cast<int>(shapes.size()); }
};

// Made from an FE model by make_mode_views (modes/mode_views_from_model.hpp),
// kept apart so that this file needs no fem/ and the engine can read views.

/// "<modal file without .h5>.modes.hdf": where genmodes --views writes the
/// views of a modal file and mbrun --views looks for them.
std::string mode_views_path(const std::string& modal_file);

/// Field names of mode i (0-based) as written: "mode 3 (12.35 Hz) displacement".
std::string mode_field_name(int i, double frequency_hz, const std::string& what);

/// Writes the VTKHDF file atomically (temporary name, then rename).
void write_mode_views(const std::string& path, const ModeViews& views);
/// Reads a file written by write_mode_views; throws InputError naming the
/// file and dataset when it is not one (e.g. "mode views a.modes.hdf: dataset
/// /fmbd/origin: missing").
ModeViews read_mode_views(const std::string& path);

}  // namespace fmbd::modes
