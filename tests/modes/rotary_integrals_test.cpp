// The rotary parts of M_i, Y_ik, P_ik (modes/modal_integrals.hpp; paper Eqs.
// 12-22 with the section, shell-fibre and concentrated-mass inertias) against
// references worked out here, independent of the code under test:
//  - exactness orders: for random fields and small eta, I_q(eta) = I_qR +
//    sum (M_i + M_i^T) eta_i + sum P_ik eta_i eta_k against the exact
//    int [(p.p)U - p p^T] dm + sum exp([theta]) J exp(-[theta]) (error O(eta^3):
//    halving eta divides it by 8), and H(eta) eta_dot against the exact
//    coupling int p x u_dot dm + sum R J R^T J_l(theta) theta_dot (O(eta^2): by 4).
//    The test's own beam rotation field is s = v' + (E I / k G A) v''' of the
//    exact static Timoshenko beam, from fem::beam_translation_shape, checked to
//    reproduce fem::beam_mass;
//  - a concentrated mass with inertia and offset: the same orders, and its
//    first-order terms in closed form;
//  - a Timoshenko beam with large rotary inertia bending in x-y, where the
//    integrals have closed forms in mass-matrix quantities (derived below).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "fem/assembly.hpp"
#include "fem/beam_element.hpp"
#include "fem/constraints.hpp"
#include "fem/model.hpp"
#include "fem/shell_element.hpp"
#include "modes/modal_integrals.hpp"

