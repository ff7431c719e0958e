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
//   16 invariant 8 [3, 3 NM], block j = Inv8_j = -integral [rho]x [phi_j]x dm
//      = M_j^T (14), by [a]x[b]x = b a^T - (a . b) U
//   17 invariant 5 [3, NM^2], column j NM + k = Inv5_jk = integral phi_j x phi_k dm
//      = Y_jk (21)
//   18 invariant 9 [3, 3 NM^2], block j NM + k = Inv9_jk = integral [phi_j]x [phi_k]x dm
//      = -P_kj (16)
// (mode j slow, k fast; each group as three lines, one per row). With these,
// MBDyn's J(q) = Inv7 + (Inv8_j + Inv8_j^T) q_j - Inv9_jk q_j q_k is our
// I_q(eta) of Eq. 12 and Inv4 + Inv5_j q_j our h + Y eta: the definitions are
// those of MBDyn's theory manual ("Invariants", I_5, I_8, I_9) and of the
// invariants its reader builds from a lumped mass (group 11). Where the modal
// file's /first, /second include rotary terms (attributes), groups 16-18 carry
// them as well (MBDyn's own lumped-mass invariants are translational only).
// Groups 14-18 are the extension written by the mboct-mbdyn package for
// MBDyn's modal element (its mbdyn_pre_write_fem_data, "invariants" export);
// MBDyn's released reader (struct/modal.cc, through the 2023 sources) reads
// groups 1-13 only and refuses any other group as "unhandled".
// Not written: group 11 (the lumped nodal masses MBDyn would build the
// invariants from: ours come from the modal file's integrals, written as 12
// and 14-18 instead), and MBDyn's Inv10, Inv11 (rotary, no file group).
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
