#include "fem/line_element.hpp"

#include "core/errors.hpp"
#include "fem/beam_element.hpp"
#include "fem/geometric_stiffness.hpp"

namespace fmbd::fem {
namespace {

bool is_rod(const ElementSet& set) {
  if (set.kind == SetKind::Shell) throw InputError("its set is a shell set, not a beam or rod set");
  return set.kind == SetKind::Rod;
}

}  // namespace

const char* line_element_kind(const ElementSet& set) { return set.kind == SetKind::Rod ? "rod" : "beam"; }

Mat12 line_element_stiffness(const Vec3& x1, const Vec3& x2, const ElementSet& set) {
  return is_rod(set) ? rod_stiffness(x1, x2, set.material, set.rod) : beam_stiffness(x1, x2, set.material, set.beam);
}

Mat12 line_element_mass(const Vec3& x1, const Vec3& x2, const ElementSet& set, MassFormulation form) {
  return is_rod(set) ? rod_mass(x1, x2, set.material, set.rod, form)
                     : beam_mass(x1, x2, set.material, set.beam, form);
}

double line_element_axial_force(const Vec3& x1, const Vec3& x2, const ElementSet& set,
                                const Eigen::Matrix<double, 12, 1>& d_e) {
  return is_rod(set) ? rod_axial_force(x1, x2, set.material, set.rod, d_e)
                     : beam_axial_force(x1, x2, set.material, set.beam, d_e);
}

Mat12 line_element_geometric_stiffness(const Vec3& x1, const Vec3& x2, const ElementSet& set, double N) {
  return is_rod(set) ? rod_geometric_stiffness(x1, x2, N)
                     : beam_geometric_stiffness(x1, x2, set.material, set.beam, N);
}

}  // namespace fmbd::fem
