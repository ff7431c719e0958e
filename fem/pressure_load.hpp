#pragma once
// Load vectors for the static solve (fem/static_solve.hpp): a uniform pressure
// on a shell element set, assembled from each element's consistent load
// (shell_pressure_load in fem/shell_element.hpp).
#include <Eigen/Core>
#include <string>

#include "fem/model.hpp"

namespace fmbd::fem {

/// Full-DOF load vector (6 per node) of a uniform pressure p (force per area)
/// along each element's normal e3 on every shell of the set `set_name`.
/// Throws InputError naming the model's source when the set is missing (listing
/// the sets) or is not a shell set, and naming the element when it is degenerate.
Eigen::VectorXd shell_set_pressure_load(const Model& model, const std::string& set_name, double p);

}  // namespace fmbd::fem
