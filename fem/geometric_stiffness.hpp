#pragma once
// Geometric (initial-stress) stiffness K_G of a prestressed body, in model
// axes, from the nodal displacement vector u of a static solution (6 DOFs per
// node, the layout of fem/assembly.hpp). The strain energy gained by a
// displacement field v superposed on the prestress sigma(u) is
//   (1/2) v^T K_G v = (1/2) int sigma_jk (dv_i/dx_j) (dv_i/dx_k) dV,
// summed over the three translation components i (the nonlinear part of the
// Green-Lagrange strain); K_G is linear in u and symmetric. Positive K_G
// (tension) stiffens, negative (compression) softens: the buckling loads of
// K phi = lambda (-K_G) phi are lambda times the load that produced u.
//
// Two-node beam: the axial force N = E A (e_x . (u_2 - u_1)) / L from the
// element's axial strain (constant along a two-node element), and
//   K_G = N int_0^L B^T B ds,  B = d/ds of the translation interpolation
// (fem::beam_translation_shape_derivative: linear axial, the beam's own cubic
// transverse shape, shear-corrected for Timoshenko), over all three
// translation components. For Euler-Bernoulli this is the standard
// (Przemieniecki, Theory of Matrix Structural Analysis, 1968; Cook et al.,
// Concepts and Applications of FEA) N/(30L) [36, 3L, -36, 3L; 3L, 4L^2, -3L,
// -L^2; ...] in each bending plane plus N/L [1, -1; -1, 1] on the axial
// translations. 3-point Gauss integrates it exactly (B is quadratic in s).
// Neglected: torsion and bending moments (the Wagner and moment terms of
// lateral-torsional buckling; they make the element K_G depend on how end
// moments are applied and vanish for the axial prestress that dominates the
// inertial load cases of slender members), and the transverse shear force.
//
// Two-node rod (fem/rod_element.hpp): the same definition with its linear
// translation field, N / L [I, -I; -I, I] on the translations.
//
// Flat shells (3- and 4-node, fem/shell_element.hpp): membrane stress
// resultants [N_11, N_22, N_12] = t C [e_11, e_22, 2 e_12] (plane stress,
// thickness t) from the element's own membrane strain of u (the QM6 field with
// its incompatible amplitudes for the quadrilateral, Allman's field for the
// triangle) at the points of fem::shell_mass_quadrature (2x2 Gauss; the
// triangle's 3-point rule), and
//   K_G = int sum_{i=1..3} (grad N u_i)^T [N_ab] (grad N u_i) dA
// in the element plane, with N the element's translation interpolation
// (bilinear / linear of the projected nodes; a warped quadrilateral's rigid
// offsets carried as in the mass). Neglected: bending moments and transverse
// shear forces (their contribution is of order t^2 / L^2 relative to the
// membrane one for thin shells) and the rotation DOFs (the in-plane
// interpolation of the normal rotation is not a shape of the mid-surface).
// 9-node MITC9 shells: the same K_G with the resultants from the element's
// assumed (tied) membrane strains at the 3x3 Gauss points, each in that
// point's tangent frame (fem::shell::SurfacePoint::R: e1 along dx/dr), and the
// gradients of the biquadratic N on the curved mid-surface in that frame.
// Membrane-only K_G is the usual choice for flat shell elements: the
// inertial load cases of a thin-walled body are carried by membrane stress.
// The linear triangle's K_G
// converges more slowly than the quadrilateral's: prefer quadrilaterals for
// buckling.
#include <Eigen/Core>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/beam_element.hpp"
#include "fem/model.hpp"

namespace fmbd::fem {

/// Axial force of a beam (tension positive) from its 12 element DOFs d_e
/// (node 1 then node 2, (u, theta) each, model axes).
double beam_axial_force(const Vec3& x1, const Vec3& x2, const Material& mat, const BeamSection& sec,
                        const Eigen::Matrix<double, 12, 1>& d_e);

/// Element K_G of a beam carrying axial force N (model axes, 12 x 12).
Mat12 beam_geometric_stiffness(const Vec3& x1, const Vec3& x2, const Material& mat, const BeamSection& sec, double N);

/// Membrane stress resultants [N_11, N_22, N_12] (force per length, element
/// axes e1, e2 of fem::shell::shell_frame; for 9 nodes the frame of each
/// point, fem::shell::quad9_surface_point) at the points of
/// fem::shell_mass_quadrature(x), from the element's 6n DOFs d_e (model axes).
std::vector<Eigen::Vector3d> shell_membrane_resultants(const std::vector<Vec3>& x, const Material& mat,
                                                       double thickness, const Eigen::VectorXd& d_e, long tag);

/// Element K_G of a shell (6n x 6n, model axes) from its 6n DOFs d_e. Throws
/// InputError naming `tag` as fem::shell_matrices does.
Eigen::MatrixXd shell_geometric_stiffness(const std::vector<Vec3>& x, const Material& mat, double thickness,
                                          const Eigen::VectorXd& d_e, long tag);

/// A rank's part of the modal projections Phi^T K_G(u_c) Phi over the items
/// [first, last): `rows` holds, at rows node_row[n].. for each node n of those
/// items, the modes (the first `nm` columns) and the load-case displacements
/// u_c (the others). Returns the nc NM x NM sums, column-major one after the
/// other (for MPI_Reduce); summed over a partition of the items they equal
/// Phi^T assemble_geometric_stiffness(model, u_c) Phi to round-off.
std::vector<double> geometric_stiffness_projection_sums(const Model& model, const Eigen::MatrixXd& rows,
                                                        const std::vector<int>& node_row, int nm, int first, int last);

/// Global sparse K_G (num_dofs x num_dofs, both triangles stored) of the
/// prestress of the full displacement vector u (num_dofs). Concentrated masses
/// and rigid links carry no stress. Element errors propagate as InputError
/// naming the element.
SparseMatrix assemble_geometric_stiffness(const Model& model, const Eigen::VectorXd& u);

}  // namespace fmbd::fem
