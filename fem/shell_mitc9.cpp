// 9-node curved shell: MITC9 (Bucalem & Bathe 1993) on the continuum-based
// (degenerated) shell kinematics of Ahmad, Irons & Zienkiewicz (1970) as in
// Bathe, "Finite Element Procedures" (2nd ed., 2014), Sec. 5.4. The contract
// and the references are in fem/shell_element.hpp; here the steps.
//
// Geometry and displacement at natural coordinates (r, s, t) in [-1, 1]^3, h_k
// the 9-node Lagrange functions, a the thickness, V_k the nodal directors:
//   X(r,s,t) = sum_k h_k (x_k + t a/2 V_k)
//   u(r,s,t) = sum_k h_k (u_k + t a/2 theta_k x V_k)
// theta_k is the node's full rotation vector (model axes, 3 DOFs); only its
// part normal to V_k moves the fibre. theta x V = -[V]x theta.
//
// Covariant strains e_ij = (g_i . u,j + g_j . u,i) / 2, g_i = dX/dr_i. The
// in-plane and transverse shear components are not taken from u directly but
// interpolated from tying points at the same t (the MITC9 scheme; a = 1/sqrt 3,
// b = sqrt(3/5)):
//   e_rr, e_rt: tied at r = +-a, s = -b, 0, b; interpolated linearly in r and
//               quadratically in s (the r-derivative of a quadratic in r is
//               linear, so this is the field the strain can represent without
//               spurious constraints);
//   e_ss, e_st: the same with r and s exchanged;
//   e_rs:       tied at (+-a, +-a), bilinear.
// The in-plane components are tied on the element centre's base vectors, not
// the tying point's own (below); e_tt is not used (plane stress along the
// fibre). The assumed covariant tensor is turned into Cartesian components in
// a local orthonormal frame (e3 along the interpolated director) by
// eps_ab = e_ij (g^i . e_a)(g^j . e_b), g^i the contravariant base vectors at
// the integration point; stresses by plane stress with k G on the transverse
// shears. Integration 3 x 3 in (r, s) and 2 points through t (the strains are
// polynomials of degree 2 in t with a nearly constant Jacobian).
//
// Patch test. Rigid motions make every covariant strain vanish at every point,
// so they stay in the null space exactly. For constant stress the assumed
// strains must also do the virtual work of the displacement strains. On a flat
// element with a bilinear map (straight edges, midside nodes at the midpoints)
// the plain tying gives the exact constant strain at every point, but its
// virtual work is not exact: with J = det[g_r g_s] linear in (r, s), the weight
// of e_rs is sigma^rs J = (g^r . sigma g^s) J, a bilinear form over J, and the
// bilinear interpolation of e_rs (a biquadratic in r, s) from the 2 x 2 points
// drops its quadratic parts, which that rational weight does not annihilate.
// (e_rr, e_ss are harmless: linear in r and cubic in s, they equal their
// interpolation at the 3 x 3 points.) The residual is about 9e-2 (membrane) and
// 5e-4 (bending) on the MacNeal-Harder patch, zero on parallelograms (J
// constant). Tying instead the components f_ab = g_a^c . eps . g_b^c of the
// strain tensor on the centre's base vectors g_a^c (constant over the element)
// makes the weights constant, S^ab = g_c^a . sigma g_c^b, and f_ab J is a
// polynomial of degree 2 in r and in s (eps J = sym(grad_rs u adj J)), which
// the 2 x 2 (e_rs) and 2 x 3 (e_rr, e_ss) Gauss tying points integrate exactly,
// and so do the interpolants: int f~ J = int f J, and the constant-stress
// virtual work is that of the displacement strains (the assumed-strain
// consistency condition of Simo & Hughes 1986, J. Appl. Mech. 53; Wisniewski &
// Turska 2018, Comput. Mech. 62, "MITC9i", also change the MITC9
// transformations to cure its distortion sensitivity).
// Constant strain is still reproduced (f is then constant). On curved shells
// "the centre's base vectors" need a frame: the surface Jacobians j of the
// point and jc of the centre are taken in an orthonormal tangent frame carried
// from the centre (e1 the projection of the centre's g_r direction), and
// f = A^T e A, e = A^-T f A^-1 with A = j^-1 jc. Where j does not vary
// (parallelograms; nearly so on cylindrical patches, either orientation)
// A = I: there this is the Bucalem-Bathe tying. With curved edges or midside nodes
// off the midpoints (a biquadratic map) J is of degree 3 and no tying of this
// kind is exact, and a constant curvature (w quadratic in x, of degree 4 in
// r, s) is not in the element's space at all: the patch test holds in the weak
// sense (error -> 0 as the elements tend to parallelograms under refinement).
//
// Poisson thickness change. The fibres keep their length, but under plane
// stress the wall thins: eps_zz = -nu/(1 - nu) (eps_11 + eps_22) (isotropic),
// a fibre displacement Delta(z) V with Delta = z eps_zz. On a curved shell
// it strains the layers: Delta d(V)/dx, i.e. eps_ab += Delta W_ab with W_ab =
// e_a . dV/dx_b (1/(R + z) in the hoop direction of a cylinder: the 3-D
// term u_r/r). Without it a membrane strain leaves a spurious linear hoop
// strain through the wall (-nu eps R/(R + z) instead of -nu eps under axial
// stress), which couples the membrane strains to the hoop curvature at
// relative order nu/(1 - nu) t/(sqrt(12) R): the tube's ovalling modes
// (issue 13) came out 1.6-4.4e-4 above 3-D elasticity, and so does this
// kinematics solved on the 3-D wall section (tools/bench/tube_fibre_kinematics.py).
// So each thickness
// level gets eps_ab += Delta W_ab, eps_zz from the membrane strain (the mean
// of the two levels' assumed strains), W at the level's own metric; it
// vanishes for rigid motions and on flat elements (W = 0). Flat-faceted
// shells (MITC4) and Sanders' theory drop both t/R terms, the metric and the
// thickness change (and are within 5e-5 of 3-D on the tube).
//
// Drilling: the rotation about the director has no stiffness in this
// kinematics. As in the flat elements, the Hughes-Brezzi term
//   gamma t int (theta . n - omega(u))^2 dA,  omega = (e2 . u,1 - e1 . u,2) / 2
// on the mid-surface (n its unit normal, (e1, e2) a tangent frame; 3 x 3
// Gauss) vanishes for rigid motions (u = w x X gives omega = w . n).
#include <Eigen/Dense>
#include <cmath>

