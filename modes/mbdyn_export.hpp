#pragma once
// Export of a mode set to MBDyn's modal element (issue 17 item 5):
// `genmodes --export mbdyn` writes "<body>.<set>.fem", the text "FEM file"
// of MBDyn's input manual (appendix "Modal Element Data", "FEM File Format"),
// its record groups filled from our modal data about the inboard node q, which
// is the FEM origin of the file (MBDyn's modal node sits there):
//   1  header: REV0, NNODES = every FE node, NNORMAL = NM, 0 attached,
//      0 constraint, 0 rejected modes (one comment line before it, as the
//      reader skips exactly one)
//   2  node labels: the mesh's node ids
//   3, 4  initial modal displacements and velocities: zeros
//   5-7  node X, Y, Z: rho = r - r_q, body axes
//   8  mode shapes: per mode a "**" comment line, then per node
//      (ux uy uz rx ry rz), the modal file's shapes (mass-normalised over the
//      augmented mass, modal-file.md)
//   9  modal mass Phi^T M Phi over the body alone, /modes/modal_mass (17)
//   10 modal stiffness, /modes/modal_stiffness (the manual reads 9 column-major;
//      ours are symmetric, as is the damping of 13, so the order does not matter)
//   11 (flavour Release only) the diagonal of the lumped mass matrix, per
//      node M_X M_Y M_Z M_RX M_RY M_RZ: NodalLumpedMass below. MBDyn builds its
//      inertia invariants 3, 4, 5, 8, (9), 10, 11 from these as node sums; the
//      rigid-body ones come from 12.
//   12 rigid body inertia: m (/rigid/mass), the centre of mass from q
//      (r_qc, 18) and the inertia about the centre of mass,
//      I_c = I_q - m (|r_qc|^2 1 - r_qc r_qc^T) (I_q of Eq. 13)
//   13 modal damping, /modes/modal_damping
//   (flavour Invariants only, instead of 11: the modal file's own invariants)
//   14 invariant 3, integral phi_i dm [3 rows, NM]: alpha (19), row a = e_a . alpha_i
//   15 invariant 4, integral rho x phi_i dm [3, NM]: h (20) about q
//   16 invariant 8 [3, 3 NM], block j = Inv8_j = -integral [rho]x [phi_j]x dm
//      = M_j^T (14), by [a]x[b]x = b a^T - (a . b) U
//   17 invariant 5 [3, NM^2], column j NM + k = Inv5_jk = integral phi_j x phi_k dm
//      = Y_jk (21)
//   18 invariant 9 [3, 3 NM^2], block j NM + k = Inv9_jk = integral [phi_j]x [phi_k]x dm
//      = -P_kj (16)
//   ** END OF FILE
// (mode j slow, k fast; groups 14-18 as three lines, one per row). With these,
// MBDyn's J(q) = Inv7 + (Inv8_j + Inv8_j^T) q_j - Inv9_jk q_j q_k is our
// I_q(eta) of Eq. 12 and Inv4 + Inv5_j q_j our h + Y eta (MBDyn's theory
// manual, "Invariants"). Where the modal file's /first, /second include rotary
// terms (attributes), groups 16-18 carry them as well.
//
// Which MBDyn reads which flavour (its struct/modal.cc, read for the facts):
//   Release (default, `--export mbdyn`): groups 1-13, what MBDyn 1.7.3 reads,
//     the latest release (October 2017); its reader refuses any other group
//     ("RECORD GROUP 14 unhandled"). Groups 1, 2, 5-10 are required. Without
//     group 11 it builds no invariant beyond 12's rigid inertia (no coupling
//     of the modes with the rigid motion), so 11 is written. It is the lumped
//     mass of the same mesh: for a set computed with the consistent mass,
//     MBDyn's coupling invariants then differ from the modal file's by the
//     lumping (a discretisation error); with `mass_matrix: lumped` they are the
//     modal file's, up to the off-diagonal terms group 11 cannot hold (the file's
//     header comment gives their size).
//   Invariants (`--export mbdyn-invariants`, "<body>.<set>.invariants.fem"):
//     groups 1-10, 12-18, read by MBDyn's development sources since July 2019
//     (groups 14-18, with 19 for stress stiffening; not in any release). That
//     reader adds group 11's node sums to groups 14-18 when both are present,
//     so this flavour leaves 11 out. MBDyn's Inv10, Inv11 (rotary, no file
//     group) stay zero there: our rotary terms are in 14-18.
#include <string>

#include "modes/modal_file.hpp"
#include "modes/mode_views.hpp"

namespace fmbd::modes {

enum class MbdynFlavour { Release, Invariants };

/// Record group 11: the diagonal of the FE model's lumped mass matrix
/// (modes/nodal_lumped_mass.hpp), per node of ModeViews' mesh, model axes.
struct NodalLumpedMass {
  MatrixXd translational;  ///< [NN,3] M_X M_Y M_Z (equal for every element kind we have)
  MatrixXd rotary;         ///< [NN,3] M_RX M_RY M_RZ
  /// What group 11 leaves out of the nodes' 6x6 lumped blocks: the largest
  /// rotary product of inertia in model axes, relative to the largest rotary
  /// diagonal term, and the largest translation-rotation coupling (an offset
  /// concentrated mass), relative to sqrt(largest M_X x largest rotary term).
  double dropped_products = 0, dropped_coupling = 0;
};

/// "<modal file without .h5>.fem" (Release) or ".invariants.fem" (Invariants).
std::string mbdyn_fem_path(const std::string& modal_file, MbdynFlavour flavour = MbdynFlavour::Release);

/// Writes `path` atomically from the set's modal data and its shapes over the
/// mesh (ModeViews: node ids, positions, the inboard node's position);
/// `lumped` (group 11) is needed for Release and unused for Invariants.
void write_mbdyn_fem(const std::string& path, const ModalData& data, const ModeViews& views, MbdynFlavour flavour,
                     const NodalLumpedMass* lumped);

}  // namespace fmbd::modes
