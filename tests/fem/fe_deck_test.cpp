// Issue 17 item 1: decks built here in the style of other tools' documentation
// parse to the known model. NASTRAN: free field with commas, small field, large
// field (GRID*), continuations ('+' and '*' markers, blank first field, free
// field with an empty first field), INCLUDE, the exponent without E (4.-1),
// CORD2R and CORD2C (GRID positions and CD axes against the closed-form
// transformation), PBARL / PBEAML / PBAR / PBEAM sections against closed forms
// (BOX and I by a different decomposition than the reader's), CONM2 against
// the rigid-body mass about the grid, RBE2 with THRU, SPC / SPC1, ASET1, SET1.
// Abaqus: the keywords we read, the step data not read. Then refusals: an
// unsupported card or keyword, a malformed field, a missing reference, a
// duplicate id, each naming the file, line and card.
#include "fem/fe_deck.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <unistd.h>

#include "core/errors.hpp"
#include "fem/library_sections.hpp"

namespace fmbd::fem {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Numbers parsed from short decimal text and transformed once: round-off.
constexpr double kTolerance = 1e-12;

class FeDeck : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("fmbd_fe_deck_" + std::to_string(getpid()))).string();
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path) << text;
    return path;
  }
  std::string dir_;
};

// A small-field line: ten 8-column fields.
std::string small(std::initializer_list<std::string> fields) {
  std::string line;
  for (const auto& f : fields) line += f + std::string(8 - std::min<size_t>(8, f.size()), ' ');
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line + "\n";
}

// A large-field line: name (8), four 16-column fields, the continuation marker (8).
std::string large(const std::string& name, std::initializer_list<std::string> fields, const std::string& marker) {
  std::string line = name + std::string(8 - name.size(), ' ');
  size_t n = 0;
  for (const auto& f : fields) {
    line += f + std::string(16 - f.size(), ' ');
    ++n;
  }
  line += std::string(16 * (4 - n), ' ') + marker;
  return line + "\n";
}

const ElementSet& set_named(const Model& m, const std::string& name) { return m.sets.at(m.set_index(name)); }

Mat3 cross_matrix(const Vec3& c) {
  Mat3 C;
  C << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
  return C;
}

