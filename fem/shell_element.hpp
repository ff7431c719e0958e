#pragma once
// Flat shell elements in model axes, 6 DOFs per node (ux, uy, uz, rx, ry, rz):
//
//  * 4-node quadrilateral: MITC4 bending and transverse shear (Dvorkin & Bathe
//    1984: covariant shear strains tied at the edge midpoints, so no shear
//    locking) + QM6 membrane (Taylor, Beresford & Wilson 1976 incompatible
//    modes, condensed) so in-plane bending of rectangles and parallelograms is
//    exact (no in-plane shear locking of the bilinear membrane).
//  * 3-node triangle: DKT bending (Batoz, Bathe & Ho 1980; discrete Kirchhoff,
//    transverse shear neglected: a thin-shell element, free of shear locking by
//    construction) + Allman (1984) membrane, whose quadratic edge-normal
//    displacement is driven by the drilling rotations. MITC3 (Lee & Bathe 2004)
//    was tried first and locks in thin plates (lambda 1.48x the Kirchhoff value
//    on a 16x16 simply supported mesh at a/h = 1000), as its P1 rotations with
//    edge-tied shear over-constrain the Kirchhoff limit. The Allman membrane
//    is stiff in in-plane bending across elongated triangles (its tangential
//    edge displacement is linear): prefer quadrilaterals where that matters.
//  * Drilling: the Hughes-Brezzi (1989) term  gamma t int (rz - omega(u))^2 dA,
//    omega(u) = (v,x - u,y)/2 the in-plane rotation of the membrane field
//    (incompatible modes included), gamma = kShellDrillingRatio * G. It
//    vanishes for rigid motions and constant strains, so rigid-body modes and
//    patch tests stay exact, and makes flat assemblies non-singular.
//
// Element axes: e3 = unit normal from the node ordering (counter-clockwise
// about e3): (x2-x1) x (x3-x1) for the triangle, (x3-x1) x (x4-x2) for the
// quadrilateral; e1 along the element's xi direction ((x2+x3-x1-x4), projected);
// e2 = e3 x e1. A warped quadrilateral is projected onto its mean plane (through
// the node centroid, normal e3); the nodes sit at +-h from it and the element is
// attached to them by rigid offsets (u_p = u + r x (p - x)), which keeps the six
// rigid-body modes exact. Accepted warp: h / sqrt(A) <= kShellMaxWarp.
//
//  * 9-node quadrilateral (gmsh "Quadrilateral 9"): MITC9, a curved
//    isoparametric continuum-based shell (Bucalem & Bathe 1993, "Higher-order
//    MITC general shell elements", IJNME 36, 3729-3754; kinematics of Ahmad,
//    Irons & Zienkiewicz 1970; Bathe, "Finite Element Procedures", 2nd ed.,
//    Sec. 5.4). Fibres along nodal directors (shell_directors: the averaged
//    normals of the elements meeting at a node, per side of a fold); in-plane
//    and transverse shear strains interpolated from tying points (the MITC9
//    scheme, fem/shell_mitc9.cpp), which removes shear and membrane locking;
//    the in-plane ones tied on the element centre's base vectors, so that the
//    membrane and bending patch tests are exact on straight-sided distorted
//    elements (Bucalem & Bathe's tying on the points' own base vectors leaves
//    a residual there; identical to it where the surface metric is constant)
//    and hold in the weak sense on curved-edged ones (see the .cpp);
//    the same Hughes-Brezzi drilling term on the mid-surface. Curved elements
//    add the wall's plane-stress thickness change z eps_zz, eps_zz = -nu/(1 - nu)
//    tr(eps_m), to the in-plane strains (fixed-length fibres alone are up to
//    4.4e-4 stiff on a tube's ovalling modes; issue 13). The geometry is
//    the biquadratic interpolation of the nodes: no facets, so a mesh whose
//    midside nodes lie on the true surface converges to the curved shell.
//    The 8-node serendipity quadrilateral is not provided (its MITC8 form
//    locks on distorted meshes; Bucalem & Bathe 1993).
//
// Material: isotropic, plane stress; transverse shear factor 5/6.
// Mass (consistent): translations rho t int N^T N dA with the (bi)linear N of
// shell_translation_shape (biquadratic on the curved mid-surface for 9 nodes);
// rotary inertia rho t^3/12 int N^T N dA for the two rotations about axes in
// the tangent plane (the local normal at each quadrature point for 9 nodes);
// none for the drilling rotation (a fibre has no inertia about its own axis),
// so R^T M R is the exact rigid mass of the plate.
// Lumped: row sums of the consistent translational mass (exact total mass and
// centre of mass) and rho t^3/12 A_i for the in-plane rotations at each node.
// (The 9-node row sums are all positive: 1/36, 4/36, 16/36 of a rectangle's
// mass at corners, midsides and centre.)
#include <Eigen/Core>
#include <array>
#include <vector>

