// Issue-4 acceptance, the modal integrals of modes/modal_integrals.hpp
// (paper Eqs. 13-21 with phi_i itself, modal-file.md) against references
// worked out here:
//  - closed forms for a uniform cantilever (rho A = 1, L = 1) bending in two
//    planes, twisting and stretching. Each FE mode is matched to a continuum
//    mode phi = s f(x) e (e its direction, s = +-1 from the tip sign), and
//      M_i  = s_i int x f_i [ (e_x . e_i) U - e_x e_i^T ] dx          (14)
//      Y_ik = s_i s_k (e_i x e_k) int f_i f_k dx                       (21)
//      P_ik = s_i s_k [ (e_i . e_k) U - e_i e_k^T ] int f_i f_k dx     (16)
//    integrated by Gauss quadrature of the closed-form shapes: bending,
//    psi_n of Eqs. 29-30; axial, sqrt(2) sin(pi x / 2); torsion moves no
//    point of the axis, so its translational integrals vanish.
//  - lumped and consistent integrals converging to each other under refinement;
//  - rigid mass, centre and inertia about q equal to direct sums over the
//    model's elements and concentrated masses (to round-off);
//  - two algorithms: the skew part of M_i is [h_i]x and tr P_ik / 2 is mu_ik,
//    where h and mu come from the mass matrix and M, P from quadrature, once
//    the mass matrix's rotary part (computed exactly here) is taken out.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/eigensolver.hpp"
#include "modes/modal_integrals.hpp"
#include "modes/mode_set.hpp"
#include "uniform_beam.hpp"