TEST_F(FeDeck, NastranDocumentationStyleDeckParsesToTheKnownGeometry) {
  write("grids.bdf",
        "$ grids, included from the main deck\n" + large("GRID*", {"1", "10", "1.0", "2.0"}, "*G1") +
            large("*G1", {"3.0"}, "") + "GRID,2,20,2.0,30.0,1.5,20\n" + small({"GRID", "3", "", "0.0", "0.0", "0.0"}) +
            small({"GRID", "4", "", "4.-1", "0.0", "0.0"}) + small({"GRID", "5", "", "1.0+0", "0.", "0."}) +
            "GRID,6,,0.4,0.5,0.0\nGRID,7,,0.0,0.5,0.0\nGRID,8,,-1.0,3.0,6.5\nGRID,9,,-1.0,3.5,6.0\n");
  const std::string deck =
      "$ Portal frame in the style of the Quick Reference Guide examples\n"
      "ID TEST,FRAME\nSOL 103\nCEND\nTITLE = HAND-BUILT FRAME\nSPC = 100\nBEGIN BULK\n" +
      small({"CORD2R", "10", "0", "1.0", "2.0", "3.0", "1.0", "2.0", "4.0", "+C10"}) +
      small({"+C10", "1.0", "3.0", "3.0"}) + "CORD2C,20,10,0.,0.,0.,0.,0.,1.\n,1.,0.,0.\n" +
      "INCLUDE 'grids.bdf'\n" + small({"MAT1", "1", "7.0+10", "", "0.33", "2700."}) +
      small({"PBARL", "11", "1", "", "BOX"}) + small({"", "0.2", "0.3", "0.01", "0.02"}) +
      "PBARL,12,1,,I\n+,0.3,0.2,0.2,0.01,0.015,0.015\n" + small({"PBEAML", "13", "1", "", "TUBE"}) +
      small({"+", "0.05", "0.04"}) + small({"PBARL", "14", "1", "", "BAR"}) + small({"+", "0.1", "0.05"}) +
      small({"PBARL", "15", "1", "", "ROD"}) + small({"+", "0.03"}) +
      small({"PBEAM", "16", "1", "0.01", "2.0-5", "3.0-5", "0.0", "4.0-5"}) +
      small({"CBAR", "101", "11", "3", "4", "0.0", "0.0", "1.0"}) + small({"CBAR", "102", "12", "4", "5", "7"}) +
      small({"CBEAM", "103", "13", "5", "1", "0.0", "1.0", "0.0"}) +
      small({"CBAR", "104", "14", "1", "2", "0.0", "0.0", "1.0"}) +
      small({"CBAR", "105", "15", "2", "3", "1.0", "0.0", "0.0"}) +
      small({"CBEAM", "106", "16", "3", "5", "0.0", "0.0", "1.0"}) + small({"PSHELL", "21", "1", "0.005", "1"}) +
      small({"CQUAD4", "201", "21", "3", "4", "6", "7"}) + small({"CTRIA3", "202", "21", "4", "5", "6"}) +
      small({"CONM2", "301", "5", "", "12.5", "0.1", "0.2", "0.3", "+M1"}) +
      small({"+M1", "1.0", "0.1", "2.0", "0.2", "0.3", "3.0"}) +
      small({"RBE2", "401", "1", "123456", "8", "THRU", "9"}) + small({"SPC1", "100", "123456", "3"}) +
      small({"SPC", "100", "2", "1"}) + small({"SPC1", "200", "12", "3", "THRU", "5"}) +
      small({"ASET1", "123456", "3", "5"}) + "SET1,7,1,2\nENDDATA\nGRID,99,,this is after ENDDATA\n";
  const std::string path = write("frame.bdf", deck);
  EXPECT_EQ(mesh_format(path), MeshFormat::Nastran);
  const Model m = read_fe_deck(path, MeshFormat::Nastran);
  EXPECT_EQ(fe_deck_files(path, MeshFormat::Nastran).size(), 2u);

  // CORD2R 10: origin A = (1, 2, 3), z = B - A = e_z, C - A = e_y gives x = e_y, y = z x x = -e_x.
  const Vec3 o(1, 2, 3), ex(0, 1, 0), ey(-1, 0, 0), ez(0, 0, 1);
  ASSERT_EQ(m.num_nodes(), 9);
  const auto at = [&](long id) { return m.nodes[m.node_index(id)]; };
  EXPECT_LT((at(1) - (o + 1.0 * ex + 2.0 * ey + 3.0 * ez)).norm(), kTolerance);
  // CORD2C 20 in 10, same axes: (R, theta, Z) = (2, 30 deg, 1.5).
  const double t = std::numbers::pi / 6;
  EXPECT_LT((at(2) - (o + 2 * std::cos(t) * ex + 2 * std::sin(t) * ey + 1.5 * ez)).norm(), kTolerance);
  EXPECT_LT((at(4) - Vec3(0.4, 0, 0)).norm(), kTolerance);
  EXPECT_LT((at(5) - Vec3(1, 0, 0)).norm(), kTolerance);

  // Sections against closed forms (y_elem along the height, as NASTRAN draws them).
  ASSERT_EQ(m.beams.size(), 6u);
  const double nu = 0.33;
  {
    const BeamSection& s = set_named(m, "PID 11").beam;  // BOX 0.2 wide (z) x 0.3 high (y), walls 0.01 / 0.02
    const double b = 0.2, h = 0.3, t1 = 0.01, t2 = 0.02, hi = h - 2 * t1;
    // Top and bottom plates (parallel axis) plus the two side walls between them.
    const double Iz = 2 * (b * t1 * t1 * t1 / 12 + b * t1 * std::pow(h / 2 - t1 / 2, 2)) + 2 * t2 * hi * hi * hi / 12;
    const double Iy = 2 * t1 * b * b * b / 12 + 2 * (hi * t2 * t2 * t2 / 12 + hi * t2 * std::pow(b / 2 - t2 / 2, 2));
    EXPECT_NEAR(s.A, 2 * b * t1 + 2 * hi * t2, kTolerance);
    EXPECT_NEAR(s.Iz, Iz, kTolerance * Iz);
    EXPECT_NEAR(s.Iy, Iy, kTolerance * Iy);
    const double Am = (b - t2) * (h - t1);  // Bredt on the mid-lines
    EXPECT_NEAR(s.J, 4 * Am * Am / (2 * (b - t2) / t1 + 2 * (h - t1) / t2), kTolerance * s.J);
    EXPECT_EQ(s.theory, BeamTheory::Timoshenko);
    EXPECT_LT((s.orientation - Vec3(0, 0, 1)).norm(), kTolerance);
  }
  {
    const BeamSection& s = set_named(m, "PID 12").beam;  // I: depth 0.3, flanges 0.2 x 0.015, web 0.01
    const double h = 0.3, bf = 0.2, tw = 0.01, tf = 0.015, hw = h - 2 * tf;
    const double Iz = 2 * (bf * tf * tf * tf / 12 + bf * tf * std::pow(h / 2 - tf / 2, 2)) + tw * hw * hw * hw / 12;
    EXPECT_NEAR(s.A, 2 * bf * tf + hw * tw, kTolerance);
    EXPECT_NEAR(s.Iz, Iz, kTolerance * Iz);
    EXPECT_NEAR(s.Iy, 2 * tf * bf * bf * bf / 12 + hw * tw * tw * tw / 12, kTolerance * s.Iy);
    // G0 = 7: v = x7 - x4.
    EXPECT_LT((s.orientation - (at(7) - at(4)).normalized()).norm(), kTolerance);
  }
  {
    const BeamSection& s = set_named(m, "PID 13").beam;  // TUBE radii 0.05 / 0.04
    const double I = std::numbers::pi / 4 * (std::pow(0.05, 4) - std::pow(0.04, 4));
    EXPECT_NEAR(s.A, std::numbers::pi * (0.05 * 0.05 - 0.04 * 0.04), kTolerance);
    EXPECT_NEAR(s.Iy, I, kTolerance * I);
    EXPECT_NEAR(s.Iz, I, kTolerance * I);
    EXPECT_NEAR(s.J, 2 * I, kTolerance * I);
    EXPECT_NEAR(s.ky, BeamSection::circular_tube(0.1, 0.01, nu).ky, kTolerance);
  }
  {
    const BeamSection& s = set_named(m, "PID 14").beam;  // BAR 0.1 wide (z) x 0.05 high (y)
    EXPECT_NEAR(s.A, 0.005, kTolerance);
    EXPECT_NEAR(s.Iz, 0.1 * std::pow(0.05, 3) / 12, kTolerance * s.Iz);
    EXPECT_NEAR(s.Iy, 0.05 * std::pow(0.1, 3) / 12, kTolerance * s.Iy);
  }
  {
    const BeamSection& s = set_named(m, "PID 15").beam;  // ROD radius 0.03
    EXPECT_NEAR(s.A, std::numbers::pi * 0.03 * 0.03, kTolerance);
    EXPECT_NEAR(s.J, std::numbers::pi / 2 * std::pow(0.03, 4), kTolerance * s.J);
    // v = (1, 0, 0) in GRID 2's CD 20: the radial direction at GRID 2 (theta = 30 deg in 20).
    EXPECT_LT((s.orientation - (std::cos(t) * ex + std::sin(t) * ey)).norm(), kTolerance);
  }
  {
    const BeamSection& s = set_named(m, "PID 16").beam;  // PBEAM: K1 = K2 = 1 by default
    EXPECT_EQ(s.A, 0.01);
    EXPECT_EQ(s.Iz, 2e-5);
    EXPECT_EQ(s.Iy, 3e-5);
    EXPECT_EQ(s.J, 4e-5);
    EXPECT_EQ(s.theory, BeamTheory::Timoshenko);
    EXPECT_EQ(s.ky, 1.0);
  }
  EXPECT_EQ(set_named(m, "PID 12").material.E, 7e10);
  EXPECT_EQ(set_named(m, "PID 12").material.nu, 0.33);
  EXPECT_EQ(set_named(m, "PID 12").material.rho, 2700.0);

  const ElementSet& plate = set_named(m, "PID 21");
  EXPECT_EQ(plate.kind, SetKind::Shell);
  EXPECT_EQ(plate.shell.thickness, 0.005);
  ASSERT_EQ(m.shells.size(), 2u);
  EXPECT_EQ(m.shells[0].num_nodes, 4);
  EXPECT_EQ(m.shells[1].num_nodes, 3);

  // CONM2: the rigid mass about GRID 5, centre at the offset, I21 etc. entered as magnitudes.
  ASSERT_EQ(m.masses.size(), 1u);
  const Vec3 c(0.1, 0.2, 0.3);
  Mat3 Ic;
  Ic << 1.0, -0.1, -0.2, -0.1, 2.0, -0.3, -0.2, -0.3, 3.0;
  const double mass = 12.5;
  Mat6 M = Mat6::Zero();  // kinetic energy with v_centre = v + w x c
  M.topLeftCorner<3, 3>() = mass * Mat3::Identity();
  M.topRightCorner<3, 3>() = -mass * cross_matrix(c);
  M.bottomLeftCorner<3, 3>() = mass * cross_matrix(c);
  M.bottomRightCorner<3, 3>() = Ic + mass * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
  EXPECT_EQ(m.masses[0].node, m.node_index(5));
  EXPECT_LT((m.masses[0].M - M).norm(), kTolerance * M.norm());

  ASSERT_EQ(m.rigid_links.size(), 1u);
  EXPECT_EQ(m.rigid_links[0].reference, m.node_index(1));
  EXPECT_EQ(m.rigid_links[0].dependents, (std::vector<int>{m.node_index(8), m.node_index(9)}));

  ASSERT_EQ(m.spc_sets.count("100"), 1u);
  const auto& spc = m.spc_sets.at("100");
  ASSERT_EQ(spc.size(), 2u);
  const auto spc_at = [&](long id) {
    for (const auto& s : spc)
      if (s.node == m.node_index(id)) return s;
    ADD_FAILURE() << "no SPC at GRID " << id;
    return NodeSpc{};
  };
  EXPECT_EQ(spc_at(3).fixed, (std::array<bool, 6>{true, true, true, true, true, true}));
  EXPECT_EQ(spc_at(2).fixed, (std::array<bool, 6>{true, false, false, false, false, false}));
  EXPECT_LT((spc_at(2).axes.col(0) - (std::cos(t) * ex + std::sin(t) * ey)).norm(), kTolerance);  // radial at GRID 2
  EXPECT_LT((spc_at(2).axes.col(2) - ez).norm(), kTolerance);
  ASSERT_EQ(m.spc_sets.at("200").size(), 3u);
  EXPECT_EQ(m.node_set("ASET"), (std::vector<int>{m.node_index(3), m.node_index(5)}));
  EXPECT_EQ(m.node_set("SET1 7"), (std::vector<int>{m.node_index(1), m.node_index(2)}));
}

