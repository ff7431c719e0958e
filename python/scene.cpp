// fmbd.Scene: a scene from a file or a dict, with mbrun's overrides
// (scene/scene_overrides.hpp); run() -> fmbd.Run, linearize() ->
// fmbd.Linearization (scene/run.hpp, multibody/linearize.hpp).
#include "python/scene.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "scene/run.hpp"
#include "scene/scene_overrides.hpp"
#include "core/validate.hpp"

namespace fmbd::python {
namespace mb = multibody;

py::dict history_signals(const mb::TimeHistory& h, py::handle owner) {
  py::dict d;
  const py::ssize_t nt = h.samples();
  for (size_t s = 0; s < h.signals.size(); ++s) {
    const py::ssize_t k = h.signals[s].width();
    d[py::str(h.signals[s].name)] = view(h.values[s].data(), {nt, k}, {k * py::ssize_t(sizeof(double)), sizeof(double)}, owner);
  }
  return d;
}

namespace {

// A finished run: the report and the scene it ran (for its summaries).
struct PyRun {
  mb::Scene scene;
  mb::RunReport report;
};

// The overrides as keyword arguments (scene/scene_overrides.hpp names them
// as Python spells them: t_end, rtol, ...).
mb::TermChoice term_of(const std::optional<std::string>& t, const char* what) {
  if (*t == "on") return mb::TermChoice::On;
  if (*t == "off") return mb::TermChoice::Off;
  if (*t == "auto") return mb::TermChoice::Auto;
  throw InputError(msg(what, ": expected on, off or auto, found '", *t, "'"));
}

mb::SceneOverrides overrides_of(std::optional<double> t_end, std::optional<std::string> integrator,
                                std::optional<double> rtol, std::optional<double> atol, std::optional<double> max_steps,
                                std::optional<std::string> jacobian, std::optional<double> interval,
                                std::optional<std::string> first_order, std::optional<std::string> second_order,
                                const std::map<std::string, int>& modes, const std::map<std::string, double>& cutoff_hz) {
  mb::SceneOverrides o;
  o.t_end = t_end;
  if (integrator) o.method = mb::method_from_name(*integrator);
  o.rtol = rtol;
  o.atol = atol;
  if (max_steps) {
    if (!(*max_steps >= 1 && *max_steps <= core::kMaxSteps.value()))
      throw InputError(msg("max_steps: expected a count in [1, ", core::kMaxSteps.value(), "], found ", *max_steps));
    o.max_steps = static_cast<long>(*max_steps);
  }
  if (jacobian) o.jacobian = mb::jacobian_from_name(*jacobian);
  o.output_interval = interval;
  if (first_order) o.first_order = term_of(first_order, "first_order");
  if (second_order) o.second_order = term_of(second_order, "second_order");
  for (const auto& [b, n] : modes) {
    if (n < 0) throw InputError(msg("modes: body '", b, "': expected a count >= 0, found ", n));
    o.bodies[b].cut = fmbd::modes::CutRequest::modes(n);
  }
  for (const auto& [b, f] : cutoff_hz) {
    if (!(f > 0) || !std::isfinite(f)) throw InputError(msg("cutoff_hz: body '", b, "': expected a frequency > 0, found ", f));
    o.bodies[b].cut = fmbd::modes::CutRequest::cutoff(f);
  }
  return o;
}

std::shared_ptr<PyScene> make_scene(py::object source, std::optional<std::string> modal_dir, std::optional<std::string> name,
                                    const mb::SceneOverrides& o) {
  auto s = std::make_shared<PyScene>();
  if (py::isinstance<py::dict>(source)) {
    // JSON is YAML: the dict goes through the scene parser like a file, so the
    // same checks and messages apply ("NAME:LINE: ...", LINE of json.dumps(d, indent=1)).
    const std::string text = py::module_::import("json").attr("dumps")(source, py::arg("indent") = 1).cast<std::string>();
    const std::string base = modal_dir.value_or(std::filesystem::current_path().string());
    s->scene = mb::parse_scene(text, name.value_or("<scene dict>"), base);
  } else {
    const std::string path = py::str(py::module_::import("os").attr("fspath")(source));
    s->scene = mb::read_scene(path, modal_dir.value_or(""));
  }
  mb::apply_overrides(s->scene, o);
  return s;
}

py::dict integrator_dict(const mb::IntegratorOptions& o) {
  using namespace pybind11::literals;
  return py::dict("method"_a = mb::method_name(o.method), "rtol"_a = o.rtol, "atol"_a = o.atol, "step"_a = o.step,
                  "max_step"_a = o.max_step, "order"_a = o.order, "max_steps"_a = o.max_steps,
                  "jacobian"_a = mb::jacobian_name(o.jacobian));
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<PyRun, std::shared_ptr<PyRun>>(m, "Run", R"(The result of Scene.run().

time [nt] and signals {name: [nt, k]} are read-only views of the sampled
histories (names as in the HDF5 file: "pin.q", "beam.eta", "energy", ...);
run["pin.q"] is signals["pin.q"]. columns and units describe each signal;
stats is the run's summary as mbrun --json gives it (integrator statistics,
run time, drifts, validity warnings); summary is mbrun's text summary.)")
      .def_property_readonly("time", [](py::object self) {
        const auto& t = self.cast<const PyRun&>().report.history.time;
        return view(t.data(), {static_cast<py::ssize_t>(t.size())}, {sizeof(double)}, self);
      })
      .def_property_readonly("signals", [](py::object self) { return history_signals(self.cast<const PyRun&>().report.history, self); })
      .def("__getitem__", [](py::object self, const std::string& name) {
        const auto& h = self.cast<const PyRun&>().report.history;
        int k = 0;
        const auto& v = h.values_of(name, k);  // InputError naming the signal
        const py::ssize_t nt = h.samples();
        return view(v.data(), {nt, k}, {k * py::ssize_t(sizeof(double)), sizeof(double)}, self);
      })
      .def_property_readonly("columns", [](const PyRun& r) {
        std::map<std::string, std::vector<std::string>> c;
        for (const auto& s : r.report.history.signals) c[s.name] = s.columns;
        return c;
      })
      .def_property_readonly("units", [](const PyRun& r) {
        std::map<std::string, std::string> u;
        for (const auto& s : r.report.history.signals) u[s.name] = s.unit;
        return u;
      })
      .def_property_readonly("complete", [](const PyRun& r) { return r.report.result.complete; })
      .def_property_readonly("message", [](const PyRun& r) { return r.report.result.message; })
      .def_property_readonly("stats", [](const PyRun& r) { return to_python(mb::summary_json(r.scene, r.report)); })
      .def_property_readonly("summary", [](const PyRun& r) { return mb::summary_text(r.scene, r.report); })
      .def("__repr__", [](const PyRun& r) {
        return msg("<fmbd.Run ", r.scene.path, ": ", r.report.history.samples(), " samples of ",
                   r.report.history.signals.size(), " signals, ", r.report.result.complete ? "complete" : "stopped early",
                   ">");
      });

  py::class_<mb::Linearization, std::shared_ptr<mb::Linearization>>(m, "Linearization", R"(Scene.linearize(): Eq. 32 about the initial state,
  M du_dot + C du + K dq = B w  over the free DOFs (multibody/linearize.hpp).
frequencies_hz, omega2 [n]; modes [n,n] (columns, Phi^T M Phi = I); influence =
Phi^T B [n, inputs] with input_names; M, K, C [n,n]; B [n, inputs]; dof_names;
unstable (mode indices), mass_condition, stiffness_asymmetry, method. Arrays are views.)")
      .def_property_readonly("frequencies_hz", [](py::object s) { return view(s.cast<const mb::Linearization&>().frequencies_hz, s, true); })
      .def_property_readonly("omega2", [](py::object s) { return view(s.cast<const mb::Linearization&>().omega2, s, true); })
      .def_property_readonly("modes", [](py::object s) { return view(s.cast<const mb::Linearization&>().modes, s); })
      .def_property_readonly("influence", [](py::object s) { return view(s.cast<const mb::Linearization&>().influence, s); })
      .def_property_readonly("M", [](py::object s) { return view(s.cast<const mb::Linearization&>().M, s); })
      .def_property_readonly("K", [](py::object s) { return view(s.cast<const mb::Linearization&>().K, s); })
      .def_property_readonly("C", [](py::object s) { return view(s.cast<const mb::Linearization&>().C, s); })
      .def_property_readonly("B", [](py::object s) { return view(s.cast<const mb::Linearization&>().B, s); })
      .def_readonly("input_names", &mb::Linearization::input_names)
      .def_readonly("dof_names", &mb::Linearization::dof_names)
      .def_readonly("unstable", &mb::Linearization::unstable)
      .def_readonly("mass_condition", &mb::Linearization::mass_condition)
      .def_readonly("stiffness_asymmetry", &mb::Linearization::stiffness_asymmetry)
      .def_readonly("method", &mb::Linearization::method);

  py::class_<PyScene, std::shared_ptr<PyScene>>(m, "Scene", R"(A scene (docs/scene.md) from a file or a dict.

Scene(source, modal_dir=None, name=None, t_end=None, integrator=None, rtol=None,
      atol=None, max_steps=None, jacobian=None, interval=None, first_order=None,
      second_order=None, modes={}, cutoff_hz={})

source: a path, or a dict with the fields of a scene file (angles in degrees, as
in the file); a dict is parsed by the same parser, so the same checks and
messages apply, its lines being those of json.dumps(source, indent=1), and its
modal files are found in modal_dir (default: the current folder). The keyword
overrides are mbrun's flags (--t-end, --integrator, --rtol, --atol, --max-steps,
--jacobian), the output interval, the term choices for every body (on, off,
auto), and per-body cuts {body: N} or {body: Hz} as the scene's modes and
cutoff_hz. Errors: fmbd.InputError (a ValueError) naming file, line and field.)")
      .def(py::init([](py::object source, std::optional<std::string> modal_dir, std::optional<std::string> name,
                       std::optional<double> t_end, std::optional<std::string> integrator, std::optional<double> rtol,
                       std::optional<double> atol, std::optional<double> max_steps, std::optional<std::string> jacobian,
                       std::optional<double> interval, std::optional<std::string> first_order,
                       std::optional<std::string> second_order, const std::map<std::string, int>& modes,
                       const std::map<std::string, double>& cutoff_hz) {
             return make_scene(source, modal_dir, name,
                               overrides_of(t_end, integrator, rtol, atol, max_steps, jacobian, interval, first_order,
                                            second_order, modes, cutoff_hz));
           }),
           py::arg("source"), py::kw_only(), py::arg("modal_dir") = py::none(), py::arg("name") = py::none(),
           py::arg("t_end") = py::none(), py::arg("integrator") = py::none(), py::arg("rtol") = py::none(),
           py::arg("atol") = py::none(), py::arg("max_steps") = py::none(), py::arg("jacobian") = py::none(),
           py::arg("interval") = py::none(), py::arg("first_order") = py::none(), py::arg("second_order") = py::none(),
           py::arg("modes") = std::map<std::string, int>{}, py::arg("cutoff_hz") = std::map<std::string, double>{})
      .def_property_readonly("path", [](const PyScene& s) { return s.scene.path; })
      .def_property_readonly("units", [](const PyScene& s) { return s.scene.units; })
      .def_property_readonly("t_end", [](const PyScene& s) { return s.scene.t_end; })
      .def_property_readonly("integrator", [](const PyScene& s) { return integrator_dict(s.scene.integrator); })
      .def_property_readonly("notes", [](const PyScene& s) { return s.scene.notes; })
      .def_property_readonly("bodies", [](const PyScene& s) {
        std::vector<std::string> n;
        for (const auto& b : s.scene.spec.bodies) n.push_back(b.name);
        return n;
      })
      .def_property_readonly("loads", [](const PyScene& s) {
        std::vector<std::string> n;
        for (const auto& l : s.scene.spec.joint_loads) n.push_back(l.name);
        for (const auto& l : s.scene.spec.node_loads) n.push_back(l.name);
        return n;
      })
      .def_property_readonly("options", [](const PyScene& s) { return mb::resolved_options(s.scene, ""); },
                             "the resolved options, as mbrun prints them")
      .def(
          "run",
          [](const PyScene& s, std::optional<std::string> output, bool progress) {
            if (output) core::require_output_file(*output, "output");  // before the run, as mbrun's
            auto r = std::make_shared<PyRun>();
            r->scene = s.scene;
            const mb::System sys = mb::build_scene_system(r->scene);
            mb::ProgressCallback cb;
            if (progress)
              cb = [](double t, double te) {
                py::module_::import("sys").attr("stderr").attr("write")(
                    msg("fmbd: t = ", t, " / ", te, " (", static_cast<int>(100 * t / te), "%)\n"));
              };
            r->report = mb::run_scene(sys, r->scene, cb);
            if (output) {  // the file mbrun writes
              auto attrs = mb::resolved_options(r->scene, *output);
              attrs["terms"] = r->report.terms;
              mb::write_history_hdf5(*output, r->report.history, r->scene.units, r->report.result.complete,
                                     r->report.result.message, attrs);
            }
            return r;
          },
          py::arg("output") = py::none(), py::arg("progress") = false,
          R"(Runs the scene to t_end (mbrun). Returns fmbd.Run; a run that stops early has
complete False and its message (no exception), as mbrun writes its partial output.
output: also write the HDF5 time-history file mbrun writes (here a file name;
mbrun -o names its folder). progress: print the time reached about once a second
on stderr.)")
      .def(
          "linearize",
          [](const PyScene& s, std::optional<std::vector<std::string>> inputs) {
            const mb::System sys = mb::build_scene_system(s.scene);
            return std::make_shared<mb::Linearization>(
                mb::linearize(sys, mb::initial_state(sys), inputs.value_or(s.scene.linearize_inputs)));
          },
          py::arg("inputs") = py::none(),
          "Linearises at the initial state (mbrun --linearize); inputs: load names (default: the scene's linearize "
          "inputs, else every load).")
      .def("__repr__", [](const PyScene& s) {
        return msg("<fmbd.Scene ", s.scene.path, ": ", s.scene.spec.bodies.size(), " bodies, t_end ", s.scene.t_end,
                   ", ", mb::method_name(s.scene.integrator.method), ">");
      });
}

}  // namespace fmbd::python
