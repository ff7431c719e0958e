#pragma once
// The two-node line elements of Model::beams, by their set's kind: beams
// (fem/beam_element.hpp) or rods (fem/rod_element.hpp). One dispatch for the
// assembly, the strain energy and the geometric stiffness.
#include <Eigen/Core>

#include "fem/model.hpp"
#include "fem/rod_element.hpp"

namespace fmbd::fem {

/// "beam" or "rod", for messages.
const char* line_element_kind(const ElementSet& set);

/// Element stiffness and mass in model axes. Throws InputError (the
/// element's own checks) and for a set that is neither a beam nor a rod set.
Mat12 line_element_stiffness(const Vec3& x1, const Vec3& x2, const ElementSet& set);
Mat12 line_element_mass(const Vec3& x1, const Vec3& x2, const ElementSet& set, MassFormulation form);

/// Axial force (tension positive) from the 12 element DOFs, and the element
/// K_G under that force (fem/geometric_stiffness.hpp).
double line_element_axial_force(const Vec3& x1, const Vec3& x2, const ElementSet& set,
                                const Eigen::Matrix<double, 12, 1>& d_e);
Mat12 line_element_geometric_stiffness(const Vec3& x1, const Vec3& x2, const ElementSet& set, double N);

}  // namespace fmbd::fem
