// Issue 17 item 1: the SRMS beam links written by a small converter (below,
// from our own gmsh-route models) as a NASTRAN deck (free field; PBAR from the
// section's numbers, or PBEAML TUBE from the tube's dimensions; CONM2, RBE2,
// SPC1, ASET1) and as an Abaqus deck (B31 with PIPE, MASS and ROTARYI, *RIGID
// BODY, NSETs), then read back through the spec: every mode set gives the same
// modal data as the gmsh route, to kTolerance in frequencies and in every
// dataset. Mode signs and degenerate pairs (the tube bends alike in y and z)
// are arbitrary, so each group of equal frequencies is first aligned by the
// orthogonal map (Procrustes, from the one-mode datasets) that takes the gmsh
// route's modes to the deck's; datasets with two mode indices transform with it
// on both sides. A constraint set of the deck (SPC1 / NSET, field `spc`) gives
// the same set as the interface boundary `fixed`.
#include <gmock/gmock.h>
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <sstream>
#include <unistd.h>

#include "core/errors.hpp"
#include "fem/assembly.hpp"
#include "modes/component_model.hpp"
#include "modes/component_spec.hpp"
#include "modes/mode_set.hpp"

namespace fmbd::modes {
namespace {

namespace fs = std::filesystem;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// Same model through two readers: equal to round-off, amplified by the eigen
// solution and the integrals' sums (seen: ~1e-13).
constexpr double kTolerance = 1e-10;
// Frequencies closer than this (relative) form one degenerate group.
constexpr double kDegenerate = 1e-6;

const std::string kDir = std::string(FMBD_SOURCE_DIR) + "/meshes/srms/";
// The boom tube of meshes/srms/srms_common.yaml, written out here (ft).
constexpr double kOuterDiameter = 13.0 / 12.0, kWall = 0.08 / 12.0;

std::string num(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  std::string s = os.str();
  if (s.find_first_of(".eE") == std::string::npos) s += ".";  // NASTRAN reals carry a point
  return s;
}

struct Route {
  ComponentSpec spec;
  fem::Model model;
};

Route gmsh_route(const std::string& path) {
  Route r{read_component_spec(path), {}};
  r.model = build_component_model(r.spec);
  return r;
}

int node_of(const Route& r, const fem::NodeRef& ref) {
  return ref.group.empty() ? r.model.node_index(ref.node_id) : r.model.node_set(ref.group).front();
}

// The converter: our model (its element sets, the spec's masses, the rigid
// links) as NASTRAN free-field bulk data. Set k is PID and MID 10 + k; beams
// are CBARs with PBAR (the section's numbers) or CBEAMs with PBEAML TUBE (the
// tube's dimensions); shells CQUAD4 / CTRIA3 with PSHELL.
void write_bdf(const Route& g, const std::string& path, bool pbeaml) {
  std::ofstream out(path);
  out << "$ " << g.spec.body << " written from the gmsh route\nSOL 103\nCEND\nBEGIN BULK\n";
  for (size_t k = 0; k < g.model.sets.size(); ++k) {
    const fem::ElementSet& set = g.model.sets[k];
    const int pid = 10 + static_cast<int>(k);
    out << "MAT1," << pid << "," << num(set.material.E) << ",," << num(set.material.nu) << ","
        << num(set.material.rho) << "\n";
    if (set.kind == fem::SetKind::Shell) {
      out << "PSHELL," << pid << "," << pid << "," << num(set.shell.thickness) << "," << pid << "\n";
    } else if (pbeaml) {
      out << "PBEAML," << pid << "," << pid << ",,TUBE\n+," << num(kOuterDiameter / 2) << ","
          << num(kOuterDiameter / 2 - kWall) << "\n";
    } else {
      const fem::BeamSection& s = set.beam;
      out << "PBAR," << pid << "," << pid << "," << num(s.A) << "," << num(s.Iz) << "," << num(s.Iy) << ","
          << num(s.J) << "\n+\n+," << num(s.ky) << "," << num(s.kz) << "\n";
    }
  }
  for (int n = 0; n < g.model.num_nodes(); ++n)
    out << "GRID," << g.model.node_tags[n] << ",," << num(g.model.nodes[n].x()) << "," << num(g.model.nodes[n].y())
        << "," << num(g.model.nodes[n].z()) << "\n";
  for (const auto& b : g.model.beams) {
    const Vec3 v = g.model.sets[b.set].beam.orientation;
    out << (pbeaml ? "CBEAM," : "CBAR,") << b.tag << "," << 10 + b.set << "," << g.model.node_tags[b.nodes[0]] << ","
        << g.model.node_tags[b.nodes[1]] << "," << num(v.x()) << "," << num(v.y()) << "," << num(v.z()) << "\n";
  }
  for (const auto& e : g.model.shells) {
    out << (e.num_nodes == 4 ? "CQUAD4," : "CTRIA3,") << e.tag << "," << 10 + e.set;
    for (int k = 0; k < e.num_nodes; ++k) out << "," << g.model.node_tags[e.nodes[k]];
    out << "\n";
  }
  long eid = 900000;
  for (const auto& m : g.spec.recipe.masses) {
    const Mat3& I = m.inertia;
    out << "CONM2," << ++eid << "," << g.model.node_tags[node_of(g, m.node)] << ",," << num(m.mass) << ","
        << num(m.offset.x()) << "," << num(m.offset.y()) << "," << num(m.offset.z()) << "\n+," << num(I(0, 0)) << ","
        << num(-I(1, 0)) << "," << num(I(1, 1)) << "," << num(-I(2, 0)) << "," << num(-I(2, 1)) << "," << num(I(2, 2))
        << "\n";
  }
  for (const auto& l : g.model.rigid_links) {  // 5 dependents on the first line, 8 on each continuation
    out << "RBE2," << ++eid << "," << g.model.node_tags[l.reference] << ",123456";
    for (size_t k = 0; k < l.dependents.size(); ++k)
      out << (k >= 5 && (k - 5) % 8 == 0 ? "\n+," : ",") << g.model.node_tags[l.dependents[k]];
    out << "\n";
  }
  out << "SPC1,100,123456," << g.model.node_tags[interface_node(g.model, g.spec.inboard())] << "\nASET1,123456";
  for (const auto& i : g.spec.interfaces) out << "," << g.model.node_tags[interface_node(g.model, i)];
  out << "\nENDDATA\n";
}

// The same model as Abaqus input: B31 / PIPE or S4 / S3 / *SHELL SECTION per
// set, MASS + ROTARYI elements, *RIGID BODY, an NSET per interface.
void write_inp(const Route& g, const std::string& path) {
  std::ofstream out(path);
  out << "*HEADING\n" << g.spec.body << " written from the gmsh route\n** a comment\n*NODE, NSET=NALL\n";
  for (int n = 0; n < g.model.num_nodes(); ++n)
    out << g.model.node_tags[n] << ", " << num(g.model.nodes[n].x()) << ", " << num(g.model.nodes[n].y()) << ", "
        << num(g.model.nodes[n].z()) << "\n";
  for (size_t k = 0; k < g.model.sets.size(); ++k) {
    const fem::ElementSet& set = g.model.sets[k];
    if (set.kind == fem::SetKind::Beam) {
      out << "*ELEMENT, TYPE=B31, ELSET=SET" << k << "\n";
      for (const auto& b : g.model.beams)
        if (b.set == static_cast<int>(k))
          out << b.tag << ", " << g.model.node_tags[b.nodes[0]] << ", " << g.model.node_tags[b.nodes[1]] << "\n";
      const Vec3 v = set.beam.orientation;
      out << "*BEAM SECTION, ELSET=SET" << k << ", MATERIAL=MAT" << k << ", SECTION=PIPE\n"
          << num(kOuterDiameter / 2) << ", " << num(kWall) << "\n"
          << num(v.x()) << ", " << num(v.y()) << ", " << num(v.z()) << "\n";
    } else {
      for (int nn : {4, 3}) {
        out << "*ELEMENT, TYPE=" << (nn == 4 ? "S4" : "S3") << ", ELSET=SET" << k << "\n";
        for (const auto& e : g.model.shells) {
          if (e.set != static_cast<int>(k) || e.num_nodes != nn) continue;
          out << e.tag;
          for (int a = 0; a < nn; ++a) out << ", " << g.model.node_tags[e.nodes[a]];
          out << "\n";
        }
      }
      out << "*SHELL SECTION, ELSET=SET" << k << ", MATERIAL=MAT" << k << "\n" << num(set.shell.thickness) << "\n";
    }
    out << "*MATERIAL, NAME=MAT" << k << "\n*ELASTIC\n" << num(set.material.E) << ", " << num(set.material.nu)
        << "\n*DENSITY\n" << num(set.material.rho) << "\n";
  }
  long eid = 900000;
  int k = 0;
  for (const auto& m : g.spec.recipe.masses) {
    EXPECT_EQ(m.offset.norm(), 0.0) << "the converter writes masses at their node";
    const long node = g.model.node_tags[node_of(g, m.node)];
    ++k;
    out << "*ELEMENT, TYPE=MASS, ELSET=M" << k << "\n" << ++eid << ", " << node << "\n";
    out << "*ELEMENT, TYPE=ROTARYI, ELSET=R" << k << "\n" << ++eid << ", " << node << "\n";
    out << "*MASS, ELSET=M" << k << "\n" << num(m.mass) << "\n*ROTARY INERTIA, ELSET=R" << k << "\n";
    const Mat3& I = m.inertia;
    out << num(I(0, 0)) << ", " << num(I(1, 1)) << ", " << num(I(2, 2)) << ", " << num(I(0, 1)) << ", "
        << num(I(0, 2)) << ", " << num(I(1, 2)) << "\n";
  }
  for (const auto& i : g.spec.interfaces)
    out << "*NSET, NSET=" << i.name << "\n" << g.model.node_tags[interface_node(g.model, i)] << "\n";
  k = 0;
  for (const auto& l : g.model.rigid_links) {  // 8 ids a line, each but the last ending with a comma
    out << "*NSET, NSET=DEP" << ++k << "\n";
    for (size_t d = 0; d < l.dependents.size(); ++d)
      out << g.model.node_tags[l.dependents[d]] << (d + 1 == l.dependents.size() ? "\n" : d % 8 == 7 ? ",\n" : ", ");
    out << "*RIGID BODY, REF NODE=" << g.model.node_tags[l.reference] << ", TIE NSET=DEP" << k << "\n";
  }
  out << "*STEP\n*FREQUENCY\n10\n*BOUNDARY\nE, 1, 6\n*END STEP\n";
}

// The deck's spec: the interfaces by deck node (id for NASTRAN, NSET for Abaqus) and `sets`.
std::string write_spec(const Route& g, const std::string& dir, const std::string& deck, bool by_nset,
                       const std::string& sets) {
  const std::string path = dir + "/" + g.spec.body + "_" + fs::path(deck).extension().string().substr(1) + ".yaml";
  std::ofstream out(path);
  out << "body: " << g.spec.body << "\nunits: " << g.spec.units << "\nmesh: " << deck << "\ninterfaces:\n";
  for (const auto& i : g.spec.interfaces) {
    out << "  - {name: " << i.name << ", node: ";
    if (by_nset) out << i.name;
    else out << g.model.node_tags[interface_node(g.model, i)];
    out << ", role: " << i.role << "}\n";
  }
  out << "mode_sets:\n" << sets;
  return path;
}

ModalData compute(const Route& r, const std::string& set) {
  const fem::SystemMatrices KM = fem::assemble(r.model, r.spec.mass);
  return compute_mode_set(r.spec, r.model, KM, r.spec.mode_set(set)).data;
}

// One row of features per mode: the datasets with one mode index.
MatrixXd features(const ModalData& d) {
  const int nm = d.num_modes();
  const int nf = 15 + 6 * static_cast<int>(d.interfaces.size());
  MatrixXd F(nm, nf);
  for (int i = 0; i < nm; ++i) {
    F.block(i, 0, 1, 3) = d.alpha.row(i);
    F.block(i, 3, 1, 3) = d.h.row(i);
    for (int a = 0; a < 9; ++a) F(i, 6 + a) = d.M[i](a / 3, a % 3);
    for (size_t k = 0; k < d.interfaces.size(); ++k) {
      F.block(i, 15 + 6 * k, 1, 3) = d.interfaces[k].phi.row(i);
      F.block(i, 18 + 6 * k, 1, 3) = d.interfaces[k].phi_rot.row(i);
    }
  }
  return F;
}

// Q (block diagonal over groups of equal frequency, orthogonal): mode k of b = sum_i Q_ik mode i of a.
MatrixXd alignment(const ModalData& a, const ModalData& b) {
  const int nm = a.num_modes();
  const MatrixXd Fa = features(a), Fb = features(b);
  MatrixXd Q = MatrixXd::Zero(nm, nm);
  for (int i = 0; i < nm;) {
    int j = i + 1;
    while (j < nm && std::abs(a.frequency_hz(j) - a.frequency_hz(i)) <= kDegenerate * std::abs(a.frequency_hz(j))) ++j;
    const int g = j - i;
    // min ||Q^T Fa - Fb|| over orthogonal Q: Fb Fa^T = U S V^T, Q = V U^T.
    Eigen::JacobiSVD<MatrixXd> svd(Fb.middleRows(i, g) * Fa.middleRows(i, g).transpose(),
                                   Eigen::ComputeFullU | Eigen::ComputeFullV);
    Q.block(i, i, g, g) = svd.matrixV() * svd.matrixU().transpose();
    i = j;
  }
  return Q;
}

// Largest relative difference seen and the degenerate or sign-flipped groups
// aligned, printed per deck (the figures the README quotes).
double g_worst = 0;
int g_rotated = 0;

void expect_close(const std::string& what, const MatrixXd& got, const MatrixXd& want) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  const double scale = std::max(want.norm(), 1e-300);
  g_worst = std::max(g_worst, (got - want).norm() / scale);
  EXPECT_LE((got - want).norm(), kTolerance * scale) << what << ": relative difference " << (got - want).norm() / scale;
}

// `a`'s data in the modes Q^T: mode k becomes sum_i Q_ik (mode i of a). The
// datasets with one mode index transform with Q on one side, those with two on both.
ModalData rotated(const ModalData& a, const MatrixXd& Q) {
  const int nm = a.num_modes();
  ModalData r = a;
  auto two = [&](const MatrixXd& X) -> MatrixXd { return Q.transpose() * X * Q; };
  r.modal_mass = two(a.modal_mass);
  r.modal_stiffness = two(a.modal_stiffness);
  r.modal_damping = two(a.modal_damping);
  r.alpha = Q.transpose() * a.alpha;
  r.h = Q.transpose() * a.h;
  for (int k = 0; k < nm; ++k) {
    r.M[k].setZero();
    for (int i = 0; i < nm; ++i) r.M[k] += Q(i, k) * a.M[i];
  }
  for (int k = 0; k < nm; ++k)
    for (int l = 0; l < nm; ++l) {
      r.Y[k][l].setZero();
      r.P[k][l].setZero();
      for (int i = 0; i < nm; ++i)
        for (int j = 0; j < nm; ++j) {
          r.Y[k][l] += Q(i, k) * Q(j, l) * a.Y[i][j];
          r.P[k][l] += Q(i, k) * Q(j, l) * a.P[i][j];
        }
    }
  for (auto& i : r.interfaces) {
    i.phi = Q.transpose() * i.phi;
    i.phi_rot = Q.transpose() * i.phi_rot;
  }
  for (auto& g : r.geometric_stiffness) g.K = two(g.K);
  return r;
}

// Every dataset of `b` against `a` taken to b's modes by the alignment.
void expect_same_modal_data(const ModalData& a0, const ModalData& b) {
  ASSERT_EQ(a0.num_modes(), b.num_modes());
  ASSERT_GT(a0.num_modes(), 0);
  const int nm = a0.num_modes();
  for (int i = 0; i < nm; ++i) {
    EXPECT_LE(std::abs(a0.frequency_hz(i) - b.frequency_hz(i)), kTolerance * std::abs(b.frequency_hz(i)))
        << "mode " << i + 1 << ": " << a0.frequency_hz(i) << " Hz vs " << b.frequency_hz(i) << " Hz";
    g_worst = std::max(g_worst, std::abs(a0.frequency_hz(i) - b.frequency_hz(i)) / std::abs(b.frequency_hz(i)));
  }
  const MatrixXd Q = alignment(a0, b);
  for (int i = 0; i < nm; ++i) g_rotated += Q(i, i) < 1 - 1e-9;
  EXPECT_LE((Q.transpose() * Q - MatrixXd::Identity(nm, nm)).norm(), 1e-12);
  const ModalData a = rotated(a0, Q);
  expect_close("mass", MatrixXd::Constant(1, 1, a.mass), MatrixXd::Constant(1, 1, b.mass));
  expect_close("r_qc", a.r_qc, b.r_qc);
  expect_close("I_q", a.I_q, b.I_q);
  expect_close("modal_mass", a.modal_mass, b.modal_mass);
  expect_close("modal_stiffness", a.modal_stiffness, b.modal_stiffness);
  expect_close("modal_damping", a.modal_damping, b.modal_damping);
  expect_close("alpha", a.alpha, b.alpha);
  expect_close("h", a.h, b.h);
  auto stack = [&](const ModalData& d, int c, int which) {  // M (0), Y (1), P (2) component c as a matrix
    MatrixXd X = MatrixXd::Zero(nm, which == 0 ? 1 : nm);
    for (int i = 0; i < nm; ++i)
      for (int k = 0; k < X.cols(); ++k)
        X(i, k) = which == 0 ? d.M[i](c / 3, c % 3) : which == 1 ? d.Y[i][k](c) : d.P[i][k](c / 3, c % 3);
    return X;
  };
  for (int c = 0; c < 9; ++c) expect_close("M", stack(a, c, 0), stack(b, c, 0));
  for (int c = 0; c < 3; ++c) expect_close("Y", stack(a, c, 1), stack(b, c, 1));
  for (int c = 0; c < 9; ++c) expect_close("P", stack(a, c, 2), stack(b, c, 2));
  ASSERT_EQ(a.interfaces.size(), b.interfaces.size());
  for (size_t k = 0; k < a.interfaces.size(); ++k) {
    EXPECT_EQ(a.interfaces[k].name, b.interfaces[k].name);
    expect_close("interface " + a.interfaces[k].name + " phi", a.interfaces[k].phi, b.interfaces[k].phi);
    expect_close("interface " + a.interfaces[k].name + " phi_rot", a.interfaces[k].phi_rot, b.interfaces[k].phi_rot);
  }
  // The boundary records (an interface clamped by `spc` is recorded fixed, as `boundary: fixed` is).
  ASSERT_EQ(a.boundary.size(), b.boundary.size());
  for (size_t k = 0; k < a.boundary.size(); ++k) {
    EXPECT_EQ(a.boundary[k].interface, b.boundary[k].interface);
    EXPECT_EQ(a.boundary[k].condition, b.boundary[k].condition) << a.boundary[k].interface;
    EXPECT_EQ(a.boundary[k].free_translations.size(), b.boundary[k].free_translations.size());
    EXPECT_EQ(a.boundary[k].free_rotations.size(), b.boundary[k].free_rotations.size());
    expect_close("augmentation at " + a.boundary[k].interface, a.boundary[k].augmentation, b.boundary[k].augmentation);
  }
  ASSERT_EQ(a.geometric_stiffness.size(), b.geometric_stiffness.size());
  for (size_t k = 0; k < a.geometric_stiffness.size(); ++k) {
    EXPECT_EQ(a.geometric_stiffness[k].name, b.geometric_stiffness[k].name);
    expect_close("geometric stiffness " + a.geometric_stiffness[k].name, a.geometric_stiffness[k].K,
                 b.geometric_stiffness[k].K);
  }
}

class FeImportRoundTrip : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("fmbd_fe_import_" + std::to_string(getpid()))).string();
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