#include "core/errors.hpp"
#include "fem/shell_common.hpp"
#include "fem/shell_element.hpp"

namespace fmbd::fem::shell {

namespace {

constexpr int kN = 9;
constexpr int kDofs = 6 * kN;
using Row = Eigen::Matrix<double, 1, kDofs>;
using Mat3N = Eigen::Matrix<double, 3, kDofs>;

// Natural coordinates of the nodes, gmsh "Quadrilateral 9" order: corners
// counter-clockwise, edge midpoints (1-2, 2-3, 3-4, 4-1), centre.
constexpr double kNodeR[kN] = {-1, 1, 1, -1, 0, 1, 0, -1, 0};
constexpr double kNodeS[kN] = {-1, -1, 1, 1, -1, 0, 1, 0, 0};

// 1D quadratic Lagrange functions at -1, 0, 1 and their derivatives.
inline double lagrange(double node, double x) {
  if (node < 0) return 0.5 * x * (x - 1);
  if (node > 0) return 0.5 * x * (x + 1);
  return 1 - x * x;
}
inline double lagrange_d(double node, double x) {
  if (node < 0) return x - 0.5;
  if (node > 0) return x + 0.5;
  return -2 * x;
}

constexpr double kGauss3x[3] = {-0.77459666924148337704, 0.0, 0.77459666924148337704};
constexpr double kGauss3w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
constexpr double kTieA = kGauss2;                  // 1/sqrt(3)
constexpr double kTieB = 0.77459666924148337704;   // sqrt(3/5)

// Kinematics at (r, s, t): covariant base vectors (columns of J) and the
// derivatives u,r = U[0] d, u,s = U[1] d, u,t = U[2] d.
struct Kinematics {
  Mat3 J;
  Mat3N U[3];
};

Kinematics kinematics(const std::vector<Vec3>& x, const Vec3* V, double a, double r, double s, double t) {
  const Eigen::Matrix<double, 9, 1> h = quad9_shape(r, s);
  const Eigen::Matrix<double, 2, 9> dh = quad9_shape_derivatives(r, s);
  Kinematics k;
  k.J.setZero();
  for (auto& U : k.U) U.setZero();
  for (int n = 0; n < kN; ++n) {
    const Vec3 fibre = 0.5 * a * V[n];
    const Vec3 p = x[n] + t * fibre;
    k.J.col(0) += dh(0, n) * p;
    k.J.col(1) += dh(1, n) * p;
    k.J.col(2) += h(n) * fibre;
    const Mat3 S = skew(fibre);  // theta x fibre = -S theta
    for (int i = 0; i < 2; ++i) {
      k.U[i].block<3, 3>(0, 6 * n) = dh(i, n) * Mat3::Identity();
      k.U[i].block<3, 3>(0, 6 * n + 3) = -(dh(i, n) * t) * S;
    }
    k.U[2].block<3, 3>(0, 6 * n + 3) = -h(n) * S;
  }
  return k;
}

// Covariant (tensor) strain rows: 0 e_rr, 1 e_ss, 2 e_rs, 3 e_rt, 4 e_st.
Eigen::Matrix<double, 5, kDofs> covariant_rows(const Kinematics& k) {
  const Vec3 gr = k.J.col(0), gs = k.J.col(1), gt = k.J.col(2);
  Eigen::Matrix<double, 5, kDofs> E;
  E.row(0) = gr.transpose() * k.U[0];
  E.row(1) = gs.transpose() * k.U[1];
  E.row(2) = 0.5 * (gr.transpose() * k.U[1] + gs.transpose() * k.U[0]);
  E.row(3) = 0.5 * (gr.transpose() * k.U[2] + gt.transpose() * k.U[0]);
  E.row(4) = 0.5 * (gs.transpose() * k.U[2] + gt.transpose() * k.U[1]);
  return E;
}

// Surface Jacobian [g_r g_s] at a point in an orthonormal tangent frame
// carried from the element centre: e1 the projection of the centre's g_r
// direction e1c on the tangent plane (normal g_r x g_s), e2 = n x e1.
Eigen::Matrix2d surface_jacobian(const Mat3& J, const Vec3& e1c) {
  const Vec3 n = J.col(0).cross(J.col(1)).normalized();
  const Vec3 e1 = (e1c - e1c.dot(n) * n).normalized();
  const Vec3 e2 = n.cross(e1);
  Eigen::Matrix2d j;
  j << e1.dot(J.col(0)), e1.dot(J.col(1)), e2.dot(J.col(0)), e2.dot(J.col(1));
  return j;
}

// In-plane tensor rows [c_rr, c_ss, c_rs] -> [d_rr, d_ss, d_rs] with
// d_ab = A_ia A_jb c_ij (i, j, a, b in r, s).
Eigen::Matrix<double, 3, kDofs> transform_inplane(const Eigen::Matrix<double, 5, kDofs>& C, const Eigen::Matrix2d& A) {
  static constexpr int pa[3] = {0, 1, 0}, pb[3] = {0, 1, 1};
  Eigen::Matrix<double, 3, kDofs> D;
  for (int k = 0; k < 3; ++k) {
    const int a = pa[k], b = pb[k];
    D.row(k) = (A(0, a) * A(0, b)) * C.row(0) + (A(1, a) * A(1, b)) * C.row(1) +
               (A(0, a) * A(1, b) + A(1, a) * A(0, b)) * C.row(2);
  }
  return D;
}

// The tied strains at one thickness level t: rows at each tying point. The
// in-plane ones are not the point's covariant components e_ab but the
// components on the centre's base vectors of the same surface tensor,
// f = A^T e A with A = j^-1 jc (j, jc the surface Jacobians of the point and
// the centre in the carried frame): interpolated, they are mapped back at the
// integration point by the inverse, e = A^-T f A^-1. Where j is the same all
// over the element (parallelograms; nearly so on cylindrical patches) A = I
// and this is the plain MITC9 tying; on a flat element with straight edges it makes the
// constant-stress virtual work exact (see the header comment).
struct Tied {
  Row rr[2][3], rt[2][3];  // [r = -a, a][s = -b, 0, b]
  Row ss[2][3], st[2][3];  // [s = -a, a][r = -b, 0, b]
  Row rs[2][2];            // [r = -a, a][s = -a, a]
  Eigen::Matrix2d jc;      // centre surface Jacobian
  Vec3 e1c;                // centre g_r direction (carried frame)
};

Tied tie(const std::vector<Vec3>& x, const Vec3* V, double a, double t) {
  static constexpr double lin[2] = {-kTieA, kTieA};
  static constexpr double quad[3] = {-kTieB, 0.0, kTieB};
  Tied T;
  const Mat3 Jc = kinematics(x, V, a, 0.0, 0.0, t).J;
  T.e1c = Jc.col(0).normalized();
  T.jc = surface_jacobian(Jc, T.e1c);
  auto centre_rows = [&](const Kinematics& k) {
    return transform_inplane(covariant_rows(k), surface_jacobian(k.J, T.e1c).inverse() * T.jc);
  };
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) {
      const Kinematics kr = kinematics(x, V, a, lin[i], quad[j], t);
      T.rr[i][j] = centre_rows(kr).row(0);
      T.rt[i][j] = covariant_rows(kr).row(3);
      const Kinematics ks = kinematics(x, V, a, quad[j], lin[i], t);
      T.ss[i][j] = centre_rows(ks).row(1);
      T.st[i][j] = covariant_rows(ks).row(4);
    }
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) T.rs[i][j] = centre_rows(kinematics(x, V, a, lin[i], lin[j], t)).row(2);
  return T;
}