namespace fmbd::modes {
namespace {

using fem::Mat3;
using fem::Vec3;

constexpr double kCubicRatioLo = 6.5, kCubicRatioHi = 9.5;  // halving eta: O(eta^3) error / 8
constexpr double kQuadRatioLo = 3.3, kQuadRatioHi = 4.7;    // O(eta^2) error / 4
constexpr double kRoundoffTol = 1e-11;                      // identities, relative

Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}
Mat3 dyadic(const Vec3& p) { return p.dot(p) * Mat3::Identity() - p * p.transpose(); }
Mat3 rotation(const Vec3& th) {
  const double t = th.norm();
  return t == 0 ? Mat3::Identity() : Mat3(Eigen::AngleAxisd(t, th / t));
}
// Left Jacobian of exp: angular velocity of exp([theta]) is J_l(theta) theta_dot.
Mat3 left_jacobian(const Vec3& th) {
  const double t = th.norm();
  if (t < 1e-8) return Mat3::Identity() + 0.5 * skew(th);
  return Mat3::Identity() + (1 - std::cos(t)) / (t * t) * skew(th) +
         (t - std::sin(t)) / (t * t * t) * skew(th) * skew(th);
}

// 5-point Gauss-Legendre on [0, 1]: exact to degree 9 (the beam integrands to
// third order in eta are of degree <= 7).
const double kGx[5] = {0.0469100770306680, 0.2307653449471585, 0.5, 0.7692346550528415, 0.9530899229693320};
const double kGw[5] = {0.1184634425280945, 0.2393143352496832, 0.2844444444444444, 0.2393143352496832,
                       0.1184634425280945};

// The test's beam rotation field (3 x 12, model axes): torsion linear between
// the nodes; bending slope s = v' + (E I / k G A) v''' of the exact static
// Timoshenko beam, v the translational field fitted as a cubic in xi.
Eigen::Matrix<double, 3, 12> beam_rotation(const Vec3& x1, const Vec3& x2, const fem::Material& mat,
                                           const fem::BeamSection& sec, double xi) {
  const Mat3 R = fem::beam_axes(x1, x2, sec.orientation);
  const double L = (x2 - x1).norm();
  Eigen::Matrix4d V;
  Eigen::Matrix<double, 4, 12> vy, vz;
  for (int j = 0; j < 4; ++j) {
    const double s = j / 3.0;
    V.row(j) << 1, s, s * s, s * s * s;
    const Eigen::Matrix<double, 3, 12> NL = R * fem::beam_translation_shape(x1, x2, mat, sec, s);
    vy.row(j) = NL.row(1);
    vz.row(j) = NL.row(2);
  }
  const Eigen::Matrix<double, 4, 12> cy = V.partialPivLu().solve(vy), cz = V.partialPivLu().solve(vz);
  const bool timo = sec.theory == fem::BeamTheory::Timoshenko;
  const double ey = timo ? mat.E * sec.Iz / (sec.ky * mat.G() * sec.A) : 0.0;  // E I / k G A
  const double ez = timo ? mat.E * sec.Iy / (sec.kz * mat.G() * sec.A) : 0.0;
  auto slope = [&](const Eigen::Matrix<double, 4, 12>& c, double eps) {
    return Eigen::Matrix<double, 1, 12>((c.row(1) + 2 * xi * c.row(2) + 3 * xi * xi * c.row(3)) / L +
                                        eps * 6 * c.row(3) / (L * L * L));
  };
  Eigen::Matrix<double, 3, 12> local = Eigen::Matrix<double, 3, 12>::Zero();
  local.block<1, 3>(0, 3) = (1 - xi) * R.row(0);
  local.block<1, 3>(0, 9) = xi * R.row(0);
  local.row(1) = -slope(cz, ez);  // theta_y = -dw/dx in the Euler-Bernoulli limit
  local.row(2) = slope(cy, ey);
  return R.transpose() * local;
}

Eigen::MatrixXd dofs(const Eigen::MatrixXd& Phi, const int* nodes, int n) {
  Eigen::MatrixXd d(6 * n, Phi.cols());
  for (int a = 0; a < n; ++a) d.middleRows(6 * a, 6) = Phi.middleRows(6 * nodes[a], 6);
  return d;
}

// The exact inertia about q and angular-momentum coupling of the deformed body
// (consistent mass), for the linear translational field of the elements.
struct Exact {
  Mat3 I = Mat3::Zero();
  Vec3 c = Vec3::Zero();
};
Exact exact(const fem::Model& model, const Eigen::MatrixXd& Phi, int q, const Eigen::VectorXd& eta,
            const Eigen::VectorXd& eta_dot) {
  const Vec3 xq = model.nodes[q];
  Exact out;
  auto add_point = [&](const Vec3& rho, double m, const Vec3& u, const Vec3& u_dot) {
    const Vec3 p = rho + u;
    out.I += m * dyadic(p);
    out.c += m * p.cross(u_dot);
  };
  auto add_rotary = [&](const Mat3& J, const Vec3& th, const Vec3& th_dot) {
    const Mat3 R = rotation(th);
    out.I += R * J * R.transpose();
    out.c += R * J * R.transpose() * left_jacobian(th) * th_dot;
  };
  for (const auto& e : model.beams) {
    const auto& set = model.sets[e.set];
    const Vec3 &x1 = model.nodes[e.nodes[0]], &x2 = model.nodes[e.nodes[1]];
    const double L = (x2 - x1).norm();
    const Mat3 Re = fem::beam_axes(x1, x2, set.beam.orientation);
    const Mat3 J =
        set.material.rho * Re.transpose() * Vec3(set.beam.Iy + set.beam.Iz, set.beam.Iy, set.beam.Iz).asDiagonal() * Re;
    const Eigen::MatrixXd d = dofs(Phi, e.nodes.data(), 2);
    for (int g = 0; g < 5; ++g) {
      const Eigen::MatrixXd N = fem::beam_translation_shape(x1, x2, set.material, set.beam, kGx[g]) * d;
      const Eigen::MatrixXd T = beam_rotation(x1, x2, set.material, set.beam, kGx[g]) * d;
      add_point(x1 + kGx[g] * (x2 - x1) - xq, set.material.rho * set.beam.A * L * kGw[g], N * eta, N * eta_dot);
      add_rotary(L * kGw[g] * J, T * eta, T * eta_dot);
    }
  }
  for (const auto& e : model.shells) {
    const auto& set = model.sets[e.set];
    std::vector<Vec3> xs;
    for (int a = 0; a < e.num_nodes; ++a) xs.push_back(model.nodes[e.nodes[a]]);
    const Vec3 n =
        (e.num_nodes == 3 ? (xs[1] - xs[0]).cross(xs[2] - xs[0]) : (xs[2] - xs[0]).cross(xs[3] - xs[1])).normalized();
    const double t = set.shell.thickness, rho = set.material.rho;
    const Mat3 J = rho * t * t * t / 12 * (Mat3::Identity() - n * n.transpose());  // fibre: none about itself
    const Eigen::MatrixXd d = dofs(Phi, e.nodes.data(), e.num_nodes);
    const fem::ShellQuadrature qr = fem::shell_mass_quadrature(xs);
    for (size_t g = 0; g < qr.weights.size(); ++g) {
      const Eigen::MatrixXd S = fem::shell_translation_shape(xs, qr.points[g][0], qr.points[g][1]);
      Vec3 x = Vec3::Zero();
      Eigen::MatrixXd T = Eigen::MatrixXd::Zero(3, Phi.cols());
      for (int a = 0; a < e.num_nodes; ++a) {
        x += S(0, 6 * a) * xs[a];
        T += S(0, 6 * a) * Phi.middleRows(6 * e.nodes[a] + 3, 3);
      }
      const Eigen::MatrixXd N = S * d;
      add_point(x - xq, rho * t * qr.weights[g], N * eta, N * eta_dot);
      add_rotary(qr.weights[g] * J, T * eta, T * eta_dot);
    }
  }
  for (const auto& pm : model.masses) {
    const double m = pm.M(0, 0);
    const Vec3 dc = Vec3(pm.M(5, 1), pm.M(3, 2), pm.M(4, 0)) / m;  // lower-left block m [d]x
    const Mat3 Ic = pm.M.block<3, 3>(3, 3) + m * skew(dc) * skew(dc);
    const Eigen::MatrixXd U = Phi.middleRows(6 * pm.node, 3), T = Phi.middleRows(6 * pm.node + 3, 3);
    // The centre moves with u_n + theta_n x d.
    const Vec3 th = T * eta, th_dot = T * eta_dot;
    add_point(model.nodes[pm.node] + dc - xq, m, U * eta + th.cross(dc), U * eta_dot + th_dot.cross(dc));
    add_rotary(Ic, th, th_dot);
  }
  return out;
}

// The engine's I_q(eta) (12) and H(eta) eta_dot (22) from the integrals.
Exact from_integrals(const ModalData& d, const Eigen::VectorXd& eta, const Eigen::VectorXd& eta_dot) {
  Exact out;
  out.I = d.I_q;
  const int nm = static_cast<int>(d.M.size());  // frequencies are not filled here
  for (int i = 0; i < nm; ++i) {
    out.I += (d.M[i] + d.M[i].transpose()) * eta(i);
    for (int k = 0; k < nm; ++k) out.I += d.P[i][k] * eta(i) * eta(k);
  }
  for (int k = 0; k < nm; ++k) {
    Vec3 col = d.h.row(k).transpose();
    for (int i = 0; i < nm; ++i) col += d.Y[i][k] * eta(i);
    out.c += col * eta_dot(k);
  }
  return out;
}

ModalData integrals(const fem::Model& model, const Eigen::MatrixXd& Phi, int q) {
  const fem::SystemMatrices KM = fem::assemble(model, fem::MassFormulation::Consistent);
  ModalData d;
  compute_modal_integrals(model, KM.K, KM.M, fem::MassFormulation::Consistent, Phi, q, d);
  return d;
}

// Halves eta (eta_dot fixed) and reports the errors of I_q and of H eta_dot
// at eta and eta / 2, relative to |I_qR| and |h| |eta_dot|.
struct Orders {
  double eI1, eI2, eH1, eH2;
};
Orders orders(const fem::Model& model, const Eigen::MatrixXd& Phi, int q, const ModalData& d,
              const Eigen::VectorXd& eta, const Eigen::VectorXd& eta_dot) {
  const double sI = d.I_q.norm(), sH = d.h.norm() * eta_dot.norm();
  Orders o{};
  for (int half = 0; half < 2; ++half) {
    const Eigen::VectorXd e = half ? Eigen::VectorXd(eta / 2) : eta;
    const Exact x = exact(model, Phi, q, e, eta_dot), f = from_integrals(d, e, eta_dot);
    (half ? o.eI2 : o.eI1) = (x.I - f.I).norm() / sI;
    (half ? o.eH2 : o.eH1) = (x.c - f.c).norm() / sH;
  }
  return o;
}

fem::Material material() { return {"test", 2e3, 0.3, 1.5}; }

// Oblique Timoshenko beams, a quadrilateral and a triangular shell in tilted
// planes, and a concentrated mass with inertia and offset: every kind of rotary term.
fem::Model mixed_model() {
  fem::Model m;
  m.source = "rotary test model";
  const int n0 = m.add_node(Vec3(0, 0, 0)), n1 = m.add_node(Vec3(0.6, 0.2, 0.1)), n2 = m.add_node(Vec3(1.1, 0.5, -0.2));
  const Vec3 a(0.4, 0.1, 0.3), b(-0.1, 0.5, 0.2);  // in-plane directions of the shells
  const int n3 = m.add_node(m.nodes[n2] + a), n4 = m.add_node(m.nodes[n2] + a + b), n5 = m.add_node(m.nodes[n2] + b);
  const int n6 = m.add_node(m.nodes[n2] + 1.2 * b - 0.5 * a);
  fem::ElementSet beams{"beams", fem::SetKind::Beam, material(), {}, {}};
  beams.beam.A = 0.02;
  beams.beam.Iy = 2e-3;  // large rotary inertia: radii of gyration of order 0.3 L
  beams.beam.Iz = 5e-3;
  beams.beam.J = 4e-3;
  beams.beam.ky = beams.beam.kz = 0.8;
  beams.beam.theory = fem::BeamTheory::Timoshenko;
  beams.beam.orientation = Vec3(0.2, -0.3, 1);
  fem::ElementSet shells{"shells", fem::SetKind::Shell, material(), {}, {}};
  shells.shell.thickness = 0.08;
  m.sets = {beams, shells};
  m.beams = {{0, {n0, n1}, 1}, {0, {n1, n2}, 2}};
  m.shells = {{1, 4, {n2, n3, n4, n5}, 3}, {1, 3, {n2, n5, n6, 0}, 4}};
  Mat3 Ic;
  Ic << 0.3, 0.05, -0.02, 0.05, 0.2, 0.04, -0.02, 0.04, 0.25;
  m.masses = {{"tip mass", n4, fem::point_mass_matrix(2.0, Ic, Vec3(0.1, -0.15, 0.2))}};
  return m;
}

TEST(RotaryIntegrals, TestBeamRotationFieldReproducesTheElementMass) {
  // The reference's rotation field is the element's: rho A int N^T N + int N_r^T J N_r = beam mass.
  const fem::Model m = mixed_model();
  for (const auto& e : m.beams) {
    const auto& set = m.sets[e.set];
    const Vec3 &x1 = m.nodes[e.nodes[0]], &x2 = m.nodes[e.nodes[1]];
    const double L = (x2 - x1).norm();
    const Mat3 Re = fem::beam_axes(x1, x2, set.beam.orientation);
    const Mat3 J =
        set.material.rho * Re.transpose() * Vec3(set.beam.Iy + set.beam.Iz, set.beam.Iy, set.beam.Iz).asDiagonal() * Re;
    Eigen::Matrix<double, 12, 12> M = Eigen::Matrix<double, 12, 12>::Zero();
    for (int g = 0; g < 5; ++g) {
      const auto N = fem::beam_translation_shape(x1, x2, set.material, set.beam, kGx[g]);
      const auto T = beam_rotation(x1, x2, set.material, set.beam, kGx[g]);
      M += L * kGw[g] * (set.material.rho * set.beam.A * N.transpose() * N + T.transpose() * J * T);
    }
    const auto ref = fem::beam_mass(x1, x2, set.material, set.beam, fem::MassFormulation::Consistent);
    EXPECT_LT((M - ref).norm() / ref.norm(), kRoundoffTol);
  }
}

TEST(RotaryIntegrals, InertiaIsExactToSecondOrderAndCouplingToFirst) {
  const fem::Model model = mixed_model();
  std::srand(11);
  const Eigen::MatrixXd Phi = Eigen::MatrixXd::Random(model.num_dofs(), 3);
  const ModalData d = integrals(model, Phi, 0);
  EXPECT_TRUE(d.first_includes_rotary);
  EXPECT_TRUE(d.second_includes_rotary);
  // Zeroth order: the FE mass (I_qR, h) equals the exact body at eta = 0.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(3);
  for (int k = 0; k < 3; ++k) {
    const Exact x = exact(model, Phi, 0, zero, Eigen::VectorXd::Unit(3, k));
    EXPECT_LT((x.I - d.I_q).norm() / d.I_q.norm(), kRoundoffTol);
    EXPECT_LT((x.c - d.h.row(k).transpose()).norm() / d.h.norm(), kRoundoffTol);
  }
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd eta = 0.04 * Eigen::VectorXd::Random(3), eta_dot = Eigen::VectorXd::Random(3);
    const Orders o = orders(model, Phi, 0, d, eta, eta_dot);
    EXPECT_GT(o.eI1 / o.eI2, kCubicRatioLo);
    EXPECT_LT(o.eI1 / o.eI2, kCubicRatioHi);
    EXPECT_GT(o.eH1 / o.eH2, kQuadRatioLo);
    EXPECT_LT(o.eH1 / o.eH2, kQuadRatioHi);
    std::printf("  |eta| %.3f: I_q error %.2e -> %.2e (ratio %.2f), H eta_dot error %.2e -> %.2e (ratio %.2f)\n",
                eta.norm(), o.eI1, o.eI2, o.eI1 / o.eI2, o.eH1, o.eH2, o.eH1 / o.eH2);
  }
}

