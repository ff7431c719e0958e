// The modal file's reader and writer against ../shared/spec/modal-file.md:
// round trips, the row-major layout read back with raw HDF5 calls, refusal of
// damaged or inconsistent files, and atomic writing.
#include "modes/modal_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "core/errors.hpp"

namespace fmbd::modes {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// HDF5 stores float64 bit for bit, so a round trip must be exact.
constexpr double kRoundTripTolerance = 0.0;

// Distinct, non-round numbers, so that any transposition or offset shows.
class Sequence {
 public:
  double next() {
    ++k_;
    return 0.1 * k_ + 1.0 / (k_ + 7.0);
  }

 private:
  int k_ = 0;
};

MatrixXd filled(Sequence& s, Eigen::Index rows, Eigen::Index cols) {
  MatrixXd a(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r)
    for (Eigen::Index c = 0; c < cols; ++c) a(r, c) = s.next();
  return a;
}

MatrixXd symmetric(Sequence& s, Eigen::Index n) {
  const MatrixXd b = filled(s, n, n);
  return b + b.transpose();
}

// NM = 3, interfaces written in non-alphabetical order ("root" then "elbow"),
// every M_i, Y_ik, P_ik non-symmetric with distinct entries.
ModalData synthetic(int nm = 3) {
  Sequence s;
  ModalData d;
  d.units = "SI";
  d.body = "upper_arm";
  d.mode_set = "free-augmented";
  d.generator = "modal_file_test";
  d.source_sha256 = "0123456789abcdef";
  d.attributes["options"] = "--set free-augmented";
  d.mass = 12.5;
  d.r_qc = filled(s, 3, 1);
  d.I_q << 5.0, 0.1, 0.2, 0.1, 6.0, 0.3, 0.2, 0.3, 7.0;
  // Physically consistent (the reader checks it): ascending frequencies, a
  // positive definite modal mass, modal stiffness diag((2 pi f)^2).
  d.frequency_hz = filled(s, nm, 1);  // increasing: the sequence grows
  d.modal_mass = symmetric(s, nm) + 10.0 * nm * MatrixXd::Identity(nm, nm);
  d.modal_stiffness = (2 * M_PI * d.frequency_hz).array().square().matrix().asDiagonal();
  d.modal_damping = filled(s, nm, nm);
  d.alpha = filled(s, nm, 3);
  d.h = filled(s, nm, 3);
  for (int i = 0; i < nm; ++i) d.M.push_back(filled(s, 3, 3));
  d.Y.assign(nm, {});
  d.P.assign(nm, {});
  for (int i = 0; i < nm; ++i)
    for (int k = 0; k < nm; ++k) {
      d.Y[i].push_back(filled(s, 3, 1));
      d.P[i].push_back(filled(s, 3, 3));
    }
  d.first_includes_rotary = false;
  d.second_includes_rotary = true;

  Interface root{"root", "inboard", 7, Vec3::Zero(), filled(s, nm, 3), filled(s, nm, 3)};
  Interface elbow{"elbow", "outboard", 42, filled(s, 3, 1), filled(s, nm, 3), filled(s, nm, 3)};
  d.interfaces = {root, elbow};

  BoundaryRecord fixed;
  fixed.interface = "root";
  fixed.condition = "pinned";
  fixed.free_rotations = {Vec3(0, 0, 1)};
  BoundaryRecord augmented;
  augmented.interface = "elbow";
  augmented.condition = "free";
  augmented.free_rotations = {Vec3(1, 0, 0), Vec3(0, 1, 0)};
  augmented.free_translations = {Vec3(0.3, 0.4, 0.5)};
  augmented.augmented = true;
  augmented.augmentation = filled(s, 6, 6);
  d.boundary = {fixed, augmented};

  d.mesh_nodes = filled(s, 4, 3);
  for (int i = 0; i < nm; ++i) d.mesh_shapes.push_back(filled(s, 4, 6));
  return d;
}

// Rigid body only: NM = 0, per-mode members left empty.
ModalData rigid_only() {
  ModalData d;
  d.units = "slug-ft-s";
  d.body = "payload";
  d.mode_set = "rigid";
  d.generator = "modal_file_test";
  d.source_sha256 = "feed";
  d.mass = 3.0;
  d.r_qc = Vec3(0.5, -0.25, 2.0);
  d.I_q = Vec3(1.0, 2.0, 3.0).asDiagonal();
  d.interfaces = {Interface{"q", "inboard", 0, Vec3::Zero(), MatrixXd(), MatrixXd()}};
  BoundaryRecord b;
  b.interface = "q";
  b.condition = "fixed";
  d.boundary = {b};
  return d;
}

void expect_same(const MatrixXd& a, const MatrixXd& b, const std::string& what) {
  if (a.size() == 0 && b.size() == 0) return;  // NM = 0: 0x0 and 0x3 both mean "none"
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    for (Eigen::Index c = 0; c < a.cols(); ++c)
      EXPECT_NEAR(a(r, c), b(r, c), kRoundTripTolerance) << what << " (" << r << "," << c << ")";
}

void expect_same(const ModalData& a, const ModalData& b) {
  EXPECT_EQ(a.format, b.format);
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.units, b.units);
  EXPECT_EQ(a.body, b.body);
  EXPECT_EQ(a.mode_set, b.mode_set);
  EXPECT_EQ(a.generator, b.generator);
  EXPECT_EQ(a.source_sha256, b.source_sha256);
  EXPECT_EQ(a.attributes, b.attributes);
  EXPECT_EQ(a.mass, b.mass);
  expect_same(a.r_qc, b.r_qc, "r_qc");
  expect_same(a.I_q, b.I_q, "I_q");
  expect_same(a.frequency_hz, b.frequency_hz, "frequency_hz");
  expect_same(a.modal_mass, b.modal_mass, "modal_mass");
  expect_same(a.modal_stiffness, b.modal_stiffness, "modal_stiffness");
  expect_same(a.modal_damping, b.modal_damping, "modal_damping");
  expect_same(a.alpha, b.alpha, "alpha");
  expect_same(a.h, b.h, "h");
  ASSERT_EQ(a.M.size(), b.M.size());
  for (std::size_t i = 0; i < a.M.size(); ++i) expect_same(a.M[i], b.M[i], "M_" + std::to_string(i));
  ASSERT_EQ(a.Y.size(), b.Y.size());
  ASSERT_EQ(a.P.size(), b.P.size());
  for (std::size_t i = 0; i < a.Y.size(); ++i) {
    ASSERT_EQ(a.Y[i].size(), b.Y[i].size());
    ASSERT_EQ(a.P[i].size(), b.P[i].size());
    for (std::size_t k = 0; k < a.Y[i].size(); ++k) {
      expect_same(a.Y[i][k], b.Y[i][k], "Y");
      expect_same(a.P[i][k], b.P[i][k], "P");
    }
  }
  EXPECT_EQ(a.first_includes_rotary, b.first_includes_rotary);
  EXPECT_EQ(a.second_includes_rotary, b.second_includes_rotary);
  ASSERT_EQ(a.interfaces.size(), b.interfaces.size());
  for (std::size_t j = 0; j < a.interfaces.size(); ++j) {
    const Interface &x = a.interfaces[j], &y = b.interfaces[j];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.role, y.role);
    EXPECT_EQ(x.node, y.node);
    expect_same(x.position, y.position, x.name + " position");
    expect_same(x.phi, y.phi, x.name + " phi");
    expect_same(x.phi_rot, y.phi_rot, x.name + " phi_rot");
  }
  ASSERT_EQ(a.boundary.size(), b.boundary.size());
  for (std::size_t j = 0; j < a.boundary.size(); ++j) {
    const BoundaryRecord &x = a.boundary[j], &y = b.boundary[j];
    EXPECT_EQ(x.interface, y.interface);
    EXPECT_EQ(x.condition, y.condition);
    EXPECT_EQ(x.augmented, y.augmented);
    EXPECT_EQ(x.free_rotations, y.free_rotations);
    EXPECT_EQ(x.free_translations, y.free_translations);
    expect_same(x.augmentation, y.augmentation, x.interface + " augmentation");
  }
  expect_same(a.mesh_nodes, b.mesh_nodes, "mesh_nodes");
  ASSERT_EQ(a.mesh_shapes.size(), b.mesh_shapes.size());
  for (std::size_t i = 0; i < a.mesh_shapes.size(); ++i)
    expect_same(a.mesh_shapes[i], b.mesh_shapes[i], "mesh_shapes");
}

