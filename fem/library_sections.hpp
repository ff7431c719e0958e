#pragma once
// Beam sections of imported decks by shape and dimensions (fem/fe_deck.hpp),
// computed as our own section code does (BeamSection::circular_tube and
// ::rectangle, Cowper's shear factors) so that a deck and a spec describing the
// same tube give the same model. Element axes as in fem/model.hpp.
//
// NASTRAN PBARL / PBEAML (y_elem up, z_elem to the right in NASTRAN's figures):
//   TUBE: DIM1 outer radius, DIM2 inner radius
//   ROD:  DIM1 radius
//   BAR:  DIM1 width along z, DIM2 height along y
//   BOX:  DIM1 width along z, DIM2 height along y, DIM3 thickness of the two
//         walls across y (top, bottom), DIM4 thickness of the two side walls
//   I:    DIM1 depth along y, DIM2 / DIM3 bottom / top flange width along z,
//         DIM4 web thickness, DIM5 / DIM6 bottom / top flange thickness; only
//         the doubly symmetric I (DIM2 = DIM3, DIM5 = DIM6): otherwise the
//         centroid is off the shear centre, which our beam cannot represent.
// BOX and I, where our model differs from NASTRAN's own section code: A, Iy,
// Iz exact; J by thin-walled theory (BOX: Bredt, 4 A_m^2 / (sum of wall
// length / thickness) on the wall mid-lines; I: sum of b t^3 / 3 with the web
// between the flange mid-lines); shear factors as the area of the walls
// parallel to the shear over A (BOX: 2 DIM2 DIM4 along y, 2 DIM1 DIM3 along z;
// I: the web DIM1 DIM4 along y, 5/6 of the flanges 2 DIM2 DIM5 along z).
//
// Abaqus *BEAM SECTION (local 1 = our y, local 2 = our z):
//   PIPE: r outer radius, t wall;  CIRC: r;  RECT: a along 1, b along 2.
#include <string>
#include <vector>

#include "fem/model.hpp"

namespace fmbd::fem {

/// The section of NASTRAN TYPE (TUBE, ROD, BAR, BOX, I) from DIM1..DIMn.
/// Throws InputError naming the type and the dimension for a wrong count, a
/// non-positive dimension or an impossible shape (walls thicker than the
/// section, an unsymmetric I).
BeamSection nastran_library_section(const std::string& type, const std::vector<double>& dim, double nu);

/// Number of dimensions of NASTRAN TYPE; 0 for a type we do not support.
int nastran_library_dimensions(const std::string& type);

/// The section of Abaqus SECTION= PIPE, CIRC or RECT from its data line.
BeamSection abaqus_library_section(const std::string& type, const std::vector<double>& dim, double nu);

}  // namespace fmbd::fem