const char* const kLowerSets =
    "  - {name: fixed, boundary: {E: fixed}, cutoff_hz: 1000}\n"
    "  - {name: fixed-spc, spc: SPCNAME, cutoff_hz: 1000}\n"
    "  - {name: fixed-augmented, boundary: {E: fixed}, cutoff_hz: 1000,\n"
    "     augmentation: {W: {mass: 100.0, inertia: [100.0, 100.0, 100.0], offset: [1.5, 0.0, 0.0]}}}\n"
    "  - {name: craig-bampton-100, boundary: {E: fixed}, craig_bampton: {W: all}, cutoff_hz: 100}\n";
const char* const kUpperSets =
    "  - {name: free-free, cutoff_hz: 1000}\n"
    "  - {name: residual-100, residual_flexibility: [E], cutoff_hz: 100}\n";

std::string with_spc(const std::string& sets, const std::string& name) {
  std::string s = sets;
  const size_t at = s.find("SPCNAME");
  if (at != std::string::npos) s.replace(at, 7, name);
  return s;
}

void check_link(const std::string& dir, const std::string& file, const std::string& sets,
                const std::vector<std::pair<std::string, std::string>>& compare) {
  const Route g = gmsh_route(file);
  // The converter writes the tube by its dimensions: they are this model's section.
  const fem::BeamSection tube = fem::BeamSection::circular_tube(kOuterDiameter, kWall, g.model.sets[0].material.nu);
  if (g.model.sets[0].kind == fem::SetKind::Beam) {
    ASSERT_NEAR(tube.A, g.model.sets[0].beam.A, 1e-15 * tube.A);
    ASSERT_NEAR(tube.Iy, g.model.sets[0].beam.Iy, 1e-15 * tube.Iy);
    ASSERT_NEAR(tube.ky, g.model.sets[0].beam.ky, 1e-15);
  }

  struct Deck {
    std::string name;
    bool pbeaml, abaqus;
  };
  for (const Deck& d : {Deck{g.spec.body + ".bdf", false, false}, Deck{g.spec.body + "_pbeaml.dat", true, false},
                        Deck{g.spec.body + ".inp", false, true}}) {
    SCOPED_TRACE(d.name);
    if (d.pbeaml && g.model.beams.empty()) continue;  // the same deck as the PBAR one
    if (d.abaqus) write_inp(g, dir + "/" + d.name);
    else write_bdf(g, dir + "/" + d.name, d.pbeaml);
    const std::string spec_path =
        write_spec(g, dir, d.name, d.abaqus, with_spc(sets, d.abaqus ? g.spec.inboard().name : "\"100\""));
    const ComponentSpec spec = read_component_spec(spec_path);
    EXPECT_EQ(spec.mesh_format, d.abaqus ? fem::MeshFormat::Abaqus : fem::MeshFormat::Nastran);
    const Route r{spec, build_component_model(spec)};
    EXPECT_EQ(r.model.num_nodes(), g.model.num_nodes());
    EXPECT_EQ(r.model.beams.size(), g.model.beams.size());
    EXPECT_EQ(r.model.shells.size(), g.model.shells.size());
    EXPECT_EQ(r.model.rigid_links.size(), g.model.rigid_links.size());
    g_worst = 0;
    g_rotated = 0;
    int modes = 0;
    for (const auto& [gmsh_set, deck_set] : compare) {
      SCOPED_TRACE("mode set " + deck_set + " against the gmsh route's " + gmsh_set);
      const ModalData a = compute(g, gmsh_set), b = compute(r, deck_set);
      modes += b.num_modes();
      expect_same_modal_data(a, b);
    }
    std::cout << d.name << ": " << compare.size() << " mode sets, " << modes << " modes, largest relative difference "
              << g_worst << ", " << g_rotated << " modes re-aligned (sign or degenerate pair)\n";
  }
}

