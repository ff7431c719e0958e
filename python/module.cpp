// The fmbd Python module: the pipeline from a script (issue 19).
#include "python/bindings.hpp"

PYBIND11_MODULE(fmbd, m) {
  m.doc() =
      "fmbd: flexible multibody dynamics. genmodes() writes and returns component mode sets, read_modal() "
      "reads a modal file, Scene runs, linearises and steps a scene (see help(fmbd.Scene)).";
  fmbd::python::bind_errors(m);
  fmbd::python::bind_modal(m);
  fmbd::python::bind_genmodes(m);
  fmbd::python::bind_scene(m);
  fmbd::python::bind_simulator(m);
}
