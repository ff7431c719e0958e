#pragma once
// Strain energy of a displacement field, element by element, with each
// element's rigid motion removed before its stiffness is applied.
//
// Why: the eigenvalue of a rigid-body mode computed from the assembled K is
// not zero but roundoff, of order eps * lambda_max (for an 80-element beam
// |f_rigid| / f_1 ~ 1e-5 .. 1e-4): x^T K x cancels terms of size
// |K| |x|^2. Each element's K_e annihilates rigid motions exactly in exact
// arithmetic, so u_e^T K_e u_e = d_e^T K_e d_e with d_e = u_e minus the rigid
// motion of the element's first node; for a near-rigid mode d_e is itself
// tiny and the product carries no cancellation. The quotient 2U / (x^T M x)
// is then the rigid mode's eigenvalue to the accuracy of the mode, not of
// the matrix norm.
#include <Eigen/Core>

#include "fem/constraints.hpp"
#include "fem/eigensolver.hpp"
#include "fem/model.hpp"

namespace fmbd::fem {

/// U = 1/2 sum_e d_e^T K_e d_e for the full-DOF field u (6 per node).
double strain_energy(const Model& model, const Eigen::VectorXd& u);

/// Replaces sol.rigid_omega2 by 2U / (x^T M x) of each rigid mode (x on the
/// reduced DOFs of `red`, M the reduced mass); the Lanczos values stay in
/// sol.rigid_omega2_lanczos for the report.
void refine_rigid_eigenvalues(const Model& model, const Reduction& red, const SparseMatrix& Mr,
                              EigenSolution& sol);

}  // namespace fmbd::fem
