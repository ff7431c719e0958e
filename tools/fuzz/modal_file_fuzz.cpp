// libFuzzer harness: the modal-file reader (modes/modal_file.hpp).
//
// Structure-aware: the input is a list of edits applied, through HDF5's own
// API, to a copy of a valid seed file (tests/fuzz/data/beam.pinned.h5) held
// in memory, which then goes to read_modal_file_image. Each edit is 11 bytes:
// an operation, a target (a dataset or an attribute of the seed, by index), an element index
// and 8 bytes of a double (or of text). Fuzzing the raw bytes of HDF5 instead
// would mostly exercise libhdf5's own parser, which is not this project's
// code; the edits reach every check of the reader: missing and reshaped
// datasets, other dtypes (float32, int64), NaN/inf/negative entries (modal
// mass, stiffness, frequencies, nodes), and changed or missing attributes.
#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/hdf5_io.hpp"
#include "modes/modal_file.hpp"
#include "tools/fuzz/fuzz_common.hpp"

namespace {

struct Seed {
  std::string bytes;
  std::vector<std::string> datasets;                         // full paths
  std::vector<std::pair<std::string, std::string>> attributes;  // object path, attribute name
};

herr_t visit(hid_t root, const char* name, const H5O_info_t* info, void* out) {
  auto* seed = static_cast<Seed*>(out);
  const std::string path = std::string("/") + (std::strcmp(name, ".") == 0 ? "" : name);
  if (info->type == H5O_TYPE_DATASET) seed->datasets.push_back(path);
  const hid_t obj = H5Oopen(root, name, H5P_DEFAULT);
  for (hsize_t k = 0; obj >= 0 && k < info->num_attrs; ++k) {
    char attr[256] = {0};
    if (H5Aget_name_by_idx(obj, ".", H5_INDEX_NAME, H5_ITER_INC, k, attr, sizeof attr, H5P_DEFAULT) > 0)
      seed->attributes.emplace_back(path, attr);
  }
  if (obj >= 0) H5Oclose(obj);
  return 0;
}

const Seed& seed() {
  static const Seed s = [] {
    Seed out;
    const std::string path = fmbd::fuzz::data_dir() + "/data/beam.pinned.h5";
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    out.bytes = ss.str();
    if (out.bytes.empty()) {
      std::fprintf(stderr, "modal_file_fuzz: seed %s missing\n", path.c_str());
      std::abort();
    }
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    // HDF5 keeps freed blocks (the metadata cache of each open) for reuse
    // instead of returning them: each run would otherwise map and fault them in.
    H5set_free_list_limits(-1, -1, -1, -1, -1, -1);
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    H5Ovisit2(f, H5_INDEX_NAME, H5_ITER_INC, visit, &out, H5O_INFO_BASIC | H5O_INFO_NUM_ATTRS);
    H5Fclose(f);
    return out;
  }();
  return s;
}

// Reads a dataset as doubles with its shape (false when it is not numeric).
bool read_all(hid_t f, const std::string& path, std::vector<double>& v, std::vector<hsize_t>& shape) {
  const hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  if (d < 0) return false;
  const hid_t sp = H5Dget_space(d);
  const int rank = H5Sget_simple_extent_ndims(sp);
  shape.assign(rank > 0 ? rank : 0, 0);
  if (rank > 0) H5Sget_simple_extent_dims(sp, shape.data(), nullptr);
  hsize_t n = 1;
  for (hsize_t x : shape) n *= x;
  v.assign(n, 0.0);
  const hid_t t = H5Dget_type(d);
  const bool numeric = H5Tget_class(t) == H5T_FLOAT || H5Tget_class(t) == H5T_INTEGER;
  const bool ok = numeric && (n == 0 || H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0);
  H5Tclose(t);
  H5Sclose(sp);
  H5Dclose(d);
  return ok;
}

void write_all(hid_t f, const std::string& path, const std::vector<double>& v, const std::vector<hsize_t>& shape,
               hid_t file_type) {
  H5Ldelete(f, path.c_str(), H5P_DEFAULT);
  const hid_t sp = shape.empty() ? H5Screate(H5S_SCALAR)
                                 : H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr);
  const hid_t d = H5Dcreate2(f, path.c_str(), file_type, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (d >= 0 && !v.empty()) H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  if (d >= 0) H5Dclose(d);
  H5Sclose(sp);
}

void apply(hid_t f, const uint8_t* e) {
  const Seed& s = seed();
  double value;
  std::memcpy(&value, e + 3, sizeof value);
  const std::string& ds = s.datasets[e[1] % s.datasets.size()];
  std::vector<double> v;
  std::vector<hsize_t> shape;
  switch (e[0] % 9) {
    case 0:  // one entry to an arbitrary double
    case 1:
      if (read_all(f, ds, v, shape) && !v.empty()) {
        v[e[2] % v.size()] = value;
        write_all(f, ds, v, shape, H5T_IEEE_F64LE);
      }
      break;
    case 2:  // one entry negated (a negative mass or stiffness, a negative node)
      if (read_all(f, ds, v, shape) && !v.empty()) {
        v[e[2] % v.size()] *= -1 - (e[3] % 4);
        write_all(f, ds, v, shape, H5T_IEEE_F64LE);
      }
      break;
    case 3:  // deleted
      H5Ldelete(f, ds.c_str(), H5P_DEFAULT);
      break;
    case 4:  // another dtype
      if (read_all(f, ds, v, shape))
        write_all(f, ds, v, shape, e[2] % 3 == 0 ? H5T_IEEE_F32LE : e[2] % 3 == 1 ? H5T_STD_I64LE : H5T_STD_I32LE);
      break;
    case 5:  // another shape
      if (read_all(f, ds, v, shape)) {
        if (!shape.empty() && e[2] % 2 == 0 && shape[0] > 0) {
          shape[0] -= 1;
          v.resize(v.size() - v.size() / (shape[0] + 1));
        } else {
          shape = {v.size()};
        }
        write_all(f, ds, v, shape, H5T_IEEE_F64LE);
      }
      break;
    case 6:  // an attribute deleted
    case 7:  // an attribute replaced by a string of the input
    case 8:  // ... or by an integer
      if (!s.attributes.empty()) {
        const auto& [obj, name] = s.attributes[e[1] % s.attributes.size()];
        const hid_t o = H5Oopen(f, obj.c_str(), H5P_DEFAULT);
        if (o < 0) break;
        H5Adelete(o, name.c_str());
        const hid_t sp = H5Screate(H5S_SCALAR);
        if (e[0] % 9 == 7) {
          std::string text(reinterpret_cast<const char*>(e + 3), 8);
          text.resize(std::min<size_t>(e[2] % 9, std::strlen(text.c_str())));
          const hid_t t = H5Tcopy(H5T_C_S1);
          H5Tset_size(t, H5T_VARIABLE);
          const hid_t a = H5Acreate2(o, name.c_str(), t, sp, H5P_DEFAULT, H5P_DEFAULT);
          const char* p = text.c_str();
          if (a >= 0) H5Awrite(a, t, &p), H5Aclose(a);
          H5Tclose(t);
        } else if (e[0] % 9 == 8) {
          long n = static_cast<long>(e[2]) - 128;
          const hid_t a = H5Acreate2(o, name.c_str(), H5T_STD_I64LE, sp, H5P_DEFAULT, H5P_DEFAULT);
          if (a >= 0) H5Awrite(a, H5T_NATIVE_LONG, &n), H5Aclose(a);
        }
        H5Sclose(sp);
        H5Oclose(o);
      }
      break;
  }
}

}  // namespace

// The seed opened writable in memory (the core driver, no backing store): the
// edits, then the reader on the same open file, so that an execution touches
// no disk and opens one file (each open allocates HDF5's metadata cache).
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  constexpr size_t kEdit = 11;
  if (size > 16 * kEdit) return 0;  // a few edits at a time keep each run fast
  const Seed& s = seed();
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(fapl, 64 * 1024, /*backing_store=*/false);
  H5Pset_file_image(fapl, const_cast<char*>(s.bytes.data()), s.bytes.size());
  const hid_t f = H5Fopen("edited.h5", H5F_ACC_RDWR, fapl);
  H5Pclose(fapl);
  if (f < 0) std::abort();
  for (size_t k = 0; k + kEdit <= size; k += kEdit) apply(f, data + k);
  const fmbd::modes::h5::Group root(fmbd::modes::h5::Handle(f, H5Fclose), "edited.h5", "/");
  fmbd::fuzz::expect_clean([&] { (void)fmbd::modes::read_modal_root(root, "edited.h5"); });
  return 0;
}
