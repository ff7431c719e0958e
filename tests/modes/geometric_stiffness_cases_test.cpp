// Modal geometric stiffness of the unit load cases
// (modes/geometric_stiffness_cases.hpp) against closed forms for a uniform beam
// along +x (rho A = 1, L = 1, E Iz = 1, E Iy = 4;
// tests/modes/uniform_beam.hpp):
//   K_ik = int_0^1 N(x) phi_i'(x) phi_k'(x) dx  for two bending modes of one
//   plane (0 across planes), with the axial force N(x) of the unit load:
//     cantilever clamped at x = 0:  omega_zz (body force (x, y, 0)) N = (1 -
//     x^2)/2,
//       accel_x (body force -e_x) N = -(1 - x), tip:force_x N = 1;
//     free-free, omega_zz relieved (= spun about the centre) N = x (1 - x) / 2;
//   and the closed-form Euler-Bernoulli modes (cantilever: paper Eqs. 29-30;
//   free-free: roots of cos l cosh l = 1). Mode signs fixed by the tip value.
// Expected signs: tension (tip force +x, omega_zz) stiffens, K positive
// definite; accel_x = +1 compresses the cantilever, K negative definite.
// Identities: the free-free acceleration cases vanish after inertia relief;
// the file round trip keeps every case; the reader's and writer's messages.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "fem/assembly.hpp"
#include "core/errors.hpp"
#include "core/hdf5_io.hpp"
#include "modes/mode_set.hpp"
#include "uniform_beam.hpp"

