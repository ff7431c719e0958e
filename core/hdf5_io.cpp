#include "core/hdf5_io.hpp"

#include <algorithm>
#include <filesystem>
#include <utility>

#include "core/files.hpp"
#include "core/errors.hpp"

namespace fmbd::modes::h5 {

namespace {
// HDF5 registers an atexit handler that closes every file still open. A file
// whose flush failed (a full disk) cannot be closed and stays open; closing it
// again at exit segfaulted after the clear error was printed (issue 14). The
// handler is switched off before the first HDF5 call (a static initialiser):
// every file is closed explicitly, and at exit the OS releases what a failed
// close left.
const bool kNoAtExit = [] {
  H5dont_atexit();
  return true;
}();
}  // namespace

std::string shape_text(const Shape& shape) {
  if (shape.empty()) return "scalar";
  std::string text = "[";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i > 0) text += ",";
    text += std::to_string(shape[i]);
  }
  return text + "]";
}

std::size_t element_count(const Shape& shape) {
  std::size_t n = 1;
  for (hsize_t d : shape) n *= static_cast<std::size_t>(d);
  return n;
}

void silence_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

Handle::Handle(Handle&& other) noexcept
    : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = std::exchange(other.id_, H5I_INVALID_HID);
    closer_ = other.closer_;
  }
  return *this;
}

bool Handle::reset() {
  bool ok = true;
  if (id_ >= 0 && closer_ != nullptr) ok = closer_(id_) >= 0;
  id_ = H5I_INVALID_HID;
  return ok;
}

namespace {

Handle scalar_space() { return Handle(H5Screate(H5S_SCALAR), H5Sclose); }

Handle simple_space(const Shape& shape) {
  if (shape.empty()) return scalar_space();
  return Handle(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), H5Sclose);
}

// Variable-length UTF-8 string type: what h5py and most tools read as str.
Handle string_type() {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (type.valid()) {
    H5Tset_size(type.get(), H5T_VARIABLE);
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
  }
  return type;
}

// The names H5Literate (Info = H5L_info_t) or H5Aiterate2 (H5A_info_t)
// visits at `id` in `index` order; false when HDF5 fails.
template <class Info, class Iterate>
bool collect_names(Iterate iterate, hid_t id, H5_index_t index, std::vector<std::string>& names) {
  const auto collect = [](hid_t, const char* name, const Info*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  hsize_t position = 0;
  return iterate(id, index, H5_ITER_INC, &position, collect, &names) >= 0;
}

std::string attribute_label(const std::string& name, const std::string& path) {
  return msg("'", name, "' on ", path);
}

}  // namespace

void Group::close() {
  if (!handle_.reset()) throw InputError(msg(where(), ": HDF5 could not flush and close the file (is the disk full or the quota exceeded?)"));
}

std::string Group::child_path(const std::string& name) const {
  return path_ == "/" ? "/" + name : path_ + "/" + name;
}

std::string Group::where() const { return "modal file " + file_; }

void Group::fail(const std::string& what, const std::string& name,
                 const std::string& problem) const {
  throw InputError(msg(where(), ": ", what, " ", name, ": ", problem));
}