// ---- raw HDF5 access, independent of the code under test ----------------

std::vector<double> raw_read(const std::string& file, const std::string& dataset) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  std::vector<double> values(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return values;
}

std::vector<hsize_t> raw_shape(const std::string& file, const std::string& dataset) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return dims;
}

// Overwrites dataset `dataset` in place with `values` (same shape).
void raw_overwrite(const std::string& file, const std::string& dataset,
                   const std::vector<double>& values) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  ASSERT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
  H5Dclose(d);
  H5Fclose(f);
}

// Replaces `dataset` by a zero-filled one of shape `dims`, or removes it.
void raw_replace(const std::string& file, const std::string& dataset,
                 std::optional<std::vector<hsize_t>> dims) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(H5Ldelete(f, dataset.c_str(), H5P_DEFAULT), 0);
  if (dims) {
    const hid_t space = H5Screate_simple(static_cast<int>(dims->size()), dims->data(), nullptr);
    const hid_t d = H5Dcreate2(f, dataset.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT,
                               H5P_DEFAULT);
    std::size_t n = 1;
    for (hsize_t k : *dims) n *= k;
    const std::vector<double> zeros(n, 0.0);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, zeros.data());
    H5Dclose(d);
    H5Sclose(space);
  }
  H5Fclose(f);
}

