// The project's errors as Python exceptions with the same messages:
// InputError derives from ValueError (bad input: file, field, what was
// expected and found), NumericalError and InternalError from RuntimeError.
#include "core/errors.hpp"
#include "python/bindings.hpp"

namespace fmbd::python {

void bind_errors(py::module_& m) {
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<NumericalError>(m, "NumericalError", PyExc_RuntimeError);
  py::register_exception<InternalError>(m, "InternalError", PyExc_RuntimeError);
}

}  // namespace fmbd::python