#include "fem/model.hpp"

namespace fmbd::fem {

/// gamma / G of the Hughes-Brezzi drilling term. Small, so that it does not
/// stiffen faceted curved shells, yet large enough to keep K well conditioned.
constexpr double kShellDrillingRatio = 1e-2;
/// Largest accepted warp of a quadrilateral: h / sqrt(A), h the nodes' distance
/// from the mean plane, A the projected area (0.05 twists opposite edges by
/// about 11 degrees relative to each other).
constexpr double kShellMaxWarp = 0.05;
/// Transverse shear correction factor.
constexpr double kShellShearFactor = 5.0 / 6.0;

struct ShellMatrices {
  Eigen::MatrixXd K;  ///< 6n x 6n stiffness, model axes
  Eigen::MatrixXd M;  ///< 6n x 6n mass (consistent with rotary inertia, or lumped)
};

/// Largest angle between two elements' normals at a node for them to share
/// one averaged director (9-node shells); beyond it (a fold, a junction) each
/// side keeps its own.
constexpr double kShellDirectorAngleDeg = 20.0;

/// n = 3, 4 or 9 node coordinates (counter-clockwise about the intended normal;
/// 9: gmsh "Quadrilateral 9" order). Throws InputError naming `tag` for
/// degenerate elements (zero area, repeated nodes), inverted or non-convex
/// quadrilaterals, warp beyond kShellMaxWarp, non-positive thickness, E or
/// density, or nu outside (-1, 0.5). `directors` (9 unit vectors, 9-node
/// elements only) are the fibre directions at the nodes; null takes the
/// element's own normals there (exact for one element, and for a mesh whose
/// elements meet with a common tangent plane).
ShellMatrices shell_matrices(const std::vector<Vec3>& x, const Material& mat, double thickness,
                             MassFormulation form, long tag, const std::array<Vec3, 9>* directors = nullptr);

/// Nodal directors of the 9-node shells of `model`, one array per element of
/// model.shells in that order (left empty, zeros, for 3- and 4-node shells):
/// at each node the normalised sum of the unit normals of the 9-node shells
/// meeting there whose normal is within kShellDirectorAngleDeg of this
/// element's. Every assembly of 9-node stiffness uses these.
std::vector<std::array<Vec3, 9>> shell_directors(const Model& model);

/// Consistent nodal load vector (6n, model axes) of a uniform pressure p (force
/// per area) acting along the element normal e3 (see above): f = p int N^T e3 dA
/// on the translations (the rigid offsets of a warped quad add nodal moments).
Eigen::VectorXd shell_pressure_load(const std::vector<Vec3>& x, double p, long tag);

/// Translational field of the element's (projected) mid-surface at natural
/// coordinates (xi, eta): u = N * d, N is 3 x 6n in model axes, the
/// interpolation the consistent mass integrates. Quadrilateral: xi, eta in
/// [-1, 1] (node 1 at (-1,-1), counter-clockwise); triangle: xi = L2, eta = L3
/// (area coordinates of nodes 2 and 3).
Eigen::MatrixXd shell_translation_shape(const std::vector<Vec3>& x, double xi, double eta);

/// Quadrature rule that integrates the consistent mass exactly: points
/// (xi, eta) as above and weights including the area Jacobian (sum = area).
/// 2x2 Gauss for the quadrilateral, the 3-point (degree 2) rule for the
/// triangle, 3x3 Gauss for the 9-node quadrilateral (exact on a flat element
/// with a bilinear map; on a curved one up to the variation of the area
/// Jacobian).
struct ShellQuadrature {
  std::vector<std::array<double, 2>> points;  ///< (xi, eta)
  std::vector<double> weights;                ///< include the area Jacobian
  std::vector<Vec3> normals;                  ///< unit normal of the mid-surface at each point
};
ShellQuadrature shell_mass_quadrature(const std::vector<Vec3>& x);

/// Unit normal at each node: the element's e3 for 3 and 4 nodes, the curved
/// mid-surface's own normal at the node for 9 (the lumped rotary inertia's).
std::vector<Vec3> shell_node_normals(const std::vector<Vec3>& x);

}  // namespace fmbd::fem