void raw_set_version(const std::string& file, long version) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t a = H5Aopen(f, "version", H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_LONG, &version);
  H5Aclose(a);
  H5Fclose(f);
}

// Rewrites the string attribute `name` of object `object` as a fixed-length
// string (as other writers may produce).
void raw_set_string_attribute(const std::string& file, const std::string& object,
                              const std::string& name, const std::string& value) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t o = H5Oopen(f, object.c_str(), H5P_DEFAULT);
  H5Adelete(o, name.c_str());
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(o, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, value.data());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
  H5Oclose(o);
  H5Fclose(f);
}

// ---- fixture: a fresh folder per test ------------------------------------

class ModalFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = fs::temp_directory_path() /
              ("fmbd_modal_file_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::permissions(folder_, fs::perms::owner_all, ignored);
    fs::remove_all(folder_, ignored);
  }
  std::string path(const std::string& name) const { return (folder_ / name).string(); }
  std::string good_file() {
    const std::string file = path("good.h5");
    write_modal_file(file, synthetic());
    return file;
  }
  // Names of everything in the folder, to see that no temporary is left.
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder_)) names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  // Reads `file`, expecting refusal; returns the message.
  static std::string refusal(const std::string& file) {
    try {
      read_modal_file(file);
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "read_modal_file accepted " << file;
    return "";
  }

  fs::path folder_;
};

// ---- round trips and layout ---------------------------------------------

TEST_F(ModalFileTest, RoundTripIsExact) {
  const ModalData written = synthetic();
  write_modal_file(path("a.h5"), written);
  const ModalData read = read_modal_file(path("a.h5"));
  expect_same(written, read);
  EXPECT_EQ(read.num_modes(), 3);
  EXPECT_EQ(read.inboard().name, "root");
  EXPECT_EQ(read.interface("elbow").node, 42);
  EXPECT_EQ(listing(), std::vector<std::string>{"a.h5"});
}

TEST_F(ModalFileTest, RigidOnlyRoundTrips) {
  const ModalData written = rigid_only();
  write_modal_file(path("rigid.h5"), written);
  const ModalData read = read_modal_file(path("rigid.h5"));
  expect_same(written, read);
  EXPECT_EQ(read.num_modes(), 0);
  EXPECT_EQ(raw_shape(path("rigid.h5"), "/zeroth/alpha"), (std::vector<hsize_t>{0, 3}));
}

