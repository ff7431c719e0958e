// Element-level checks of the 3D two-node beam (fem/beam_element.hpp) and the
// section helpers (BeamSection::circular_tube, ::rectangle). References:
// identities (symmetry, rigid-body null space, rigid mass properties, rotation
// invariance, Gauss quadrature of the shape functions) and closed forms
// (cantilever tip deflections, section constants from textbook tables).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "fem/beam_element.hpp"
#include "core/errors.hpp"
#include "fem/model.hpp"

namespace fmbd::fem {
namespace {

using ::testing::HasSubstr;

constexpr double kTol = 1e-11;        // relative, identities and exact closed forms
constexpr double kTableTol = 5e-4;    // relative, against 3-4 digit textbook tables

Material steel() { return {"steel", 210e9, 0.3, 7850}; }

// A general section with distinct Iy, Iz so the two bending planes differ.
BeamSection general_section(BeamTheory theory, const Vec3& v) {
  BeamSection s;
  s.A = 3.0e-3;
  s.Iy = 4.0e-6;
  s.Iz = 1.5e-6;
  s.J = 2.5e-6;
  s.ky = 0.8;
  s.kz = 0.7;
  s.theory = theory;
  s.orientation = v;
  return s;
}

Mat3 skew(const Vec3& a) {
  Mat3 S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

// 12 x 6 rigid-body motions of the two nodes about the origin: columns are
// translations x, y, z and rotations about x, y, z; u = t + theta x p.
Eigen::Matrix<double, 12, 6> rigid_modes(const Vec3& x1, const Vec3& x2) {
  Eigen::Matrix<double, 12, 6> Rm = Eigen::Matrix<double, 12, 6>::Zero();
  const Vec3 p[2] = {x1, x2};
  for (int n = 0; n < 2; ++n) {
    Rm.block<3, 3>(6 * n, 0) = Mat3::Identity();
    Rm.block<3, 3>(6 * n, 3) = -skew(p[n]);
    Rm.block<3, 3>(6 * n + 3, 3) = Mat3::Identity();
  }
  return Rm;
}

Mat12 rotate12(const Mat12& A, const Mat3& Q) {
  Mat12 T = Mat12::Zero();
  for (int b = 0; b < 4; ++b) T.block<3, 3>(3 * b, 3 * b) = Q;
  return T * A * T.transpose();
}

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

struct Case {
  Vec3 x1, x2, v;
};

// Element placements: along axes, skewed, and with v nearly (not quite) along the element.
std::vector<Case> placements() {
  return {
      {{0, 0, 0}, {1.2, 0, 0}, {0, 0, 1}},
      {{0, 0, 0}, {0, 0, 2.0}, {1, 0, 0}},
      {{1, -2, 0.5}, {1.7, -1.1, 1.9}, {0.3, 1, -0.2}},
      {{-3, 4, 5}, {-2.5, 4.25, 5.8}, {1, 0.5, 1.6 + 1e-3}},
      {{10, 10, 10}, {10.1, 9.9, 10.3}, {-1, 2, 3}},
  };
}

// ---------------------------------------------------------------- symmetry, null space

TEST(BeamElement, MatricesAreSymmetric) {
  for (const auto& c : placements())
    for (auto theory : {BeamTheory::EulerBernoulli, BeamTheory::Timoshenko}) {
      const auto sec = general_section(theory, c.v);
      const Mat12 K = beam_stiffness(c.x1, c.x2, steel(), sec);
      EXPECT_LT((K - K.transpose()).norm(), kTol * K.norm());
      for (auto form : {MassFormulation::Consistent, MassFormulation::Lumped}) {
        const Mat12 M = beam_mass(c.x1, c.x2, steel(), sec, form);
        EXPECT_LT((M - M.transpose()).norm(), kTol * M.norm());
        // Positive definite: every DOF carries inertia (rotary included).
        EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat12>(M).eigenvalues().minCoeff(), 0.0);
      }
    }
}

TEST(BeamElement, StiffnessHasExactlySixRigidBodyModes) {
  for (const auto& c : placements())
    for (auto theory : {BeamTheory::EulerBernoulli, BeamTheory::Timoshenko}) {
      const Mat12 K = beam_stiffness(c.x1, c.x2, steel(), general_section(theory, c.v));
      const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Mat12>(K).eigenvalues();
      const double scale = ev.cwiseAbs().maxCoeff();
      int zeros = 0;
      for (int i = 0; i < 12; ++i) zeros += std::abs(ev(i)) < 1e-10 * scale;
      EXPECT_EQ(zeros, 6) << "eigenvalues " << ev.transpose();
      EXPECT_GT(ev(6), 1e-8 * scale);  // the elastic ones are clearly positive
      const auto Rm = rigid_modes(c.x1, c.x2);
      EXPECT_LT((K * Rm).norm(), kTol * K.norm() * Rm.norm());
    }
}

// ---------------------------------------------------------------- mass properties

// Rigid 6x6 mass about the origin from first principles: mass rho A L at the
// midpoint; inertia about the centre in element axes diag(rho (Iy+Iz) L,
// rho A L^3/12 + rho Iy L, rho A L^3/12 + rho Iz L) plus `extra_transverse`.
Mat6 rigid_mass_reference(const Case& c, const Material& m, const BeamSection& s, double extra_transverse) {
  const double L = (c.x2 - c.x1).norm();
  const double mass = m.rho * s.A * L;
  const double rod = mass * L * L / 12.0 + extra_transverse;
  const Vec3 diag(m.rho * (s.Iy + s.Iz) * L, rod + m.rho * s.Iy * L, rod + m.rho * s.Iz * L);
  const Mat3 R = beam_axes(c.x1, c.x2, c.v);
  const Mat3 I_c = R.transpose() * diag.asDiagonal() * R;
  return point_mass_matrix(mass, I_c, 0.5 * (c.x1 + c.x2));
}

TEST(BeamElement, ConsistentMassReproducesRigidMassAndInertia) {
  for (const auto& c : placements())
    for (auto theory : {BeamTheory::EulerBernoulli, BeamTheory::Timoshenko}) {
      const auto sec = general_section(theory, c.v);
      const Mat12 M = beam_mass(c.x1, c.x2, steel(), sec, MassFormulation::Consistent);
      const auto Rm = rigid_modes(c.x1, c.x2);
      const Mat6 rigid = Rm.transpose() * M * Rm;
      EXPECT_LT(rel(rigid, rigid_mass_reference(c, steel(), sec, 0.0)), kTol);
    }
}

TEST(BeamElement, LumpedMassKeepsMassCentreAndRotaryInertia) {
  // Half the mass at each end: mass, centre and section rotary inertia exact;
  // the transverse inertia of the two end lumps is m L^2/4, i.e. m L^2/6 above
  // the rod's m L^2/12 (documented in fem/beam_element.cpp).
  for (const auto& c : placements()) {
    const auto sec = general_section(BeamTheory::EulerBernoulli, c.v);
    const Mat12 M = beam_mass(c.x1, c.x2, steel(), sec, MassFormulation::Lumped);
    // No coupling between nodes or between translations and rotations; the
    // translational lumps are isotropic (diagonal in any axes), the rotary 3x3
    // blocks are diagonal in element axes.
    Mat12 blocks = Mat12::Zero();
    for (int b = 0; b < 4; ++b) blocks.block<3, 3>(3 * b, 3 * b) = M.block<3, 3>(3 * b, 3 * b);
    EXPECT_LT((M - blocks).norm(), kTol * M.norm());
    for (int n = 0; n < 2; ++n) {
      const Mat3 Mt = M.block<3, 3>(6 * n, 6 * n);
      EXPECT_LT((Mt - Mt(0, 0) * Mat3::Identity()).norm(), kTol * Mt.norm());
    }
    const double L = (c.x2 - c.x1).norm();
    const double mass = steel().rho * sec.A * L;
    const auto Rm = rigid_modes(c.x1, c.x2);
    const Mat6 rigid = Rm.transpose() * M * Rm;
    EXPECT_LT(rel(rigid, rigid_mass_reference(c, steel(), sec, mass * L * L / 6.0)), kTol);
  }
}

// 4-point Gauss-Legendre on [0, 1]: exact to degree 7, the integrand N^T N is degree 6.
void gauss4(double (&xi)[4], double (&w)[4]) {
  const double a = std::sqrt(3.0 / 7 - 2.0 / 7 * std::sqrt(6.0 / 5));
  const double b = std::sqrt(3.0 / 7 + 2.0 / 7 * std::sqrt(6.0 / 5));
  const double wa = (18 + std::sqrt(30.0)) / 36, wb = (18 - std::sqrt(30.0)) / 36;
  const double p[4] = {-b, -a, a, b}, q[4] = {wb, wa, wa, wb};
  for (int i = 0; i < 4; ++i) {
    xi[i] = 0.5 * (1 + p[i]);
    w[i] = 0.5 * q[i];
  }
}

TEST(BeamElement, TranslationShapeIsTheInterpolationOfTheConsistentMass) {
  double xi[4], w[4];
  gauss4(xi, w);
  for (const auto& c : placements())
    for (auto theory : {BeamTheory::EulerBernoulli, BeamTheory::Timoshenko}) {
      const auto sec = general_section(theory, c.v);
      const double L = (c.x2 - c.x1).norm();
      Mat12 Mq = Mat12::Zero();
      for (int g = 0; g < 4; ++g) {
        const auto N = beam_translation_shape(c.x1, c.x2, steel(), sec, xi[g]);
        Mq += w[g] * L * steel().rho * sec.A * N.transpose() * N;
      }
      // Translational part of the consistent mass: rotary terms are linear in
      // (Iy, Iz); doubling I and k together leaves Phi and the translational
      // part unchanged, so M_t = 2 M(I) - M(2I).
      auto sec2 = sec;
      sec2.Iy *= 2;
      sec2.Iz *= 2;
      sec2.ky *= 2;
      sec2.kz *= 2;
      const Mat12 M1 = beam_mass(c.x1, c.x2, steel(), sec, MassFormulation::Consistent);
      const Mat12 M2 = beam_mass(c.x1, c.x2, steel(), sec2, MassFormulation::Consistent);
      EXPECT_LT(rel(Mq, 2 * M1 - M2), kTol);
    }
}

TEST(BeamElement, TranslationShapeInterpolatesNodesAndRigidMotion) {
  for (const auto& c : placements())
    for (auto theory : {BeamTheory::EulerBernoulli, BeamTheory::Timoshenko}) {
      const auto sec = general_section(theory, c.v);
      const auto N0 = beam_translation_shape(c.x1, c.x2, steel(), sec, 0.0);
      const auto N1 = beam_translation_shape(c.x1, c.x2, steel(), sec, 1.0);
      Eigen::Matrix<double, 3, 12> E0 = Eigen::Matrix<double, 3, 12>::Zero(), E1 = E0;
      E0.block<3, 3>(0, 0) = Mat3::Identity();
      E1.block<3, 3>(0, 6) = Mat3::Identity();
      EXPECT_LT((N0 - E0).norm(), kTol);
      EXPECT_LT((N1 - E1).norm(), kTol);
      const auto Rm = rigid_modes(c.x1, c.x2);
      for (double xi : {0.13, 0.5, 0.77}) {
        const Vec3 p = c.x1 + xi * (c.x2 - c.x1);
        Eigen::Matrix<double, 3, 6> expected;
        expected << Mat3::Identity(), -skew(p);
        const auto N = beam_translation_shape(c.x1, c.x2, steel(), sec, xi);
        EXPECT_LT(rel(N * Rm, expected), kTol);
      }
    }
}

// ---------------------------------------------------------------- rotation invariance

TEST(BeamElement, RotatingTheElementRotatesItsMatrices) {
  const Mat3 Q = Eigen::AngleAxisd(0.9, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  for (const auto& c : placements())
    for (auto theory : {BeamTheory::EulerBernoulli, BeamTheory::Timoshenko}) {
      const auto sec = general_section(theory, c.v);
      auto secQ = sec;
      secQ.orientation = Q * c.v;
      const Vec3 y1 = Q * c.x1, y2 = Q * c.x2;
      EXPECT_LT(rel(beam_stiffness(y1, y2, steel(), secQ), rotate12(beam_stiffness(c.x1, c.x2, steel(), sec), Q)),
                kTol);
      for (auto form : {MassFormulation::Consistent, MassFormulation::Lumped})
        EXPECT_LT(rel(beam_mass(y1, y2, steel(), secQ, form), rotate12(beam_mass(c.x1, c.x2, steel(), sec, form), Q)),
                  kTol);
    }
}

TEST(BeamElement, AxesFollowTheOrientationVectorAsCbar) {
  const Mat3 R = beam_axes({0, 0, 0}, {2, 0, 0}, {1, 1, 0});
  EXPECT_LT((R.row(0).transpose() - Vec3(1, 0, 0)).norm(), kTol);
  EXPECT_LT((R.row(1).transpose() - Vec3(0, 1, 0)).norm(), kTol);  // y in the x-v plane, towards v
  EXPECT_LT((R.row(2).transpose() - Vec3(0, 0, 1)).norm(), kTol);
  EXPECT_LT((R * R.transpose() - Mat3::Identity()).norm(), kTol);
  EXPECT_NEAR(R.determinant(), 1.0, kTol);
}

// ---------------------------------------------------------------- cantilever statics

// Clamped at the first node of `n` equal elements from x0 along `dir`;
// returns the tip DOFs (6) under tip load `f` (6, model axes).
Eigen::Matrix<double, 6, 1> cantilever_tip(const Vec3& x0, const Vec3& dir, double L, int n, const Material& m,
                                           const BeamSection& s, const Eigen::Matrix<double, 6, 1>& f) {
  const int ndof = 6 * (n + 1);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(ndof, ndof);
  for (int e = 0; e < n; ++e) {
    const Vec3 a = x0 + dir * (L * e / n), b = x0 + dir * (L * (e + 1) / n);
    K.block<12, 12>(6 * e, 6 * e) += beam_stiffness(a, b, m, s);
  }
  Eigen::VectorXd F = Eigen::VectorXd::Zero(ndof);
  F.tail<6>() = f;
  const Eigen::VectorXd u = K.bottomRightCorner(ndof - 6, ndof - 6).ldlt().solve(F.tail(ndof - 6));
  return u.tail<6>();
}

TEST(BeamElement, CantileverTipMatchesClosedFormsEulerBernoulliAndTimoshenko) {
  const Material m = steel();
  const double L = 1.5, G = m.G();
  for (auto theory : {BeamTheory::EulerBernoulli, BeamTheory::Timoshenko}) {
    const auto s = general_section(theory, {0, 1, 0});  // element axes = model axes
    const bool timo = theory == BeamTheory::Timoshenko;
    const double shear_y = timo ? L / (s.ky * G * s.A) : 0.0;  // tip deflection per unit force, shear part
    const double shear_z = timo ? L / (s.kz * G * s.A) : 0.0;
    using V6 = Eigen::Matrix<double, 6, 1>;
    struct Load {
      V6 f, expected;
    };
    const double P = 1e3, Mo = 2e3;
    std::vector<Load> loads;
    V6 f, e;
    // Force along y: v = PL^3/3EIz + PL/(ky G A), theta_z = PL^2/2EIz.
    f << 0, P, 0, 0, 0, 0;
    e << 0, P * L * L * L / (3 * m.E * s.Iz) + P * shear_y, 0, 0, 0, P * L * L / (2 * m.E * s.Iz);
    loads.push_back({f, e});
    // Force along z: w = PL^3/3EIy + PL/(kz G A), theta_y = -PL^2/2EIy.
    f << 0, 0, P, 0, 0, 0;
    e << 0, 0, P * L * L * L / (3 * m.E * s.Iy) + P * shear_z, 0, -P * L * L / (2 * m.E * s.Iy), 0;
    loads.push_back({f, e});
    // Moment about z: theta_z = ML/EIz, v = ML^2/2EIz (no shear).
    f << 0, 0, 0, 0, 0, Mo;
    e << 0, Mo * L * L / (2 * m.E * s.Iz), 0, 0, 0, Mo * L / (m.E * s.Iz);
    loads.push_back({f, e});
    // Moment about y: theta_y = ML/EIy, w = -ML^2/2EIy.
    f << 0, 0, 0, 0, Mo, 0;
    e << 0, 0, -Mo * L * L / (2 * m.E * s.Iy), 0, Mo * L / (m.E * s.Iy), 0;
    loads.push_back({f, e});
    // Axial force and torque: PL/EA, TL/GJ.
    f << P, 0, 0, Mo, 0, 0;
    e << P * L / (m.E * s.A), 0, 0, Mo * L / (G * s.J), 0, 0;
    loads.push_back({f, e});

    // Along x, and the same cantilever rotated in space (loads and answers rotated).
    const Mat3 Q = Eigen::AngleAxisd(-1.1, Vec3(0.3, 0.8, -0.5).normalized()).toRotationMatrix();
    for (const auto& ld : loads)
      for (int n : {1, 4}) {
        EXPECT_LT(rel(cantilever_tip({0, 0, 0}, {1, 0, 0}, L, n, m, s, ld.f), ld.expected), kTol)
            << (timo ? "Timoshenko" : "Euler-Bernoulli") << ", " << n << " elements, load " << ld.f.transpose();
        auto sQ = s;
        sQ.orientation = Q * s.orientation;
        V6 fQ, eQ;
        fQ << Q * ld.f.head<3>(), Q * ld.f.tail<3>();
        eQ << Q * ld.expected.head<3>(), Q * ld.expected.tail<3>();
        EXPECT_LT(rel(cantilever_tip({1, 2, 3}, Q * Vec3(1, 0, 0), L, n, m, sQ, fQ), eQ), kTol)
            << "rotated, " << n << " elements";
      }
  }
}

TEST(BeamElement, TimoshenkoTendsToEulerBernoulliForStiffShear) {
  auto eb = general_section(BeamTheory::EulerBernoulli, {0, 0, 1});
  auto ts = general_section(BeamTheory::Timoshenko, {0, 0, 1});
  ts.ky = ts.kz = 1e9;
  const Vec3 a(0, 0, 0), b(0.8, 0.1, 0);
  EXPECT_LT(rel(beam_stiffness(a, b, steel(), ts), beam_stiffness(a, b, steel(), eb)), 1e-8);
  EXPECT_LT(rel(beam_mass(a, b, steel(), ts, MassFormulation::Consistent),
                beam_mass(a, b, steel(), eb, MassFormulation::Consistent)),
            1e-8);
}

// ---------------------------------------------------------------- bad input

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError thrown)";
}

TEST(BeamElement, BadInputIsReportedWithTheValue) {
  const Vec3 a(0, 0, 0), b(1, 0, 0);
  const auto ok = general_section(BeamTheory::Timoshenko, {0, 0, 1});
  const Material mat = steel();
  auto K = [&](const Vec3& x1, const Vec3& x2, const Material& m, const BeamSection& s) {
    return [=] { beam_stiffness(x1, x2, m, s); };
  };
  EXPECT_THAT(error_of(K(a, a, mat, ok)), HasSubstr("zero length"));
  EXPECT_THAT(error_of([&] { beam_mass(b, b, mat, ok, MassFormulation::Consistent); }), HasSubstr("zero length"));
  auto par = ok;
  par.orientation = {-2, 0, 0};
  EXPECT_THAT(error_of(K(a, b, mat, par)), HasSubstr("parallel to the element axis"));
  par.orientation = {0, 0, 0};
  EXPECT_THAT(error_of(K(a, b, mat, par)), HasSubstr("orientation vector v = (0 0 0) is zero"));

  auto with = [&](auto change) {
    Material m = mat;
    BeamSection s = ok;
    change(m, s);
    return std::make_pair(m, s);
  };
  struct Bad {
    std::pair<Material, BeamSection> input;
    std::string expected;
  };
  const std::vector<Bad> bad = {
      {with([](Material& m, BeamSection&) { m.E = 0; }), "expected Young's modulus E > 0, got 0"},
      {with([](Material& m, BeamSection&) { m.E = -5; }), "expected Young's modulus E > 0, got -5"},
      {with([](Material& m, BeamSection&) { m.nu = -1.5; }), "Poisson's ratio nu in (-1, 0.5], got -1.5"},
      {with([](Material&, BeamSection& s) { s.A = -1e-3; }), "expected section area A > 0, got -0.001"},
      {with([](Material&, BeamSection& s) { s.Iy = 0; }), "expected second moment Iy > 0, got 0"},
      {with([](Material&, BeamSection& s) { s.Iz = -2; }), "expected second moment Iz > 0, got -2"},
      {with([](Material&, BeamSection& s) { s.J = 0; }), "expected torsion constant J > 0, got 0"},
      {with([](Material&, BeamSection& s) { s.ky = 0; }), "shear correction factor ky (Timoshenko) > 0, got 0"},
      {with([](Material&, BeamSection& s) { s.kz = -1; }), "shear correction factor kz (Timoshenko) > 0, got -1"},
  };
  for (const auto& c : bad) {
    EXPECT_THAT(error_of(K(a, b, c.input.first, c.input.second)), HasSubstr(c.expected));
    EXPECT_THAT(error_of([&] { beam_mass(a, b, c.input.first, c.input.second, MassFormulation::Lumped); }),
                HasSubstr(c.expected));
  }
  Material light = mat;
  light.rho = 0;
  EXPECT_THAT(error_of([&] { beam_mass(a, b, light, ok, MassFormulation::Consistent); }),
              HasSubstr("expected density rho > 0, got 0"));
  // Euler-Bernoulli does not need the shear factors.
  auto eb = ok;
  eb.theory = BeamTheory::EulerBernoulli;
  eb.ky = eb.kz = 0;
  EXPECT_NO_THROW(beam_stiffness(a, b, mat, eb));
}

// ---------------------------------------------------------------- sections

TEST(BeamSection, CircularTubeProperties) {
  const double D = 0.2, t = 0.01, nu = 0.3, pi = std::numbers::pi;
  const auto s = BeamSection::circular_tube(D, t, nu);
  // With the mean diameter D_m: A = pi D_m t exactly, I = pi D_m^3 t / 8 (1 + (t/D_m)^2).
  const double Dm = D - t;
  EXPECT_NEAR(s.A / (pi * Dm * t), 1.0, kTol);
  EXPECT_NEAR(s.Iy / (pi * Dm * Dm * Dm * t / 8), 1.0 + (t / Dm) * (t / Dm), kTol);
  EXPECT_EQ(s.Iy, s.Iz);
  EXPECT_NEAR(s.J / (2 * s.Iy), 1.0, kTol);
  // Cowper (1966) Table 1 limits: solid circle 6(1+nu)/(7+6nu); thin tube 2(1+nu)/(4+3nu).
  const auto solid = BeamSection::circular_tube(D, D / 2, nu);
  EXPECT_NEAR(solid.ky, 6 * (1 + nu) / (7 + 6 * nu), kTol);
  EXPECT_NEAR(solid.Iy / (pi * std::pow(D, 4) / 64), 1.0, kTol);
  const auto thin = BeamSection::circular_tube(D, 1e-6 * D, nu);
  EXPECT_NEAR(thin.kz, 2 * (1 + nu) / (4 + 3 * nu), 1e-5);
  EXPECT_EQ(s.shape, "circular-tube");
}

TEST(BeamSection, RectangleProperties) {
  const double b = 0.03, h = 0.08, nu = 0.3;
  const auto s = BeamSection::rectangle(b, h, nu);
  EXPECT_NEAR(s.A / (b * h), 1.0, kTol);
  EXPECT_NEAR(s.Iz / (h * b * b * b / 12), 1.0, kTol);  // width along y
  EXPECT_NEAR(s.Iy / (b * h * h * h / 12), 1.0, kTol);
  EXPECT_NEAR(s.ky, 10 * (1 + nu) / (12 + 11 * nu), kTol);
  EXPECT_EQ(s.ky, s.kz);
  // Torsion J = beta a b^3 (a long side, b short side), Timoshenko & Goodier
  // (Theory of Elasticity, 3rd ed., Sec. 109, table): beta = 0.141, 0.229, 0.263, 0.281, 0.312
  // for a/b = 1, 2, 3, 4, 10 (0.1406 for the square to four digits); 1/3 as a/b -> infinity.
  const std::vector<std::pair<double, double>> table = {
      {1, 0.1406}, {2, 0.229}, {3, 0.263}, {4, 0.281}, {10, 0.312}};
  for (const auto& [ratio, beta] : table) {
    const double tol = ratio == 1 ? kTableTol : 2e-3;  // three-digit entries
    const auto r = BeamSection::rectangle(0.01, 0.01 * ratio, nu);
    EXPECT_NEAR(r.J / (beta * 0.01 * ratio * 1e-6), 1.0, tol) << "a/b = " << ratio;
    const auto rt = BeamSection::rectangle(0.01 * ratio, 0.01, nu);  // same J turned by 90 degrees
    EXPECT_NEAR(rt.J / r.J, 1.0, kTol);
  }
  const auto strip = BeamSection::rectangle(1e-3, 1.0, nu);
  EXPECT_NEAR(strip.J / (1.0 * 1e-9 / 3), 1.0, 1e-3);  // 1 - 0.63 b/a
}

TEST(BeamSection, ImpossibleDimensionsAreRejected) {
  EXPECT_THAT(error_of([] { BeamSection::circular_tube(0.1, 0.06, 0.3); }),
              HasSubstr("wall thickness 0.06 exceeds the outer radius 0.05"));
  EXPECT_THAT(error_of([] { BeamSection::circular_tube(-0.1, 0.01, 0.3); }),
              HasSubstr("expected outer diameter > 0, got -0.1"));
  EXPECT_THAT(error_of([] { BeamSection::circular_tube(0.1, 0, 0.3); }),
              HasSubstr("expected wall thickness > 0, got 0"));
  EXPECT_THAT(error_of([] { BeamSection::rectangle(0, 0.1, 0.3); }), HasSubstr("expected width (along y) > 0, got 0"));
  EXPECT_THAT(error_of([] { BeamSection::rectangle(0.1, -1, 0.3); }),
              HasSubstr("expected height (along z) > 0, got -1"));
  EXPECT_THAT(error_of([] { BeamSection::rectangle(0.1, 0.1, 0.7); }), HasSubstr("nu in (-1, 0.5], got 0.7"));
}

}  // namespace
}  // namespace fmbd::fem
