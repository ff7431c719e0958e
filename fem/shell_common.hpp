#pragma once
// Internals shared by the flat shell elements (fem/shell_element.hpp): the
// element frame (mean plane, axes, projected node coordinates, rigid offsets of
// warped quadrilaterals), input checks, the plane-stress matrix and the
// element-local stiffness of each element. Local DOFs per node, in element
// axes: (u, v, w, rx, ry, rz); u, v in-plane, w along the normal e3.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "core/so3.hpp"
#include "fem/model.hpp"

namespace fmbd::fem::shell {

using Vec2 = Eigen::Vector2d;

struct ShellFrame {
  int n = 0;                           ///< 3 or 4 nodes
  Mat3 R = Mat3::Identity();           ///< rows e1, e2, e3 in model axes (local = R * model)
  Vec3 origin = Vec3::Zero();          ///< node centroid (on the mean plane)
  std::array<Vec2, 4> p{};             ///< projected node coordinates in (e1, e2) about origin
  std::array<Vec3, 4> offset{};        ///< projected point minus node, model axes (zero when flat)
  double area = 0;                     ///< area of the projected element
  double warp = 0;                     ///< h / sqrt(area), 0 for triangles
};

/// Frame of the element with nodes x (3 or 4). Throws InputError naming `tag`
/// for a wrong node count, zero area, an inverted or non-convex quadrilateral,
/// or warp beyond kShellMaxWarp.
ShellFrame shell_frame(const std::vector<Vec3>& x, long tag);

/// A (6n x 6n): element-local DOFs = A * model DOFs (rotation to element axes
/// after the rigid offset from each node to its projected point).
Eigen::MatrixXd local_from_model(const ShellFrame& f);

/// Throws InputError naming `tag` for t <= 0, E <= 0, rho <= 0 or nu outside (-1, 0.5).
void check_shell_material(const Material& mat, double thickness, long tag);

/// Plane-stress elasticity [sxx, syy, sxy] = C [exx, eyy, 2exy].
Eigen::Matrix3d plane_stress(const Material& mat);

using core::skew;  // skew(a) b = a x b

/// The flat elements' local stiffness [6 n, 6 n] from its membrane-drilling
/// part Km (u, v, rz of each node) and its bending part Kb (w, rx, ry), each
/// [3 n, 3 n] in node order: the two fields do not couple in a flat element.
Eigen::MatrixXd membrane_plus_bending(const Eigen::MatrixXd& Km, const Eigen::MatrixXd& Kb);
/// The membrane-drilling DOFs (u, v, rz of each node, [3 n]) of element-local DOFs [6 n].
Eigen::VectorXd membrane_dofs(const Eigen::VectorXd& d_local);

/// Element-local stiffness, 24 x 24: MITC4 bending/shear + QM6 membrane + drilling.
Eigen::MatrixXd mitc4_local_stiffness(const ShellFrame& f, const Material& mat, double thickness);
/// Element-local stiffness, 18 x 18: DKT bending + Allman membrane + drilling.
Eigen::MatrixXd tri3_local_stiffness(const ShellFrame& f, const Material& mat, double thickness);

/// Membrane strains [exx, eyy, 2exy] (element axes) at the given points from
/// element-local DOFs (24 for MITC4, 18 for the triangle), with the element's
/// own membrane field: QM6 incompatible amplitudes recovered from the static
/// condensation; Allman's quadratic field driven by the drilling rotations.
/// Points as in fem::ShellQuadrature: (xi, eta) for the quadrilateral,
/// (L2, L3) for the triangle.
std::vector<Eigen::Vector3d> mitc4_membrane_strains(const ShellFrame& f, const Material& mat, double thickness,
                                                    const Eigen::VectorXd& d_local,
                                                    const std::vector<std::array<double, 2>>& points);
std::vector<Eigen::Vector3d> tri3_membrane_strains(const ShellFrame& f, const Eigen::VectorXd& d_local,
                                                   const std::vector<std::array<double, 2>>& points);

/// Bilinear shape functions and their (xi, eta) derivatives, node 1 at (-1,-1).
Eigen::Vector4d quad_shape(double xi, double eta);
Eigen::Matrix<double, 2, 4> quad_shape_derivatives(double xi, double eta);

/// 2-point Gauss abscissa 1/sqrt(3) (weights 1).
inline constexpr double kGauss2 = 0.57735026918962576451;

// ---- 9-node curved shell (MITC9, fem/shell_mitc9.cpp) ----
// Nodes in gmsh "Quadrilateral 9" order: corners (r, s) = (-1,-1), (1,-1),
// (1,1), (-1,1); edge midpoints (0,-1), (1,0), (0,1), (-1,0); centre (0,0).

/// Biquadratic Lagrange shape functions and their (r, s) derivatives.
Eigen::Matrix<double, 9, 1> quad9_shape(double r, double s);
Eigen::Matrix<double, 2, 9> quad9_shape_derivatives(double r, double s);

/// A point of the isoparametric mid-surface.
struct SurfacePoint {
  Vec3 x = Vec3::Zero();             ///< position, model axes
  Vec3 g_r = Vec3::Zero();           ///< dx/dr
  Vec3 g_s = Vec3::Zero();           ///< dx/ds
  double dA = 0;                     ///< |g_r x g_s|: area per dr ds
  Mat3 R = Mat3::Identity();         ///< rows e1 (along g_r), e2, e3 (unit normal g_r x g_s)
};
SurfacePoint quad9_surface_point(const std::vector<Vec3>& x, double r, double s);

/// Unit normals of the element's own mid-surface at its 9 nodes.
std::array<Vec3, 9> quad9_node_normals(const std::vector<Vec3>& x);

/// Throws InputError naming `tag` for a wrong node count, coincident corners,
/// or a surface Jacobian that vanishes or flips over the element (inverted,
/// misordered or badly placed midside nodes).
void check_quad9(const std::vector<Vec3>& x, long tag);

/// Stiffness, 54 x 54 in model axes (6 DOFs per node, the rotations the full
/// rotation vectors), with the nodal directors (unit vectors) `directors`.
Eigen::MatrixXd mitc9_stiffness(const std::vector<Vec3>& x, const std::array<Vec3, 9>& directors,
                                const Material& mat, double thickness);

/// Assumed (MITC9) membrane strains [e11, e22, 2e12] of the mid-surface in the
/// frame SurfacePoint::R at each (r, s) of `points`, from the 54 DOFs d_e
/// (model axes).
std::vector<Eigen::Vector3d> mitc9_membrane_strains(const std::vector<Vec3>& x, const Eigen::VectorXd& d_e,
                                                    const std::vector<std::array<double, 2>>& points);

}  // namespace fmbd::fem::shell