TEST_F(ModalFileTest, MatricesAreStoredRowMajor) {
  const ModalData d = synthetic();
  const std::string file = good_file();
  const int nm = d.num_modes();

  ASSERT_EQ(raw_shape(file, "/first/M"), (std::vector<hsize_t>{3, 3, 3}));
  const std::vector<double> M = raw_read(file, "/first/M");
  for (int i = 0; i < nm; ++i)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(M[(i * 3 + r) * 3 + c], d.M[i](r, c)) << i << r << c;

  ASSERT_EQ(raw_shape(file, "/second/P"), (std::vector<hsize_t>{3, 3, 3, 3}));
  const std::vector<double> P = raw_read(file, "/second/P");
  for (int i = 0; i < nm; ++i)
    for (int k = 0; k < nm; ++k)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(P[((i * nm + k) * 3 + r) * 3 + c], d.P[i][k](r, c));

  const std::vector<double> Y = raw_read(file, "/first/Y");
  for (int i = 0; i < nm; ++i)
    for (int k = 0; k < nm; ++k)
      for (int a = 0; a < 3; ++a) EXPECT_EQ(Y[(i * nm + k) * 3 + a], d.Y[i][k](a));

  ASSERT_EQ(raw_shape(file, "/zeroth/alpha"), (std::vector<hsize_t>{3, 3}));
  const std::vector<double> alpha = raw_read(file, "/zeroth/alpha");
  const std::vector<double> damping = raw_read(file, "/modes/modal_damping");
  for (int i = 0; i < nm; ++i)
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(alpha[i * 3 + a], d.alpha(i, a));
      EXPECT_EQ(damping[i * nm + a], d.modal_damping(i, a));
    }

  ASSERT_EQ(raw_shape(file, "/mesh/shapes"), (std::vector<hsize_t>{3, 4, 6}));
  const std::vector<double> shapes = raw_read(file, "/mesh/shapes");
  for (int i = 0; i < nm; ++i)
    for (int n = 0; n < 4; ++n)
      for (int c = 0; c < 6; ++c) EXPECT_EQ(shapes[(i * 4 + n) * 6 + c], d.mesh_shapes[i](n, c));
}

TEST_F(ModalFileTest, ReadsFixedLengthStringAttributes) {
  const std::string file = good_file();
  raw_set_string_attribute(file, "/", "units", "slug-ft-s");
  EXPECT_EQ(read_modal_file(file).units, "slug-ft-s");
}

// ---- refused files ---------------------------------------------------------

TEST_F(ModalFileTest, RefusesTruncatedFile) {
  const std::string file = good_file();
  fs::resize_file(file, fs::file_size(file) / 2);
  const std::string message = refusal(file);
  EXPECT_THAT(message, HasSubstr(file));
  EXPECT_THAT(message, HasSubstr("not an HDF5 file or truncated"));
}

TEST_F(ModalFileTest, RefusesGarbageAndMissingFiles) {
  const std::string garbage = path("garbage.h5");
  std::ofstream(garbage) << "this is not an HDF5 file\n";
  EXPECT_THAT(refusal(garbage), HasSubstr("not an HDF5 file or truncated"));
  EXPECT_THAT(refusal(path("absent.h5")), HasSubstr("no such file"));
}

TEST_F(ModalFileTest, ASymlinkLoopOrAFolderIsNamedAsSuch) {
  // Issue 14 item 7: a loop was reported as "no such file".
  fs::create_symlink(path("loop2.h5"), path("loop1.h5"));
  fs::create_symlink(path("loop1.h5"), path("loop2.h5"));
  EXPECT_THAT(refusal(path("loop1.h5")), HasSubstr("loop1.h5: cannot be opened: Too many levels of symbolic links"));
  fs::create_directories(path("folder.h5"));
  EXPECT_THAT(refusal(path("folder.h5")), HasSubstr("folder.h5: is a folder, not a file"));
  EXPECT_THAT(refusal("/dev/null"), HasSubstr("/dev/null: is not a regular file"));
}

TEST_F(ModalFileTest, AnImageInMemoryReadsLikeTheFile) {
  const std::string file = good_file();
  std::ifstream in(file, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  const ModalData a = read_modal_file(file), b = read_modal_file_image(bytes.str(), "image.h5");
  EXPECT_EQ(a.frequency_hz, b.frequency_hz);
  EXPECT_EQ(a.modal_mass, b.modal_mass);
  EXPECT_EQ(a.body, b.body);
  try {
    read_modal_file_image(bytes.str().substr(0, bytes.str().size() / 2), "half.h5");
    FAIL() << "a truncated image was read";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("modal file half.h5: not an HDF5 file or truncated"));
  }
}

