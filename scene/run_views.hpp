#pragma once
// Animations of a run for ParaView (issue 17 item 3): `mbrun --views` writes
// <output stem>.views.xdmf with its heavy data in <output stem>.views.h5, an
// XDMF 2 temporal collection (one step per output sample) of spatial
// collections, one grid per body:
//   flexible bodies: the FE mesh from the body's mode views (the
//     "<modal file>.modes.hdf" that genmodes --views wrote beside the modal
//     file, modes/mode_views.hpp), each node at
//       p_WN = p_WB + R_WB (rho_n + sum_i eta_i phi_i(n)),   rho_n = r_n - r_q,
//     with the point fields `elastic_displacement` (sum_i eta_i phi_i(n), body
//     axes) and `elastic_displacement_W` (the same in W axes: ParaView's Warp By
//     Vector on it magnifies the deformation). The modal file holds the interface nodes only (modal-file.md), so
//     a flexible body without its views file is refused naming that file. The
//     first NM modes of the views are those the scene keeps. The field is the
//     linear one: with geometric stiffening on, the engine's own node signals
//     also carry the second-order shortening -1/2 eta^T K eta, which is not
//     drawn.
//   rigid bodies: their interface frames, a line from q to each interface
//     node and a triad at each (three lines along the body axes, a quarter of
//     the body's characteristic length long), cell field `axis` (-1 link, 0 x,
//     1 y, 2 z).
// Cells are XDMF Mixed topology (polyvertex, polyline, triangle,
// quadrilateral; 9-node quadrilaterals are drawn by their corners).
// HDF5 layout: /time [nt]; /bodies/<body>/topology [L] (int64);
// /steps/<k>/<body>/points [NN,3]; /steps/<k>/<body>/elastic_displacement and
// elastic_displacement_W [NN,3] (flexible); /bodies/<body>/axis [NC] (rigid). Both files are written to
// a temporary name and renamed, the HDF5 file first.
#include <optional>
#include <string>
#include <vector>

#include "modes/mode_views.hpp"
#include "scene/output.hpp"
#include "scene/scene.hpp"
#include "multibody/system.hpp"

namespace fmbd::multibody {

/// Adds to the scene's output what the views need and it does not already
/// sample: the pose of every body ("B.position", "B.quaternion") and the modal
/// coordinates of every flexible body ("B.eta").
void request_view_signals(Scene& scene);

/// The mode views of each body of `sys` (nullopt for rigid bodies; bodies of
/// `scene.spec` matched by name), read from
/// modes::mode_views_path(the body's modal file) and checked against the modal
/// file: same source_sha256, frequencies and interface node positions. Throws
/// InputError naming the body and the views file when it is absent or does
/// not match.
std::vector<std::optional<modes::ModeViews>> load_body_views(const Scene& scene, const System& sys);

/// "<output without .h5>.views.xdmf".
std::string run_views_path(const std::string& output);

/// Writes the XDMF file `xdmf_path` and its HDF5 file (xdmf_path with .h5 for
/// .xdmf) from the sampled history (which must hold the signals of
/// request_view_signals).
void write_run_views(const std::string& xdmf_path, const System& sys, const TimeHistory& history,
                     const std::vector<std::optional<modes::ModeViews>>& views);

}  // namespace fmbd::multibody