// Linear interpolation through +-a and quadratic through -b, 0, b.
inline void linear_weights(double x, double w[2]) {
  w[0] = 0.5 * (1 - x / kTieA);
  w[1] = 0.5 * (1 + x / kTieA);
}
inline void quadratic_weights(double x, double w[3]) {
  const double b2 = kTieB * kTieB;
  w[0] = x * (x - kTieB) / (2 * b2);
  w[1] = 1 - x * x / b2;
  w[2] = x * (x + kTieB) / (2 * b2);
}

// Assumed covariant rows [e_rr, e_ss, e_rs, e_rt, e_st] at (r, s), where the
// point's base vectors are J, from the tied values.
Eigen::Matrix<double, 5, kDofs> assumed_rows(const Tied& T, const Mat3& J, double r, double s) {
  double lr[2], ls[2], qr[3], qs[3];
  linear_weights(r, lr);
  linear_weights(s, ls);
  quadratic_weights(r, qr);
  quadratic_weights(s, qs);
  Eigen::Matrix<double, 5, kDofs> E = Eigen::Matrix<double, 5, kDofs>::Zero();
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 3; ++j) {
      E.row(0) += (lr[i] * qs[j]) * T.rr[i][j];
      E.row(3) += (lr[i] * qs[j]) * T.rt[i][j];
      E.row(1) += (ls[i] * qr[j]) * T.ss[i][j];
      E.row(4) += (ls[i] * qr[j]) * T.st[i][j];
    }
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) E.row(2) += (lr[i] * ls[j]) * T.rs[i][j];
  E.topRows<3>() = transform_inplane(E, T.jc.inverse() * surface_jacobian(J, T.e1c));
  return E;
}