TEST_F(ModalFileTest, RefusesAnotherFormatVersion) {
  const std::string file = good_file();
  raw_set_version(file, 2);
  const std::string message = refusal(file);
  EXPECT_THAT(message, HasSubstr(file));
  EXPECT_THAT(message, HasSubstr("format version 2, this reader reads version 1"));
}

TEST_F(ModalFileTest, RefusesAnotherFormat) {
  const std::string file = good_file();
  raw_set_string_attribute(file, "/", "format", "something-else");
  EXPECT_THAT(refusal(file), HasSubstr("expected 'fmbd-modal', found 'something-else'"));
}

TEST_F(ModalFileTest, RefusesNaNNamingDatasetAndIndex) {
  const std::string file = good_file();
  std::vector<double> M = raw_read(file, "/first/M");
  M[(1 * 3 + 2) * 3 + 0] = std::numeric_limits<double>::quiet_NaN();  // M_1(2,0)
  raw_overwrite(file, "/first/M", M);
  const std::string message = refusal(file);
  EXPECT_THAT(message, HasSubstr(file));
  EXPECT_THAT(message, HasSubstr("dataset /first/M"));
  EXPECT_THAT(message, HasSubstr("entry [1,2,0] is NaN"));
}

TEST_F(ModalFileTest, RefusesInfinityInInterface) {
  const std::string file = good_file();
  std::vector<double> phi = raw_read(file, "/interfaces/elbow/phi_rot");
  phi[4] = -std::numeric_limits<double>::infinity();
  raw_overwrite(file, "/interfaces/elbow/phi_rot", phi);
  const std::string message = refusal(file);
  EXPECT_THAT(message, HasSubstr("dataset /interfaces/elbow/phi_rot"));
  EXPECT_THAT(message, HasSubstr("entry [1,1] is infinite"));
}

TEST_F(ModalFileTest, RefusesWrongShape) {
  const std::string file = good_file();
  raw_replace(file, "/zeroth/alpha", std::vector<hsize_t>{2, 3});
  const std::string message = refusal(file);
  EXPECT_THAT(message, HasSubstr(file));
  EXPECT_THAT(message, HasSubstr("dataset /zeroth/alpha: expected shape [3,3], found [2,3]"));
}

TEST_F(ModalFileTest, RefusesAsymmetricModalMass) {
  const std::string file = good_file();
  std::vector<double> mu = raw_read(file, "/modes/modal_mass");
  mu[0 * 3 + 1] *= 1.0 + 1e-6;  // far above the 1e-9 relative tolerance
  raw_overwrite(file, "/modes/modal_mass", mu);
  const std::string message = refusal(file);
  EXPECT_THAT(message, HasSubstr(file));
  EXPECT_THAT(message, HasSubstr("dataset /modes/modal_mass: not symmetric"));
}

TEST_F(ModalFileTest, AcceptsRoundOffAsymmetry) {
  const std::string file = good_file();
  std::vector<double> mu = raw_read(file, "/modes/modal_mass");
  mu[0 * 3 + 1] *= 1.0 + 1e-13;  // round-off, well inside the tolerance
  raw_overwrite(file, "/modes/modal_mass", mu);
  EXPECT_NO_THROW(read_modal_file(file));
}

TEST_F(ModalFileTest, RefusesMissingDataset) {
  const std::string file = good_file();
  raw_replace(file, "/second/P", std::nullopt);
  const std::string message = refusal(file);
  EXPECT_THAT(message, HasSubstr(file));
  EXPECT_THAT(message, HasSubstr("dataset /second/P: missing"));
}

TEST_F(ModalFileTest, RefusesFileWithoutInboardInterface) {
  const std::string file = good_file();
  raw_set_string_attribute(file, "/interfaces/root", "role", "outboard");
  const std::string message = refusal(file);
  EXPECT_THAT(message, HasSubstr(file));
  EXPECT_THAT(message, HasSubstr("group /interfaces: expected exactly one interface with role 'inboard'"));
}

TEST_F(ModalFileTest, RefusesRigidInertiaThatIsNotPositiveDefinite) {
  const std::string file = good_file();
  raw_overwrite(file, "/rigid/I_q", {1, 0, 0, 0, 1, 0, 0, 0, -1});
  const std::string message = refusal(file);
  EXPECT_THAT(message, HasSubstr("dataset /rigid/I_q: not positive definite"));
}

