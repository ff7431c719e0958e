#pragma once
// Shared pieces of the fmbd Python module: one bind_* function per area (one
// file each), and the NumPy views the bindings return.
//
// Views, not copies: Eigen matrices and the sampled histories are returned as
// read-only NumPy arrays over the C++ memory, with the Python object that owns
// it as their base (so the array keeps it alive). Copying is left to the
// caller (np.array(view)). The few attributes that copy say so in their doc.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include "core/errors.hpp"
#include <nlohmann/json.hpp>
#include <vector>

namespace fmbd::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_modal(py::module_& m);
void bind_genmodes(py::module_& m);
void bind_scene(py::module_& m);
void bind_simulator(py::module_& m);

/// A read-only array over `data` with `shape` and `strides` (bytes), kept alive by `owner`.
inline py::array view(const double* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides,
                      py::handle owner) {
  py::array a(py::dtype::of<double>(), std::move(shape), std::move(strides), data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}
/// A column-major Eigen matrix or vector as a read-only view ([rows, cols], or [n] when `vector`).
template <class Derived>
py::array view(const Eigen::PlainObjectBase<Derived>& m, py::handle owner, bool vector = false) {
  constexpr py::ssize_t s = sizeof(double);
  if (vector) return view(m.data(), {m.size()}, {s}, owner);
  return view(m.data(), {m.rows(), m.cols()}, {s, s * m.rows()}, owner);
}
/// nlohmann JSON to Python objects (through the json module: one format, no hand-written walk).
inline py::object to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

}  // namespace fmbd::python