// Local orthonormal frame (rows e1, e2, e3) with e3 along `normal` and e1 the
// projection of `tangent`.
Mat3 frame(const Vec3& tangent, const Vec3& normal) {
  const Vec3 e3 = normal.normalized();
  const Vec3 e1 = (tangent - tangent.dot(e3) * e3).normalized();
  Mat3 R;
  R.row(0) = e1.transpose();
  R.row(1) = e3.cross(e1).transpose();
  R.row(2) = e3.transpose();
  return R;
}

// Engineering strains [e11, e22, g12, g13, g23] in frame R from the covariant
// tensor components [e_rr, e_ss, e_rs, e_rt, e_st]: Q = R J^-T holds the
// contravariant base vectors in the local frame.
Eigen::Matrix<double, 5, 5> cartesian_from_covariant(const Mat3& R, const Mat3& J) {
  const Mat3 Q = R * J.inverse().transpose();
  static constexpr int pa[5] = {0, 1, 0, 0, 1};
  static constexpr int pb[5] = {0, 1, 1, 2, 2};
  Eigen::Matrix<double, 5, 5> T;
  for (int k = 0; k < 5; ++k) {
    const int a = pa[k], b = pb[k];
    const double f = a == b ? 1.0 : 2.0;
    T(k, 0) = f * Q(a, 0) * Q(b, 0);
    T(k, 1) = f * Q(a, 1) * Q(b, 1);
    T(k, 2) = f * (Q(a, 0) * Q(b, 1) + Q(a, 1) * Q(b, 0));
    T(k, 3) = f * (Q(a, 0) * Q(b, 2) + Q(a, 2) * Q(b, 0));
    T(k, 4) = f * (Q(a, 1) * Q(b, 2) + Q(a, 2) * Q(b, 1));
  }
  return T;
}

}  // namespace

