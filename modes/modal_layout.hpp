#pragma once
// The modal file's float64 datasets as flat row-major arrays: the one place
// that maps ModalData's Eigen (column-major) members to the file layout of
// ../shared/spec/modal-file.md and back. Used by the writer, the reader and
// the finiteness check of validate_modal_data.
#include <string>
#include <vector>

#include "modes/hdf5_io.hpp"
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

/// Row-major flattening of a matrix of any storage order.
std::vector<double> row_major(const MatrixXd& a);
/// rows x cols matrix from row-major `values` starting at `offset`.
MatrixXd from_row_major(const std::vector<double>& values, Eigen::Index rows, Eigen::Index cols,
                        std::size_t offset = 0);

/// Row-major multi-index of flat position `flat` in `shape`: "[1,2,0]".
std::string index_text(const h5::Shape& shape, std::size_t flat);

}  // namespace fmbd::modes::layout