namespace fmbd::modes {
namespace {

using namespace uniform_beam;

constexpr double kClosedFormTol = 1e-4;   // relative to m (Y, P) or sqrt(m) L (M), 200 elements, issue 4
constexpr double kFrequencyTol = 1e-4;    // axial and torsion frequencies, 200 linear elements
constexpr double kRoundoffTol = 1e-12;    // rigid totals vs direct sums, relative
constexpr double kTwoAlgorithmsTol = 1e-10;  // quadrature vs mass matrix (round-off)
constexpr int kElements = 200;

ModeSetResult cantilever(const fem::Model& model, int modes, fem::MassFormulation form) {
  ComponentSpec spec = beam_spec(model.num_nodes(), revolute_z(), form);
  spec.mode_sets = {mode_set("cantilever", modes, {{"root", fixed()}})};
  return compute_mode_set(spec, model, fem::assemble(model, form), spec.mode_sets[0]);
}

// The continuum mode an FE mode stands for: phi(x) = s f(x) e.
struct Continuum {
  Kind kind = Kind::Mixed;
  int n = 0;  // index within its kind, 1-based
  double s = 1;
  Vec3 e = Vec3::Zero();
  std::function<double(double)> f = [](double) { return 0.0; };
};

std::vector<Continuum> match(const ModalData& d) {
  std::vector<Continuum> out;
  int count[5] = {0, 0, 0, 0, 0};
  const Interface& tip = d.interface("tip");
  for (int i = 0; i < d.num_modes(); ++i) {
    Continuum c;
    c.kind = tip_kind(d, i);
    c.n = ++count[static_cast<int>(c.kind)];
    const int n = c.n;
    if (c.kind == Kind::BendXY || c.kind == Kind::BendXZ) {
      const int a = c.kind == Kind::BendXY ? 1 : 2;
      c.e = Vec3::Unit(a);
      c.f = [n](double x) { return cantilever_psi(n, x); };
      c.s = (tip.phi(i, a) > 0) == (cantilever_psi(n, 1.0) > 0) ? 1 : -1;
    } else if (c.kind == Kind::Axial) {
      EXPECT_EQ(n, 1) << "only the first axial mode has a closed form here";
      c.e = Vec3::UnitX();
      c.f = [](double x) { return std::sqrt(2.0) * std::sin(M_PI * x / 2); };
      c.s = tip.phi(i, 0) > 0 ? 1 : -1;
    }
    out.push_back(c);
  }
  return out;
}

Mat3 ref_M(const Continuum& c) {
  const double q = c.s * integrate([&](double x) { return x * c.f(x); });
  return q * (c.e.x() * Mat3::Identity() - Vec3::UnitX() * c.e.transpose());
}
double overlap(const Continuum& a, const Continuum& b) {
  return a.s * b.s * integrate([&](double x) { return a.f(x) * b.f(x); });
}
Vec3 ref_Y(const Continuum& a, const Continuum& b) { return overlap(a, b) * a.e.cross(b.e); }
Mat3 ref_P(const Continuum& a, const Continuum& b) {
  return overlap(a, b) * (a.e.dot(b.e) * Mat3::Identity() - a.e * b.e.transpose());
}

// Worst errors of M, Y, P over the modes `use` (scales m = 1, sqrt(m) L = 1).
struct Errors {
  double M = 0, Y = 0, P = 0;
};
Errors compare(const ModalData& d, const std::vector<Continuum>& c, const std::vector<int>& use) {
  Errors e;
  for (int i : use) {
    e.M = std::max(e.M, (d.M[i] - ref_M(c[i])).norm());
    for (int k : use) {
      e.Y = std::max(e.Y, (d.Y[i][k] - ref_Y(c[i], c[k])).norm());
      e.P = std::max(e.P, (d.P[i][k] - ref_P(c[i], c[k])).norm());
    }
  }
  return e;
}

TEST(ModalIntegrals, BendingInTwoPlanesMatchesClosedForms) {
  const fem::Model model = straight_beam(kElements);
  const ModeSetResult r = cantilever(model, 10, fem::MassFormulation::Consistent);
  const ModalData& d = r.data;
  const std::vector<Continuum> c = match(d);
  std::vector<int> use;
  int xy = 0, xz = 0;
  for (int i = 0; i < d.num_modes(); ++i) {
    ASSERT_TRUE(c[i].kind == Kind::BendXY || c[i].kind == Kind::BendXZ) << "mode " << i << " is not pure bending";
    xy += c[i].kind == Kind::BendXY;
    xz += c[i].kind == Kind::BendXZ;
    use.push_back(i);
  }
  EXPECT_GE(xy, 5);
  EXPECT_GE(xz, 3);
  const Errors e = compare(d, c, use);
  EXPECT_LT(e.M, kClosedFormTol);
  EXPECT_LT(e.Y, kClosedFormTol);
  EXPECT_LT(e.P, kClosedFormTol);
  std::printf("  bending (%d x-y, %d x-z modes): worst |M_i - ref| %.2e, |Y_ik - ref| %.2e, |P_ik - ref| %.2e\n", xy,
              xz, e.M, e.Y, e.P);
  // The pairs that carry Y: x-y mode n with x-z mode n (e_y x e_z = e_x), |Y| = 1.
  for (int i : use)
    for (int k : use)
      if (c[i].kind == Kind::BendXY && c[k].kind == Kind::BendXZ && c[i].n == c[k].n) {
        EXPECT_NEAR(std::abs(d.Y[i][k].x()), 1.0, kClosedFormTol) << "pair " << i << ", " << k;
      }
}

TEST(ModalIntegrals, AxialAndTorsionModesMatchClosedForms) {
  // Iz/A = 1e-6 brings the first axial mode (w = pi/2 sqrt(E/rho) = 1571) within
  // the lowest 28 modes; J = 0.263 (Iy + Iz) puts torsion at w ~ 500.
  BeamProperties p;
  p.r2 = 1e-6;
  p.j_over_ip = 0.263;
  const fem::Model model = straight_beam(kElements, p);
  const ModeSetResult r = cantilever(model, 28, fem::MassFormulation::Consistent);
  const ModalData& d = r.data;
  const std::vector<Continuum> c = match(d);
  int axial = -1, torsion = -1;
  std::vector<int> use;
  for (int i = 0; i < d.num_modes(); ++i) {
    if (c[i].kind == Kind::Axial && axial < 0) axial = i;
    if (c[i].kind == Kind::Torsion && torsion < 0) torsion = i;
    // Low bending modes only: the closed forms leave out rotary inertia, which
    // moves mode n by about (I/A) lambda_n^2 = 2e-5 (x-y, n = 2; x-z, n = 1).
    if ((c[i].kind == Kind::BendXY && c[i].n <= 2) || (c[i].kind == Kind::BendXZ && c[i].n == 1)) use.push_back(i);
  }
  ASSERT_GE(axial, 0) << "no axial mode among the first 28";
  ASSERT_GE(torsion, 0) << "no torsion mode among the first 28";
  const fem::Material& mat = model.sets[0].material;
  const fem::BeamSection& sec = model.sets[0].beam;
  const double w_axial = M_PI / 2 * std::sqrt(mat.E / mat.rho);
  const double w_torsion = M_PI / 2 * std::sqrt(mat.G() * sec.J / (mat.rho * (sec.Iy + sec.Iz)));
  const double ea = d.frequency_hz(axial) * 2 * M_PI / w_axial - 1;
  const double et = d.frequency_hz(torsion) * 2 * M_PI / w_torsion - 1;
  EXPECT_LT(std::abs(ea), kFrequencyTol);
  EXPECT_LT(std::abs(et), kFrequencyTol);

  use.push_back(axial);
  const Errors e = compare(d, c, use);
  EXPECT_LT(e.M, kClosedFormTol);
  EXPECT_LT(e.Y, kClosedFormTol);
  EXPECT_LT(e.P, kClosedFormTol);
  // The axial mode's own integrals, spelled out: M = (4 sqrt 2 / pi^2)(U - e_x e_x), P = U - e_x e_x.
  const Mat3 Ux = Mat3::Identity() - Vec3::UnitX() * Vec3::UnitX().transpose();
  EXPECT_LT((c[axial].s * d.M[axial] - 4 * std::sqrt(2.0) / (M_PI * M_PI) * Ux).norm(), kClosedFormTol);
  EXPECT_LT((d.P[axial][axial] - Ux).norm(), kClosedFormTol);

  // Torsion moves no point of the axis, so its translational integrals vanish
  // and what is left is the section's rotary part (modal_integrals.hpp) for
  // theta = theta_x e_x, J = rho diag(Iy + Iz, Iy, Iz), with the continuum mode
  // theta_x = s sqrt(2 / (rho Ip)) sin(pi x / 2) (int rho Ip theta_x^2 = 1):
  //   M_t  = int theta_x [ (J_y - J_z)/2 (e_y e_z + e_z e_y) + J_x/2 [e_x]x ]
  //   P_tt = int theta_x^2 (J_z - J_y) (e_y e_y - e_z e_z) = (Iz - Iy)/(Iy + Iz) (e_y e_y - e_z e_z)
  //   Y_tt = 0.
  // (The translational-only integrals of the earlier version made all three
  // vanish; the twisted section's inertia does change, so these are the right ones.)
  const double rIp = mat.rho * (sec.Iy + sec.Iz);
  const double st = d.interface("tip").phi_rot(torsion, 0) > 0 ? 1 : -1;
  const double int_theta = st * std::sqrt(2 / rIp) * 2 / M_PI;
  Mat3 ref_Mt = Mat3::Zero();
  ref_Mt(1, 2) = ref_Mt(2, 1) = 0.5 * mat.rho * (sec.Iy - sec.Iz);
  ref_Mt(1, 2) -= 0.5 * rIp;  // J_x/2 [e_x]x
  ref_Mt(2, 1) += 0.5 * rIp;
  ref_Mt *= int_theta;
  const Mat3 ref_Ptt = (sec.Iz - sec.Iy) / (sec.Iy + sec.Iz) * Vec3(0, 1, -1).asDiagonal();
  const double t = std::max({(d.M[torsion] - ref_Mt).norm() / ref_Mt.norm(),
                             (d.P[torsion][torsion] - ref_Ptt).norm() / ref_Ptt.norm(), d.Y[torsion][torsion].norm()});
  EXPECT_LT(t, kClosedFormTol);
  EXPECT_GT(d.interface("tip").phi_rot.row(torsion).norm(), 1.0) << "the torsion mode should twist the tip";
  std::printf("  axial %.2e / torsion %.2e relative frequency error; with the axial mode: worst |M - ref| %.2e, "
              "|Y - ref| %.2e, |P - ref| %.2e; torsion's rotary M, P, Y relative error %.1e\n",
              ea, et, e.M, e.Y, e.P, t);
}

TEST(ModalIntegrals, LumpedAndConsistentIntegralsConvergeToEachOther) {
  const int meshes[3] = {20, 40, 80};
  double diff[3];
  for (int m = 0; m < 3; ++m) {
    const fem::Model model = straight_beam(meshes[m]);
    const ModeSetResult rc = cantilever(model, 4, fem::MassFormulation::Consistent);
    const ModeSetResult rl = cantilever(model, 4, fem::MassFormulation::Lumped);
    const ModalData &c = rc.data, &l = rl.data;
    const std::vector<Continuum> mc = match(c), ml = match(l);
    // Signs of the lumped modes aligned with the consistent ones (both matched to the continuum).
    double D = 0;
    for (int i = 0; i < 4; ++i) {
      ASSERT_EQ(mc[i].kind, ml[i].kind) << "mode " << i;
      ASSERT_EQ(mc[i].n, ml[i].n) << "mode " << i;
      const double si = mc[i].s * ml[i].s;
      D = std::max({D, (c.M[i] - si * l.M[i]).norm(), (c.alpha.row(i) - si * l.alpha.row(i)).norm(),
                    (c.h.row(i) - si * l.h.row(i)).norm()});
      for (int k = 0; k < 4; ++k) {
        const double sk = mc[k].s * ml[k].s;
        D = std::max({D, (c.Y[i][k] - si * sk * l.Y[i][k]).norm(), (c.P[i][k] - si * sk * l.P[i][k]).norm()});
      }
    }
    diff[m] = D;
    std::printf("  %3d elements: max |consistent - lumped| over alpha, h, M, Y, P (4 modes) = %.3e\n", meshes[m], D);
  }
  // Halving the element size must at least halve the difference (it is O(h^2)).
  EXPECT_LT(diff[1], 0.5 * diff[0]);
  EXPECT_LT(diff[2], 0.5 * diff[1]);
  EXPECT_LT(diff[2], 1e-2);
}

// ---------------------------------------------------------------- a beam, a link and masses

struct Assembly3D {
  fem::Model model;
  Vec3 xq;
};

// An inclined beam from xq, a node off its tip held by a rigid link, a
// concentrated mass with an offset centre and a full inertia on that node,
// and a second mass on a beam node.
Assembly3D linked_model(bool with_inertia, double r2) {
  Assembly3D a;
  fem::Model& m = a.model;
  m.source = "beam with link and masses";
  a.xq = Vec3(1.0, 2.0, -0.5);
  const Vec3 dir = Vec3(1, 2, 2) / 3.0;
  const double L = 3.0;
  const int n = 6;
  for (int i = 0; i <= n; ++i) m.add_node(a.xq + dir * (L * i / n));
  fem::Material mat{"al", 70e9, 0.33, 2700};
  fem::BeamSection s;
  s.A = 0.01;
  s.Iz = r2 * s.A;
  s.Iy = 3 * s.Iz;
  s.J = s.Iy + s.Iz;
  s.orientation = Vec3(0, 0, 1);
  m.sets.push_back(fem::ElementSet{"beam", fem::SetKind::Beam, mat, s, {}});
  for (int i = 0; i < n; ++i) m.beams.push_back(fem::BeamElement{0, {i, i + 1}, i + 1});
  const int p = m.add_node(m.nodes[n] + Vec3(0.2, -0.1, 0.3));
  m.rigid_links.push_back(fem::RigidLink{"bracket", n, {p}});
  Mat3 Ic;
  Ic << 0.4, 0.05, 0, 0.05, 0.3, 0.02, 0, 0.02, 0.2;
  if (!with_inertia) Ic.setZero();
  m.masses.push_back(fem::PointMass{"payload", p, fem::point_mass_matrix(5.0, Ic, Vec3(0.1, 0.05, -0.2))});
  m.masses.push_back(
      fem::PointMass{"clamp", 3, fem::point_mass_matrix(1.5, with_inertia ? Mat3(0.01 * Mat3::Identity()) : Mat3::Zero(),
                                                        Vec3::Zero())});
  return a;
}

ModeSetResult free_free(const fem::Model& model, int modes, fem::MassFormulation form) {
  JointSpec j;
  j.type = "free";
  ComponentSpec spec = beam_spec(7, j, form);  // tip: node id 7, the beam's end
  spec.mode_sets = {mode_set("free-free", modes, {})};
  return compute_mode_set(spec, model, fem::assemble(model, form), spec.mode_sets[0]);
}

Mat3 point_inertia(double m, const Vec3& r) { return m * (r.squaredNorm() * Mat3::Identity() - r * r.transpose()); }

TEST(ModalIntegrals, RigidMassCentreAndInertiaEqualTheModelTotals) {
  const Assembly3D a = linked_model(true, 1e-3);
  for (auto form : {fem::MassFormulation::Consistent, fem::MassFormulation::Lumped}) {
    const bool lumped = form == fem::MassFormulation::Lumped;
    // Direct sums: each beam element's translational mass (a uniform rod, or
    // half at each node when lumped) and its section's rotary inertia
    // rho L (Ip e_x e_x + Iy e_y e_y + Iz e_z e_z) in element axes; each
    // concentrated mass at its centre with its own inertia.
    double m = 0;
    Vec3 s = Vec3::Zero();
    Mat3 I = Mat3::Zero();
    for (const auto& e : a.model.beams) {
      const auto& set = a.model.sets[e.set];
      const Vec3 p1 = a.model.nodes[e.nodes[0]] - a.xq, p2 = a.model.nodes[e.nodes[1]] - a.xq;
      const double L = (p2 - p1).norm(), me = set.material.rho * set.beam.A * L;
      const Vec3 ex = (p2 - p1) / L, ez = ex.cross(set.beam.orientation).normalized(), ey = ez.cross(ex);
      m += me;
      s += me * 0.5 * (p1 + p2);
      if (lumped) {
        I += point_inertia(0.5 * me, p1) + point_inertia(0.5 * me, p2);
      } else {  // int_0^L (|p + t ex|^2 U - (p + t ex)(p + t ex)^T) rho A dt
        const Vec3 d = p2 - p1;
        I += me * ((p1.squaredNorm() + p1.dot(d) + d.squaredNorm() / 3) * Mat3::Identity() -
                   (p1 * p1.transpose() + 0.5 * (p1 * d.transpose() + d * p1.transpose()) + d * d.transpose() / 3));
      }
      const double rl = set.material.rho * L;
      I += rl * ((set.beam.Iy + set.beam.Iz) * ex * ex.transpose() + set.beam.Iy * ey * ey.transpose() +
                 set.beam.Iz * ez * ez.transpose());
    }
    const struct {
      int node;
      double m;
      Mat3 Ic;
      Vec3 c;
    } masses[2] = {{7, 5.0, (Mat3() << 0.4, 0.05, 0, 0.05, 0.3, 0.02, 0, 0.02, 0.2).finished(), Vec3(0.1, 0.05, -0.2)},
                   {3, 1.5, 0.01 * Mat3::Identity(), Vec3::Zero()}};
    for (const auto& pm : masses) {
      const Vec3 r = a.model.nodes[pm.node] + pm.c - a.xq;
      m += pm.m;
      s += pm.m * r;
      I += pm.Ic + point_inertia(pm.m, r);
    }

    const ModeSetResult res = free_free(a.model, 4, form);
    const ModalData& d = res.data;
    const double em = std::abs(d.mass - m) / m;
    const double ec = (d.mass * d.r_qc - s).norm() / s.norm();
    const double ei = (d.I_q - I).norm() / I.norm();
    EXPECT_LT(em, kRoundoffTol);
    EXPECT_LT(ec, kRoundoffTol);
    EXPECT_LT(ei, kRoundoffTol);
    std::printf("  %s: relative error of m %.1e, m r_qc %.1e, I_q %.1e\n", lumped ? "lumped    " : "consistent", em,
                ec, ei);
  }
}

// The rotary part of the mass matrix, exactly: Euler-Bernoulli beam mass is
// rho A M_t + rho I M_r (section and torsion terms linear in Iy, Iz), so
// M(Iy, Iz doubled) - M is the beams' rotary part; the masses add I_c.
fem::SparseMatrix rotary_mass(const fem::Model& model, fem::MassFormulation form) {
  fem::Model doubled = model;
  doubled.masses.clear();
  fem::Model single = doubled;
  for (auto& set : doubled.sets) {
    set.beam.Iy *= 2;
    set.beam.Iz *= 2;
  }
  std::vector<fem::PointMass> inertias;
  for (const auto& pm : model.masses) {
    fem::PointMass r = pm;
    r.M.setZero();  // I_c = (M about the node) - (the same mass without I_c)
    const Vec3 c = Vec3(pm.M(5, 1), pm.M(3, 2), pm.M(4, 0)) / pm.M(0, 0);  // lower-left block m [c]x
    r.M = pm.M - fem::point_mass_matrix(pm.M(0, 0), Mat3::Zero(), c);
    inertias.push_back(r);
  }
  return fem::SparseMatrix(fem::assemble(doubled, form).M - fem::assemble(single, form).M +
                           fem::assemble_point_masses(model, inertias));
}

TEST(ModalIntegrals, QuadratureAgreesWithTheMassMatrix) {
  // Two algorithms for the same integrals of the linked model's free-free
  // modes: h and mu from the mass matrix (rotary terms included) against
  // M_i and P_ik by element quadrature (rotary terms included, modal_integrals.hpp):
  //   vee(M_i - M_i^T) = int rho x phi_i dm + int J theta_i = h_i,
  //   tr(P_ik) / 2     = int phi_i . phi_k dm = mu_ik - phi_i^T M_rot phi_k.
  // (Before the rotary terms the first reference was h_i - R^T M_rot phi_i.)
  const Assembly3D a = linked_model(true, 1e-6);
  for (auto form : {fem::MassFormulation::Consistent, fem::MassFormulation::Lumped}) {
    const fem::SystemMatrices KM = fem::assemble(a.model, form);
    const fem::Reduction red = fem::build_reduction(a.model, {});
    fem::EigenRequest req;
    req.num_modes = 10;
    req.expected_rigid = red.expected_rigid_modes;
    const fem::EigenSolution sol = fem::solve_eigen(fem::SparseMatrix(red.T.transpose() * KM.K * red.T),
                                                    fem::SparseMatrix(red.T.transpose() * KM.M * red.T), req);
    const Eigen::MatrixXd Phi = red.T * sol.modes;
    ModalData d;
    compute_modal_integrals(a.model, KM.K, KM.M, form, Phi, 0, d);
    const fem::SparseMatrix Mrot = rotary_mass(a.model, form);
    const Eigen::MatrixXd mu_rot = Phi.transpose() * (Mrot * Phi);
    const double scale_h = std::sqrt(d.mass * d.I_q.trace());
    const int nm = static_cast<int>(Phi.cols());
    ASSERT_EQ(d.M.size(), static_cast<size_t>(nm));
    double eh = 0, emu = 0, rot = 0;
    for (int i = 0; i < nm; ++i) {
      const Mat3 S = d.M[i] - d.M[i].transpose();  // = [int rho x phi_i dm]x
      const Vec3 h_quad(S(2, 1), S(0, 2), S(1, 0));
      eh = std::max(eh, (h_quad - Vec3(d.h.row(i))).norm() / scale_h);
      rot = std::max(rot, mu_rot(i, i));
      for (int k = 0; k < nm; ++k)
        emu = std::max(emu, std::abs(0.5 * d.P[i][k].trace() - (d.modal_mass(i, k) - mu_rot(i, k))));
    }
    EXPECT_LT(eh, kTwoAlgorithmsTol);
    EXPECT_LT(emu, kTwoAlgorithmsTol);
    EXPECT_GT(rot, 1e3 * kTwoAlgorithmsTol) << "the rotary share should be visible, or the test shows nothing";
    std::printf("  %s: |vee(M_i - M_i^T) - h_i| / sqrt(m tr I_q) %.1e, |tr P_ik / 2 - mu_ik + mu_rot| "
                "%.1e (largest rotary share of mu_ii %.1e)\n",
                form == fem::MassFormulation::Lumped ? "lumped    " : "consistent", eh, emu, rot);
  }
}

}  // namespace
}  // namespace fmbd::modes
