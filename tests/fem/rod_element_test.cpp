// Rods (fem/rod_element.hpp): against closed forms. The discrete chains of
// linear elements have exact eigenvalues (a fixed-free chain is the symmetric
// half of a fixed-fixed one of twice the elements), so the assembled model is
// checked to rounding, and their convergence to the continuum's
// (2k - 1) pi / (2 L) sqrt(E / rho) at the known order h^2; a two-bar truss
// against its static deflection; a taut string's K_G against the string's
// frequencies k pi / L sqrt(N / (rho A)); the automatic elimination of the
// rotations only rods reach.
#include "fem/rod_element.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <iostream>
#include <numbers>

#include "core/errors.hpp"
#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/geometric_stiffness.hpp"

namespace fmbd::fem {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kExactTol = 1e-10;  // relative: discrete closed forms, rounding only

Material aluminium() {
  Material m;
  m.name = "aluminium";
  m.E = 7.0e10;
  m.nu = 0.33;
  m.rho = 2700;
  return m;
}

// A model with one rod set (set 0) and no nodes yet.
Model rod_model(const std::string& source, const RodSection& sec, const Material& mat) {
  Model m;
  m.source = source;
  m.sets.push_back(ElementSet{"rods", SetKind::Rod, mat, {}, {}, sec});
  return m;
}

// n rods from the origin along unit `dir`, length L; set 0.
Model rod_line(int n, double L, const Vec3& dir, const RodSection& sec, const Material& mat) {
  Model m = rod_model("rod line", sec, mat);
  for (int j = 0; j <= n; ++j) m.add_node(dir * (L * j / n));
  for (int j = 0; j < n; ++j) m.beams.push_back(BeamElement{0, {j, j + 1}, j + 1});
  return m;
}

// Ascending eigenvalues of the reduced pencil (dense; the models are small).
Eigen::VectorXd omega2(const Model& model, const Reduction& red, MassFormulation form) {
  const SystemMatrices KM = assemble(model, form);
  const Eigen::MatrixXd K = Eigen::MatrixXd(red.T.transpose() * KM.K * red.T);
  const Eigen::MatrixXd M = Eigen::MatrixXd(red.T.transpose() * KM.M * red.T);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
  EXPECT_EQ(es.info(), Eigen::Success);
  return es.eigenvalues();
}

// Fixed-free chain of n linear elements, mode k: phi = (2k - 1) pi / (2n),
// omega^2 = (c/h)^2 * 6 (1 - cos phi) / (2 + cos phi) (consistent mass) or
// 4 sin^2(phi / 2) (lumped).
double chain_omega2(int n, int k, double c, double L, MassFormulation form) {
  const double h = L / n, phi = (2 * k - 1) * kPi / (2 * n);
  const double s = form == MassFormulation::Consistent ? 6 * (1 - std::cos(phi)) / (2 + std::cos(phi))
                                                       : 4 * std::sin(phi / 2) * std::sin(phi / 2);
  return c * c / (h * h) * s;
}

// Root fixed; every other node translates along `dir` only, rotations free
// (those normal to the rod are eliminated as unresisted).
Reduction axial_reduction(const Model& m, const Vec3& dir) {
  std::vector<NodeCondition> c{NodeCondition::fixed(0, "root")};
  for (int j = 1; j < m.num_nodes(); ++j) {
    NodeCondition nc = NodeCondition::free(j, "n" + std::to_string(j));
    nc.free_translations = {dir};
    c.push_back(nc);
  }
  return build_reduction(m, c);
}

TEST(Rod, FixedFreeAxialAndTorsionChainsMatchTheirClosedForms) {
  const Vec3 dir = Vec3(1, 2, -2) / 3.0;  // oblique: the model-axes transformation counts
  const double L = 2.0;
  RodSection sec;
  sec.A = 3e-4;
  sec.J = 1.4e-8;  // J = polar inertia: round section
  const Material mat = aluminium();
  const double c_axial = std::sqrt(mat.E / mat.rho), c_torsion = std::sqrt(mat.G() / mat.rho);
  for (MassFormulation form : {MassFormulation::Consistent, MassFormulation::Lumped}) {
    const int n = 12;
    const Model m = rod_line(n, L, dir, sec, mat);
    const Reduction red = axial_reduction(m, dir);
    // Two normal rotations at each of the n free nodes have no stiffness.
    ASSERT_EQ(static_cast<int>(red.eliminated_rotations.size()), 2 * n);
    for (const auto& u : red.eliminated_rotations) EXPECT_NEAR(u.axis.dot(dir), 0.0, 1e-12);
    EXPECT_EQ(red.num_reduced, 2 * n);  // axial translation and torsion per node
    Eigen::VectorXd got = omega2(m, red, form);
    std::vector<double> want;
    for (int k = 1; k <= n; ++k) {
      want.push_back(chain_omega2(n, k, c_axial, L, form));
      want.push_back(chain_omega2(n, k, c_torsion, L, form));
    }
    std::sort(want.begin(), want.end());
    double worst = 0;
    for (int i = 0; i < 2 * n; ++i) {
      EXPECT_NEAR(got(i), want[i], kExactTol * want[i]) << "mode " << i;
      worst = std::max(worst, std::abs(got(i) / want[i] - 1));
    }
    std::cout << (form == MassFormulation::Consistent ? "consistent" : "lumped")
              << " mass: largest relative omega^2 difference from the discrete closed form " << worst << "\n";
  }
}

TEST(Rod, ConsistentMassConvergesAtOrderTwoFromAbove) {
  const double L = 1.5;
  RodSection sec;
  sec.A = 1e-4;
  const Material mat = aluminium();
  const double c = std::sqrt(mat.E / mat.rho);
  double previous = 0;
  for (int n : {8, 16, 32}) {
    const Model m = rod_line(n, L, Vec3::UnitX(), sec, mat);
    const Eigen::VectorXd w2 = omega2(m, axial_reduction(m, Vec3::UnitX()), MassFormulation::Consistent);
    // J = 0: all three rotations of every free node are eliminated.
    EXPECT_EQ(axial_reduction(m, Vec3::UnitX()).eliminated_rotations.size(), 3u * n);
    const double exact = 3 * kPi / (2 * L) * c;  // second mode
    const double err = std::sqrt(w2(1)) / exact - 1;
    EXPECT_GT(err, 0);  // consistent mass: an upper bound (Rayleigh-Ritz)
    // Leading term of the discrete form: (phi_h)^2 / 24, phi_h = 3 pi / (2 n).
    const double lead = std::pow(3 * kPi / (2 * n), 2) / 24;
    EXPECT_NEAR(err / lead, 1.0, 0.03);
    if (previous > 0) {
      const double order = std::log2(previous / err);
      std::cout << "n = " << n << ": relative error " << err << ", observed order " << order << "\n";
      EXPECT_NEAR(order, 2.0, 0.02);
    }
    previous = err;
  }
}

TEST(Rod, TwoBarTrussDeflectsAsItsClosedForm) {
  // Bars from A(-a, 0, 0) and B(a, 0, 0) to C(0, -h, 0), C loaded by -P along y:
  // each bar carries N = P / (2 sin alpha), C moves down P L / (2 E A sin^2 alpha).
  const double a = 0.8, h = 0.6, P = 1.0e4;
  RodSection sec;
  sec.A = 2e-4;
  sec.J = 1e-8;
  const Material mat = aluminium();
  Model m = rod_model("two-bar truss", sec, mat);
  m.add_node(Vec3(-a, 0, 0));
  m.add_node(Vec3(a, 0, 0));
  m.add_node(Vec3(0, -h, 0));
  m.beams = {BeamElement{0, {0, 2}, 1}, BeamElement{0, {1, 2}, 2}};
  NodeCondition plane = NodeCondition::free(2, "C");
  plane.free_translations = {Vec3::UnitX(), Vec3::UnitY()};
  const Reduction red = build_reduction(m, {NodeCondition::fixed(0, "A"), NodeCondition::fixed(1, "B"), plane});
  // The bars' torsion resists rotations in the plane; the normal one is eliminated.
  ASSERT_EQ(red.eliminated_rotations.size(), 1u);
  EXPECT_EQ(red.eliminated_rotations[0].node, 2);
  EXPECT_NEAR(std::abs(red.eliminated_rotations[0].axis.z()), 1.0, 1e-12);
  const SystemMatrices KM = assemble(m);
  const Eigen::MatrixXd Kr = Eigen::MatrixXd(red.T.transpose() * KM.K * red.T);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(m.num_dofs());
  f(6 * 2 + 1) = -P;
  const Eigen::VectorXd u = red.T * Kr.ldlt().solve(red.T.transpose() * f);
  const double Lb = std::hypot(a, h), sin_a = h / Lb;
  EXPECT_NEAR(u(6 * 2 + 1), -P * Lb / (2 * mat.E * sec.A * sin_a * sin_a), 1e-12 * P * Lb / (mat.E * sec.A));
  EXPECT_NEAR(u(6 * 2 + 0), 0.0, 1e-14);
  const Eigen::Matrix<double, 12, 1> d1 = (Eigen::Matrix<double, 12, 1>() << u.segment<6>(0), u.segment<6>(12)).finished();
  EXPECT_NEAR(rod_axial_force(m.nodes[0], m.nodes[2], mat, sec, d1), P / (2 * sin_a), 1e-9 * P);
}

TEST(Rod, ElementGeometricStiffnessIsTheStringsAndTheBeamsAxialTerm) {
  const Vec3 x1(0.1, -0.2, 0.3), x2(0.9, 0.4, -0.1);
  const double N = 250.0, L = (x2 - x1).norm();
  const Vec3 e = (x2 - x1) / L;
  const Mat12 K = rod_geometric_stiffness(x1, x2, N);
  const Mat3 string = N / L * (Mat3::Identity() - e * e.transpose());
  const Mat3 axial = N / L * e * e.transpose();
  EXPECT_LT((K.block<3, 3>(0, 0) - (string + axial)).norm(), 1e-13 * N / L);
  EXPECT_LT((K.block<3, 3>(0, 6) + (string + axial)).norm(), 1e-13 * N / L);
  const double rotation_terms = K.block<3, 3>(3, 3).norm() + K.block<3, 3>(0, 3).norm();
  EXPECT_EQ(rotation_terms, 0.0);
}

TEST(Rod, TautStringFrequenciesFromTheGeometricStiffness) {
  // Pinned-pinned string of length L under tension N: omega_k = k pi / L sqrt(N / (rho A)).
  // The tension comes from a static axial stretch, through the assembled K_G.
  const int n = 24;
  const double L = 3.0, N = 800.0;
  RodSection sec;
  sec.A = 5e-6;
  const Material mat = aluminium();
  const Model m = rod_line(n, L, Vec3::UnitX(), sec, mat);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(m.num_dofs());
  for (int j = 0; j <= n; ++j) u(6 * j) = N / (mat.E * sec.A) * m.nodes[j].x();
  const SparseMatrix KG = assemble_geometric_stiffness(m, u);
  const SystemMatrices KM = assemble(m);
  std::vector<NodeCondition> c{NodeCondition::fixed(0, "a"), NodeCondition::fixed(n, "b")};
  for (int j = 1; j < n; ++j) {
    NodeCondition nc = NodeCondition::free(j, "n" + std::to_string(j));
    nc.free_translations = {Vec3::UnitY()};
    c.push_back(nc);
  }
  const Reduction red = build_reduction(m, c);
  const Eigen::MatrixXd K = Eigen::MatrixXd(red.T.transpose() * (KM.K + KG) * red.T);
  const Eigen::MatrixXd M = Eigen::MatrixXd(red.T.transpose() * KM.M * red.T);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
  const double c2 = N / (mat.rho * sec.A), h = L / n;
  for (int k = 1; k <= 4; ++k) {
    // Discrete (consistent mass, fixed-fixed): phi = k pi / n.
    const double phi = k * kPi / n;
    const double discrete = c2 / (h * h) * 6 * (1 - std::cos(phi)) / (2 + std::cos(phi));
    EXPECT_NEAR(es.eigenvalues()(k - 1), discrete, kExactTol * discrete);
    const double continuum = std::pow(k * kPi / L, 2) * c2;
    EXPECT_NEAR(es.eigenvalues()(k - 1) / continuum, 1.0, std::pow(phi, 2) / 12 * 1.05);
  }
}

TEST(Rod, RefusesBadSectionsNamingTheElement) {
  RodSection sec;
  sec.A = 1e-4;
  sec.J = -1;
  Model m = rod_line(2, 1.0, Vec3::UnitX(), sec, aluminium());
  try {
    assemble(m);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rod element 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("J >= 0"), std::string::npos) << e.what();
  }
  m.sets[0].rod.J = 0;
  m.sets[0].material.rho = 0;
  EXPECT_THROW(assemble(m), InputError);  // no mass at all
  m.sets[0].rod.nsm = 0.3;                // NSM alone is a mass
  const SystemMatrices KM = assemble(m, MassFormulation::Lumped);
  EXPECT_NEAR(Eigen::MatrixXd(KM.M).trace(), 3 * 0.3 * 1.0, 1e-14);
}

}  // namespace
}  // namespace fmbd::fem