TEST(RotaryIntegrals, ConcentratedMassWithInertiaAndOffset) {
  // A mass on node 1, q at node 0 (no elements): centre rho_c = x_1 + d moving
  // with a_i = phi_i(x_1) + theta_i x d, inertia I_c turned by theta_i. First
  // order in closed form, from the kinetic energy directly:
  //   M_i + M_i^T = m [2 (rho_c . a_i) U - rho_c a_i^T - a_i rho_c^T] + [theta_i] I_c - I_c [theta_i]
  //   vee(M_i - M_i^T) = h_i = m rho_c x a_i + I_c theta_i.
  fem::Model model;
  model.add_node(Vec3(0, 0, 0));
  model.add_node(Vec3(0.5, 0.3, -0.2));
  Mat3 Ic;
  Ic << 0.4, 0.1, 0.0, 0.1, 0.15, -0.05, 0.0, -0.05, 0.3;
  const double m = 3.0;
  const Vec3 dc(0.25, -0.1, 0.3);
  model.masses = {{"mass", 1, fem::point_mass_matrix(m, Ic, dc)}};
  std::srand(5);
  const Eigen::MatrixXd Phi = Eigen::MatrixXd::Random(model.num_dofs(), 2);
  const ModalData d = integrals(model, Phi, 0);
  const Vec3 rc = model.nodes[1] + dc;
  double e1 = 0, eh = 0;
  for (int i = 0; i < 2; ++i) {
    const Vec3 th = Phi.block<3, 1>(9, i), a = Vec3(Phi.block<3, 1>(6, i)) + th.cross(dc);
    const Mat3 ref = m * (2 * rc.dot(a) * Mat3::Identity() - rc * a.transpose() - a * rc.transpose()) + skew(th) * Ic -
                     Ic * skew(th);
    e1 = std::max(e1, (d.M[i] + d.M[i].transpose() - ref).norm() / ref.norm());
    const Mat3 S = d.M[i] - d.M[i].transpose();
    const Vec3 h_ref = m * rc.cross(a) + Ic * th;
    eh = std::max({eh, (Vec3(S(2, 1), S(0, 2), S(1, 0)) - h_ref).norm() / h_ref.norm(),
                   (Vec3(d.h.row(i).transpose()) - h_ref).norm() / h_ref.norm()});
  }
  EXPECT_LT(e1, kRoundoffTol);
  EXPECT_LT(eh, kRoundoffTol);
  const Eigen::VectorXd eta = Eigen::Vector2d(0.05, -0.03), eta_dot = Eigen::Vector2d(1.0, 0.5);
  const Orders o = orders(model, Phi, 0, d, eta, eta_dot);
  EXPECT_GT(o.eI1 / o.eI2, kCubicRatioLo);
  EXPECT_LT(o.eI1 / o.eI2, kCubicRatioHi);
  EXPECT_GT(o.eH1 / o.eH2, kQuadRatioLo);
  EXPECT_LT(o.eH1 / o.eH2, kQuadRatioHi);
  std::printf("  first order %.1e, h %.1e; I_q error %.2e -> %.2e (ratio %.2f), H error %.2e -> %.2e (%.2f)\n", e1, eh,
              o.eI1, o.eI2, o.eI1 / o.eI2, o.eH1, o.eH2, o.eH1 / o.eH2);
}

