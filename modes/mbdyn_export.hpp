#pragma once
// Export of a mode set to MBDyn's modal element (issue 17 item 5):
// `genmodes --export mbdyn` writes "<body>.<set>.fem", the text "FEM file"
// of MBDyn's input manual (section "Modal Element", "FEM File Format"), its
// record groups filled from our modal data about the inboard node q, which is
// the FEM origin of the file (MBDyn's modal node sits there):
//   1  header: REV0, NNODES = every FE node, NNORMAL = NM, 0 attached,
//      0 constraint, 0 rejected modes
//   2  node labels: the mesh's node ids
//   3, 4  initial modal displacements and velocities: zeros
//   5-7  node X, Y, Z: rho = r - r_q, body axes
//   8  mode shapes: per mode, per node (ux uy uz rx ry rz), the modal file's
//      shapes (mass-normalised over the augmented mass, modal-file.md)
//   9  modal mass Phi^T M Phi over the body alone, /modes/modal_mass (17)
//   10 modal stiffness, /modes/modal_stiffness (the manual reads 9 column-major;
//      ours are symmetric, as is the damping of 13, so the order does not matter)
//   12 rigid body inertia: m (/rigid/mass), the centre of mass from q
//      (r_qc, 18) and the inertia about the centre of mass,
//      I_c = I_q - m (|r_qc|^2 1 - r_qc r_qc^T) (I_q of Eq. 13)
//   13 modal damping, /modes/modal_damping
//   14 invariant 3, integral phi_i dm [3 rows, NM]: alpha (19), row a = e_a . alpha_i
//   15 invariant 4, integral rho x phi_i dm [3, NM]: h (20) about q
// Not written: group 11 (the lumped nodal masses MBDyn would build the
// invariants from: ours come from the consistent mass matrix and are written
// as groups 12, 14 and 15 instead) and the first- and second-order invariants
// (groups 16-18, MBDyn's Inv8, Inv5 and Inv9, our M_i, Y_ik and P_ik): their
// index order and signs are MBDyn's own and are not checked here against an
// MBDyn run (MBDyn is not a dependency), so MBDyn takes them as absent.
#include <string>

#include "modes/modal_file.hpp"
#include "modes/mode_views.hpp"

namespace fmbd::modes {

/// "<modal file without .h5>.fem".
std::string mbdyn_fem_path(const std::string& modal_file);

/// Writes `path` atomically from the set's modal data and its shapes over the
/// mesh (ModeViews: node ids, positions, the inboard node's position).
void write_mbdyn_fem(const std::string& path, const ModalData& data, const ModeViews& views);

}  // namespace fmbd::modes
