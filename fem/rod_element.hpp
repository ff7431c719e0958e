#pragma once
// Two-node rod (NASTRAN CROD/PROD, CONROD) in model axes: axial stiffness
// E A / L and torsion G J / L, nothing in bending or shear. 12 DOFs as the
// beam's: node 1 (u, theta), node 2 (u, theta).
//
// Mass, per length m' = rho A + nsm (nsm: non-structural mass per length,
// translational only). Consistent: the linear interpolation of all three
// translations, m' L / 6 [2 I, I; I, 2 I] (NASTRAN's coupled rod mass), and
// the polar inertia rho J of the torsion, rho J L / 6 [2, 1; 1, 2] on the
// axial rotations e . theta. Lumped: half of each at each node. rho J is the
// section's polar inertia only for a round section (solid or tube, J = Ip);
// for other sections it is the torsion constant, which is smaller. The
// rotations about axes normal to the rod have neither stiffness nor mass: at
// nodes only rods connect they are eliminated (unresisted_rotations, applied
// by fem::build_reduction, NASTRAN's AUTOSPC).
#include <Eigen/Core>
#include <vector>

#include "fem/model.hpp"

namespace fmbd::fem {

using Mat12 = Eigen::Matrix<double, 12, 12>;
using Shape3x12 = Eigen::Matrix<double, 3, 12>;

/// Unit axis x2 - x1; throws InputError for zero length.
Vec3 rod_axis(const Vec3& x1, const Vec3& x2);

/// Mass per length rho A + nsm.
double rod_mass_per_length(const Material& mat, const RodSection& sec);

/// Stiffness in model axes. Throws InputError for E <= 0, A <= 0, J < 0, nu
/// outside (-1, 0.5] or zero length.
Mat12 rod_stiffness(const Vec3& x1, const Vec3& x2, const Material& mat, const RodSection& sec);

/// Mass in model axes, consistent or lumped (header). Throws InputError as
/// rod_stiffness, and for rho < 0, nsm < 0 or rho A + nsm = 0.
Mat12 rod_mass(const Vec3& x1, const Vec3& x2, const Material& mat, const RodSection& sec, MassFormulation form);

/// Translation field at xi in [0, 1]: u = (1 - xi) u_1 + xi u_2 (3 x 12), the
/// interpolation of the consistent mass.
Shape3x12 rod_translation_shape(double xi);

/// Rotation field whose rho J int N^T N ds is the rotary part of rod_mass:
/// the axial component e e^T of the linear interpolation of the nodal
/// rotations (3 x 12, model axes).
Shape3x12 rod_rotation_shape(const Vec3& x1, const Vec3& x2, double xi);

/// Axial force (tension positive) from the 12 element DOFs.
double rod_axial_force(const Vec3& x1, const Vec3& x2, const Material& mat, const RodSection& sec,
                       const Eigen::Matrix<double, 12, 1>& d_e);

/// K_G of a rod carrying axial force N: N int B^T B ds = N / L [I, -I; -I, I]
/// on the translations (the definition of fem/geometric_stiffness.hpp with the
/// linear field; its part normal to the rod is the string stiffness
/// N / L (I - e e^T), its axial part N / L the beam's).
Mat12 rod_geometric_stiffness(const Vec3& x1, const Vec3& x2, double N);

/// A rotation axis at a node that no element resists: at a node that rods
/// touch and no beam, shell or rigid link does, every axis normal to the axes
/// of its rods with J > 0 (all three when none has J > 0). As NASTRAN's
/// AUTOSPC, by stiffness: a concentrated mass's rotary inertia at such a node
/// does not keep the axis (it would be a mode of zero frequency).
struct UnresistedRotation {
  int node = -1;
  Vec3 axis = Vec3::Zero();  ///< unit, model axes
};

/// Every unresisted rotation of the model, by node (0 to 3 axes per node).
std::vector<UnresistedRotation> unresisted_rotations(const Model& model);

}  // namespace fmbd::fem