TEST_F(FeImportRoundTrip, LowerArmBeamAsBdfPbeamlAndInpGivesTheGmshRoutesModalData) {
  check_link(dir_, kDir + "lower_arm_beam.yaml", kLowerSets,
             {{"fixed", "fixed"}, {"fixed", "fixed-spc"}, {"fixed-augmented", "fixed-augmented"},
              {"craig-bampton-100", "craig-bampton-100"}});
}

TEST_F(FeImportRoundTrip, UpperArmBeamAsBdfPbeamlAndInpGivesTheGmshRoutesModalData) {
  check_link(dir_, kDir + "upper_arm_beam.yaml", kUpperSets, {{"free-free", "free-free"}, {"residual-100", "residual-100"}});
}

// The shell link: meshes/srms/lower_arm_shell.geo at a coarse mesh (8 around,
// 12 along: the test's speed), the shipped spec's numbers; CQUAD4 / S4 shells and
// the two ring RBE2s with continuation lines (8 ring nodes each).
TEST_F(FeImportRoundTrip, LowerArmShellAsBdfAndInpGivesTheGmshRoutesModalData) {
  const std::string spec = dir_ + "/lower_arm_shell.yaml";
  std::ofstream(spec) << "body: lower_arm\nunits: slug-ft-s\nmesh: " << kDir << "lower_arm_shell.geo\n"
                      << "mesh_options: {parameters: {outer_diameter: " << num(kOuterDiameter) << ", wall: "
                      << num(kWall) << ", n_around: 8, n_along_lower: 12}}\n"
                      << "materials: {boom: {E: 2.506e9, nu: 0.3, density: 3.221}}\n"
                      << "sets: {boom: {material: boom, shell: {thickness: " << num(kWall) << "}}}\n"
                      << "masses: [{name: wrist, node: W, mass: 10.0, inertia: [1.2, 1.2, 1.2]}]\n"
                      << "rigid_links:\n  - {name: elbow ring, reference: E, nodes: ring_inboard}\n"
                      << "  - {name: wrist ring, reference: W, nodes: ring_outboard}\n"
                      << "interfaces:\n  - {name: E, node: E, role: inboard, joint: {type: fixed}}\n"
                      << "  - {name: W, node: W, role: outboard}\nmode_sets:\n"
                      << "  - {name: fixed, boundary: {E: fixed}, cutoff_hz: 300}\n"
                      << "  - {name: fixed-augmented, boundary: {E: fixed}, cutoff_hz: 300,\n"
                      << "     augmentation: {W: {mass: 100.0, inertia: [100.0, 100.0, 100.0], offset: [1.5, 0.0, 0.0]}}}\n";
  const std::string sets =
      "  - {name: fixed, boundary: {E: fixed}, cutoff_hz: 300}\n"
      "  - {name: fixed-spc, spc: SPCNAME, cutoff_hz: 300}\n"
      "  - {name: fixed-augmented, boundary: {E: fixed}, cutoff_hz: 300,\n"
      "     augmentation: {W: {mass: 100.0, inertia: [100.0, 100.0, 100.0], offset: [1.5, 0.0, 0.0]}}}\n";
  check_link(dir_, spec, sets, {{"fixed", "fixed"}, {"fixed", "fixed-spc"}, {"fixed-augmented", "fixed-augmented"}});
}

