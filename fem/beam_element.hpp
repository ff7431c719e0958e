#pragma once
// Two-node 3D beam element, Euler-Bernoulli or Timoshenko (shear correction
// factors ky, kz), in model axes. 12 DOFs: node 1 (u, theta), node 2 (u, theta).
//
// Stiffness: exact for the static Timoshenko beam (shear parameter
// Phi = 12 E I / (k G A L^2); Phi = 0 gives Euler-Bernoulli).
// Consistent mass: translational inertia with the cubic (shear-corrected)
// interpolation plus rotary inertia rho*I of the section and polar rho*(Iy+Iz)
// for torsion. Lumped mass: half the mass at each node (isotropic) and half the
// section's rotary inertia rho*L*diag(Iy+Iz, Iy, Iz) (element axes) at each node;
// no coupling between nodes. Mass, centre of mass, torsional and rotary inertia
// are exact; the transverse inertia about the centre is rho*A*L^3/4 instead of
// rho*A*L^3/12 (the end lumps already exceed it; the negative nodal inertia
// that would cancel the excess would make M indefinite). It converges as the
// mesh is refined.
#include <Eigen/Core>

#include "fem/model.hpp"

namespace fmbd::fem {

using Mat12 = Eigen::Matrix<double, 12, 12>;

/// Element axes: rows are e_x, e_y, e_z in model axes (a rotation matrix).
/// Throws InputError when the element has zero length or `v` is parallel to it.
Mat3 beam_axes(const Vec3& x1, const Vec3& x2, const Vec3& v);

/// Stiffness in model axes. Throws InputError for non-positive E, A, Iy, Iz, J
/// (and k for Timoshenko), zero length or a parallel orientation vector.
Mat12 beam_stiffness(const Vec3& x1, const Vec3& x2, const Material& mat, const BeamSection& sec);

/// Mass in model axes, consistent or lumped, rotary inertia included.
Mat12 beam_mass(const Vec3& x1, const Vec3& x2, const Material& mat, const BeamSection& sec,
                MassFormulation form);

/// Translational displacement field of the element at natural coordinate
/// xi in [0, 1] (0 at node 1): u(xi) = N(xi) * d, N is 3x12 in model axes,
/// the same interpolation the consistent mass matrix uses. Needed for the
/// modal integrals by element quadrature.
Eigen::Matrix<double, 3, 12> beam_translation_shape(const Vec3& x1, const Vec3& x2, const Material& mat,
                                                    const BeamSection& sec, double xi);

/// Rotation field at xi in [0, 1], 3x12 in model axes: the interpolation whose
/// rho I int N^T N dx is beam_mass's rotary part (linear torsion; the bending
/// rotations of the exact static Timoshenko solution, Przemieniecki eq. 11.42,
/// the derivatives of the Hermite cubics when Phi = 0). For the rotary modal
/// integrals (modes/modal_integrals.hpp).
Eigen::Matrix<double, 3, 12> beam_rotation_shape(const Vec3& x1, const Vec3& x2, const Material& mat,
                                                 const BeamSection& sec, double xi);

/// Derivative along the element of beam_translation_shape: du/ds = B(xi) * d,
/// s the arc length (d/ds = (1/L) d/dxi), B is 3x12 in model axes. Used by the
/// geometric stiffness (fem/geometric_stiffness.hpp).
Eigen::Matrix<double, 3, 12> beam_translation_shape_derivative(const Vec3& x1, const Vec3& x2, const Material& mat,
                                                               const BeamSection& sec, double xi);

}  // namespace fmbd::fem
