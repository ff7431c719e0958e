#pragma once
// Flat shell elements in model axes: the 4-node MITC4 quadrilateral (assumed
// transverse shear strains, free of shear locking; membrane by ... see source)
// and a 3-node triangle, both with a drilling stiffness. 6 DOFs per node.
// Element axes from the mesh: normal from the node ordering (counter-clockwise).
#include <Eigen/Core>
#include <vector>

#include "fem/model.hpp"

namespace fmbd::fem {

struct ShellMatrices {
  Eigen::MatrixXd K;  ///< 6n x 6n stiffness, model axes
  Eigen::MatrixXd M;  ///< 6n x 6n mass (consistent with rotary inertia, or lumped)
};

/// n = 3 or 4 node coordinates. Throws InputError naming `tag` for degenerate
/// or inverted elements (zero area, warp beyond the limit in the source),
/// non-positive thickness, E or density.
ShellMatrices shell_matrices(const std::vector<Vec3>& x, const Material& mat, double thickness,
                             MassFormulation form, long tag);

/// Consistent nodal load vector (6n) of a uniform pressure p acting along the
/// element normal (positive along n = (x2-x1) x (x3-x1) direction convention of the source).
Eigen::VectorXd shell_pressure_load(const std::vector<Vec3>& x, double p, long tag);

/// Translational field at natural coordinates (xi, eta) in the element's
/// parent domain: u = N * d, 3 x 6n, as used by the consistent mass. Also the
/// parent-domain quadrature rule that integrates the mass: points and weights
/// with the area Jacobian included (sum of weights = area).
Eigen::MatrixXd shell_translation_shape(const std::vector<Vec3>& x, double xi, double eta);
struct ShellQuadrature {
  std::vector<std::array<double, 2>> points;  ///< (xi, eta)
  std::vector<double> weights;                ///< include the area Jacobian
};
ShellQuadrature shell_mass_quadrature(const std::vector<Vec3>& x);

}  // namespace fmbd::fem