// The spec against the deck: what it may not give, and references it must get right.
TEST_F(FeImportRoundTrip, SpecRefusesWhatTheDeckOwnsAndReferencesTheDeckLacks) {
  const Route g = gmsh_route(kDir + "lower_arm_beam.yaml");
  write_bdf(g, dir_ + "/arm.bdf", false);
  const long e = g.model.node_tags[interface_node(g.model, g.spec.inboard())];
  auto spec = [&](const std::string& extra, const std::string& interfaces, const std::string& sets) {
    std::ofstream(dir_ + "/arm.yaml") << "body: arm\nunits: SI\nmesh: arm.bdf\n" << extra << "interfaces:\n"
                                      << interfaces << "mode_sets:\n" << sets;
    return dir_ + "/arm.yaml";
  };
  const std::string ifs = "  - {name: E, node: " + std::to_string(e) + ", role: inboard}\n  - {name: W, node: " +
                          std::to_string(g.model.node_tags[interface_node(g.model, g.spec.interfaces[1])]) +
                          ", role: outboard}\n";
  const std::string fixed = "  - {name: fixed, boundary: {E: fixed}, modes: 2}\n";
  auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(message([&] { read_component_spec(spec("materials: {m: {E: 1, nu: 0.3, density: 1}}\n", ifs, fixed)); }),
              ::testing::HasSubstr("arm.yaml:4: materials: the deck"));
  EXPECT_THAT(message([&] { read_component_spec(spec("mesh_options: {element_size: 0.1}\n", ifs, fixed)); }),
              ::testing::HasSubstr("expected no 'mesh_options'"));
  EXPECT_THAT(message([&] { build_component_model(read_component_spec(spec("", ifs, "  - {name: s, spc: \"7\", modes: 2}\n"))); }),
              ::testing::AllOf(::testing::HasSubstr("spc '7' is not a constraint set"), ::testing::HasSubstr("100")));
  EXPECT_THAT(message([&] {
                build_component_model(read_component_spec(
                    spec("", "  - {name: E, node: " + std::to_string(e) + ", role: inboard}\n", fixed)));
              }),
              ::testing::HasSubstr("expected the interfaces to be exactly these grids"));
  EXPECT_THAT(message([&] {
                build_component_model(read_component_spec(spec("", "  - {name: E, node: 77777, role: inboard}\n", fixed)));
              }),
              ::testing::HasSubstr("arm.yaml:5: interface 'E': node id 77777 is not a node of the deck"));
  // The format by name, whatever the extension.
  fs::copy_file(dir_ + "/arm.bdf", dir_ + "/arm.deck");
  std::ofstream(dir_ + "/named.yaml") << "body: arm\nunits: SI\nmesh: {file: arm.deck, format: nastran}\ninterfaces:\n"
                                      << ifs << "mode_sets:\n" << fixed;
  const ComponentSpec named = read_component_spec(dir_ + "/named.yaml");
  EXPECT_EQ(named.mesh_format, fem::MeshFormat::Nastran);
  EXPECT_EQ(build_component_model(named).beams.size(), g.model.beams.size());
  std::ofstream(dir_ + "/unknown.yaml") << "body: arm\nunits: SI\nmesh: {file: arm.deck, format: ansys}\n";
  EXPECT_THAT(message([&] { read_component_spec(dir_ + "/unknown.yaml"); }),
              ::testing::HasSubstr("unknown.yaml:3: mesh: mesh format 'ansys' is not known"));
  std::ofstream(dir_ + "/gmsh.yaml") << "body: b\nunits: SI\nmesh: x.geo\nmaterials: {m: {E: 1, nu: 0.3, density: 1}}\n"
                                        "sets: {b: {material: m, beam: {A: 1, Iy: 1, Iz: 1, J: 1}}}\n"
                                        "interfaces: [{name: q, node: 1, role: inboard}]\n"
                                        "mode_sets: [{name: s, spc: \"1\", modes: 2}]\n";
  EXPECT_THAT(message([&] { read_component_spec(dir_ + "/gmsh.yaml"); }),
              ::testing::HasSubstr("gmsh.yaml:7: mode set 's'.spc: constraint sets come from a NASTRAN or Abaqus deck"));
}

