// Bad input of issue 5 not covered by bad_input_test.cpp and scene_test.cpp:
// a modal file that fails its checks, read through a scene (the message names
// the scene line, the file and the dataset); Inf in a scene; a mass matrix
// that turns singular during a run because the modes nearly span the rigid
// motion the joint allows (the many-cantilever-modes case of paper
// Sec. III.A), stopped with the time, the state and that likely cause, and
// the partial history written and flagged incomplete.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "beam_modes.hpp"
#include "core/errors.hpp"
#include "modes/modal_file.hpp"
#include "multibody/integrate.hpp"
#include "scene/run.hpp"
#include "scene/scene.hpp"

namespace mb = fmbd::multibody;
namespace fs = std::filesystem;
using mb::Vec3;
using testing::HasSubstr;

namespace {

std::string temp_folder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("bad_input_files_" + std::to_string(::getpid())) / name;
  fs::create_directories(p);
  return p.string();
}

std::string scene_error(const std::string& text, const std::string& dir) {
  try {
    const mb::Scene sc = mb::parse_scene(text, "s.yaml", dir);
    mb::build_scene_system(sc);
  } catch (const fmbd::InputError& e) {
    return e.what();
  }
  return "";
}

// Overwrites entry k of a float dataset in place (the writer refuses bad data,
// so a bad file is made by editing a good one).
void poke(const std::string& file, const char* dataset, int k, double value) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
  ASSERT_GE(d, 0);
  const hid_t s = H5Dget_space(d);
  std::vector<double> v(H5Sget_simple_extent_npoints(s));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  v.at(k) = value;
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
}

const char* kBeamScene = R"(units: nondimensional
bodies:
  - {name: beam, type: flexible, modal_file: beam.h5}
joints:
  - {name: pin, type: revolute, parent: world, child: beam, axis: [0, 0, 1]}
)";

}  // namespace

TEST(BadModalFile, FailsItsChecksThroughTheScene) {
  const std::string dir = temp_folder("checks");
  const std::string file = dir + "/beam.h5";
  const auto d = beamtest::beam_data(beamtest::planar_modes(beamtest::Bc::PinnedFree, 3), 1, 1, 1, 1e-3);
  fmbd::modes::write_modal_file(file, *d);
  EXPECT_EQ(scene_error(kBeamScene, dir), "");  // the good file is accepted
  poke(file, "/modes/modal_mass", 1, 0.5);      // [0,1] != [1,0]
  std::string e = scene_error(kBeamScene, dir);
  EXPECT_THAT(e, HasSubstr("s.yaml:3:"));
  EXPECT_THAT(e, HasSubstr("modal_file"));
  EXPECT_THAT(e, HasSubstr("beam.h5"));
  EXPECT_THAT(e, HasSubstr("/modes/modal_mass"));
  EXPECT_THAT(e, HasSubstr("not symmetric"));
  fmbd::modes::write_modal_file(file, *d);
  poke(file, "/zeroth/h", 5, std::numeric_limits<double>::infinity());
  e = scene_error(kBeamScene, dir);
  EXPECT_THAT(e, HasSubstr("/zeroth/h"));
  EXPECT_THAT(e, HasSubstr("infinite"));
  fmbd::modes::write_modal_file(file, *d);
  poke(file, "/rigid/mass", 0, std::numeric_limits<double>::quiet_NaN());
  e = scene_error(kBeamScene, dir);
  EXPECT_THAT(e, HasSubstr("/rigid/mass"));
  EXPECT_THAT(e, HasSubstr("NaN"));
  fs::resize_file(file, fs::file_size(file) / 2);
  EXPECT_THAT(scene_error(kBeamScene, dir), HasSubstr("not an HDF5 file or truncated"));
}

TEST(BadScene, InfinityIsNotANumberHere) {
  const std::string dir = temp_folder("inf");
  std::string s = R"(units: SI
bodies:
  - {name: a, type: rigid, mass: 1, inertia: [1, 1, 1]}
joints:
  - {name: j1, type: revolute, child: a, axis: [0, 0, 1], q0: [VALUE]}
)";
  s.replace(s.find("VALUE"), 5, ".inf");
  const std::string e = scene_error(s, dir);
  EXPECT_THAT(e, HasSubstr("s.yaml:5:"));
  EXPECT_THAT(e, HasSubstr("q0"));
  EXPECT_THAT(e, HasSubstr("finite"));
  std::string g = R"(units: SI
gravity: [0, -.inf, 0]
bodies:
  - {name: a, type: rigid, mass: 1, inertia: [1, 1, 1]}
joints:
  - {name: j1, type: revolute, child: a, axis: [0, 0, 1]}
)";
  EXPECT_THAT(scene_error(g, dir), HasSubstr("gravity"));
}

TEST(BadScene, IntegratorOrderOutsideTheMethodsRangeIsNamed) {
  const std::string dir = temp_folder("order");
  const std::string s = R"(units: SI
bodies:
  - {name: a, type: rigid, mass: 1, inertia: [1, 1, 1]}
joints:
  - {name: j1, type: revolute, child: a, axis: [0, 0, 1]}
integrator: {method: cvode-bdf, order: 6}
)";
  const std::string e = scene_error(s, dir);
  EXPECT_THAT(e, HasSubstr("s.yaml:6:"));
  EXPECT_THAT(e, HasSubstr("cvode-bdf takes an order from 1 to 5, found 6"));
}

