#pragma once
// Linear vector fields over the body, b(rho) = b0 + G rho with rho = x - x_q:
// the body forces per unit mass of the inertial load cases
// (modes/geometric_stiffness_cases.hpp) and, with G skew, the rigid motions
// (fem::rigid_body_modes' columns: translation e_a is b0 = e_a; rotation
// about e_a is G = [e_a]x). Their nodal DOF vector has translations b(rho_n)
// and rotations the field's rigid rotation, the axial vector of (G - G^T) / 2.
#include <Eigen/Core>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/model.hpp"

namespace fmbd::fem {

struct LinearField {
  Vec3 b0 = Vec3::Zero();
  Mat3 G = Mat3::Zero();
};

/// The field's DOFs at node `n` (6 values).
Eigen::Matrix<double, 6, 1> linear_field_node_dofs(const Model& model, int n, const Vec3& x_q, const LinearField& f);

/// The field's DOF vector over the model (num_dofs).
Eigen::VectorXd linear_field_dofs(const Model& model, const Vec3& x_q, const LinearField& f);

/// M d_f for each field f, summed over the element items [first, last) of
/// fem::visit_elements (the body's own mass, concentrated masses included):
/// num_dofs x fields.size(), zero outside those items' nodes. Summed over a
/// partition of the items it equals the assembled M times the DOF vectors to
/// round-off (a rank's part of the distributed load cases).
Eigen::MatrixXd element_mass_times_fields(const Model& model, MassFormulation form, const Vec3& x_q,
                                          const std::vector<LinearField>& fields, int first, int last);

}  // namespace fmbd::fem