TEST_F(ModalFileTest, ValidatesDataInMemory) {
  ModalData d = synthetic();
  d.mass = 0;
  try {
    validate_modal_data(d, "test data");
    ADD_FAILURE() << "zero mass accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("test data: dataset /rigid/mass: expected a positive mass"));
  }
  d = synthetic();
  d.interfaces[0].position = Vec3(1, 0, 0);
  EXPECT_THROW(validate_modal_data(d, "test data"), InputError);
  d = synthetic();
  d.boundary[1].interface = "wrist";
  EXPECT_THROW(validate_modal_data(d, "test data"), InputError);
  d = synthetic();
  d.Y[2].pop_back();
  EXPECT_THROW(validate_modal_data(d, "test data"), InputError);
}

// ---- atomic writing ----------------------------------------------------------

TEST_F(ModalFileTest, WriteIntoMissingFolderThrowsAndLeavesNothing) {
  const std::string file = path("no/such/folder/a.h5");
  try {
    write_modal_file(file, synthetic());
    ADD_FAILURE() << "write into a missing folder succeeded";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file));
    EXPECT_THAT(e.what(), HasSubstr("does not exist"));
  }
  EXPECT_TRUE(listing().empty());
}

TEST_F(ModalFileTest, WriteIntoReadOnlyFolderThrowsAndLeavesNothing) {
  const fs::path locked = folder_ / "locked";
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(locked.c_str(), W_OK) == 0) {
    fs::permissions(locked, fs::perms::owner_all);
    GTEST_SKIP() << "running with permission to write anywhere (root): cannot make a read-only folder";
  }
  const std::string file = (locked / "a.h5").string();
  try {
    write_modal_file(file, synthetic());
    ADD_FAILURE() << "write into a read-only folder succeeded";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file));
    EXPECT_THAT(e.what(), HasSubstr("is not writable"));
  }
  fs::permissions(locked, fs::perms::owner_all);
  EXPECT_TRUE(fs::is_empty(locked));
}

TEST_F(ModalFileTest, WriteWhereFolderIsAFileThrows) {
  std::ofstream(path("plain")) << "x";
  try {
    write_modal_file(path("plain") + "/a.h5", synthetic());
    ADD_FAILURE() << "write below a plain file succeeded";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("is not a folder"));
  }
  EXPECT_EQ(listing(), std::vector<std::string>{"plain"});
}

TEST_F(ModalFileTest, FailedWriteLeavesPreviousFileIntact) {
  const std::string file = good_file();
  ModalData bad = synthetic();
  bad.modal_mass(1, 2) = std::numeric_limits<double>::quiet_NaN();
  bad.body = "replacement";
  try {
    write_modal_file(file, bad);
    ADD_FAILURE() << "invalid data written";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file));
    EXPECT_THAT(e.what(), HasSubstr("dataset /modes/modal_mass: entry [1,2] is NaN"));
  }
  expect_same(synthetic(), read_modal_file(file));
  EXPECT_EQ(listing(), std::vector<std::string>{"good.h5"});
}

// The rename is the last step: when it fails (the final name is a folder) the
// complete temporary must be removed and the folder under that name untouched.
TEST_F(ModalFileTest, FailedRenameRemovesTemporary) {
  const fs::path target = folder_ / "taken.h5";
  fs::create_directory(target);
  std::ofstream((target / "keep").string()) << "x";
  try {
    write_modal_file(target.string(), synthetic());
    ADD_FAILURE() << "write over a folder succeeded";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(target.string()));
    EXPECT_THAT(e.what(), HasSubstr("cannot rename"));
  }
  EXPECT_EQ(listing(), std::vector<std::string>{"taken.h5"});
  EXPECT_TRUE(fs::exists(target / "keep"));
}

TEST_F(ModalFileTest, RewriteReplacesPreviousFile) {
  const std::string file = good_file();
  ModalData other = rigid_only();
  write_modal_file(file, other);
  expect_same(other, read_modal_file(file));
  EXPECT_EQ(listing(), std::vector<std::string>{"good.h5"});
}

}  // namespace
}  // namespace fmbd::modes
