// Section properties from dimensions (BeamSection::circular_tube, ::rectangle).
//
// Conventions (element axes, see fem/model.hpp): y and z are the section axes;
// Iy = integral z^2 dA resists bending in the x-z plane, Iz = integral y^2 dA
// resists bending in the x-y plane. Shear correction factors are Cowper's
// (G. R. Cowper, "The shear coefficient in Timoshenko's beam theory",
// J. Appl. Mech. 33, 1966, Table 1).
#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "fem/model.hpp"

namespace fmbd::fem {
namespace {

void check_dimension(const char* section, const char* what, double value) {
  if (!(value > 0) || !std::isfinite(value))
    throw InputError(msg(section, " section: expected ", what, " > 0, got ", value));
}

void check_poisson(const char* section, double nu) {
  if (!(nu > -1.0 && nu <= 0.5))
    throw InputError(msg(section, " section: expected Poisson's ratio nu in (-1, 0.5], got ", nu));
}

// Saint-Venant torsion constant of a solid a x b rectangle, a >= b:
// J = a b^3 / 3 [1 - 192 b / (pi^5 a) sum_{n odd} tanh(n pi a / (2 b)) / n^5]
// (Timoshenko & Goodier, Theory of Elasticity, Sec. 109).
double rectangle_torsion_constant(double a, double b) {
  const double pi = std::numbers::pi;
  double sum = 0;
  for (int n = 1; n < 200; n += 2) {
    const double term = std::tanh(n * pi * a / (2 * b)) / std::pow(n, 5);
    sum += term;
    if (term < 1e-17 * sum) break;
  }
  return a * b * b * b / 3.0 * (1.0 - 192.0 * b / (std::pow(pi, 5) * a) * sum);
}

}  // namespace

BeamSection BeamSection::circular_tube(double outer_diameter, double wall, double nu) {
  check_dimension("circular-tube", "outer diameter", outer_diameter);
  check_dimension("circular-tube", "wall thickness", wall);
  check_poisson("circular-tube", nu);
  const double ro = 0.5 * outer_diameter;
  // wall == radius is the solid circle; thicker is impossible.
  if (wall > ro)
    throw InputError(msg("circular-tube section: wall thickness ", wall, " exceeds the outer radius ", ro,
                         " (outer diameter ", outer_diameter, ")"));
  const double ri = ro - wall;
  const double pi = std::numbers::pi;
  BeamSection s;
  s.A = pi * (ro * ro - ri * ri);
  s.Iy = s.Iz = 0.25 * pi * (std::pow(ro, 4) - std::pow(ri, 4));
  s.J = s.Iy + s.Iz;  // polar moment: exact for a circular section
  // Cowper, hollow circle, m = ri / ro.
  const double m = ri / ro, q = (1 + m * m) * (1 + m * m);
  s.ky = s.kz = 6 * (1 + nu) * q / ((7 + 6 * nu) * q + (20 + 12 * nu) * m * m);
  s.shape = "circular-tube";
  return s;
}

BeamSection BeamSection::rectangle(double width_y, double height_z, double nu) {
  check_dimension("rectangle", "width (along y)", width_y);
  check_dimension("rectangle", "height (along z)", height_z);
  check_poisson("rectangle", nu);
  const double b = width_y, h = height_z;
  BeamSection s;
  s.A = b * h;
  s.Iy = b * h * h * h / 12.0;  // integral z^2 dA
  s.Iz = h * b * b * b / 12.0;  // integral y^2 dA
  s.J = rectangle_torsion_constant(std::max(b, h), std::min(b, h));
  s.ky = s.kz = 10 * (1 + nu) / (12 + 11 * nu);  // Cowper, rectangle
  s.shape = "rectangle";
  return s;
}

}  // namespace fmbd::fem
