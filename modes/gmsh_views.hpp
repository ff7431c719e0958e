#pragma once
// The mode views for gmsh users (issue 17 item 2): "<body>.<set>.modes.msh",
// a gmsh MSH 4.1 ASCII file with the mesh (nodes with the mesh's ids; beams and
// rigid links as 2-node lines on curve 1, shells as 3-node triangles, 4-node
// or 9-node quadrilaterals on surface 1, point masses as points on point 1) and
// one $NodeData view per mode: the mode's displacement (3 components) at every
// node, named like the VTKHDF fields ("mode 1 (3.217 Hz) displacement"), one
// step each, its time value the frequency in Hz. Rotations are in the VTKHDF file.
//
// Written as text rather than through gmsh's API: the API keeps one global
// model per process (fem/gmsh_reader.cpp guards it for reading), and the
// format is small and documented (gmsh reference manual, "MSH file format").
#include <string>

#include "modes/mode_views.hpp"

namespace fmbd::modes {

/// Writes `path` atomically (temporary name, then rename).
void write_mode_views_msh(const std::string& path, const ModeViews& views);

/// "<modal file without .h5>.modes.msh".
std::string mode_views_msh_path(const std::string& modal_file);

}  // namespace fmbd::modes
