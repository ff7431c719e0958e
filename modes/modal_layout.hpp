#pragma once
// The modal file's float64 datasets as flat row-major arrays: the one place
// that maps ModalData's Eigen (column-major) members to the file layout of
// ../shared/spec/modal-file.md and back. Used by the writer, the reader and
// the finiteness check of validate_modal_data.
#include <string>
#include <utility>
#include <vector>

#include "core/hdf5_io.hpp"
#include "modes/modal_file.hpp"

namespace fmbd::modes::layout {

/// One float64 dataset: full HDF5 path, shape, values in row-major order.
struct Array {
  std::string path;
  h5::Shape shape;
  std::vector<double> values;
};

/// Every float64 dataset the file holds for `data`, in writing order.
/// Sizes must already have been checked (validate_modal_data does it first).
std::vector<Array> float_arrays(const ModalData& data);

/// The root's string attributes after format and version, in writing order,
/// with the member of ModalData each holds.
inline constexpr std::pair<const char*, std::string ModalData::*> kRootTexts[] = {
    {"units", &ModalData::units},         {"body", &ModalData::body},
    {"mode_set", &ModalData::mode_set},   {"generator", &ModalData::generator},
    {"source_sha256", &ModalData::source_sha256}};
/// format, version or one of kRootTexts (not an extra attribute).
bool standard_root_attribute(const std::string& name);

/// Names joined by `separator` ("a,b,c"), and split back; "" is no names.
std::string join_list(const std::vector<std::string>& names, char separator);
std::vector<std::string> split_list(const std::string& text, char separator);

/// Row-major flattening of a matrix of any storage order.
std::vector<double> row_major(const MatrixXd& a);
/// rows x cols matrix from row-major `values` starting at `offset`.
MatrixXd from_row_major(const std::vector<double>& values, Eigen::Index rows, Eigen::Index cols,
                        std::size_t offset = 0);

/// Row-major multi-index of flat position `flat` in `shape`: "[1,2,0]".
std::string index_text(const h5::Shape& shape, std::size_t flat);

// /geometric_stiffness: the texts of modal_file.hpp's GeometricStiffnessCase.
/// Attribute `kind`: "angular_velocity_product", "angular_acceleration",
/// "linear_acceleration", "interface_force" or "interface_moment".
const char* kind_text(GeometricStiffnessCase::Kind kind);
/// The kind of a `kind` text; false when the text names none.
bool kind_from_text(const std::string& text, GeometricStiffnessCase::Kind& kind);
/// The kind texts, comma-separated (for messages).
std::string kind_texts();
/// Attribute `axes`: "x", "y" or "z" (a), or "xy" etc. (a, b) for products.
std::string axes_text(const GeometricStiffnessCase& c);
/// The dataset name the contract gives the case (omega_xz, alpha_y, accel_z,
/// <interface>:force_x, <interface>:moment_y); it encodes kind, axes and
/// interface, so a name that differs from it is inconsistent.
std::string case_name(const GeometricStiffnessCase& c);

}  // namespace fmbd::modes::layout