namespace fmbd::modes {
namespace {

using namespace uniform_beam;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

// FE (200 cubic elements, piecewise-constant N of the two-node bar) against
// Euler-Bernoulli closed forms: the N of each element is the mean of the exact
// one, an O(h^2) = 1e-5 error; the rotary inertia of the FE mass moves the
// modes by ~1e-6. Relative to the largest entry.
constexpr double kClosedFormTol = 1e-4;
constexpr double kReliefTol = 1e-9;  // rigid accelerations of a free-free body, relative to omega_zz
constexpr int kElements = 200;
constexpr int kModes = 6;  // xy 1-4 and xz 1-2: bending modes only

const GeometricStiffnessCase& find_case(const ModalData& d, const std::string& name) {
  for (const auto& c : d.geometric_stiffness)
    if (c.name == name) return c;
  ADD_FAILURE() << "no case " << name;
  static const GeometricStiffnessCase none;
  return none;
}

// -------------------------------------------------------- closed-form modes

/// Mass-normalised free-free mode n (n = 1, 2, ...) of the unit beam; d = 0
/// value, 1 slope. Roots of cos l cosh l = 1 bisected near (n + 1/2) pi.
double free_lambda(int n) {
  auto f = [](double l) { return std::cos(l) - 1 / std::cosh(l); };
  double lo = (n + 0.5) * M_PI - 0.5, hi = (n + 0.5) * M_PI + 0.5;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if ((f(mid) < 0) == (f(lo) < 0))
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}
double free_shape(int n, double x, int d) {
  const double l = free_lambda(n);
  const double s = (std::cosh(l) - std::cos(l)) / (std::sinh(l) - std::sin(l));
  const double z = l * x;
  if (d == 0) return std::cosh(z) + std::cos(z) - s * (std::sinh(z) + std::sin(z));
  return l * (std::sinh(z) - std::sin(z) - s * (std::cosh(z) + std::cos(z)));
}
double free_psi(int n, double x, int d) {
  static std::vector<double> norms;
  if (norms.size() < static_cast<std::size_t>(n)) norms.resize(n, 0.0);
  if (norms[n - 1] == 0)
    norms[n - 1] = std::sqrt(integrate([&](double s) { return std::pow(free_shape(n, s, 0), 2); }));
  return free_shape(n, x, d) / norms[n - 1];
}

using Shape = std::function<double(int n, double x, int d)>;

// The closed-form K in the FE mode basis: each FE mode i is bending mode n_i
// of its plane, sign fixed by its tip translation against psi_n(1).
Eigen::MatrixXd closed_form(const ModalData& d, const Shape& psi, const std::function<double(double)>& N) {
  const int nm = d.num_modes();
  const Interface& tip = d.interface("tip");
  std::vector<int> plane(nm), order(nm);
  std::vector<double> sign(nm);
  int count[2] = {0, 0};
  for (int i = 0; i < nm; ++i) {
    const Kind k = tip_kind(d, i);
    EXPECT_TRUE(k == Kind::BendXY || k == Kind::BendXZ) << "mode " << i;
    plane[i] = k == Kind::BendXY ? 0 : 1;
    order[i] = ++count[plane[i]];
    sign[i] = (tip.phi(i, 1 + plane[i]) > 0) == (psi(order[i], 1.0, 0) > 0) ? 1.0 : -1.0;
  }
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nm, nm);
  for (int i = 0; i < nm; ++i)
    for (int k = 0; k < nm; ++k) {
      if (plane[i] != plane[k]) continue;
      K(i, k) = sign[i] * sign[k] *
                integrate([&](double x) { return N(x) * psi(order[i], x, 1) * psi(order[k], x, 1); }, 256);
    }
  return K;
}

double rel_error(const Eigen::MatrixXd& fe, const Eigen::MatrixXd& exact) {
  return (fe - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
}

ModeSetResult solve_set(const ModeSetSpec& set, const JointSpec& joint) {
  const fem::Model model = straight_beam(kElements);
  ComponentSpec spec = beam_spec(kElements + 1, joint);
  spec.mode_sets = {set};
  return compute_mode_set(spec, model, fem::assemble(model), set);
}

JointSpec locked() {
  JointSpec j;
  j.type = "fixed";
  return j;
}

JointSpec free_joint() {
  JointSpec j;
  j.type = "free";
  return j;
}

const ModeSetResult& cantilever() {
  static const ModeSetResult r = solve_set(mode_set("clamped", kModes, {{"root", fixed()}}), locked());
  return r;
}

const ModeSetResult& free_free() {
  static const ModeSetResult r = solve_set(mode_set("free", kModes, {}), free_joint());
  return r;
}

// -------------------------------------------------------- cantilever

TEST(GeometricStiffnessCases, CantileverCaseListAndRelief) {
  const ModalData& d = cantilever().data;
  std::vector<std::string> names;
  for (const auto& c : d.geometric_stiffness) names.push_back(c.name);
  // 6 + 3 + 3 inertial, 6 at the free tip, none at the clamped root.
  const std::vector<std::string> expected{"omega_xx",     "omega_yy",     "omega_zz",    "omega_xy",    "omega_yz",
                                          "omega_xz",     "alpha_x",      "alpha_y",     "alpha_z",     "accel_x",
                                          "accel_y",      "accel_z",      "tip:force_x", "tip:force_y", "tip:force_z",
                                          "tip:moment_x", "tip:moment_y", "tip:moment_z"};
  EXPECT_EQ(names, expected);
  EXPECT_THAT(d.geometric_stiffness_relief, HasSubstr("none"));
  EXPECT_EQ(cantilever().report.geometric_stiffness_cases, 18);
}

void expect_definite(const Eigen::MatrixXd& K, double sign, const std::string& what) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues();
  EXPECT_GT(sign * (sign > 0 ? ev.minCoeff() : ev.maxCoeff()), 0.0) << what << ": eigenvalues " << ev.transpose();
}

TEST(GeometricStiffnessCases, CantileverSpinAboutZ) {
  const ModalData& d = cantilever().data;
  const Eigen::MatrixXd& K = find_case(d, "omega_zz").K;
  const Eigen::MatrixXd exact = closed_form(d, cantilever_psi, [](double x) { return (1 - x * x) / 2; });
  const double err = rel_error(K, exact);
  std::cout << "omega_zz: relative error " << err << "\n";
  EXPECT_LT(err, kClosedFormTol);
  expect_definite(K, +1, "omega_zz (tension)");
}

TEST(GeometricStiffnessCases, CantileverAxialAcceleration) {
  const ModalData& d = cantilever().data;
  const Eigen::MatrixXd& K = find_case(d, "accel_x").K;
  const Eigen::MatrixXd exact = closed_form(d, cantilever_psi, [](double x) { return -(1 - x); });
  const double err = rel_error(K, exact);
  std::cout << "accel_x: relative error " << err << "\n";
  EXPECT_LT(err, kClosedFormTol);
  expect_definite(K, -1, "accel_x (compression)");
}

TEST(GeometricStiffnessCases, CantileverTipForce) {
  const ModalData& d = cantilever().data;
  const Eigen::MatrixXd& K = find_case(d, "tip:force_x").K;
  const Eigen::MatrixXd exact = closed_form(d, cantilever_psi, [](double) { return 1.0; });
  const double err = rel_error(K, exact);
  std::cout << "tip:force_x: relative error " << err << "\n";
  EXPECT_LT(err, kClosedFormTol);
  expect_definite(K, +1, "tip:force_x (tension)");
}

// -------------------------------------------------------- free-free

TEST(GeometricStiffnessCases, FreeFreeAccelerationsVanishAfterRelief) {
  const ModalData& d = free_free().data;
  EXPECT_THAT(d.geometric_stiffness_relief, HasSubstr("6 rigid motions"));
  // Loads at both free interfaces.
  EXPECT_EQ(d.geometric_stiffness.size(), 12u + 12u);
  const double scale = find_case(d, "omega_zz").K.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  for (const char* name : {"accel_x", "accel_y", "accel_z", "alpha_x", "alpha_y", "alpha_z"}) {
    const double size = find_case(d, name).K.cwiseAbs().maxCoeff();
    std::cout << name << ": |K| / |K_omega_zz| = " << size / scale << "\n";
    EXPECT_LT(size, kReliefTol * scale) << name;
  }
}

// omega_zz about q = the root, relieved of the net inertia force, is the spin
// about the centre: N = int_x^1 (s - 1/2) ds = x (1 - x) / 2.
TEST(GeometricStiffnessCases, FreeFreeSpinAboutTheCentre) {
  const ModalData& d = free_free().data;
  const Eigen::MatrixXd& K = find_case(d, "omega_zz").K;
  const Eigen::MatrixXd exact = closed_form(d, free_psi, [](double x) { return x * (1 - x) / 2; });
  const double err = rel_error(K, exact);
  std::cout << "free-free omega_zz: relative error " << err << "\n";
  EXPECT_LT(err, kClosedFormTol);
  expect_definite(K, +1, "free-free omega_zz (tension)");
}

// Pinned about z at the root: the rotation about z is free and relieved, so
// alpha_z (a rigid rotation field about q) leaves no stress, while omega_zz
// still stretches the beam (relieved only of its moment about z, which is
// zero).
TEST(GeometricStiffnessCases, PinnedAngularAccelerationAboutThePinIsRelieved) {
  const ModeSetResult r = solve_set(mode_set("pinned", kModes, {{"root", pinned_z()}}), revolute_z());
  const ModalData& d = r.data;
  EXPECT_THAT(d.geometric_stiffness_relief, HasSubstr("1 rigid motion"));
  EXPECT_EQ(d.geometric_stiffness.size(),
            12u + 12u);  // the pinned root is loaded too
  const double scale = find_case(d, "omega_zz").K.cwiseAbs().maxCoeff();
  ASSERT_GT(scale, 0.0);
  EXPECT_LT(find_case(d, "alpha_z").K.cwiseAbs().maxCoeff(), kReliefTol * scale);
  // A force at the pin goes into the support.
  EXPECT_EQ(find_case(d, "root:force_x").K.cwiseAbs().maxCoeff(), 0.0);
  expect_definite(find_case(d, "omega_zz").K, +1, "pinned omega_zz (tension)");
}

// A tip mass offset along y: omega_xx (body force (0, y, z)) loads only the
// mass, transversally, so the beam bends without axial force and K_G = 0
// (beams carry axial prestress only), while the load is not zero. Every case
// keeps the shape [NM,NM] and the set writes.
TEST(GeometricStiffnessCases, LoadWithoutAxialForceGivesZero) {
  fem::Model model = straight_beam(kElements);
  model.masses.push_back(
      {"tip mass", kElements, fem::point_mass_matrix(0.5, Mat3::Identity() * 1e-3, Vec3(0, 0.1, 0))});
  ComponentSpec spec = beam_spec(kElements + 1, locked());
  const ModeSetSpec set = mode_set("clamped", kModes, {{"root", fixed()}});
  spec.mode_sets = {set};
  const ModalData d = compute_mode_set(spec, model, fem::assemble(model), set).data;
  for (const auto& c : d.geometric_stiffness) {
    EXPECT_EQ(c.K.rows(), kModes) << c.name;
    EXPECT_EQ(c.K.cols(), kModes) << c.name;
  }
  EXPECT_EQ(find_case(d, "omega_xx").K.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(find_case(d, "omega_yy").K.cwiseAbs().maxCoeff(), 0.0);
  const std::string file =
      (fs::temp_directory_path() / ("fmbd-gs-mass-" + std::to_string(::getpid()) + ".h5")).string();
  EXPECT_NO_THROW(write_modal_file(file, d));
  std::remove(file.c_str());
}

// -------------------------------------------------------- the modal file

class GeometricStiffnessFile : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("fmbd-gs-test-" + std::to_string(::getpid()));
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string path(const std::string& name) const { return (folder_ / name).string(); }
  fs::path folder_;
};

TEST_F(GeometricStiffnessFile, RoundTrip) {
  const ModalData& d = cantilever().data;
  write_modal_file(path("a.h5"), d);
  const ModalData back = read_modal_file(path("a.h5"));
  ASSERT_EQ(back.geometric_stiffness.size(), d.geometric_stiffness.size());
  EXPECT_EQ(back.geometric_stiffness_relief, d.geometric_stiffness_relief);
  for (std::size_t c = 0; c < d.geometric_stiffness.size(); ++c) {
    const auto& a = d.geometric_stiffness[c];
    const auto& b = back.geometric_stiffness[c];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.kind, a.kind);
    EXPECT_EQ(b.a, a.a);
    EXPECT_EQ(b.b, a.b);
    EXPECT_EQ(b.interface, a.interface);
    EXPECT_EQ(b.K, a.K) << a.name;  // float64 stored as float64: exact
  }
}