Eigen::Matrix<double, 9, 1> quad9_shape(double r, double s) {
  Eigen::Matrix<double, 9, 1> h;
  for (int n = 0; n < kN; ++n) h(n) = lagrange(kNodeR[n], r) * lagrange(kNodeS[n], s);
  return h;
}

Eigen::Matrix<double, 2, 9> quad9_shape_derivatives(double r, double s) {
  Eigen::Matrix<double, 2, 9> d;
  for (int n = 0; n < kN; ++n) {
    d(0, n) = lagrange_d(kNodeR[n], r) * lagrange(kNodeS[n], s);
    d(1, n) = lagrange(kNodeR[n], r) * lagrange_d(kNodeS[n], s);
  }
  return d;
}

SurfacePoint quad9_surface_point(const std::vector<Vec3>& x, double r, double s) {
  FMBD_CHECK(x.size() == 9);
  const Eigen::Matrix<double, 9, 1> h = quad9_shape(r, s);
  const Eigen::Matrix<double, 2, 9> dh = quad9_shape_derivatives(r, s);
  SurfacePoint p;
  p.x.setZero();
  p.g_r.setZero();
  p.g_s.setZero();
  for (int n = 0; n < kN; ++n) {
    p.x += h(n) * x[n];
    p.g_r += dh(0, n) * x[n];
    p.g_s += dh(1, n) * x[n];
  }
  const Vec3 c = p.g_r.cross(p.g_s);
  p.dA = c.norm();
  p.R = frame(p.g_r, c);
  return p;
}

std::array<Vec3, 9> quad9_node_normals(const std::vector<Vec3>& x) {
  std::array<Vec3, 9> v;
  for (int n = 0; n < kN; ++n) v[n] = quad9_surface_point(x, kNodeR[n], kNodeS[n]).R.row(2).transpose();
  return v;
}

void check_quad9(const std::vector<Vec3>& x, long tag) {
  if (x.size() != 9) throw InputError(msg("shell element ", tag, ": expected 9 nodes, got ", x.size()));
  double max_edge2 = 0;
  for (int i = 0; i < 4; ++i) max_edge2 = std::max(max_edge2, (x[(i + 1) % 4] - x[i]).squaredNorm());
  if (!(max_edge2 > 0) || !std::isfinite(max_edge2))
    throw InputError(msg("shell element ", tag, ": degenerate element (all corner nodes coincide)"));
  // The surface Jacobian must stay positive and keep one orientation over the
  // element: checked at the nodes and the 3 x 3 Gauss points.
  const Vec3 n0 = quad9_surface_point(x, 0, 0).g_r.cross(quad9_surface_point(x, 0, 0).g_s);
  std::vector<std::array<double, 2>> pts;
  for (int n = 0; n < kN; ++n) pts.push_back({kNodeR[n], kNodeS[n]});
  for (double r : kGauss3x)
    for (double s : kGauss3x) pts.push_back({r, s});
  for (const auto& pt : pts) {
    const SurfacePoint p = quad9_surface_point(x, pt[0], pt[1]);
    const double oriented = p.g_r.cross(p.g_s).dot(n0.normalized());
    if (!(oriented > 1e-8 * max_edge2))
      throw InputError(msg("shell element ", tag, ": inverted or badly distorted 9-node quadrilateral (surface ",
                           "Jacobian ", oriented, " at (r, s) = (", pt[0], ", ", pt[1], "), element size^2 ",
                           max_edge2, "); check the node order (gmsh 'Quadrilateral 9': 4 corners counter-",
                           "clockwise, the 4 edge midpoints, the centre) and the midside node positions"));
  }
}

