// Issue-3 item 1: beams, shells, a concentrated mass and a rigid link in one
// gmsh mesh (a .geo meshed by the API), built by build_model and solved.
// The structure: a cantilever beam [0, L1] along x (Euler-Bernoulli, E Iy),
// a rigid link from its end node J to the root edge of a flat shell strip of
// width b and thickness t at x in [L1 + d, L] (nu = 0, so the strip bends as a
// beam of E b t^3 / 12, no anticlastic coupling), and a rigid body on J.
// References worked out here:
//  - tip deflection under a tip shear P along z, by the unit-load method:
//      w = P int (L - x)^2 / EI(x) dx + P L2 / (k G b t)
//        = P (L^3 - (L - L1)^3) / (3 E Iy) + P L2^3 / (3 E b t^3 / 12) + P L2 / (k G b t)
//    (the link is rigid; the beam has no shear term);
//  - mass and first moment: direct sums of the parts;
//  - free-free: exactly six rigid-body modes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/eigensolver.hpp"
#include "fem/mesh.hpp"
#include "fem/model_builder.hpp"
#include "fem/shell_element.hpp"
#include "fem/static_solve.hpp"
#include "fem/strain_energy.hpp"

namespace fmbd::fem {
namespace {

constexpr double kRoundoffTol = 1e-12;   // mass totals, relative
constexpr double kDeflectionTol = 1e-3;  // tip deflection at the finer mesh, relative (bilinear shell)
constexpr double kRigidTol = 1e-6;       // |f_rigid| / f_1, issue 2
// Backward error of the direct solve, a sanity check (not the accuracy claim):
// about eps times the condition number of a thin shell tied to a stiff beam.
constexpr double kSolveResidualTol = 1e-8;

constexpr double kL1 = 1.0, kGap = 0.05, kL2 = 1.0, kWidth = 0.1, kThick = 0.01;
constexpr double kE = 70e9, kRho = 2700;
constexpr double kBeamA = 2e-3, kBeamIy = 4e-7, kBeamIz = 1e-6, kBeamJ = 1.2e-6;
constexpr double kMass = 3.0;
const Vec3 kMassOffset(0.02, 0.01, -0.03);

std::string geo_text(int along) {
  return "L1 = " + std::to_string(kL1) + "; d = " + std::to_string(kGap) + "; L2 = " + std::to_string(kL2) +
         "; b = " + std::to_string(kWidth) + "; n = " + std::to_string(along) +
         ";\n"
         "Point(1) = {0, 0, 0}; Point(2) = {L1, 0, 0}; Line(1) = {1, 2}; Transfinite Curve{1} = 21;\n"
         "Point(3) = {L1 + d, -b/2, 0}; Point(4) = {L1 + d + L2, -b/2, 0};\n"
         "Point(5) = {L1 + d + L2, b/2, 0}; Point(6) = {L1 + d, b/2, 0};\n"
         "Line(2) = {3, 4}; Line(3) = {4, 5}; Line(4) = {5, 6}; Line(5) = {6, 3};\n"
         "Curve Loop(1) = {2, 3, 4, 5}; Plane Surface(1) = {1};\n"
         "Transfinite Curve{2, 4} = n + 1; Transfinite Curve{3, 5} = 3;\n"
         "Transfinite Surface{1}; Recombine Surface{1};\n"
         "Physical Curve(\"beam\") = {1}; Physical Surface(\"strip\") = {1};\n"
         "Physical Point(\"root\") = {1}; Physical Point(\"joint\") = {2};\n"
         "Physical Curve(\"strip_root\") = {5}; Physical Curve(\"strip_tip\") = {3};\n";
}

class MixedMesh : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("fmbd_mixed_mesh_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  Model model(int along) {
    const std::string geo = (dir_ / ("mixed" + std::to_string(along) + ".geo")).string();
    std::ofstream(geo) << geo_text(along);
    const Mesh mesh = read_mesh(geo);
    ModelRecipe r;
    BeamSection s;
    s.A = kBeamA;
    s.Iy = kBeamIy;
    s.Iz = kBeamIz;
    s.J = kBeamJ;
    s.orientation = Vec3(0, 1, 0);  // element y = model y: bending in x-z uses Iy
    const Material mat{"al", kE, 0.0, kRho};
    r.beams.push_back({"beam", mat, s});
    r.shells.push_back({"strip", mat, kThick});
    r.rigid_links.push_back(RigidLinkRecipe{"bracket", NodeRef{"joint", -1}, "strip_root"});
    r.masses.push_back({"housing", NodeRef{"joint", -1}, kMass, Vec3(0.01, 0.02, 0.03).asDiagonal(), kMassOffset});
    r.node_set_groups = {"strip_tip"};
    return build_model(mesh, r);
  }

