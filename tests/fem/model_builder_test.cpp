// build_model on the shipped SRMS meshes and on bad recipes. References:
// closed-form mass, first moment and axial inertia of a circular tube and of
// the inscribed polygonal prism the shell mesh represents, computed here;
// the rigid-body modes are built here too (u = a + theta x (x - o)).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "fem/assembly.hpp"
#include "core/errors.hpp"
#include "fem/model_builder.hpp"

namespace fmbd::fem {
namespace {

using ::testing::HasSubstr;

constexpr double kRelTol = 1e-10;  // closed forms that the elements integrate exactly (round-off only)

// SRMS boom (issue 3 item 4), slug-ft-s.
constexpr double kElbowX = 20.93;
constexpr double kWristX = 44.10;
constexpr double kOffsetZ = 0.75;
constexpr double kOuterDiameter = 13.0 / 12;
constexpr double kWall = 0.08 / 12;
constexpr int kAround = 24;  // .geo default
constexpr double kPi = 3.14159265358979323846;

const Material kAluminium{"aluminium", 2.506e9, 0.3, 3.221};

// Annulus area and the thin-wall mid-surface radius; pi*(Ro^2 - Ri^2) = 2*pi*Rm*t exactly.
const double kRo = kOuterDiameter / 2, kRi = kRo - kWall, kRm = (kRo + kRi) / 2;
const double kArea = kPi * (kRo * kRo - kRi * kRi);

std::string srms(const std::string& file) { return std::string(FMBD_SOURCE_DIR) + "/meshes/srms/" + file; }

// The shell closed forms below depend on the quads around, not along: fewer
// along keeps the tests fast.
MeshOptions with_parameters(std::map<std::string, double> parameters) {
  MeshOptions opt;
  opt.parameters = std::move(parameters);
  return opt;
}

// 6 rigid-body motions about o, columns (tx, ty, tz, rx, ry, rz), built independently of fem/constraints.
Eigen::MatrixXd rigid_modes(const Model& m, const Vec3& o) {
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(m.num_dofs(), 6);
  for (int n = 0; n < m.num_nodes(); ++n) {
    const Vec3 r = m.nodes[n] - o;
    for (int k = 0; k < 3; ++k) {
      R(6 * n + k, k) = 1;
      R(6 * n + 3 + k, 3 + k) = 1;
      const Vec3 u = Vec3::Unit(k).cross(r);
      for (int i = 0; i < 3; ++i) R(6 * n + i, 3 + k) = u(i);
    }
  }
  return R;
}

// R^T M R: [m I, -m [c]x; m [c]x, I_o] for a rigid body, c its centre of mass from o.
Eigen::MatrixXd rigid_mass(const Model& m, MassFormulation form = MassFormulation::Consistent) {
  const SystemMatrices sys = assemble(m, form);
  const Eigen::MatrixXd R = rigid_modes(m, Vec3::Zero());
  return R.transpose() * (sys.M * R);
}

BeamSection boom_section() { return BeamSection::circular_tube(kOuterDiameter, kWall, kAluminium.nu); }

std::string error_of(const Mesh& mesh, const ModelRecipe& recipe) {
  try {
    build_model(mesh, recipe);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ModelBuilder, UpperArmBeamMassAndInertia) {
  const Mesh mesh = read_mesh(srms("upper_arm_beam.geo"));
  ModelRecipe r;
  r.beams.push_back({"boom", kAluminium, boom_section()});
  const Model model = build_model(mesh, r);
  ASSERT_EQ(model.beams.size(), 40u);
  ASSERT_EQ(model.sets.size(), 1u);
  EXPECT_EQ(model.sets[0].kind, SetKind::Beam);
  EXPECT_EQ(model.num_nodes(), 41);
  EXPECT_EQ(model.node_set("S").size(), 1u);
  EXPECT_EQ(model.node_set("boom").size(), 41u);
  EXPECT_NEAR(kArea, boom_section().A, kRelTol * kArea);

  const double m = kAluminium.rho * kArea * kElbowX;
  for (auto form : {MassFormulation::Consistent, MassFormulation::Lumped}) {
    const Eigen::MatrixXd MR = rigid_mass(model, form);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(MR(k, k), m, kRelTol * m);
    // First moment m*L/2 along x: the (uy, rz) entry.
    EXPECT_NEAR(MR(1, 5), m * kElbowX / 2, kRelTol * m * kElbowX);
  }
  // About y through S: m L^2/3 from the axis, m (Ro^2 + Ri^2)/4 from the section
  // (the consistent beam mass holds the section's rotary inertia).
  const double Iyy = m * (kElbowX * kElbowX / 3 + (kRo * kRo + kRi * kRi) / 4);
  EXPECT_NEAR(rigid_mass(model)(4, 4), Iyy, kRelTol * Iyy);
  const double Ixx = m * (kRo * kRo + kRi * kRi) / 2;  // polar, about the tube axis
  EXPECT_NEAR(rigid_mass(model)(3, 3), Ixx, kRelTol * Ixx);
}

TEST(ModelBuilder, UpperArmShellMassAgainstTubeAndPolygon) {
  const Mesh mesh = read_mesh(srms("upper_arm_shell.geo"), with_parameters({{"n_along_upper", 30}}));
  ModelRecipe r;
  r.shells.push_back({"boom", kAluminium, kWall});
  r.rigid_links.push_back(RigidLinkRecipe{"shoulder_ring", NodeRef{"S", -1}, "ring_inboard"});
  r.rigid_links.push_back(RigidLinkRecipe{"elbow_ring", NodeRef{"E", -1}, "ring_outboard"});
  const Model model = build_model(mesh, r);
  ASSERT_EQ(model.shells.size(), static_cast<size_t>(kAround * 30));
  for (const auto& e : model.shells) ASSERT_EQ(e.num_nodes, 4);
  ASSERT_EQ(model.rigid_links.size(), 2u);
  EXPECT_EQ(model.rigid_links[0].reference, model.node_set("S")[0]);
  EXPECT_EQ(model.rigid_links[0].dependents, model.node_set("ring_inboard"));
  EXPECT_EQ(model.rigid_links[1].dependents.size(), static_cast<size_t>(kAround));
  EXPECT_EQ(model.rigid_links[1].reference, model.node_set("E")[0]);

  // The mesh is the prism inscribed in the mid-surface cylinder: N chords of
  // length c at distance Rm cos(pi/N) from the axis.
  const double c = 2 * kRm * std::sin(kPi / kAround);
  const double m_polygon = kAluminium.rho * kWall * kAround * c * kElbowX;
  const double m_tube = kAluminium.rho * kArea * kElbowX;
  const Eigen::MatrixXd MR = rigid_mass(model);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(MR(k, k), m_polygon, kRelTol * m_polygon);
  // Chord vs arc: m_polygon / m_tube = sin(pi/N) / (pi/N) = 1 - (pi/N)^2/6 + ...
  const double x = kPi / kAround;
  EXPECT_NEAR(MR(0, 0) / m_tube, 1 - x * x / 6, x * x * x * x / 100);
  EXPECT_NEAR(MR(1, 5), m_polygon * kElbowX / 2, kRelTol * m_polygon * kElbowX);
  // About the axis: each chord has r^2 = (Rm cos x)^2 + s^2, mean (Rm cos x)^2 + c^2/12;
  // the shell's rotary inertia (rho t^3/12 per area, rotation in the facet's
  // plane) adds between 0 and m t^2/12.
  const double Ixx = m_polygon * (std::pow(kRm * std::cos(x), 2) + c * c / 12);
  EXPECT_GE(MR(3, 3) - Ixx, -kRelTol * Ixx);
  EXPECT_LE(MR(3, 3) - Ixx, m_polygon * kWall * kWall / 12 + kRelTol * Ixx);
}

TEST(ModelBuilder, LowerArmShellBracketLink) {
  const Mesh mesh = read_mesh(srms("lower_arm_shell.geo"), with_parameters({{"n_along_lower", 33}}));
  ModelRecipe r;
  r.shells.push_back({"boom", kAluminium, kWall});
  r.rigid_links.push_back(RigidLinkRecipe{"elbow_bracket", NodeRef{"E", -1}, "ring_inboard"});
  r.rigid_links.push_back(RigidLinkRecipe{"wrist_ring", NodeRef{"W", -1}, "ring_outboard"});
  r.masses.push_back({"wrist", {"W"}, 10, 1.2 * Mat3::Identity(), Vec3::Zero()});
  const Model model = build_model(mesh, r);
  const int E = model.node_set("E")[0];
  EXPECT_NEAR((model.nodes[E] - Vec3(kElbowX, 0, 0)).norm(), 0, kRelTol * kWristX);
  for (int d : model.rigid_links[0].dependents) EXPECT_NEAR(model.nodes[d].x(), kElbowX, kRelTol * kWristX);
  const double L = kWristX - kElbowX;
  const double m_polygon = kAluminium.rho * kWall * kAround * 2 * kRm * std::sin(kPi / kAround) * L;
  const double m = m_polygon + 10;
  const Eigen::MatrixXd MR = rigid_mass(model);
  EXPECT_NEAR(MR(0, 0), m, kRelTol * m);
  // First moment about the x axis offset: m_boom z_offset + 10 z_offset (the wrist at W).
  EXPECT_NEAR(MR(0, 4), m * kOffsetZ, kRelTol * m * kWristX);
}

TEST(ModelBuilder, OneBodyArmBeamWithHousingsAndPayload) {
  const Mesh mesh = read_mesh(srms("arm_beam.geo"));
  ModelRecipe r;
  r.beams.push_back({"upper_boom", kAluminium, boom_section()});
  r.beams.push_back({"lower_boom", kAluminium, boom_section()});
  r.rigid_links.push_back(RigidLinkRecipe{"elbow_bracket", NodeRef{"E", -1}, "lower_boom_inboard"});
  r.masses.push_back({"shoulder", {"S"}, 8, 0.6 * Mat3::Identity(), Vec3::Zero()});
  r.masses.push_back({"elbow", {"E"}, 7, 0.5 * Mat3::Identity(), Vec3::Zero()});
  r.masses.push_back({"wrist", {"W"}, 10, 1.2 * Mat3::Identity(), Vec3::Zero()});
  r.masses.push_back({"payload", {"W"}, 100, 100 * Mat3::Identity(), Vec3(1.5, 0, 0)});
  const Model model = build_model(mesh, r);
  ASSERT_EQ(model.masses.size(), 4u);
  EXPECT_EQ(model.masses[3].node, model.node_set("W")[0]);
  EXPECT_EQ(model.masses[3].M, point_mass_matrix(100, 100 * Mat3::Identity(), Vec3(1.5, 0, 0)));
  ASSERT_EQ(model.rigid_links.size(), 1u);
  EXPECT_EQ(model.rigid_links[0].reference, model.node_set("E")[0]);
  EXPECT_EQ(model.rigid_links[0].dependents, model.node_set("lower_boom_inboard"));

  const double rhoA = kAluminium.rho * kArea;
  const double L1 = kElbowX, L2 = kWristX - kElbowX;
  const double m = rhoA * (L1 + L2) + 8 + 7 + 10 + 100;
  // First moment along x: booms at their mid-points, housings at S, E, W, payload at W + 1.5.
  const double mx = rhoA * (L1 * L1 / 2 + L2 * (kElbowX + kWristX) / 2) + 7 * kElbowX + 10 * kWristX +
                    100 * (kWristX + 1.5);
  const double mz = (rhoA * L2 + 10 + 100) * kOffsetZ;
  const Eigen::MatrixXd MR = rigid_mass(model);
  EXPECT_NEAR(MR(0, 0), m, kRelTol * m);
  EXPECT_NEAR(MR(1, 5), mx, kRelTol * m * kWristX);
  EXPECT_NEAR(MR(0, 4), mz, kRelTol * m * kWristX);
}

TEST(ModelBuilder, OneBodyArmShellLinks) {
  const Mesh mesh = read_mesh(srms("arm_shell.geo"), with_parameters({{"n_along_upper", 30}, {"n_along_lower", 33}}));
  ModelRecipe r;
  r.shells.push_back({"upper_boom", kAluminium, kWall});
  r.shells.push_back({"lower_boom", kAluminium, kWall});
  r.rigid_links.push_back(RigidLinkRecipe{"shoulder_ring", NodeRef{"S", -1}, "upper_ring_inboard"});
  r.rigid_links.push_back(RigidLinkRecipe{"elbow_ring", NodeRef{"E", -1}, "upper_ring_outboard"});
  r.rigid_links.push_back(RigidLinkRecipe{"elbow_bracket", NodeRef{"E", -1}, "lower_ring_inboard"});
  r.rigid_links.push_back(RigidLinkRecipe{"wrist_ring", NodeRef{"W", -1}, "lower_ring_outboard"});
  const Model model = build_model(mesh, r);
  EXPECT_EQ(model.sets.size(), 2u);
  EXPECT_EQ(model.rigid_links.size(), 4u);
  EXPECT_EQ(model.node_sets.size(), mesh.groups.size());
  const double m = kAluminium.rho * kWall * kAround * 2 * kRm * std::sin(kPi / kAround) * kWristX;
  EXPECT_NEAR(rigid_mass(model)(2, 2), m, kRelTol * m);
}

TEST(ModelBuilder, NodeIdReferenceAndNodeSetGroups) {
  const Mesh mesh = read_mesh(srms("upper_arm_shell.geo"));
  ModelRecipe r;
  r.shells.push_back({"boom", kAluminium, kWall});
  r.node_set_groups = {"ring_inboard", "ring_outboard"};
  const long e_tag = mesh.node_tags[mesh.group("E").nodes[0]];
  r.masses.push_back({"elbow", {"", e_tag}, 7, 0.5 * Mat3::Identity(), Vec3::Zero()});
  const Model model = build_model(mesh, r);
  ASSERT_EQ(model.masses.size(), 1u);
  EXPECT_EQ(model.masses[0].node, mesh.group("E").nodes[0]);
  EXPECT_TRUE(model.rigid_links.empty());
}

// ---- bad recipes ----

TEST(ModelBuilderBadInput, GroupMissingFromMesh) {
  const Mesh mesh = read_mesh(srms("upper_arm_beam.geo"));
  ModelRecipe r;
  r.beams.push_back({"bom", kAluminium, boom_section()});
  const std::string what = error_of(mesh, r);
  EXPECT_THAT(what, HasSubstr("upper_arm_beam.geo"));
  EXPECT_THAT(what, HasSubstr("'bom' is not a Physical group"));
  EXPECT_THAT(what, HasSubstr("E, S, boom"));
}

TEST(ModelBuilderBadInput, BeamGroupOfSurfaceElements) {
  const Mesh mesh = read_mesh(srms("upper_arm_shell.geo"));
  ModelRecipe r;
  r.beams.push_back({"boom", kAluminium, boom_section()});
  EXPECT_THAT(error_of(mesh, r), HasSubstr("beam group 'boom' holds surface elements"));
}

TEST(ModelBuilderBadInput, ShellGroupOfLineElements) {
  const Mesh mesh = read_mesh(srms("upper_arm_beam.geo"));
  ModelRecipe r;
  r.shells.push_back({"boom", kAluminium, kWall});
  EXPECT_THAT(error_of(mesh, r), HasSubstr("shell group 'boom' holds line elements"));
}

TEST(ModelBuilderBadInput, GroupGivenTwoSections) {
  const Mesh mesh = read_mesh(srms("upper_arm_beam.geo"));
  ModelRecipe r;
  r.beams.push_back({"boom", kAluminium, boom_section()});
  r.beams.push_back({"boom", kAluminium, boom_section()});
  EXPECT_THAT(error_of(mesh, r), HasSubstr("'boom' is given a section twice"));
}

TEST(ModelBuilderBadInput, NonPositiveShellThickness) {
  const Mesh mesh = read_mesh(srms("upper_arm_shell.geo"));
  ModelRecipe r;
  r.shells.push_back({"boom", kAluminium, 0.0});
  r.node_set_groups = {"ring_inboard", "ring_outboard"};
  EXPECT_THAT(error_of(mesh, r), HasSubstr("shell group 'boom': expected thickness > 0, got 0"));
}

TEST(ModelBuilderBadInput, EmptyRigidLinkSet) {
  // Hand-made: a Physical group whose entity carries no elements.
  Mesh mesh;
  mesh.source = "hand-made";
  mesh.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0)};
  mesh.node_tags = {1, 2};
  mesh.groups["beam"] = {"beam", 1, {{2, {0, 1}, 1}}, {0, 1}};
  mesh.groups["root"] = {"root", 0, {{1, {0}, 2}}, {0}};
  mesh.groups["empty"] = {"empty", 1, {}, {}};
  ModelRecipe r;
  r.beams.push_back({"beam", kAluminium, boom_section()});
  r.rigid_links.push_back(RigidLinkRecipe{"clamp", NodeRef{"root", -1}, "empty"});
  const std::string what = error_of(mesh, r);
  EXPECT_THAT(what, HasSubstr("rigid link 'clamp'"));
  EXPECT_THAT(what, HasSubstr("dependent group 'empty' has no nodes"));
}

TEST(ModelBuilderBadInput, RigidLinkContainingItsReference) {
  const Mesh mesh = read_mesh(srms("upper_arm_beam.geo"));
  ModelRecipe r;
  r.beams.push_back({"boom", kAluminium, boom_section()});
  r.rigid_links.push_back(RigidLinkRecipe{"stiffener", NodeRef{"S", -1}, "boom"});
  const std::string what = error_of(mesh, r);
  EXPECT_THAT(what, HasSubstr("rigid link 'stiffener'"));
  EXPECT_THAT(what, HasSubstr("group 'boom' contains the link's own reference node"));
}

TEST(ModelBuilderBadInput, UnknownElementGroup) {
  const Mesh mesh = read_mesh(srms("upper_arm_shell.geo"));
  ModelRecipe r;
  r.shells.push_back({"boom", kAluminium, kWall});
  r.rigid_links.push_back(RigidLinkRecipe{"shoulder_ring", NodeRef{"S", -1}, "ring_inboard"});
  const std::string what = error_of(mesh, r);
  EXPECT_THAT(what, HasSubstr("unknown group 'ring_outboard'"));
  EXPECT_THAT(what, HasSubstr("no material and section"));
}

TEST(ModelBuilderBadInput, NodeReferenceToAGroupOfManyNodes) {
  const Mesh mesh = read_mesh(srms("upper_arm_shell.geo"));
  ModelRecipe r;
  r.shells.push_back({"boom", kAluminium, kWall});
  r.node_set_groups = {"ring_outboard"};
  r.masses.push_back({"shoulder", {"ring_inboard"}, 8, 0.6 * Mat3::Identity(), Vec3::Zero()});
  const std::string what = error_of(mesh, r);
  EXPECT_THAT(what, HasSubstr("concentrated mass 'shoulder'"));
  EXPECT_THAT(what, HasSubstr("group 'ring_inboard' must hold exactly one node, it holds 24"));
}

TEST(ModelBuilderBadInput, NodeIdNotInMesh) {
  const Mesh mesh = read_mesh(srms("upper_arm_beam.geo"));
  ModelRecipe r;
  r.beams.push_back({"boom", kAluminium, boom_section()});
  r.masses.push_back({"tip", {"", 9999}, 1, Mat3::Zero(), Vec3::Zero()});
  EXPECT_THAT(error_of(mesh, r), HasSubstr("node id 9999 is not in the mesh"));
}

TEST(ModelBuilderBadInput, BadConcentratedMass) {
  const Mesh mesh = read_mesh(srms("upper_arm_beam.geo"));
  ModelRecipe r;
  r.beams.push_back({"boom", kAluminium, boom_section()});
  r.masses.push_back({"elbow", {"E"}, -7, Mat3::Zero(), Vec3::Zero()});
  const std::string what = error_of(mesh, r);
  EXPECT_THAT(what, HasSubstr("concentrated mass 'elbow'"));
  EXPECT_THAT(what, HasSubstr("expected mass > 0"));
}

}  // namespace
}  // namespace fmbd::fem