TEST_F(FeDeck, AbaqusDocumentationStyleDeckParsesToTheKnownModel) {
  const std::string path = write("frame.inp",
                                 "*Heading\n hand-built frame in the style of the CalculiX examples\n"
                                 "** nodes\n*NODE, NSET=Nall\n1, 0., 0., 0.\n2, 1., 0., 0.\n3, 2., 0., 0.\n"
                                 "4, 1., 1., 0.\n5, 2., 1., 0.\n6, 0., 0., 0.5\n"
                                 "*Element, type=B31, elset=Beams\n1, 1, 2\n2, 2,\n 3\n"
                                 "*ELEMENT, TYPE=S4R, ELSET=Plate\n3, 2, 3, 5, 4\n"
                                 "*ELEMENT, TYPE=S3, ELSET=Tri\n4, 1, 2, 4\n"
                                 "*ELEMENT, TYPE=MASS, ELSET=Tipmass\n10, 5\n"
                                 "*ELEMENT, TYPE=ROTARYI, ELSET=TipRot\n11, 5\n"
                                 "*NSET, NSET=Root\n1\n*NSET, NSET=Pair, GENERATE\n2, 3, 1\n"
                                 "*NSET, NSET=Both\nRoot, Pair\n*ELSET, ELSET=Shells\nPlate, Tri\n"
                                 "*BEAM SECTION, ELSET=Beams, MATERIAL=Steel, SECTION=RECT\n0.02, 0.05\n0., 0., 1.\n"
                                 "*Shell Section, elset=Shells, material=Steel\n0.004\n"
                                 "*MATERIAL, NAME=Steel\n*ELASTIC\n2.1e11, 0.3\n*DENSITY\n7850.\n"
                                 "*MASS, ELSET=Tipmass\n3.5\n*ROTARY INERTIA, ELSET=TipRot\n"
                                 "0.2, 0.25, 0.3, 0.01, 0.02, 0.03\n*RIGID BODY, REF NODE=6, TIE NSET=Root\n"
                                 "*STEP\n*FREQUENCY\n10\n*BOUNDARY\nRoot, 1, 6\n*END STEP\n");
  EXPECT_EQ(mesh_format(path), MeshFormat::Abaqus);
  const Model m = read_fe_deck(path, MeshFormat::Abaqus);
  ASSERT_EQ(m.num_nodes(), 6);
  ASSERT_EQ(m.beams.size(), 2u);
  const BeamSection& s = set_named(m, "BEAMS").beam;  // RECT a = 0.02 along local 1 (= y), b = 0.05 along 2
  EXPECT_NEAR(s.A, 0.001, kTolerance);
  EXPECT_NEAR(s.Iy, 0.02 * std::pow(0.05, 3) / 12, kTolerance * s.Iy);
  EXPECT_NEAR(s.Iz, 0.05 * std::pow(0.02, 3) / 12, kTolerance * s.Iz);
  EXPECT_EQ(s.theory, BeamTheory::Timoshenko);
  EXPECT_EQ(s.orientation, Vec3(0, 0, 1));
  EXPECT_EQ(m.beams[1].nodes, (std::array<int, 2>{m.node_index(2), m.node_index(3)}));  // continued data line
  const ElementSet& sh = set_named(m, "SHELLS");
  EXPECT_EQ(sh.shell.thickness, 0.004);
  EXPECT_EQ(sh.material.E, 2.1e11);
  EXPECT_EQ(sh.material.rho, 7850.0);
  ASSERT_EQ(m.shells.size(), 2u);
  EXPECT_EQ(m.shells[0].num_nodes, 4);
  EXPECT_EQ(m.shells[1].num_nodes, 3);
  ASSERT_EQ(m.masses.size(), 2u);
  Mat6 M = Mat6::Zero();
  for (const auto& pm : m.masses) {
    EXPECT_EQ(pm.node, m.node_index(5));
    M += pm.M;
  }
  Mat3 I;
  I << 0.2, 0.01, 0.02, 0.01, 0.25, 0.03, 0.02, 0.03, 0.3;
  const Mat3 translation = M.topLeftCorner<3, 3>(), rotation = M.bottomRightCorner<3, 3>();
  const Mat3 coupling = M.topRightCorner<3, 3>();
  EXPECT_EQ(translation, 3.5 * Mat3::Identity());
  EXPECT_EQ(rotation, I);
  EXPECT_EQ(coupling, Mat3::Zero());
  ASSERT_EQ(m.rigid_links.size(), 1u);
  EXPECT_EQ(m.rigid_links[0].reference, m.node_index(6));
  EXPECT_EQ(m.rigid_links[0].dependents, (std::vector<int>{m.node_index(1)}));
  EXPECT_EQ(m.node_set("BOTH"), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(m.node_set("NALL").size(), 6u);
  EXPECT_EQ(m.spc_sets.at("ROOT").size(), 1u);  // the model data's NSETs; the step's *BOUNDARY is not read
}

// Refusals: one line changed in a deck that otherwise reads.
const char* const kGoodBdf =
    "GRID,1,,0.0,0.0,0.0\n"          // line 1
    "GRID,2,,1.0,0.0,0.0\n"          // line 2
    "MAT1,1,2.0+11,,0.3,7800.\n"     // line 3
    "PBAR,10,1,1.0-3,1.0-6,2.0-6,3.0-6\n"  // line 4
    "CBAR,100,10,1,2,0.0,0.0,1.0\n";       // line 5

TEST_F(FeDeck, NastranRefusesNamingFileLineCardAndField) {
  const std::string good = write("good.bdf", kGoodBdf);
  EXPECT_EQ(read_fe_deck(good, MeshFormat::Nastran).beams.size(), 1u);
  auto replace_line = [&](int line, const std::string& text) {
    std::string deck = kGoodBdf;
    size_t begin = 0;
    for (int l = 1; l < line; ++l) begin = deck.find('\n', begin) + 1;
    deck.replace(begin, deck.find('\n', begin) - begin, text);
    return deck;
  };
  struct Case {
    std::string deck;
    std::vector<std::string> expect;
  };
  const std::vector<Case> cases{
      {std::string(kGoodBdf) + "CELAS1,200,5,1,1\n", {"bad.bdf:6: CELAS1", "not supported", "never skipped"}},
      {std::string(kGoodBdf) + "CBUSH,201,5,1,2\n", {"bad.bdf:6: CBUSH", "not supported"}},
      {std::string(kGoodBdf) + "CTUBE,202,5,1,2\n", {"bad.bdf:6: CTUBE", "not supported", "PROD"}},
      {std::string(kGoodBdf) + "CROD,202,5,1,2\n", {"bad.bdf:6: CROD 202, field 3 (PID)",
                                                     "property 5 is not defined (expected PROD 5)"}},
      {std::string(kGoodBdf) + "CROD,202,10,1,2\n", {"bad.bdf:6: CROD 202, field 3 (PID)",
                                                      "property 10 is a PBAR; expected PROD"}},
      {std::string(kGoodBdf) + "CONROD,203,1,2,1,1.0-4,-1.0\n", {"bad.bdf:6: CONROD 203, field 7 (J)",
                                                                  "torsion constant >= 0"}},
      {std::string(kGoodBdf) + "CONROD,203,1,1,1,1.0-4\n", {"bad.bdf:6: CONROD 203, field 4 (G2)",
                                                             "same grid"}},
      {std::string(kGoodBdf) + "PARAM,WTMASS,0.00259\n", {"bad.bdf:6: PARAM", "WTMASS"}},
      {replace_line(2, "GRID,2,,1.2.3,0.0,0.0"), {"bad.bdf:2: GRID 2, field 4 (X1)", "expected a real number",
                                                  "'1.2.3'"}},
      {replace_line(5, "CBAR,100,99,1,2,0.0,0.0,1.0"), {"bad.bdf:5: CBAR 100, field 3 (PID)",
                                                        "property 99 is not defined"}},
      {replace_line(4, "PBAR,10,5,1.0-3,1.0-6,2.0-6,3.0-6"), {"bad.bdf:4: PBAR 10, field 3 (MID)",
                                                               "material 5 is not defined"}},
      {replace_line(2, "GRID,1,,1.0,0.0,0.0"), {"bad.bdf:2: GRID 1, field 2 (GRID id)", "duplicate GRID id 1",
                                                "bad.bdf:1"}},
      {replace_line(5, "CBAR,100,10,1,3,0.0,0.0,1.0"), {"bad.bdf:5: CBAR 100, field 5 (GB)", "GRID 3 is not defined"}},
      {replace_line(5, "CBAR,100,10,1,2,0.0,0.0,1.0\n+,1"), {"bad.bdf:6: CBAR 100, field 12 (PA)", "pin flags"}},
      {replace_line(5, "CBAR,100,10,1,2,0.0,0.0,1.0\n+,,,0.1"), {"bad.bdf:6: CBAR 100, field 14 (W1A)",
                                                                "offsets are not supported"}},
      {replace_line(3, "MAT1,1,2.0+11,,0.3"), {"bad.bdf:3: MAT1 1, field 6 (RHO)", "mass density"}},
      {replace_line(1, "+,1.0"), {"bad.bdf:1", "continuation line", "no card before it"}},
      {replace_line(1, "GRID\t1"), {"bad.bdf:1", "tab"}},
      {replace_line(1, "INCLUDE 'missing.bdf'"), {"bad.bdf:1: INCLUDE 'missing.bdf'", "missing.bdf"}},
      {replace_line(5, "CBAR,100,10,1,2,0.0,0.0,1.0,,,"), {"bad.bdf:5", "free-field line with 10 fields"}},
  };
  for (const auto& c : cases) {
    const std::string path = write("bad.bdf", c.deck);
    try {
      read_fe_deck(path, MeshFormat::Nastran);
      ADD_FAILURE() << "accepted:\n" << c.deck;
    } catch (const InputError& e) {
      for (const auto& s : c.expect) EXPECT_THAT(e.what(), HasSubstr(s)) << c.deck;
    }
  }
}

const char* const kGoodInp =
    "*NODE\n1, 0., 0., 0.\n2, 1., 0., 0.\n"                          // lines 1-3
    "*ELEMENT, TYPE=B31, ELSET=B\n1, 1, 2\n"                         // lines 4-5
    "*BEAM SECTION, ELSET=B, MATERIAL=M, SECTION=CIRC\n0.01\n"       // lines 6-7
    "*MATERIAL, NAME=M\n*ELASTIC\n2.0e11, 0.3\n*DENSITY\n7800.\n";  // lines 8-12

TEST_F(FeDeck, AbaqusRefusesNamingFileLineAndKeyword) {
  const std::string good = write("good.inp", kGoodInp);
  EXPECT_EQ(read_fe_deck(good, MeshFormat::Abaqus).beams.size(), 1u);
  struct Case {
    std::string deck;
    std::vector<std::string> expect;
  };
  std::string with_bad_node = kGoodInp;
  with_bad_node.replace(with_bad_node.find("1., 0., 0."), 10, "1.0x, 0., 0.");
  std::string duplicate_node = kGoodInp;
  duplicate_node.replace(duplicate_node.find("2, 1."), 5, "1, 1.");
  std::string solid = kGoodInp;
  solid.replace(solid.find("TYPE=B31"), 8, "TYPE=C3D8");
  std::string no_material = kGoodInp;
  no_material.replace(no_material.find("MATERIAL=M"), 10, "MATERIAL=X");
  std::string box = kGoodInp;
  box.replace(box.find("SECTION=CIRC"), 12, "SECTION=BOX");
  const std::vector<Case> cases{
      {std::string(kGoodInp) + "*BOUNDARY\n1, 1, 6\n", {"bad.inp:13: keyword *BOUNDARY is not supported",
                                                        "never skipped"}},
      {with_bad_node, {"bad.inp:3: *NODE: x (data field 2): expected a number, got '1.0x'"}},
      {duplicate_node, {"bad.inp:3: *NODE: duplicate node number 1"}},
      {solid, {"bad.inp:4: *ELEMENT: element TYPE=C3D8 is not supported"}},
      {no_material, {"bad.inp:6: *BEAM SECTION: material X is not defined"}},
      {box, {"bad.inp:7: *BEAM SECTION", "SECTION=BOX is not supported"}},
      {std::string(kGoodInp) + "*STEP\n*FREQUENCY\n", {"bad.inp:13: *STEP without *END STEP"}},
  };
  for (const auto& c : cases) {
    const std::string path = write("bad.inp", c.deck);
    try {
      read_fe_deck(path, MeshFormat::Abaqus);
      ADD_FAILURE() << "accepted:\n" << c.deck;
    } catch (const InputError& e) {
      for (const auto& s : c.expect) EXPECT_THAT(e.what(), HasSubstr(s)) << c.deck;
    }
  }
}

}  // namespace
}  // namespace fmbd::fem