  std::filesystem::path dir_;
};

TEST_F(MixedMesh, HoldsEveryKindOfEntity) {
  const Model m = model(20);
  EXPECT_EQ(m.beams.size(), 20u);
  EXPECT_EQ(m.shells.size(), 20u * 2);
  for (const auto& e : m.shells) EXPECT_EQ(e.num_nodes, 4);
  ASSERT_EQ(m.rigid_links.size(), 1u);
  EXPECT_EQ(m.rigid_links[0].dependents.size(), 3u);
  EXPECT_EQ(m.rigid_links[0].reference, m.node_set("joint")[0]);
  ASSERT_EQ(m.masses.size(), 1u);
}

TEST_F(MixedMesh, MassAndFirstMomentAreTheSumOfTheParts) {
  const Model m = model(20);
  const double mb = kRho * kBeamA * kL1, ms = kRho * kWidth * kThick * kL2;
  const double mass = mb + ms + kMass;
  const Vec3 first = mb * Vec3(kL1 / 2, 0, 0) + ms * Vec3(kL1 + kGap + kL2 / 2, 0, 0) +
                     kMass * (Vec3(kL1, 0, 0) + kMassOffset);
  for (auto form : {MassFormulation::Consistent, MassFormulation::Lumped}) {
    const SystemMatrices sys = assemble(m, form);
    const Eigen::MatrixXd R = rigid_body_modes(m, Vec3::Zero());
    const Eigen::MatrixXd MR = R.transpose() * (sys.M * R);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(MR(k, k), mass, kRoundoffTol * mass);
    // Lower-left block m [c]x: (rz, uy) = m c_x, (rx, uz) = m c_y, (ry, ux) = m c_z.
    const Vec3 mc(MR(5, 1), MR(3, 2), MR(4, 0));
    EXPECT_LT((mc - first).norm(), kRoundoffTol * first.norm()) << mc.transpose() << " vs " << first.transpose();
  }
}

TEST_F(MixedMesh, TipDeflectionMatchesTheUnitLoadMethod) {
  const double L = kL1 + kGap + kL2, P = 100.0;
  const double G = kE / 2;  // nu = 0
  const double ref = P * (L * L * L - std::pow(L - kL1, 3)) / (3 * kE * kBeamIy) +
                     P * std::pow(kL2, 3) / (3 * kE * kWidth * std::pow(kThick, 3) / 12) +
                     P * kL2 / (kShellShearFactor * G * kWidth * kThick);
  double previous = 1;
  for (int along : {10, 20, 40}) {
    const Model m = model(along);
    const SystemMatrices sys = assemble(m);
    const Reduction red = build_reduction(m, {NodeCondition::fixed(m.node_set("root")[0], "root")});
    EXPECT_EQ(red.expected_rigid_modes, 0);
    // P along z shared over the tip edge's 3 nodes like a consistent line load (1/4, 1/2, 1/4).
    const std::vector<int>& tip = m.node_set("strip_tip");
    ASSERT_EQ(tip.size(), 3u);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(m.num_dofs());
    for (int n : tip) f(6 * n + 2) = P * (std::abs(m.nodes[n].y()) < 1e-12 ? 0.5 : 0.25);
    const StaticSolution s = solve_static(m, sys.K, red, f);
    EXPECT_LT(s.residual, kSolveResidualTol);
    double w = 0;
    for (int n : tip) w += s.u(6 * n + 2) / 3;
    const double err = std::abs(w / ref - 1);
    std::printf("  mixed mesh, %2d shell elements along: tip w %.6e, unit-load method %.6e, rel. error %.2e\n",
                along, w, ref, err);
    EXPECT_LT(err, previous) << "the error must fall under refinement";
    previous = err;
  }
  EXPECT_LT(previous, kDeflectionTol);
}

TEST_F(MixedMesh, FreeFreeHasExactlySixRigidModes) {
  const Model m = model(20);
  const SystemMatrices sys = assemble(m);
  const Reduction red = build_reduction(m, {});
  EXPECT_EQ(red.expected_rigid_modes, 6);
  EigenRequest req;
  req.num_modes = 6;
  req.expected_rigid = red.expected_rigid_modes;
  EigenSolution sol = solve_eigen(SparseMatrix(red.T.transpose() * sys.K * red.T),
                                  SparseMatrix(red.T.transpose() * sys.M * red.T), req);
  refine_rigid_eigenvalues(m, red, SparseMatrix(red.T.transpose() * sys.M * red.T), sol);
  ASSERT_EQ(sol.rigid_omega2.size(), 6);
  EXPECT_TRUE(sol.warnings.empty());
  const double f1 = sol.frequency_hz()(0);
  for (int k = 0; k < 6; ++k)
    EXPECT_LT(std::sqrt(std::abs(sol.rigid_omega2(k))) / (2 * M_PI), kRigidTol * f1) << "rigid mode " << k;
  for (int k = 0; k < sol.residual.size(); ++k) EXPECT_LT(sol.residual(k), 1e-6) << "mode " << k;
}

}  // namespace
}  // namespace fmbd::fem