Group Group::create_group(const std::string& name, bool track_order) const {
  Handle plist(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  if (track_order && plist.valid())
    H5Pset_link_creation_order(plist.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  Handle group(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, plist.get(), H5P_DEFAULT), H5Gclose);
  if (!group.valid()) fail("group", child_path(name), "HDF5 could not create it");
  return Group(std::move(group), file_, child_path(name));
}

void Group::write_raw(const std::string& name, const void* values, std::size_t count, const Shape& shape,
                      hid_t file_type, hid_t memory_type) const {
  FMBD_CHECK(count == element_count(shape), name);
  Handle space = simple_space(shape);
  Handle set(H5Dcreate2(id(), name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!set.valid()) fail("dataset", child_path(name), "HDF5 could not create it");
  if (count > 0 && H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values) < 0)
    fail("dataset", child_path(name), "HDF5 could not write it");
}

void Group::write_doubles(const std::string& name, const std::vector<double>& values,
                          const Shape& shape) const {
  write_raw(name, values.data(), values.size(), shape, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}

void Group::write_longs(const std::string& name, const std::vector<long>& values, const Shape& shape) const {
  write_raw(name, values.data(), values.size(), shape, H5T_STD_I64LE, H5T_NATIVE_LONG);
}

void Group::write_bytes(const std::string& name, const std::vector<unsigned char>& values, const Shape& shape) const {
  write_raw(name, values.data(), values.size(), shape, H5T_STD_U8LE, H5T_NATIVE_UCHAR);
}

void Group::write_long(const std::string& name, long value) const {
  write_raw(name, &value, 1, {}, H5T_STD_I64LE, H5T_NATIVE_LONG);
}

void Group::write_ascii_attribute(const std::string& name, const std::string& value) const {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (!type.valid() || H5Tset_size(type.get(), std::max<std::size_t>(1, value.size())) < 0 ||
      H5Tset_strpad(type.get(), H5T_STR_NULLPAD) < 0 || H5Tset_cset(type.get(), H5T_CSET_ASCII) < 0)
    fail("attribute", attribute_label(name, path_), "HDF5 could not make its string type");
  Handle space = scalar_space();
  Handle attr(H5Acreate2(id(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  std::string text = value.empty() ? std::string(1, '\0') : value;
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), text.data()) < 0)
    fail("attribute", attribute_label(name, path_), "HDF5 could not write it");
}

void Group::write_longs_attribute(const std::string& name, const std::vector<long>& values) const {
  Handle space = simple_space({values.size()});
  Handle attr(H5Acreate2(id(), name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_LONG, values.data()) < 0)
    fail("attribute", attribute_label(name, path_), "HDF5 could not write it");
}

void Group::write_string_attribute(const std::string& name, const std::string& value) const {
  Handle type = string_type();
  Handle space = scalar_space();
  Handle attr(H5Acreate2(id(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  const char* text = value.c_str();
  if (!attr.valid() || H5Awrite(attr.get(), type.get(), &text) < 0)
    fail("attribute", attribute_label(name, path_), "HDF5 could not write it");
}

void Group::write_long_attribute(const std::string& name, long value) const {
  Handle space = scalar_space();
  Handle attr(H5Acreate2(id(), name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  if (!attr.valid() || H5Awrite(attr.get(), H5T_NATIVE_LONG, &value) < 0)
    fail("attribute", attribute_label(name, path_), "HDF5 could not write it");
}

bool Group::has_child(const std::string& name) const {
  return H5Lexists(id(), name.c_str(), H5P_DEFAULT) > 0 &&
         H5Oexists_by_name(id(), name.c_str(), H5P_DEFAULT) > 0;
}

Group Group::open_group(const std::string& name) const {
  if (!has_child(name)) fail("group", child_path(name), "missing");
  Handle group(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), H5Gclose);
  if (!group.valid()) fail("group", child_path(name), "cannot be opened as a group");
  return Group(std::move(group), file_, child_path(name));
}

Group Group::open_object(const std::string& name) const {
  if (!has_child(name)) fail("dataset", child_path(name), "missing");
  Handle object(H5Oopen(id(), name.c_str(), H5P_DEFAULT), H5Oclose);
  if (!object.valid()) fail("dataset", child_path(name), "cannot be opened");
  return Group(std::move(object), file_, child_path(name));
}

std::vector<std::string> Group::child_names() const {
  unsigned flags = 0;
  Handle plist(H5Gget_create_plist(id()), H5Pclose);
  if (plist.valid()) H5Pget_link_creation_order(plist.get(), &flags);
  const H5_index_t index = (flags & H5P_CRT_ORDER_INDEXED) ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
  std::vector<std::string> names;
  if (!collect_names<H5L_info_t>(H5Literate, id(), index, names))
    fail("group", path_, "HDF5 could not list its members");
  return names;
}

Handle Group::open_dataset(const std::string& name) const {
  if (!has_child(name)) fail("dataset", child_path(name), "missing");
  Handle set(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.valid()) fail("dataset", child_path(name), "cannot be opened as a dataset");
  return set;
}

Shape Group::dataset_shape(const std::string& name) const {
  Handle set = open_dataset(name);
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const H5S_class_t kind = space.valid() ? H5Sget_simple_extent_type(space.get()) : H5S_NO_CLASS;
  if (kind == H5S_SCALAR) return {};
  if (kind != H5S_SIMPLE) fail("dataset", child_path(name), "has no readable shape");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail("dataset", child_path(name), "has no readable shape");
  Shape shape(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), shape.data(), nullptr);
  return shape;
}

template <class T>
std::vector<T> Group::read_any(const std::string& name, Shape& shape, H5T_class_t type_class, hid_t memory_type,
                               const char* expected) const {
  shape = dataset_shape(name);
  Handle set = open_dataset(name);
  Handle type(H5Dget_type(set.get()), H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != type_class)
    fail("dataset", child_path(name), msg("expected ", expected, ", found another type"));
  if (type_class == H5T_FLOAT && H5Tget_size(type.get()) != 8)
    fail("dataset", child_path(name), msg("expected float64 values, found a ", 8 * H5Tget_size(type.get()),
                                          "-bit float (write it as float64)"));
  std::vector<T> values(element_count(shape));
  if (!values.empty() && H5Dread(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    fail("dataset", child_path(name), "HDF5 could not read it (file damaged?)");
  return values;
}

std::vector<double> Group::read_doubles_any(const std::string& name, Shape& shape) const {
  return read_any<double>(name, shape, H5T_FLOAT, H5T_NATIVE_DOUBLE, "float64 values");
}

std::vector<double> Group::read_doubles(const std::string& name, const Shape& expected) const {
  const Shape found = dataset_shape(name);
  if (found != expected)
    fail("dataset", child_path(name),
         msg("expected shape ", shape_text(expected), ", found ", shape_text(found)));
  Shape shape;
  return read_doubles_any(name, shape);
}

long Group::read_long(const std::string& name) const {
  const Shape found = dataset_shape(name);
  if (!found.empty() && element_count(found) != 1)
    fail("dataset", child_path(name), msg("expected a scalar, found shape ", shape_text(found)));
  Shape shape;
  return read_longs_any(name, shape)[0];
}

std::vector<long> Group::read_longs_any(const std::string& name, Shape& shape) const {
  return read_any<long>(name, shape, H5T_INTEGER, H5T_NATIVE_LONG, "integers");
}

bool Group::has_attribute(const std::string& name) const {
  return H5Aexists(id(), name.c_str()) > 0;
}

std::vector<std::string> Group::attribute_names() const {
  std::vector<std::string> names;
  if (!collect_names<H5A_info_t>(H5Aiterate2, id(), H5_INDEX_NAME, names))
    fail("group", path_, "HDF5 could not list its attributes");
  return names;
}

Handle Group::open_attribute(const std::string& name) const {
  if (!has_attribute(name)) fail("attribute", attribute_label(name, path_), "missing");
  Handle attr(H5Aopen(id(), name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) fail("attribute", attribute_label(name, path_), "cannot be opened");
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  if (!space.valid() || H5Sget_simple_extent_npoints(space.get()) != 1)
    fail("attribute", attribute_label(name, path_), "expected a single value");
  return attr;
}

bool Group::attribute_is_string(const std::string& name) const {
  Handle attr = open_attribute(name);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  return type.valid() && H5Tget_class(type.get()) == H5T_STRING;
}

std::string Group::read_string_attribute(const std::string& name) const {
  Handle attr = open_attribute(name);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING)
    fail("attribute", attribute_label(name, path_), "expected a string, found another type");
  const htri_t variable = H5Tis_variable_str(type.get());
  if (variable > 0) {
    Handle memory = string_type();
    char* text = nullptr;
    if (H5Aread(attr.get(), memory.get(), &text) < 0 || text == nullptr)
      fail("attribute", attribute_label(name, path_), "HDF5 could not read it");
    std::string value(text);
    H5free_memory(text);
    return value;
  }
  // Fixed-length string (as other writers may produce): strip the padding.
  const std::size_t size = H5Tget_size(type.get());
  Handle memory(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(memory.get(), size + 1);
  std::string buffer(size + 1, '\0');
  if (H5Aread(attr.get(), memory.get(), buffer.data()) < 0)
    fail("attribute", attribute_label(name, path_), "HDF5 could not read it");
  buffer.resize(buffer.find('\0') == std::string::npos ? size : buffer.find('\0'));
  while (!buffer.empty() && buffer.back() == ' ') buffer.pop_back();
  return buffer;
}

long Group::read_long_attribute(const std::string& name) const {
  Handle attr = open_attribute(name);
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  if (!type.valid() || H5Tget_class(type.get()) != H5T_INTEGER)
    fail("attribute", attribute_label(name, path_), "expected an integer, found another type");
  long value = 0;
  if (H5Aread(attr.get(), H5T_NATIVE_LONG, &value) < 0)
    fail("attribute", attribute_label(name, path_), "HDF5 could not read it");
  return value;
}

Group create_file(const std::string& path) {
  silence_errors();
  Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (access.valid()) H5Pset_fclose_degree(access.get(), H5F_CLOSE_STRONG);
  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose);
  if (!file.valid()) throw InputError(msg("modal file ", path, ": HDF5 could not create it"));
  return Group(std::move(file), path, "/");
}

Group open_file(const std::string& path) {
  silence_errors();
  core::require_input_file(path, "modal file");
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw InputError(msg("modal file ", path, ": not an HDF5 file or truncated"));
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw InputError(msg("modal file ", path, ": not an HDF5 file or truncated"));
  return Group(std::move(file), path, "/");
}

Group open_file_image(const std::string& bytes, const std::string& name) {
  silence_errors();
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  // The image is copied into the driver's own buffer; nothing is written back.
  const bool ready = fapl.valid() && H5Pset_fapl_core(fapl.get(), 64 * 1024, /*backing_store=*/false) >= 0 &&
                     H5Pset_file_image(fapl.get(), const_cast<char*>(bytes.data()), bytes.size()) >= 0;
  if (!ready) throw InputError(msg("modal file ", name, ": cannot open the image in memory"));
  Handle file(H5Fopen(name.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose);
  if (!file.valid()) throw InputError(msg("modal file ", name, ": not an HDF5 file or truncated"));
  return Group(std::move(file), name, "/");
}

}  // namespace fmbd::modes::h5
