#pragma once
// Small RAII wrappers over HDF5's C API, just what the modal file needs.
//
// Every failure throws fmbd::InputError naming the file and the HDF5 path
// ("modal file a.h5: dataset /first/M: expected shape [3,3,3], found [3,3]").
// HDF5's own error-stack printing is switched off (silence_errors) so that
// these messages are the only ones the user sees.
//
// Datasets are float64, row-major (HDF5's order: the last index varies
// fastest); a shape is the list of dimensions, {} for a scalar.
#include <hdf5.h>

#include <string>
#include <vector>

namespace fmbd::modes::h5 {

using Shape = std::vector<hsize_t>;

/// "[3,3]", "scalar" for {}.
std::string shape_text(const Shape& shape);
/// Number of elements: the product of the dimensions (1 for a scalar).
std::size_t element_count(const Shape& shape);

/// Turns off HDF5's automatic printing of its error stack (process-wide).
void silence_errors();

/// An HDF5 identifier that is closed when it goes out of scope. Move-only.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  /// Closes now; returns false when HDF5 reports a failure (e.g. on flush).
  bool reset();

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

/// An open file or group, with the names used in messages.
class Group {
 public:
  Group(Handle handle, std::string file, std::string path)
      : handle_(std::move(handle)), file_(std::move(file)), path_(std::move(path)) {}

  hid_t id() const { return handle_.get(); }
  /// Closes now (for a file: flushes and closes it); throws when HDF5 fails.
  void close();
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  /// HDF5 path of a child: "/first" + "M" -> "/first/M".
  std::string child_path(const std::string& name) const;
  /// "modal file <file>"; messages continue with ": dataset /x: ...".
  std::string where() const;

  // --- writing -------------------------------------------------------------
  /// New child group; with track_order its children list in creation order.
  Group create_group(const std::string& name, bool track_order = false) const;
  /// `values` row-major, values.size() == element_count(shape).
  void write_doubles(const std::string& name, const std::vector<double>& values,
                     const Shape& shape) const;
  void write_long(const std::string& name, long value) const;  ///< scalar int64
  /// Integer datasets (mesh connectivity of the view files, modes/mode_views.hpp):
  /// int64, or uint8 for VTK cell types; values.size() == element_count(shape).
  void write_longs(const std::string& name, const std::vector<long>& values, const Shape& shape) const;
  void write_bytes(const std::string& name, const std::vector<unsigned char>& values, const Shape& shape) const;
  /// A fixed-length ASCII string attribute (VTKHDF's `Type`: ParaView 5.11's
  /// reader refuses the variable-length UTF-8 strings of write_string_attribute).
  void write_ascii_attribute(const std::string& name, const std::string& value) const;
  /// An int64 array attribute (VTKHDF's `Version`).
  void write_longs_attribute(const std::string& name, const std::vector<long>& values) const;
  void write_string_attribute(const std::string& name, const std::string& value) const;
  void write_long_attribute(const std::string& name, long value) const;

  // --- reading -------------------------------------------------------------
  bool has_child(const std::string& name) const;
  Group open_group(const std::string& name) const;  ///< throws when missing
  /// A child dataset (or group) opened for its attributes: on the result only
  /// the attribute members, path() and where() apply. Throws when missing.
  Group open_object(const std::string& name) const;
  /// Names of the child links, in creation order when tracked, else by name.
  std::vector<std::string> child_names() const;
  /// Shape of a dataset; throws when it is missing or not a simple dataspace.
  Shape dataset_shape(const std::string& name) const;
  /// Reads a float dataset, checking that its shape equals `expected`.
  std::vector<double> read_doubles(const std::string& name, const Shape& expected) const;
  /// Reads a float dataset of any shape; `shape` receives it.
  std::vector<double> read_doubles_any(const std::string& name, Shape& shape) const;
  long read_long(const std::string& name) const;  ///< scalar integer dataset
  /// Reads an integer dataset of any integer type and shape; `shape` receives it.
  std::vector<long> read_longs_any(const std::string& name, Shape& shape) const;

  bool has_attribute(const std::string& name) const;
  std::vector<std::string> attribute_names() const;
  bool attribute_is_string(const std::string& name) const;
  std::string read_string_attribute(const std::string& name) const;
  long read_long_attribute(const std::string& name) const;

 private:
  [[noreturn]] void fail(const std::string& what, const std::string& name,
                         const std::string& problem) const;
  Handle open_dataset(const std::string& name) const;
  /// A dataset of any shape (into `shape`) whose type is of `type_class` (a
  /// float: float64), read as `memory_type`; `expected` names the type in messages.
  template <class T>
  std::vector<T> read_any(const std::string& name, Shape& shape, H5T_class_t type_class, hid_t memory_type,
                          const char* expected) const;
  void write_raw(const std::string& name, const void* values, std::size_t count, const Shape& shape, hid_t file_type,
                 hid_t memory_type) const;
  Handle open_attribute(const std::string& name) const;

  Handle handle_;
  std::string file_;
  std::string path_;
};

/// Creates (truncating) an HDF5 file. Closing it closes every object still
/// open in it, so that once close() returns the file is complete on disk.
/// Throws InputError naming `path`.
Group create_file(const std::string& path);
/// Opens an existing file read-only; a file that is not HDF5 or is truncated
/// gets "not an HDF5 file or truncated".
Group open_file(const std::string& path);
/// Opens the bytes of an HDF5 file held in memory, read-only (the core driver
/// with no backing store); `name` stands for the file in messages.
Group open_file_image(const std::string& bytes, const std::string& name);

}  // namespace fmbd::modes::h5