Eigen::MatrixXd mitc9_stiffness(const std::vector<Vec3>& x, const std::array<Vec3, 9>& directors,
                                const Material& mat, double thickness) {
  FMBD_CHECK(x.size() == 9);
  const Vec3* V = directors.data();
  const double a = thickness;
  Eigen::Matrix<double, 5, 5> D = Eigen::Matrix<double, 5, 5>::Zero();
  D.topLeftCorner<3, 3>() = plane_stress(mat);
  D(3, 3) = D(4, 4) = kShellShearFactor * mat.G();

  Eigen::Matrix<double, kDofs, kDofs> K = Eigen::Matrix<double, kDofs, kDofs>::Zero();
  // The two thickness levels together: the Poisson thickness change (header)
  // needs the membrane strain, their mean.
  const double level[2] = {-kGauss2, kGauss2};
  const Tied T[2] = {tie(x, V, a, level[0]), tie(x, V, a, level[1])};
  const double poisson = mat.nu / (1 - mat.nu);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double r = kGauss3x[i], s = kGauss3x[j];
      Kinematics k[2];
      Mat3 R[2];
      Eigen::Matrix<double, 5, kDofs> B[2];
      for (int l = 0; l < 2; ++l) {
        k[l] = kinematics(x, V, a, r, s, level[l]);
        R[l] = frame(k[l].J.col(0), k[l].J.col(2));
        B[l] = cartesian_from_covariant(R[l], k[l].J) * assumed_rows(T[l], k[l].J, r, s);
      }
      const Row trace = 0.5 * (B[0].row(0) + B[0].row(1) + B[1].row(0) + B[1].row(1));
      const Eigen::Matrix<double, 2, 9> dh = quad9_shape_derivatives(r, s);
      Vec3 dV[2] = {Vec3::Zero(), Vec3::Zero()};  // V,r and V,s
      for (int n = 0; n < kN; ++n)
        for (int c = 0; c < 2; ++c) dV[c] += dh(c, n) * V[n];
      for (int l = 0; l < 2; ++l) {
        // W_ab = e_a . dV/dx_b, the curvature of the director field in the frame.
        const Mat3 Q = R[l] * k[l].J.inverse().transpose();
        Eigen::Matrix2d W;
        for (int p = 0; p < 2; ++p)
          for (int q = 0; q < 2; ++q) W(p, q) = R[l].row(p).dot(dV[0]) * Q(q, 0) + R[l].row(p).dot(dV[1]) * Q(q, 1);
        const double dz = -poisson * level[l] * 0.5 * a;  // Delta(z) per unit membrane trace
        B[l].row(0) += (dz * W(0, 0)) * trace;
        B[l].row(1) += (dz * W(1, 1)) * trace;
        B[l].row(2) += (dz * (W(0, 1) + W(1, 0))) * trace;
        K.noalias() += (kGauss3w[i] * kGauss3w[j] * k[l].J.determinant()) * (B[l].transpose() * D * B[l]);
      }
    }

  // Drilling on the mid-surface.
  const double gamma_t = kShellDrillingRatio * mat.G() * thickness;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double r = kGauss3x[i], s = kGauss3x[j];
      const SurfacePoint p = quad9_surface_point(x, r, s);
      const Kinematics k = kinematics(x, V, a, r, s, 0.0);
      Mat3 M;
      M << p.g_r, p.g_s, p.R.row(2).transpose();
      const Mat3 G = M.inverse().transpose();  // columns g^r, g^s, n
      const Vec3 e1 = p.R.row(0).transpose(), e2 = p.R.row(1).transpose(), n = p.R.row(2).transpose();
      const Mat3N du1 = G.col(0).dot(e1) * k.U[0] + G.col(1).dot(e1) * k.U[1];
      const Mat3N du2 = G.col(0).dot(e2) * k.U[0] + G.col(1).dot(e2) * k.U[1];
      const Eigen::Matrix<double, 9, 1> h = quad9_shape(r, s);
      Row g = -0.5 * (e2.transpose() * du1 - e1.transpose() * du2);
      for (int m = 0; m < kN; ++m) g.segment<3>(6 * m + 3) += h(m) * n.transpose();
      K.noalias() += (kGauss3w[i] * kGauss3w[j] * p.dA * gamma_t) * (g.transpose() * g);
    }
  return K;
}

std::vector<Eigen::Vector3d> mitc9_membrane_strains(const std::vector<Vec3>& x, const Eigen::VectorXd& d_e,
                                                    const std::vector<std::array<double, 2>>& points) {
  FMBD_CHECK(x.size() == 9 && d_e.size() == kDofs);
  // At t = 0 the strains do not depend on the directors; any will do.
  const std::array<Vec3, 9> V = quad9_node_normals(x);
  const Tied T = tie(x, V.data(), 1.0, 0.0);
  std::vector<Eigen::Vector3d> out;
  out.reserve(points.size());
  for (const auto& pt : points) {
    const SurfacePoint p = quad9_surface_point(x, pt[0], pt[1]);
    Mat3 J;
    J << p.g_r, p.g_s, p.R.row(2).transpose();
    const Eigen::Matrix<double, 5, kDofs> B = cartesian_from_covariant(p.R, J) * assumed_rows(T, J, pt[0], pt[1]);
    out.push_back(B.topRows<3>() * d_e);
  }
  return out;
}

}  // namespace fmbd::fem::shell