namespace {

// A pinned body (I_q = diag(1e-3, 1/3, 1/3), a slender bar) with one mode whose
// coupling with the pin's rotation nearly spans it: h_z^2 / mu = 0.995 I_zz
// (three cantilever modes of the paper's beam give 0.9987). A first-order
// term (M_1)_zz = -1/3 lowers I_zz(eta) = I_zz - (2/3) eta, so the pin's
// effective inertia I_zz(eta) - h_z^2 / mu reaches zero at eta = 0.0025 and the
// mass matrix turns singular near t = 0.25.
std::shared_ptr<fmbd::modes::ModalData> spanning_mode() {
  const Eigen::Matrix3d I = Vec3(1e-3, 1.0 / 3, 1.0 / 3).asDiagonal();
  auto d = std::make_shared<fmbd::modes::ModalData>(
      *mb::rigid_body_data("bar", 1.0, Vec3(0.5, 0, 0), I, {{"tip", Vec3(1, 0, 0)}}));
  d->frequency_hz = Eigen::VectorXd::Zero(1);
  d->modal_mass = Eigen::MatrixXd::Identity(1, 1);
  d->modal_stiffness = Eigen::MatrixXd::Zero(1, 1);
  d->modal_damping = Eigen::MatrixXd::Zero(1, 1);
  d->alpha = Eigen::MatrixXd::Zero(1, 3);
  d->h = Eigen::MatrixXd::Zero(1, 3);
  d->h(0, 2) = std::sqrt(0.995 / 3);
  Eigen::Matrix3d M1 = Eigen::Matrix3d::Zero();
  M1(2, 2) = -1.0 / 3;
  d->M = {M1};
  d->Y = {{Vec3::Zero()}};
  d->P = {{Eigen::Matrix3d::Zero()}};
  for (auto& f : d->interfaces) {
    f.phi = Eigen::MatrixXd::Zero(1, 3);
    f.phi_rot = Eigen::MatrixXd::Zero(1, 3);
  }
  return d;
}

}  // namespace

TEST(SingularMass, ModesSpanningTheJointMotionStopTheRunWithTheirCause) {
  const std::string dir = temp_folder("singular");
  mb::Scene sc = mb::parse_scene(R"(units: SI
bodies:
  - {name: bar, type: rigid, mass: 1, centre: [0.5, 0, 0], inertia: [1.0e-3, 0.3333, 0.3333], interfaces: {tip: [1, 0, 0]}}
joints:
  - {name: pin, type: revolute, parent: world, child: bar, axis: [0, 0, 1]}
integrator: {method: cvode-bdf, rtol: 1.0e-8, atol: 1.0e-10}
t_end: 1
output: {interval: 0.01, signals: [joints, modal, energy]}
)", "s.yaml", dir);
  sc.spec.bodies[0].data = spanning_mode();
  sc.spec.bodies[0].first_order = mb::TermChoice::On;
  sc.spec.bodies[0].eta_dot0 = Eigen::VectorXd::Constant(1, 0.01);
  const mb::System sys = mb::build_scene_system(sc);
  ASSERT_EQ(sys.bodies[0].nm, 1);
  const mb::RunReport rep = mb::run_scene(sys, sc);
  ASSERT_FALSE(rep.result.complete);
  const std::string& m = rep.result.message;
  std::printf("%s\n", m.c_str());
  EXPECT_THAT(m, HasSubstr("t = 0.2"));  // the time
  EXPECT_THAT(m, HasSubstr("mass matrix"));
  EXPECT_THAT(m, HasSubstr("body 'bar'"));
  EXPECT_THAT(m, HasSubstr("max|eta| = 0.002"));  // the state
  EXPECT_THAT(m, HasSubstr("cantilever"));        // the likely cause
  EXPECT_THAT(m, HasSubstr("span 0.995 of the rigid inertia"));
  EXPECT_GT(rep.result.final_state.t, 0.2);  // the last good state, before the stop
  EXPECT_LE(rep.result.final_state.t, 0.25);
  // what was sampled is written, flagged incomplete, with the reason
  ASSERT_GT(rep.history.samples(), 20);
  const std::string path = dir + "/out.h5";
  mb::write_history_hdf5(path, rep.history, sc.units, rep.result.complete, rep.result.message,
                         mb::resolved_options(sc, path));
  const auto info = mb::read_history_info(path);
  EXPECT_FALSE(info.complete);
  EXPECT_THAT(info.attributes.at("stop_reason"), HasSubstr("mass matrix"));
  EXPECT_EQ(info.samples, rep.history.samples());
  mb::write_history_csv(dir + "/out.csv", rep.history, false);
  std::ifstream csv(dir + "/out.csv");
  std::string first;
  std::getline(csv, first);
  EXPECT_EQ(first, "# complete = false");
}
