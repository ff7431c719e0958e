// Library beam sections of imported decks (see fem/library_sections.hpp).
#include "fem/library_sections.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace fmbd::fem {
namespace {

void check_count(const char* who, const std::string& type, const std::vector<double>& dim, size_t n) {
  if (dim.size() != n)
    throw InputError(msg(who, " ", type, ": expected ", n, " dimensions, got ", dim.size()));
  for (size_t i = 0; i < n; ++i)
    if (!(dim[i] > 0) || !std::isfinite(dim[i]))
      throw InputError(msg(who, " ", type, ": expected DIM", i + 1, " > 0, got ", dim[i]));
}

BeamSection box(const std::vector<double>& d) {
  const double b = d[0], h = d[1], t1 = d[2], t2 = d[3];
  const double bi = b - 2 * t2, hi = h - 2 * t1;
  if (!(bi > 0) || !(hi > 0))
    throw InputError(msg("PBARL/PBEAML BOX: the walls fill the section (expected DIM1 > 2 DIM4 and DIM2 > 2 DIM3, "
                         "got DIM1 ", b, ", DIM2 ", h, ", DIM3 ", t1, ", DIM4 ", t2, ")"));
  BeamSection s;
  s.A = b * h - bi * hi;
  s.Iz = (b * h * h * h - bi * hi * hi * hi) / 12.0;  // integral y^2 dA, y along the height
  s.Iy = (h * b * b * b - hi * bi * bi * bi) / 12.0;
  const double bm = b - t2, hm = h - t1;              // wall mid-lines
  s.J = 2.0 * t1 * t2 * bm * bm * hm * hm / (bm * t2 + hm * t1);
  s.ky = 2.0 * h * t2 / s.A;
  s.kz = 2.0 * b * t1 / s.A;
  s.shape = "box";
  return s;
}

BeamSection i_section(const std::vector<double>& d) {
  if (d[1] != d[2] || d[4] != d[5])
    throw InputError(msg("PBARL/PBEAML I: only the doubly symmetric I is supported (expected DIM2 = DIM3 and "
                         "DIM5 = DIM6, got DIM2 ", d[1], ", DIM3 ", d[2], ", DIM5 ", d[4], ", DIM6 ", d[5],
                         "); an unsymmetric I has its centroid off the shear centre"));
  const double h = d[0], bf = d[1], tw = d[3], tf = d[4];
  const double hw = h - 2 * tf;
  if (!(hw > 0) || !(tw < bf))
    throw InputError(msg("PBARL/PBEAML I: expected DIM1 > DIM5 + DIM6 and DIM4 < DIM2, got DIM1 ", h, ", DIM2 ", bf,
                         ", DIM4 ", tw, ", DIM5 ", tf));
  BeamSection s;
  s.A = 2 * bf * tf + hw * tw;
  s.Iz = (bf * h * h * h - (bf - tw) * hw * hw * hw) / 12.0;
  s.Iy = (2 * tf * bf * bf * bf + hw * tw * tw * tw) / 12.0;
  s.J = (2 * bf * tf * tf * tf + (h - tf) * tw * tw * tw) / 3.0;
  s.ky = h * tw / s.A;
  s.kz = 5.0 / 6.0 * 2 * bf * tf / s.A;
  s.shape = "I";
  return s;
}

}  // namespace

int nastran_library_dimensions(const std::string& type) {
  if (type == "TUBE" || type == "BAR") return 2;
  if (type == "ROD") return 1;
  if (type == "BOX") return 4;
  if (type == "I") return 6;
  return 0;
}

BeamSection nastran_library_section(const std::string& type, const std::vector<double>& dim, double nu) {
  const int n = nastran_library_dimensions(type);
  if (n == 0)
    throw InputError(msg("PBARL/PBEAML TYPE '", type, "' is not supported (expected TUBE, ROD, BAR, BOX or I)"));
  check_count("PBARL/PBEAML", type, dim, n);
  if (type == "TUBE") {
    if (!(dim[1] < dim[0]))
      throw InputError(msg("PBARL/PBEAML TUBE: expected the inner radius DIM2 < the outer radius DIM1, got DIM1 ",
                           dim[0], ", DIM2 ", dim[1]));
    return BeamSection::circular_tube(2 * dim[0], dim[0] - dim[1], nu);
  }
  if (type == "ROD") return BeamSection::circular_tube(2 * dim[0], dim[0], nu);
  if (type == "BAR") return BeamSection::rectangle(dim[1], dim[0], nu);
  if (type == "BOX") return box(dim);
  return i_section(dim);
}

BeamSection abaqus_library_section(const std::string& type, const std::vector<double>& dim, double nu) {
  if (type == "PIPE") {
    check_count("*BEAM SECTION", type, dim, 2);
    return BeamSection::circular_tube(2 * dim[0], dim[1], nu);
  }
  if (type == "CIRC") {
    check_count("*BEAM SECTION", type, dim, 1);
    return BeamSection::circular_tube(2 * dim[0], dim[0], nu);
  }
  if (type == "RECT") {
    check_count("*BEAM SECTION", type, dim, 2);
    return BeamSection::rectangle(dim[0], dim[1], nu);
  }
  throw InputError(msg("*BEAM SECTION SECTION=", type, " is not supported (expected PIPE, CIRC or RECT)"));
}

}  // namespace fmbd::fem
