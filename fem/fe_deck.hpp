#pragma once
// FE models imported from other tools' input decks as a component's mesh and
// properties: NASTRAN bulk data (fem/nastran_reader.cpp) and Abaqus/CalculiX
// input (fem/abaqus_reader.cpp). A deck gives the same fem::Model the gmsh
// route (fem/mesh.hpp + fem/model_builder.hpp) gives: nodes, beam and shell
// element sets with material and section, concentrated masses, rigid links,
// named node sets, plus the constraint sets (Model::spc_sets) a mode set may
// select. Everything downstream (mode sets, integrals, the modal file) is the
// same code. Units are the spec's: numbers are taken as written.
//
// Node indices are dense, in ascending deck node id order; Model::node_tags
// holds the ids (GRID / *NODE numbers), which the spec uses as node ids.
//
// NASTRAN (free, small and large field, continuations, INCLUDE; see
// fem/bulk_data_cards.hpp). Cards read:
//   GRID (CP, CD: CORD2R / CORD2C; PS and SEID must be blank),
//   CORD2R, CORD2C (A origin, B on z, C in the x-z plane, in RID),
//   CBAR / CBEAM (v by X1-X3 in GA's CD, or OFFT B: basic, or G0; pin flags,
//     offsets, CBEAM warping and SA/SB must be blank or zero),
//   PBAR (A I1 I2 J; K1 K2: Timoshenko with ky = K1, kz = K2, blank or 0:
//     Euler-Bernoulli; NSM and I12 zero; stress points ignored),
//   PBEAM (constant section only; K1 K2 default 1.0; S1, S2, NSI, CW, M, N zero),
//   PBARL / PBEAML (TUBE, ROD, BAR, BOX, I; constant; Timoshenko with the
//     section code's shear factors, fem/library_sections.hpp),
//   CQUAD4 / CTRIA3 (MITC4 / DKT) with PSHELL (MID2 = MID1 or blank-refused,
//     12I/T^3 = 1, no NSM, no MID4; ZOFFS and corner thicknesses blank),
//   MAT1 (two of E, G, NU; RHO > 0; A, TREF, GE, ST, SC, SS not used: damping
//     is the mode set's),
//   CONM2 (mass, offset, inertia about the centre with NASTRAN's sign: the
//     matrix [I11 -I21 -I31; -I21 I22 -I32; -I31 -I32 I33]; CID -1, 0 or a
//     system whose axes at the grid are used),
//   RBE2 (GN, CM = 123456, GMi with THRU: a rigid link, eliminated),
//   SPC (D = 0) / SPC1 -> Model::spc_sets["SID"] (components in each grid's CD),
//   ASET / ASET1 (C = 123456) -> node set "ASET" (the spec's interfaces must
//     then be exactly these grids), SET1 -> node set "SET1 SID".
// Element sets: one per property and orientation vector, named "PID 7" (or
// "PID 7 v2", ... for further orientations).
//   CROD + PROD (MID A J C NSM; J blank = 0, C not used) / CONROD (G1 G2 MID A
//     J C NSM): rods (fem/rod_element.hpp), one set per PROD ("PID 7") and per
//     CONROD material and section ("CONROD <first EID>").
//
// Abaqus / CalculiX (keywords and parameters case-insensitive; names are
// upper-cased as Abaqus does): *HEADING, *NODE (NSET=), *ELEMENT (TYPE=B31,
// S4, S4R, S3, MASS, ROTARYI; ELSET=), *NSET / *ELSET (GENERATE), *BEAM
// SECTION (ELSET, MATERIAL, SECTION=PIPE|CIRC|RECT; second line n1, default
// (0, 0, -1); B31 is Timoshenko), *SHELL SECTION (ELSET, MATERIAL; thickness),
// *MATERIAL (NAME) with *ELASTIC (E, nu; isotropic) and *DENSITY, *MASS and
// *ROTARY INERTIA (ELSET of MASS / ROTARYI elements; I11 I22 I33 I12 I13 I23
// as the inertia tensor's components), *RIGID BODY (REF NODE, TIE NSET).
// The history data (*STEP ... *END STEP) is not read: mode sets come from the
// spec. Every NSET is also a constraint set (all six DOFs of its nodes fixed).
//
// Any other card or keyword is refused by name with its file and line.
#include <string>
#include <vector>

#include "fem/model.hpp"

namespace fmbd::fem {

enum class MeshFormat { Gmsh, Nastran, Abaqus };

/// The format of `path` by its extension (.bdf .dat .nas .blk .bulk: NASTRAN;
/// .inp: Abaqus; otherwise gmsh), or by `format` when not empty ("gmsh",
/// "nastran", "abaqus"; anything else is an InputError).
MeshFormat mesh_format(const std::string& path, const std::string& format = "");

/// Reads a NASTRAN or Abaqus deck. Throws InputError "FILE:LINE: CARD ...,
/// field N (NAME): expected ..., got ..." for a malformed field, a missing
/// reference (GRID, PID, MID, CID not found), a duplicate id, an unsupported
/// card, keyword or option.
Model read_fe_deck(const std::string& path, MeshFormat format);

/// The files a deck reads (itself and its INCLUDEs), for the source hash.
std::vector<std::string> fe_deck_files(const std::string& path, MeshFormat format);

Model read_nastran_deck(const std::string& path);
Model read_abaqus_deck(const std::string& path);

}  // namespace fmbd::fem