// The comparison itself: data taken to other modes by a known orthogonal map
// (every sign flipped, the first pair of equal frequencies rotated by 30 deg)
// compare equal after the alignment, which recovers the map; a change of one
// dataset by 1e-8 is caught.
TEST(FeImportComparison, AlignsSignsAndDegeneratePairsAndCatchesADifference) {
  const Route g = gmsh_route(kDir + "lower_arm_beam.yaml");
  const ModalData a = compute(g, "fixed");
  const int nm = a.num_modes();
  MatrixXd Q0 = -MatrixXd::Identity(nm, nm);
  int pair = -1;
  for (int i = 0; i + 1 < nm && pair < 0; ++i)
    if (std::abs(a.frequency_hz(i + 1) - a.frequency_hz(i)) <= kDegenerate * a.frequency_hz(i)) pair = i;
  ASSERT_GE(pair, 0) << "the tube's bending modes come in pairs of equal frequency";
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  Q0.block(pair, pair, 2, 2) << c, -s, s, c;
  const ModalData b = rotated(a, Q0);
  expect_same_modal_data(a, b);
  EXPECT_LT((alignment(a, b) - Q0).norm(), 1e-9);
  ModalData changed = b;
  changed.P[1][2](0, 1) *= 1 + 1e-8;
  changed.P[1][2](0, 1) += 1e-8 * changed.P[0][0].norm();
  EXPECT_NONFATAL_FAILURE(expect_same_modal_data(a, changed), "P: relative difference");
}

}  // namespace
}  // namespace fmbd::modes