TEST(RotaryIntegrals, PlanarTimoshenkoBeamWithLargeRotaryInertia) {
  // Beam along x from q, bending in x-y only: phi_i = f_i(x) e_y, theta_i =
  // t_i(x) e_z, section J = rho diag(Iy + Iz, Iy, Iz) (J_x - J_y = rho Iz).
  // Turning the section by t about z changes its x-y inertia by
  //   rho Iz [t (e_x e_y + e_y e_x) + t^2 (e_y e_y - e_x e_x)] + O(t^3),
  // so with mu^r_ik = int rho Iz t_i t_k dx and hr_i = int rho Iz t_i dx (the
  // rotary parts of Phi^T M Phi and of h_i . e_z) and mu^t = mu - mu^r:
  //   P_ik = mu^t_ik (U - e_y e_y) + mu^r_ik (e_y e_y - e_x e_x)   (translational + rotary)
  //   M_i + M_i^T = (2 hr_i - h_i . e_z)(e_x e_y + e_y e_x)        (int x f_i dm = h_i . e_z - hr_i)
  //   Y_ik = 0.
  // (Not rho I (theta_i . theta_k U - theta_i theta_k^T): that would be a
  // point mass's, while a section's rotation changes only its in-plane inertia.)
  // The rotary mass matrix comes from the FE mass itself: doubling Iz and
  // ky keeps the shear parameter 12 E Iz / (ky G A L^2), so M(2 Iz, 2 ky) - M is the x-y
  // rotary part plus rho Iz in torsion (rx, which these fields leave at 0).
  const int ne = 8;
  fem::Model model;
  for (int n = 0; n <= ne; ++n) model.add_node(Vec3(double(n) / ne, 0, 0));
  fem::ElementSet set{"beam", fem::SetKind::Beam, material(), {}, {}};
  set.beam.A = 1;
  set.beam.Iz = 0.03;
  set.beam.Iy = 0.01;
  set.beam.J = 0.02;
  set.beam.ky = set.beam.kz = 5.0 / 6;
  set.beam.theory = fem::BeamTheory::Timoshenko;
  set.beam.orientation = Vec3(0, 1, 0);  // element y = model y: Iz resists x-y bending
  model.sets = {set};
  for (int n = 0; n < ne; ++n) model.beams.push_back({0, {n, n + 1}, n + 1});
  fem::Model doubled = model;
  doubled.sets[0].beam.Iz *= 2;
  doubled.sets[0].beam.ky *= 2;
  const fem::SparseMatrix M = fem::assemble(model).M;
  const fem::SparseMatrix Mrot = fem::SparseMatrix(fem::assemble(doubled).M - M);

  std::srand(3);
  const int nm = 3;
  Eigen::MatrixXd Phi = Eigen::MatrixXd::Zero(model.num_dofs(), nm);
  for (int n = 0; n <= ne; ++n) {
    Phi.row(6 * n + 1) = Eigen::RowVectorXd::Random(nm);      // uy
    Phi.row(6 * n + 5) = 3 * Eigen::RowVectorXd::Random(nm);  // rz
  }
  const ModalData d = integrals(model, Phi, 0);
  const Eigen::MatrixXd mu = Phi.transpose() * (M * Phi), mur = Phi.transpose() * (Mrot * Phi);
  const Eigen::VectorXd hr = Phi.transpose() * (Mrot * fem::rigid_body_modes(model, Vec3::Zero()).col(5));
  const Mat3 Uyy = Vec3::UnitY() * Vec3::UnitY().transpose(), Uxx = Vec3::UnitX() * Vec3::UnitX().transpose();
  const Mat3 Sxy = Vec3::UnitX() * Vec3::UnitY().transpose() + Vec3::UnitY() * Vec3::UnitX().transpose();
  double eP = 0, eM = 0, eY = 0, share = 0;
  for (int i = 0; i < nm; ++i) {
    const Mat3 refM = (2 * hr(i) - d.h(i, 2)) * Sxy;
    eM = std::max(eM, (d.M[i] + d.M[i].transpose() - refM).norm() / refM.norm());
    for (int k = 0; k < nm; ++k) {
      const Mat3 refP = (mu(i, k) - mur(i, k)) * (Mat3::Identity() - Uyy) + mur(i, k) * (Uyy - Uxx);
      eP = std::max(eP, (d.P[i][k] - refP).norm() / std::sqrt(mu(i, i) * mu(k, k)));
      eY = std::max(eY, d.Y[i][k].norm() / std::sqrt(mu(i, i) * mu(k, k)));
    }
    share = std::max(share, mur(i, i) / mu(i, i));
  }
  EXPECT_LT(eP, kRoundoffTol);
  EXPECT_LT(eM, kRoundoffTol);
  EXPECT_LT(eY, kRoundoffTol);
  EXPECT_GT(share, 0.1) << "the rotary share of mu should be large, or the test shows little";
  std::printf("  P %.1e, M + M^T %.1e, Y %.1e (relative); largest rotary share of mu_ii %.2f\n", eP, eM, eY, share);
}

}  // namespace
}  // namespace fmbd::modes
