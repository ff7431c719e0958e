// read_mesh on the shipped meshes (.geo meshed by the API, and a .msh v4
// written from one at test time) and on bad input. References: the geometry
// the .geo files are specified by (meshes/srms/README.md), computed here.
#include <gmock/gmock.h>
#include <gmsh.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <unistd.h>

#include "core/errors.hpp"
#include "fem/mesh.hpp"
#include "fem/model_builder.hpp"

namespace fmbd::fem {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kGeomTol = 1e-12;  // relative to the arm length: coordinates are exact up to round-off

// SRMS geometry (issue 3 item 4), ft.
constexpr double kElbowX = 20.93;
constexpr double kWristX = 44.10;
constexpr double kOffsetZ = 0.75;
constexpr double kOuterDiameter = 13.0 / 12;
constexpr double kWall = 0.08 / 12;
constexpr double kMidRadius = (kOuterDiameter - kWall) / 2;
constexpr int kAround = 24;       // .geo defaults
constexpr int kAlongUpper = 120;
constexpr int kAlongLower = 132;
constexpr double kPi = 3.14159265358979323846;

std::string srms(const std::string& file) { return std::string(FMBD_SOURCE_DIR) + "/meshes/srms/" + file; }

std::vector<std::string> names(const Mesh& m) {
  std::vector<std::string> out;
  for (const auto& [n, g] : m.groups) out.push_back(n);
  return out;
}

// The single node of a Physical point group.
Vec3 point_of(const Mesh& m, const std::string& group) {
  const MeshGroup& g = m.group(group);
  EXPECT_EQ(g.dim, 0);
  EXPECT_EQ(g.nodes.size(), 1u) << group;
  return m.nodes.at(g.nodes.front());
}

bool contains(const std::vector<int>& sorted, int n) { return std::binary_search(sorted.begin(), sorted.end(), n); }

// Sum of the element lengths of a line group.
double line_length(const Mesh& m, const MeshGroup& g) {
  double L = 0;
  for (const auto& e : g.elements) L += (m.nodes[e.nodes[1]] - m.nodes[e.nodes[0]]).norm();
  return L;
}

// Area of the quadrilaterals of a group (each split along a diagonal; the tube's quads are planar).
double surface_area(const Mesh& m, const MeshGroup& g) {
  double A = 0;
  for (const auto& e : g.elements) {
    const Vec3& a = m.nodes[e.nodes[0]];
    for (int k = 1; k + 1 < e.num_nodes; ++k)
      A += 0.5 * (m.nodes[e.nodes[k]] - a).cross(m.nodes[e.nodes[k + 1]] - a).norm();
  }
  return A;
}

// Every node of the group lies at the mid-surface radius from the axis
// (x, 0, z_axis), with x in [x0, x1].
void expect_on_tube(const Mesh& m, const MeshGroup& g, double z_axis, double x0, double x1) {
  for (int n : g.nodes) {
    const Vec3& p = m.nodes[n];
    const double r = std::hypot(p.y(), p.z() - z_axis);
    ASSERT_NEAR(r, kMidRadius, kGeomTol * kWristX) << g.name << " node " << m.node_tags[n];
    ASSERT_GE(p.x(), x0 - kGeomTol * kWristX);
    ASSERT_LE(p.x(), x1 + kGeomTol * kWristX);
  }
}

void expect_ring(const Mesh& m, const std::string& name, double x, double z_axis) {
  const MeshGroup& g = m.group(name);
  EXPECT_EQ(g.dim, 1);
  EXPECT_EQ(g.elements.size(), static_cast<size_t>(kAround)) << name;
  EXPECT_EQ(g.nodes.size(), static_cast<size_t>(kAround)) << name;
  expect_on_tube(m, g, z_axis, x, x);
  // A closed polygon inscribed in the circle.
  EXPECT_NEAR(line_length(m, g), 2 * kAround * kMidRadius * std::sin(kPi / kAround), kGeomTol * kWristX);
}

// A boom's tube: n_around x n_along quads at the mid-surface radius, area of
// the inscribed prism N * 2R sin(pi/N) * L.
void expect_tube(const Mesh& m, const std::string& name, int along, double z_axis, double x0, double x1) {
  const MeshGroup& g = m.group(name);
  EXPECT_EQ(g.dim, 2);
  EXPECT_EQ(g.elements.size(), static_cast<size_t>(kAround * along));
  EXPECT_EQ(g.nodes.size(), static_cast<size_t>(kAround * (along + 1)));
  for (const auto& e : g.elements) ASSERT_EQ(e.num_nodes, 4);
  expect_on_tube(m, g, z_axis, x0, x1);
  const double area = 2 * kAround * kMidRadius * std::sin(kPi / kAround) * (x1 - x0);
  EXPECT_NEAR(surface_area(m, g), area, 1e-10 * area);
}

class MeshFile : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::filesystem::temp_directory_path() / ("fmbd_mesh_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }
  static std::string write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  static std::string path(const std::string& name) { return (dir_ / name).string(); }

  // Meshes `geo` with the gmsh API at `order` and writes MSH 4.1 to `msh`.
  static void geo_to_msh(const std::string& geo, const std::string& msh, int dim, int order) {
    gmsh::initialize(0, nullptr, false);
    try {
      gmsh::option::setNumber("General.Terminal", 0);
      gmsh::onelab::clear();
      gmsh::open(geo);
      gmsh::model::mesh::generate(dim);
      if (order != 1) gmsh::model::mesh::setOrder(order);
      gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
      gmsh::write(msh);
    } catch (...) {
      gmsh::finalize();
      FAIL() << "gmsh could not write " << msh;
    }
    gmsh::finalize();
  }

  static std::filesystem::path dir_;
};
std::filesystem::path MeshFile::dir_;

std::string error_of(const std::string& path, const MeshOptions& opt = {}) {
  try {
    read_mesh(path, opt);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MeshRead, CantileverBeamLine) {
  const Mesh m = read_mesh(std::string(FMBD_SOURCE_DIR) + "/meshes/beams/cantilever.geo");
  EXPECT_THAT(names(m), ElementsAre("beam", "root", "tip"));
  EXPECT_EQ(m.nodes.size(), 41u);
  const MeshGroup& beam = m.group("beam");
  EXPECT_EQ(beam.dim, 1);
  ASSERT_EQ(beam.elements.size(), 40u);
  EXPECT_EQ(beam.nodes.size(), 41u);
  for (const auto& e : beam.elements) {
    EXPECT_EQ(e.num_nodes, 2);
    EXPECT_NEAR((m.nodes[e.nodes[1]] - m.nodes[e.nodes[0]]).norm(), 1.0 / 40, kGeomTol);
  }
  EXPECT_NEAR((point_of(m, "root") - Vec3(0, 0, 0)).norm(), 0, kGeomTol);
  EXPECT_NEAR((point_of(m, "tip") - Vec3(1, 0, 0)).norm(), 0, kGeomTol);
  EXPECT_EQ(m.node_tags.size(), m.nodes.size());
  EXPECT_TRUE(std::is_sorted(m.node_tags.begin(), m.node_tags.end()));
}

TEST(MeshRead, ParametersOverrideDefineConstant) {
  MeshOptions opt;
  opt.parameters = {{"length", 2.5}, {"n_elements", 10}};
  const Mesh m = read_mesh(std::string(FMBD_SOURCE_DIR) + "/meshes/beams/cantilever.geo", opt);
  EXPECT_EQ(m.nodes.size(), 11u);
  EXPECT_EQ(m.group("beam").elements.size(), 10u);
  EXPECT_NEAR((point_of(m, "tip") - Vec3(2.5, 0, 0)).norm(), 0, kGeomTol);
}

TEST(MeshRead, UpperArmBeam) {
  const Mesh m = read_mesh(srms("upper_arm_beam.geo"));
  EXPECT_THAT(names(m), ElementsAre("E", "S", "boom"));
  EXPECT_EQ(m.nodes.size(), 41u);
  EXPECT_EQ(m.group("boom").elements.size(), 40u);
  EXPECT_NEAR(line_length(m, m.group("boom")), kElbowX, kGeomTol * kElbowX);
  EXPECT_NEAR((point_of(m, "S") - Vec3(0, 0, 0)).norm(), 0, kGeomTol);
  EXPECT_NEAR((point_of(m, "E") - Vec3(kElbowX, 0, 0)).norm(), 0, kGeomTol * kElbowX);
  EXPECT_TRUE(contains(m.group("boom").nodes, m.group("S").nodes[0]));
  EXPECT_TRUE(contains(m.group("boom").nodes, m.group("E").nodes[0]));
}

TEST(MeshRead, LowerArmBeamHasSeparateElbowNode) {
  const Mesh m = read_mesh(srms("lower_arm_beam.geo"));
  EXPECT_THAT(names(m), ElementsAre("E", "W", "boom", "boom_inboard"));
  EXPECT_EQ(m.nodes.size(), 42u);  // 41 on the boom + E
  const MeshGroup& boom = m.group("boom");
  EXPECT_EQ(boom.elements.size(), 40u);
  EXPECT_NEAR(line_length(m, boom), kWristX - kElbowX, kGeomTol * kWristX);
  EXPECT_NEAR((point_of(m, "E") - Vec3(kElbowX, 0, 0)).norm(), 0, kGeomTol * kWristX);
  EXPECT_NEAR((point_of(m, "boom_inboard") - Vec3(kElbowX, 0, kOffsetZ)).norm(), 0, kGeomTol * kWristX);
  EXPECT_NEAR((point_of(m, "W") - Vec3(kWristX, 0, kOffsetZ)).norm(), 0, kGeomTol * kWristX);
  EXPECT_FALSE(contains(boom.nodes, m.group("E").nodes[0]));
  EXPECT_TRUE(contains(boom.nodes, m.group("boom_inboard").nodes[0]));
  EXPECT_TRUE(contains(boom.nodes, m.group("W").nodes[0]));
}

TEST(MeshRead, ArmBeam) {
  const Mesh m = read_mesh(srms("arm_beam.geo"));
  EXPECT_THAT(names(m), ElementsAre("E", "S", "W", "lower_boom", "lower_boom_inboard", "upper_boom"));
  EXPECT_EQ(m.nodes.size(), 82u);
  EXPECT_EQ(m.group("upper_boom").elements.size(), 40u);
  EXPECT_EQ(m.group("lower_boom").elements.size(), 40u);
  EXPECT_TRUE(contains(m.group("upper_boom").nodes, m.group("E").nodes[0]));
  EXPECT_FALSE(contains(m.group("lower_boom").nodes, m.group("E").nodes[0]));
  EXPECT_NEAR((point_of(m, "lower_boom_inboard") - Vec3(kElbowX, 0, kOffsetZ)).norm(), 0, kGeomTol * kWristX);
  EXPECT_NEAR((point_of(m, "W") - Vec3(kWristX, 0, kOffsetZ)).norm(), 0, kGeomTol * kWristX);
}

TEST(MeshRead, UpperArmShell) {
  const Mesh m = read_mesh(srms("upper_arm_shell.geo"));
  EXPECT_THAT(names(m), ElementsAre("E", "S", "boom", "ring_inboard", "ring_outboard"));
  EXPECT_EQ(m.nodes.size(), static_cast<size_t>(kAround * (kAlongUpper + 1) + 2));
  expect_tube(m, "boom", kAlongUpper, 0, 0, kElbowX);
  expect_ring(m, "ring_inboard", 0, 0);
  expect_ring(m, "ring_outboard", kElbowX, 0);
  EXPECT_NEAR((point_of(m, "S") - Vec3(0, 0, 0)).norm(), 0, kGeomTol);
  EXPECT_NEAR((point_of(m, "E") - Vec3(kElbowX, 0, 0)).norm(), 0, kGeomTol * kElbowX);
  EXPECT_FALSE(contains(m.group("boom").nodes, m.group("S").nodes[0]));
  EXPECT_FALSE(contains(m.group("boom").nodes, m.group("E").nodes[0]));
}

TEST(MeshRead, LowerArmShell) {
  const Mesh m = read_mesh(srms("lower_arm_shell.geo"));
  EXPECT_THAT(names(m), ElementsAre("E", "W", "boom", "ring_inboard", "ring_outboard"));
  // The ring centre B is a geometry point in no Physical group: not a node.
  EXPECT_EQ(m.nodes.size(), static_cast<size_t>(kAround * (kAlongLower + 1) + 2));
  expect_tube(m, "boom", kAlongLower, kOffsetZ, kElbowX, kWristX);
  expect_ring(m, "ring_inboard", kElbowX, kOffsetZ);
  expect_ring(m, "ring_outboard", kWristX, kOffsetZ);
  EXPECT_NEAR((point_of(m, "E") - Vec3(kElbowX, 0, 0)).norm(), 0, kGeomTol * kWristX);
  EXPECT_NEAR((point_of(m, "W") - Vec3(kWristX, 0, kOffsetZ)).norm(), 0, kGeomTol * kWristX);
}

TEST(MeshRead, ArmShell) {
  const Mesh m = read_mesh(srms("arm_shell.geo"));
  EXPECT_THAT(names(m), ElementsAre("E", "S", "W", "lower_boom", "lower_ring_inboard", "lower_ring_outboard",
                                    "upper_boom", "upper_ring_inboard", "upper_ring_outboard"));
  EXPECT_EQ(m.nodes.size(), static_cast<size_t>(kAround * (kAlongUpper + 1) + kAround * (kAlongLower + 1) + 3));
  expect_tube(m, "upper_boom", kAlongUpper, 0, 0, kElbowX);
  expect_tube(m, "lower_boom", kAlongLower, kOffsetZ, kElbowX, kWristX);
  expect_ring(m, "upper_ring_outboard", kElbowX, 0);
  expect_ring(m, "lower_ring_inboard", kElbowX, kOffsetZ);
  expect_ring(m, "lower_ring_outboard", kWristX, kOffsetZ);
  EXPECT_NEAR((point_of(m, "W") - Vec3(kWristX, 0, kOffsetZ)).norm(), 0, kGeomTol * kWristX);
}

TEST(MeshRead, ShellDensityParameters) {
  MeshOptions opt;
  opt.parameters = {{"n_around", 8}, {"n_along_upper", 10}};
  const Mesh m = read_mesh(srms("upper_arm_shell.geo"), opt);
  EXPECT_EQ(m.group("boom").elements.size(), 80u);
  EXPECT_EQ(m.nodes.size(), 8u * 11 + 2);
  // gmsh state is global: the next read must see the file's defaults again.
  const Mesh d = read_mesh(srms("upper_arm_shell.geo"));
  EXPECT_EQ(d.group("boom").elements.size(), static_cast<size_t>(kAround * kAlongUpper));
}

TEST(MeshBadInput, UnknownParameter) {
  MeshOptions opt;
  opt.parameters = {{"n_arround", 8}};
  const std::string what = error_of(srms("upper_arm_shell.geo"), opt);
  EXPECT_THAT(what, HasSubstr("upper_arm_shell.geo"));
  EXPECT_THAT(what, HasSubstr("parameter 'n_arround'"));
}

TEST(MeshBadInput, BadParameterValueCaughtByTheGeo) {
  MeshOptions opt;
  opt.parameters = {{"n_around", 10}};
  const std::string what = error_of(srms("upper_arm_shell.geo"), opt);
  EXPECT_THAT(what, HasSubstr("n_around must be a multiple of 4"));
}

TEST_F(MeshFile, Msh4WrittenFromGeoReadsTheSame) {
  const std::string msh = path("upper_arm_shell.msh");
  geo_to_msh(srms("upper_arm_shell.geo"), msh, 2, 1);
  const Mesh a = read_mesh(srms("upper_arm_shell.geo"));
  const Mesh b = read_mesh(msh);
  EXPECT_EQ(b.source, msh);
  EXPECT_EQ(names(a), names(b));
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (const auto& [name, g] : a.groups) {
    EXPECT_EQ(g.elements.size(), b.group(name).elements.size()) << name;
    EXPECT_EQ(g.nodes.size(), b.group(name).nodes.size()) << name;
  }
  expect_tube(b, "boom", kAlongUpper, 0, 0, kElbowX);
  expect_ring(b, "ring_outboard", kElbowX, 0);
}

TEST_F(MeshFile, RecombineAndElementSizeOnUnstructuredSurface) {
  // A 2 x 1 plate meshed freely: triangles, or quads when recombined.
  const std::string geo = write("plate.geo",
                                "Point(1)={0,0,0,0.25}; Point(2)={2,0,0,0.25}; Point(3)={2,1,0,0.25};"
                                "Point(4)={0,1,0,0.25}; Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4};"
                                "Line(4)={4,1}; Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1};"
                                "Physical Surface(\"plate\")={1}; Physical Curve(\"edge\")={4};\n");
  const Mesh tri = read_mesh(geo);
  for (const auto& e : tri.group("plate").elements) ASSERT_EQ(e.num_nodes, 3);
  EXPECT_NEAR(surface_area(tri, tri.group("plate")), 2.0, 1e-12);
  MeshOptions opt;
  opt.recombine = true;
  const Mesh quad = read_mesh(geo, opt);
  int quads = 0;
  for (const auto& e : quad.group("plate").elements) quads += e.num_nodes == 4;
  EXPECT_GT(quads, 0);
  EXPECT_NEAR(surface_area(quad, quad.group("plate")), 2.0, 1e-12);
  opt = {};
  opt.element_size = 0.1;
  const Mesh fine = read_mesh(geo, opt);
  EXPECT_GT(fine.group("plate").elements.size(), 2 * tri.group("plate").elements.size());
  EXPECT_NEAR(line_length(fine, fine.group("edge")), 1.0, 1e-12);
}

TEST_F(MeshFile, ElementSizeTooSmallForTheGeometryIsRefusedBeforeMeshing) {
  // 2 x 1 plate at h = 1e-4: about 2e8 elements (gmsh would need tens of GB);
  // refused from the geometry's size, so the call returns at once.
  const std::string geo = write("plate_tiny.geo",
                                "Point(1)={0,0,0}; Point(2)={2,0,0}; Point(3)={2,1,0}; Point(4)={0,1,0};"
                                "Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4}; Line(4)={4,1};"
                                "Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1}; Physical Surface(\"plate\")={1};\n");
  MeshOptions opt;
  opt.element_size = 1e-4;
  opt.element_size_origin = "plate.yaml:4";
  const auto start = std::chrono::steady_clock::now();
  const std::string what = error_of(geo, opt);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  EXPECT_THAT(what, HasSubstr("plate.yaml:4: mesh_options.element_size 0.0001 is too small for " + geo));
  EXPECT_THAT(what, HasSubstr("of extent 2 x 1 x 0"));
  EXPECT_THAT(what, HasSubstr("200000000 mesh elements exceed the limit of 2000000 (set FMBD_MAX_ELEMENTS"));
  // Without an origin the mesh file is named first.
  opt.element_size_origin.clear();
  EXPECT_THAT(error_of(geo, opt), HasSubstr(geo + ": mesh_options.element_size 0.0001"));
}

TEST_F(MeshFile, EntitiesOutsidePhysicalGroupsAreIgnored) {
  const std::string geo = write("extra.geo",
                                "Point(1)={0,0,0}; Point(2)={1,0,0}; Point(3)={0,5,0}; Line(1)={1,2};"
                                "Line(2)={2,3}; Transfinite Curve{1}=5; Transfinite Curve{2}=7;"
                                "Physical Curve(\"beam\")={1};\n");
  const Mesh m = read_mesh(geo);
  EXPECT_THAT(names(m), ElementsAre("beam"));
  EXPECT_EQ(m.nodes.size(), 5u);
  EXPECT_EQ(m.group("beam").elements.size(), 4u);
}

TEST(MeshRead, SecondOrderShellTubeHasQuad9OnTheCylinder) {
  // The upper boom at second order: 9-node quadrilaterals whose midside and
  // centre nodes lie on the cylinder (not on the chords), rings of 3-node lines.
  MeshOptions opt;
  opt.parameters = {{"n_around", 8}, {"n_along_upper", 10}};
  opt.element_order = 2;
  const Mesh m = read_mesh(srms("upper_arm_shell.geo"), opt);
  const MeshGroup& boom = m.group("boom");
  ASSERT_EQ(boom.elements.size(), 80u);
  EXPECT_EQ(m.nodes.size(), 16u * 21 + 2);
  for (const auto& e : boom.elements) {
    ASSERT_EQ(e.num_nodes, 9);
    for (int k = 0; k < 9; ++k) {
      const Vec3& x = m.nodes[e.nodes[k]];
      EXPECT_NEAR(std::hypot(x.y(), x.z()), kMidRadius, 1e-9 * kMidRadius) << "element " << e.tag << " node " << k;
    }
  }
  for (const auto& e : m.group("ring_inboard").elements) EXPECT_EQ(e.num_nodes, 3);
  EXPECT_EQ(m.group("ring_inboard").nodes.size(), 16u);
}

TEST_F(MeshFile, IncompleteQuad8AndTri6AreRefusedNamingTheType) {
  const std::string body =
      "Point(1)={0,0,0}; Point(2)={1,0,0}; Point(3)={1,1,0}; Point(4)={0,1,0}; Line(1)={1,2}; Line(2)={2,3};"
      "Line(3)={3,4}; Line(4)={4,1}; Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1}; Transfinite Surface{1};"
      "Transfinite Curve{1:4}=3; Physical Surface(\"plate\")={1};\n";
  const std::string quad8 =
      write("quad8.geo", "Mesh.ElementOrder=2; Mesh.SecondOrderIncomplete=1;\n" + body + "Recombine Surface{1};\n");
  const std::string what8 = error_of(quad8);
  EXPECT_THAT(what8, HasSubstr("quad8.geo"));
  EXPECT_THAT(what8, HasSubstr("Quadrilateral 8"));
  EXPECT_THAT(what8, HasSubstr("incomplete 8-node quadrilateral is not implemented"));
  const std::string tri6 = write("tri6.geo", "Mesh.ElementOrder=2;\n" + body);
  const std::string what6 = error_of(tri6);
  EXPECT_THAT(what6, HasSubstr("Triangle 6"));
  EXPECT_THAT(what6, HasSubstr("6-node triangles are not implemented"));
}

TEST(MeshBadInput, MissingFile) {
  const std::string what = error_of(srms("no_such_arm.geo"));
  EXPECT_THAT(what, HasSubstr("no_such_arm.geo"));
  EXPECT_THAT(what, HasSubstr("cannot open"));
}

TEST_F(MeshFile, WrongExtension) {
  const std::string what = error_of(write("arm.stl", "solid\n"));
  EXPECT_THAT(what, HasSubstr("arm.stl"));
  EXPECT_THAT(what, HasSubstr("extension '.stl'"));
}

TEST_F(MeshFile, SyntaxErrorThenAGoodReadStillWorks) {
  const std::string bad = write("syntax.geo", "Point(1) = {0, 0;\n");
  const std::string what = error_of(bad);
  EXPECT_THAT(what, HasSubstr("syntax.geo"));
  EXPECT_THAT(what, HasSubstr("syntax error"));
  // gmsh was finalised on the way out: the next read starts clean.
  EXPECT_EQ(read_mesh(srms("upper_arm_beam.geo")).nodes.size(), 41u);
}

TEST_F(MeshFile, NoPhysicalGroups) {
  const std::string what = error_of(write("nophys.geo", "Point(1)={0,0,0}; Point(2)={1,0,0}; Line(1)={1,2};\n"));
  EXPECT_THAT(what, HasSubstr("nophys.geo"));
  EXPECT_THAT(what, HasSubstr("no Physical groups"));
}

TEST_F(MeshFile, UnnamedPhysicalGroup) {
  const std::string what = error_of(write("unnamed.geo",
                                          "Point(1)={0,0,0}; Point(2)={1,0,0}; Line(1)={1,2};"
                                          "Physical Curve(\"beam\")={1}; Physical Point(7)={2};\n"));
  EXPECT_THAT(what, HasSubstr("unnamed.geo"));
  EXPECT_THAT(what, HasSubstr("Physical group 7 of dimension 0 has no name"));
}

TEST_F(MeshFile, OneNameForTwoGroups) {
  const std::string what = error_of(write("twice.geo",
                                          "Point(1)={0,0,0}; Point(2)={1,0,0}; Line(1)={1,2};"
                                          "Physical Curve(\"tip\")={1}; Physical Point(\"tip\")={2};\n"));
  EXPECT_THAT(what, HasSubstr("twice.geo"));
  EXPECT_THAT(what, HasSubstr("'tip' is used by two Physical groups"));
}

TEST_F(MeshFile, SecondOrderTriangles) {
  const std::string geo = write("plate2.geo",
                                "Point(1)={0,0,0,0.5}; Point(2)={1,0,0,0.5}; Point(3)={1,1,0,0.5};"
                                "Point(4)={0,1,0,0.5}; Line(1)={1,2}; Line(2)={2,3}; Line(3)={3,4};"
                                "Line(4)={4,1}; Curve Loop(1)={1,2,3,4}; Plane Surface(1)={1};"
                                "Physical Surface(\"plate\")={1};\n");
  const std::string msh = path("plate2.msh");
  geo_to_msh(geo, msh, 2, 2);
  const std::string what = error_of(msh);
  EXPECT_THAT(what, HasSubstr("plate2.msh"));
  EXPECT_THAT(what, HasSubstr("second-order triangle (type 9"));
  EXPECT_THAT(what, HasSubstr("group 'plate'"));
  EXPECT_THAT(what, HasSubstr("e.g. element "));
}

TEST_F(MeshFile, SecondOrderLines) {
  const std::string msh = path("beam2.msh");
  geo_to_msh(std::string(FMBD_SOURCE_DIR) + "/meshes/beams/cantilever.geo", msh, 1, 2);
  // 3-node lines are read (second-order meshes' edges serve as node sets),
  // but beams are 2-node elements: build_model refuses them as a beam set.
  const Mesh m = read_mesh(msh);
  for (const auto& e : m.group("beam").elements) ASSERT_EQ(e.num_nodes, 3);
  ModelRecipe recipe;
  recipe.beams.push_back({"beam", Material{"steel", 2.1e11, 0.3, 7850}, BeamSection::circular_tube(0.1, 0.005, 0.3)});
  std::string what = "no error";
  try {
    build_model(m, recipe);
  } catch (const InputError& e) {
    what = e.what();
  }
  EXPECT_THAT(what, HasSubstr("beam group 'beam' holds 3-node line elements"));
  EXPECT_THAT(what, HasSubstr("mesh the beams at first order"));
}

TEST_F(MeshFile, GeometryErrorInGeo) {
  const std::string what =
      error_of(write("dup.geo", "Point(1)={0,0,0}; Point(1)={1,0,0}; Physical Point(\"p\")={1};\n"));
  EXPECT_THAT(what, HasSubstr("dup.geo"));
  EXPECT_THAT(what, HasSubstr("gmsh could not"));
}

}  // namespace
}  // namespace fmbd::fem