TEST_F(GeometricStiffnessFile, WithoutTheGroupStaysValid) {
  ModalData d = cantilever().data;
  d.geometric_stiffness.clear();
  d.geometric_stiffness_relief.clear();
  write_modal_file(path("b.h5"), d);
  EXPECT_TRUE(read_modal_file(path("b.h5")).geometric_stiffness.empty());
}

std::string write_error(const std::string& file, const ModalData& d) {
  try {
    write_modal_file(file, d);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string read_error(const std::string& file) {
  try {
    read_modal_file(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST_F(GeometricStiffnessFile, WrongShape) {
  ModalData d = cantilever().data;
  d.geometric_stiffness[2].K = Eigen::MatrixXd::Zero(kModes, kModes + 1);
  const std::string m = write_error(path("c.h5"), d);
  EXPECT_THAT(m, HasSubstr(path("c.h5")));
  EXPECT_THAT(m, HasSubstr("dataset /geometric_stiffness/omega_zz"));
  EXPECT_THAT(m, HasSubstr("expected shape [6,6], found [6,7]"));
}

TEST_F(GeometricStiffnessFile, Asymmetric) {
  ModalData d = cantilever().data;
  Eigen::MatrixXd& K = d.geometric_stiffness[12].K;
  K(0, 1) += 1e-6 * K.cwiseAbs().maxCoeff();
  const std::string m = write_error(path("d.h5"), d);
  EXPECT_THAT(m, HasSubstr("dataset /geometric_stiffness/tip:force_x"));
  EXPECT_THAT(m, HasSubstr("not symmetric"));
}

TEST_F(GeometricStiffnessFile, NameInconsistentWithAttributes) {
  ModalData d = cantilever().data;
  d.geometric_stiffness[0].name = "omega_yy_extra";
  const std::string m = write_error(path("e.h5"), d);
  EXPECT_THAT(m, HasSubstr("name the case 'omega_xx'"));
}

TEST_F(GeometricStiffnessFile, UnknownInterface) {
  ModalData d = cantilever().data;
  d.geometric_stiffness[12].interface = "elbow";
  const std::string m = write_error(path("f.h5"), d);
  EXPECT_THAT(m, HasSubstr("'elbow' names no interface"));
}

// Rewrites a string attribute of a dataset in an existing file.
void set_attribute(const std::string& file, const std::string& dataset, const std::string& name,
                   const std::string& value) {
  h5::Handle f(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
  ASSERT_TRUE(f.valid());
  h5::Handle object(H5Oopen(f.get(), dataset.c_str(), H5P_DEFAULT), H5Oclose);
  ASSERT_TRUE(object.valid());
  ASSERT_GE(H5Adelete(object.get(), name.c_str()), 0);
  const h5::Group g(std::move(object), file, dataset);
  g.write_string_attribute(name, value);
}

TEST_F(GeometricStiffnessFile, UnknownKind) {
  write_modal_file(path("g.h5"), cantilever().data);
  set_attribute(path("g.h5"), "/geometric_stiffness/omega_xx", "kind", "centrifugal");
  const std::string m = read_error(path("g.h5"));
  EXPECT_THAT(m, HasSubstr("modal file " + path("g.h5")));
  EXPECT_THAT(m, HasSubstr("attribute 'kind' on /geometric_stiffness/omega_xx"));
  EXPECT_THAT(m, HasSubstr("found 'centrifugal'"));
}

TEST_F(GeometricStiffnessFile, ListedCaseMissing) {
  write_modal_file(path("h.h5"), cantilever().data);
  {
    h5::Handle f(H5Fopen(path("h.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
    ASSERT_GE(H5Ldelete(f.get(), "/geometric_stiffness/accel_y", H5P_DEFAULT), 0);
  }
  EXPECT_THAT(read_error(path("h.h5")),
              HasSubstr("dataset /geometric_stiffness/accel_y: listed in attribute 'load_cases'"));
}

}  // namespace
}  // namespace fmbd::modes
