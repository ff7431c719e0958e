// fmbd.genmodes(): the genmodes pipeline (tools/lib/genmodes_run.hpp) from
// Python, returning one fmbd.ModeSet per set, each with its data (the file's
// contents, fmbd.ModalData) and, when computed, the checks genmodes prints.
#include <pybind11/stl.h>

#include "python/bindings.hpp"
#include "tools/lib/genmodes_run.hpp"

namespace fmbd::python {
namespace {

using tools::GenmodesSet;

// progress: True prints "genmodes: LINE" on sys.stderr, a callable gets each line, False/None nothing.
tools::GenmodesProgress progress_of(py::object progress, const char* tool) {
  if (progress.is_none() || (py::isinstance<py::bool_>(progress) && !progress.cast<bool>())) return {};
  if (py::isinstance<py::bool_>(progress))
    return [tool](const std::string& line) {
      py::module_::import("sys").attr("stderr").attr("write")(msg(tool, ": ", line, "\n"));
    };
  return [progress](const std::string& line) { progress(line); };
}

}  // namespace

void bind_genmodes(py::module_& m) {
  py::class_<GenmodesSet, std::shared_ptr<GenmodesSet>>(m, "ModeSet", R"(One mode set written by fmbd.genmodes().

name, file, skipped (the file was up to date and was read back), modal (the
fmbd.ModalData of the file) and diagnostics (the checks genmodes prints, as a dict:
rigid modes, residuals, joint_checks (Eqs. 27-28), completeness, condition of the
rigid-elastic mass block, warnings, notes; None when skipped). Every attribute
of ModalData is also an attribute of the set: s.frequency_hz, s.alpha, s.M ...)")
      .def_property_readonly("name", [](const GenmodesSet& s) { return s.name; })
      .def_property_readonly("file", [](const GenmodesSet& s) { return s.file; })
      .def_property_readonly("skipped", [](const GenmodesSet& s) { return s.skipped; })
      .def_property_readonly("modal",
                             [](const GenmodesSet& s) { return std::const_pointer_cast<modes::ModalData>(s.data); })
      .def_property_readonly("diagnostics",
                             [](const GenmodesSet& s) -> py::object {
                               if (!s.report) return py::none();
                               return to_python(tools::mode_set_report_json(*s.report));
                             })
      .def("__getattr__", [](const GenmodesSet& s, const std::string& name) -> py::object {
        const py::object data = py::cast(std::const_pointer_cast<modes::ModalData>(s.data));
        return data.attr(name.c_str());  // a py::object, not an accessor of the temporary
      })
      .def("__repr__", [](const GenmodesSet& s) {
        return msg("<fmbd.ModeSet '", s.name, "' -> ", s.file, ": ", s.data->num_modes(), " modes",
                   s.skipped ? ", up to date (skipped)" : "", ">");
      });

  m.def(
      "genmodes",
      [](const std::string& spec_path, std::optional<std::string> set, const std::string& out_dir, bool force,
         py::object progress) {
        tools::GenmodesOptions o;
        o.set = set.value_or("");
        o.out_dir = out_dir;
        o.force = force;
        auto run = tools::run_genmodes(spec_path, o, progress_of(progress, "genmodes"));
        std::vector<std::shared_ptr<GenmodesSet>> sets;
        for (auto& s : run.sets) sets.push_back(std::make_shared<GenmodesSet>(std::move(s)));
        return sets;
      },
      py::arg("spec_path"), py::arg("set") = py::none(), py::arg("out_dir") = ".", py::arg("force") = false,
      py::arg("progress") = true,
      R"(Runs genmodes on a component spec: writes <out_dir>/<body>.<set>.h5 for each mode set
(or only `set`) and returns the fmbd.ModeSet list. As the genmodes program: sets whose
file is up to date are read back, not recomputed, unless force=True. progress: True
prints the progress lines on stderr, a callable receives them, False is quiet.
Errors: fmbd.InputError (a ValueError) naming the spec, line and field.)");
}

}  // namespace fmbd::python
