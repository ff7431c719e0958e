// Issue 14: the modal-file reader checks the physics it can check cheaply
// (modes/modal_validate.cpp): positive definite modal mass, non-negative
// modal stiffness equal to diag((2 pi f)^2), frequencies >= 0 and ascending,
// interface nodes >= 0, a rigid inertia obeying the triangle inequality, and
// float64 datasets. Each bad case names the file and the dataset.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "core/errors.hpp"
#include "modes/modal_file.hpp"

namespace fmbd::modes {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// Two modes of a consistent set: M = I, K = diag((2 pi f)^2).
ModalData consistent() {
  ModalData d;
  d.units = "SI";
  d.body = "beam";
  d.mode_set = "pinned";
  d.generator = "modal_physics_test";
  d.mass = 2.0;
  d.I_q = Eigen::Vector3d(1.0, 2.0, 2.5).asDiagonal();
  d.frequency_hz = Eigen::Vector2d(1.5, 4.0);
  d.modal_mass = MatrixXd::Identity(2, 2);
  d.modal_stiffness = (2 * M_PI * d.frequency_hz).array().square().matrix().asDiagonal();
  d.modal_damping = MatrixXd::Zero(2, 2);
  d.alpha = MatrixXd::Zero(2, 3);
  d.h = MatrixXd::Zero(2, 3);
  d.M.assign(2, Mat3::Zero());
  d.Y.assign(2, std::vector<Vec3>(2, Vec3::Zero()));
  d.P.assign(2, std::vector<Mat3>(2, Mat3::Zero()));
  d.interfaces = {{"root", "inboard", 1, Vec3::Zero(), MatrixXd::Zero(2, 3), MatrixXd::Zero(2, 3)},
                  {"tip", "outboard", 11, Vec3(1, 0, 0), MatrixXd::Ones(2, 3), MatrixXd::Ones(2, 3)}};
  return d;
}

struct Bad {
  const char* name;
  std::function<void(ModalData&)> edit;
  const char* fragment;
};

class ModalPhysics : public ::testing::TestWithParam<Bad> {};

TEST_P(ModalPhysics, RefusedNamingTheDataset) {
  ModalData d = consistent();
  GetParam().edit(d);
  try {
    validate_modal_data(d, "modal file x.h5");
    FAIL() << GetParam().name << " accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("modal file x.h5: ")) << GetParam().name;
    EXPECT_THAT(std::string(e.what()), HasSubstr(GetParam().fragment)) << GetParam().name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Issue14, ModalPhysics,
    ::testing::Values(
        Bad{"negative_modal_mass", [](ModalData& d) { d.modal_mass(1, 1) = -1; },
            "dataset /modes/modal_mass: expected a positive definite matrix, found smallest eigenvalue -1"},
        Bad{"indefinite_modal_mass", [](ModalData& d) { d.modal_mass(0, 1) = d.modal_mass(1, 0) = 2; },
            "dataset /modes/modal_mass: expected a positive definite matrix"},
        Bad{"negative_modal_stiffness", [](ModalData& d) { d.modal_stiffness(0, 0) = -237.7; },
            "dataset /modes/modal_stiffness: entry [0,0] = -237.7: expected a non-negative modal stiffness"},
        Bad{"stiffness_not_frequency", [](ModalData& d) { d.modal_stiffness(1, 1) *= 1.01; },
            "is not (2 pi f)^2"},
        Bad{"stiffness_coupled",
            [](ModalData& d) { d.modal_stiffness(0, 1) = d.modal_stiffness(1, 0) = 10; },
            "entry [0,1] = 10: expected a diagonal matrix"},
        Bad{"negative_frequency", [](ModalData& d) { d.frequency_hz(0) = -1.5; },
            "dataset /modes/frequency_hz: entry [0] = -1.5: expected a frequency >= 0"},
        Bad{"descending_frequency",
            [](ModalData& d) {
              std::swap(d.frequency_hz(0), d.frequency_hz(1));
              d.modal_stiffness = (2 * M_PI * d.frequency_hz).array().square().matrix().asDiagonal();
            },
            "expected ascending frequencies"},
        Bad{"negative_node", [](ModalData& d) { d.interfaces[1].node = -7; },
            "dataset /interfaces/tip/node: expected an FE node id >= 0, found -7"},
        Bad{"inertia_triangle", [](ModalData& d) { d.I_q = Eigen::Vector3d(1, 1, 5).asDiagonal(); },
            "dataset /rigid/I_q: principal moments 1, 1, 5 violate the triangle inequality"},
        // A raw basis (issue 15) may couple its shapes, but its stiffness stays semi-definite.
        Bad{"raw_stiffness_indefinite",
            [](ModalData& d) {
              d.attributes["basis"] = "raw";
              const double k = std::sqrt(d.modal_stiffness(0, 0) * d.modal_stiffness(1, 1));
              d.modal_stiffness(0, 1) = d.modal_stiffness(1, 0) = 2 * k;
            },
            "dataset /modes/modal_stiffness: expected a positive semi-definite matrix (raw basis)"}),
    [](const auto& info) { return std::string(info.param.name); });

// The contract's full modal_stiffness: accepted for a raw basis (positive
// definite, diagonal the Rayleigh quotients (2 pi f)^2), refused without it (above).
TEST(ModalPhysics, RawBasisWithCoupledStiffnessIsAccepted) {
  ModalData d = consistent();
  d.attributes["basis"] = "raw";
  const double k = std::sqrt(d.modal_stiffness(0, 0) * d.modal_stiffness(1, 1));
  d.modal_stiffness(0, 1) = d.modal_stiffness(1, 0) = 0.5 * k;
  d.modal_mass(0, 1) = d.modal_mass(1, 0) = 0.3;
  EXPECT_NO_THROW(validate_modal_data(d, "modal file x.h5"));
}

TEST(ModalPhysicsFile, ConsistentDataRoundTripAndFloat32Refused) {
  const fs::path dir = fs::temp_directory_path() / msg("fmbd-modal-physics-", ::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "beam.pinned.h5").string();
  write_modal_file(path, consistent());
  EXPECT_NO_THROW(read_modal_file(path));
  // Rewrite /modes/frequency_hz as float32 (what another writer might do).
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  ASSERT_GE(H5Ldelete(f, "/modes/frequency_hz", H5P_DEFAULT), 0);
  const hsize_t n = 2;
  const double v[2] = {1.5, 4.0};
  const hid_t sp = H5Screate_simple(1, &n, nullptr);
  const hid_t ds = H5Dcreate2(f, "/modes/frequency_hz", H5T_IEEE_F32LE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v), 0);
  H5Dclose(ds);
  H5Sclose(sp);
  H5Fclose(f);
  try {
    read_modal_file(path);
    FAIL() << "float32 accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()),
                HasSubstr("modal file " + path + ": dataset /modes/frequency_hz: expected float64 values, found a 32-bit float"));
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fmbd::modes
