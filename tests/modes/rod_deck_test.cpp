// Rods read from a NASTRAN deck (CROD + PROD, and CONROD) give the modal
// data of the same bar built another way: a CBAR model whose bending is
// constrained out by SPCs (PBAR I1 = I2 = J / 2, so that the beam's polar
// inertia rho (I1 + I2) is the rod's rho J), through the same spec and mode
// set. The one difference is known in closed form: the beam's section also
// has inertia rho I about the axes normal to it, the rod's none, so I_q
// differs by rho L J / 2 (U - e e^T), e the bar's axis. The bar is oblique,
// its grids' CD system along it. The frequencies are also checked
// against the closed form of the discrete fixed-free chains, axial and
// torsional (tests/fem/rod_element_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <unistd.h>

#include "fem/assembly.hpp"
#include "modes/component_model.hpp"
#include "modes/component_spec.hpp"
#include "modes/mode_set.hpp"

namespace fmbd::modes {
namespace {

namespace fs = std::filesystem;
constexpr double kTolerance = 1e-10;  // same matrices through two element paths: round-off only
constexpr double kPi = std::numbers::pi;

constexpr int kElements = 20;
constexpr double kLength = 2.0, kE = 7.0e10, kNu = 0.33, kRho = 2700, kA = 3e-4, kJ = 1.4e-8;

std::string num(double v) {
  std::ostringstream os;
  os << std::setprecision(17) << v;
  std::string s = os.str();
  if (s.find_first_of(".eE") == std::string::npos) s += ".";
  return s;
}

enum class Deck { CrodProd, Conrod, ConstrainedCbar };

// The bar's axis, oblique so that element axes and the grids' CD system count,
// and a normal to it: CORD2R 1 has x along the bar, z along the normal.
const Eigen::Vector3d kAxis = Eigen::Vector3d(1, 2, 2) / 3.0, kNormal = Eigen::Vector3d(2, -2, 1) / 3.0;

// Free-field deck of the bar, GRID 1 at the root, every GRID's CD the bar's
// system; SPC1 100 keeps the tip-ward grids on the axis (rods: 23; beams:
// 2356, bending out).
void write_deck(const std::string& path, Deck deck) {
  std::ofstream out(path);
  out << "BEGIN BULK\nCORD2R,1,0,0.,0.,0.," << num(kNormal.x()) << "," << num(kNormal.y()) << ","
      << num(kNormal.z()) << ",\n," << num(kAxis.x()) << "," << num(kAxis.y()) << "," << num(kAxis.z()) << "\n";
  for (int j = 0; j <= kElements; ++j) {
    const Eigen::Vector3d x = kAxis * (kLength * j / kElements);
    out << "GRID," << j + 1 << ",," << num(x.x()) << "," << num(x.y()) << "," << num(x.z()) << ",1\n";
  }
  out << "MAT1,1," << num(kE) << ",," << num(kNu) << "," << num(kRho) << "\n";
  for (int j = 0; j < kElements; ++j) {
    if (deck == Deck::CrodProd) out << "CROD," << j + 1 << ",7," << j + 1 << "," << j + 2 << "\n";
    if (deck == Deck::Conrod)
      out << "CONROD," << j + 1 << "," << j + 1 << "," << j + 2 << ",1," << num(kA) << "," << num(kJ) << ",0.5\n";
    if (deck == Deck::ConstrainedCbar) out << "CBAR," << j + 1 << ",7," << j + 1 << "," << j + 2 << ",0.,1.,0.\n";
  }
  if (deck == Deck::CrodProd) out << "PROD,7,1," << num(kA) << "," << num(kJ) << ",0.25\n";  // C: not used
  if (deck == Deck::ConstrainedCbar)
    out << "PBAR,7,1," << num(kA) << "," << num(kJ / 2) << "," << num(kJ / 2) << "," << num(kJ) << "\n";
  out << "SPC1,100," << (deck == Deck::ConstrainedCbar ? "2356" : "23") << ",2,THRU," << kElements + 1 << "\n";
  out << "ENDDATA\n";
}

ModeSetResult run(const std::string& dir, Deck deck, const std::string& name) {
  const std::string bdf = dir + "/" + name + ".bdf", yaml = dir + "/" + name + ".yaml";
  write_deck(bdf, deck);
  std::ofstream(yaml) << "body: bar\nunits: SI\nmesh: " << name << ".bdf\nmass_matrix: consistent\ninterfaces:\n"
                      << "  - {name: E, node: 1, role: inboard}\n  - {name: W, node: " << kElements + 1
                      << ", role: outboard}\nmode_sets:\n  - {name: axial, boundary: {E: fixed}, spc: \"100\", "
                         "modes: 8}\n";
  const ComponentSpec spec = read_component_spec(yaml);
  const fem::Model model = build_component_model(spec);
  const fem::SystemMatrices KM = fem::assemble(model, spec.mass);
  return compute_mode_set(spec, model, KM, spec.mode_set("axial"));
}

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
}

// Mode signs are arbitrary: +1 or -1 per mode from the tip's axial motion and twist.
Eigen::VectorXd signs(const ModalData& d) {
  const Interface& w = d.interface("W");
  Eigen::VectorXd s(d.num_modes());
  for (int i = 0; i < d.num_modes(); ++i)
    s(i) = kAxis.dot(w.phi.row(i).transpose() + w.phi_rot.row(i).transpose()) > 0 ? 1.0 : -1.0;
  return s;
}

void expect_same(const ModalData& a, const ModalData& b, const Eigen::Matrix3d& I_q_difference) {
  ASSERT_EQ(a.num_modes(), b.num_modes());
  const int nm = a.num_modes();
  const Eigen::VectorXd s = signs(a).cwiseProduct(signs(b));
  const Eigen::MatrixXd S = s * s.transpose();
  EXPECT_LT(rel(a.frequency_hz, b.frequency_hz), kTolerance);
  EXPECT_NEAR(a.mass, b.mass, kTolerance * b.mass);
  EXPECT_LT((a.r_qc - b.r_qc).norm(), kTolerance * kLength);
  EXPECT_LT(rel(a.I_q, b.I_q + I_q_difference), kTolerance);
  EXPECT_LT(rel(a.modal_mass, S.cwiseProduct(b.modal_mass)), kTolerance);
  EXPECT_LT(rel(a.modal_stiffness, S.cwiseProduct(b.modal_stiffness)), kTolerance);
  EXPECT_LT(rel(a.alpha, s.asDiagonal() * b.alpha), kTolerance);
  EXPECT_LT(rel(a.h, s.asDiagonal() * b.h), kTolerance);
  for (const char* itf : {"E", "W"}) {
    EXPECT_LT((a.interface(itf).phi - s.asDiagonal() * b.interface(itf).phi).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((a.interface(itf).phi_rot - s.asDiagonal() * b.interface(itf).phi_rot).cwiseAbs().maxCoeff(), 1e-9);
  }
  double scale_M = 0, diff_M = 0, scale_Y = 0, diff_Y = 0, scale_P = 0, diff_P = 0;
  for (int i = 0; i < nm; ++i) {
    scale_M = std::max(scale_M, a.M[i].cwiseAbs().maxCoeff());
    diff_M = std::max(diff_M, (a.M[i] - s(i) * b.M[i]).cwiseAbs().maxCoeff());
    for (int k = 0; k < nm; ++k) {
      scale_Y = std::max(scale_Y, a.Y[i][k].cwiseAbs().maxCoeff());
      diff_Y = std::max(diff_Y, (a.Y[i][k] - S(i, k) * b.Y[i][k]).cwiseAbs().maxCoeff());
      scale_P = std::max(scale_P, a.P[i][k].cwiseAbs().maxCoeff());
      diff_P = std::max(diff_P, (a.P[i][k] - S(i, k) * b.P[i][k]).cwiseAbs().maxCoeff());
    }
  }
  std::cout << "frequencies " << rel(a.frequency_hz, b.frequency_hz) << ", I_q " << rel(a.I_q, b.I_q + I_q_difference)
            << ", alpha " << rel(a.alpha, s.asDiagonal() * b.alpha) << ", h " << rel(a.h, s.asDiagonal() * b.h)
            << ", M_i " << diff_M / scale_M << ", Y_ik " << diff_Y << " (largest " << scale_Y << ")" << ", P_ik " << diff_P / scale_P << ", "
            << a.geometric_stiffness.size() << " K_G cases\n";
  EXPECT_LE(diff_M, kTolerance * scale_M);
  EXPECT_LE(diff_Y, kTolerance * std::max(scale_Y, scale_M));  // Y vanishes: every mode moves along the bar
  EXPECT_LE(diff_P, kTolerance * scale_P);
  // K_G cases: some vanish to round-off (an angular acceleration about the bar
  // stresses it not), so the scale is the largest over all cases.
  ASSERT_EQ(a.geometric_stiffness.size(), b.geometric_stiffness.size());
  double scale_G = 0;
  for (const auto& c : a.geometric_stiffness) scale_G = std::max(scale_G, c.K.cwiseAbs().maxCoeff());
  for (size_t c = 0; c < a.geometric_stiffness.size(); ++c) {
    SCOPED_TRACE(a.geometric_stiffness[c].name);
    const Eigen::MatrixXd Kb = S.cwiseProduct(b.geometric_stiffness[c].K);
    EXPECT_LE((a.geometric_stiffness[c].K - Kb).cwiseAbs().maxCoeff(), kTolerance * scale_G);
  }
}

class RodDeck : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("fmbd_rod_deck_" + std::to_string(::getpid()))).string();
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

TEST_F(RodDeck, CrodAndConrodGiveTheModalDataOfTheConstrainedCbarAndTheClosedForm) {
  const ModeSetResult crod = run(dir_, Deck::CrodProd, "crod");
  const ModeSetResult conrod = run(dir_, Deck::Conrod, "conrod");
  const ModeSetResult cbar = run(dir_, Deck::ConstrainedCbar, "cbar");
  const ModalData& r = crod.data;
  ASSERT_EQ(r.num_modes(), 8);
  // Axial and torsional modes of the discrete fixed-free chain, interleaved.
  const double h = kLength / kElements, G = kE / (2 * (1 + kNu));
  std::vector<double> want;
  for (double c2 : {kE / kRho, G / kRho})
    for (int k = 1; k <= kElements; ++k) {
      const double phi = (2 * k - 1) * kPi / (2 * kElements);
      want.push_back(std::sqrt(c2 / (h * h) * 6 * (1 - std::cos(phi)) / (2 + std::cos(phi))) / (2 * kPi));
    }
  std::sort(want.begin(), want.end());
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(r.frequency_hz(i), want[i], kTolerance * want[i]) << "mode " << i;
  EXPECT_NEAR(r.mass, kRho * kA * kLength, 1e-12 * r.mass);
  // The rotations normal to the bar at the 20 tip-ward grids: no stiffness, eliminated and reported.
  bool noted = false;
  for (const auto& n : crod.report.notes) noted = noted || n.find("40 rotation DOFs") != std::string::npos;
  EXPECT_TRUE(noted);
  {
    SCOPED_TRACE("CONROD against CROD + PROD");
    expect_same(conrod.data, r, Eigen::Matrix3d::Zero());
  }
  {
    SCOPED_TRACE("constrained CBAR against CROD + PROD");
    const Eigen::Matrix3d extra =
        kRho * kLength * kJ / 2 * (Eigen::Matrix3d::Identity() - kAxis * kAxis.transpose());
    expect_same(cbar.data, r, extra);
  }
}

}  // namespace
}  // namespace fmbd::modes
