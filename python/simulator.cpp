// fmbd.Simulator (Scene.simulator()): a scene advanced step by step for
// control loops, the loads set from Python between steps (scene/stepper.hpp).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "core/errors.hpp"
#include "multibody/energy.hpp"
#include "scene/output.hpp"
#include "scene/run.hpp"
#include "scene/stepper.hpp"
#include "python/scene.hpp"

namespace fmbd::python {
namespace {
namespace mb = multibody;

struct PySimulator {
  explicit PySimulator(const mb::Scene& scene)
      : stepper(scene), sampler(stepper.system(), scene.output), ws(stepper.system()) {}
  mb::Stepper stepper;
  mb::Sampler sampler;  // the scene's output signals, recorded by sample()
  mb::Workspace ws;
  std::map<std::string, double> held;

  int joint(const std::string& name) const {
    const int j = stepper.system().joint_index(name);
    if (j < 0) throw InputError(msg("simulator: no joint '", name, "' in ", stepper.scene().path));
    return j;
  }
  int body(const std::string& name) const {
    const int b = stepper.system().body_index(name);
    if (b < 0) throw InputError(msg("simulator: no body '", name, "' in ", stepper.scene().path));
    return b;
  }
};

py::object stats_dict(const mb::IntegratorStats& s) { return to_python(mb::integrator_stats_json(s)); }

void set_inputs(PySimulator& s, const py::dict& inputs) {
  for (auto [k, v] : inputs) {
    const std::string name = py::str(k);
    if (v.is_none()) {
      s.stepper.release_input(name);
      s.held.erase(name);
    } else {
      const double value = v.cast<double>();
      s.stepper.set_input(name, value);
      s.held[name] = value;
    }
  }
}

}  // namespace

void bind_simulator(py::module_& m) {
  py::class_<PySimulator, std::shared_ptr<PySimulator>>(m, "Simulator", R"(A scene advanced step by step (Scene.simulator()).

sim.step(dt, inputs) integrates from t to t + dt with the scene's integrator;
inputs {load name: value} holds each value on that load from now on (the load's
value multiplies its direction or force/torque, in place of its profile; None
gives the load back to its profile). Every load of the scene is an input.
The integrator starts afresh at each step: with a fixed-step method and dt a
multiple of its step, stepping reproduces Scene.run() to rounding; adaptive
methods agree with it within their tolerances.
t, q, u (copies) can be read and set; joint_q/joint_u/eta/eta_dot give parts of
them; energy() the kinetic, strain and gravity energy; sample() records the
scene's output signals at the current state, history() returns them.)")
      .def("step",
           [](PySimulator& s, double dt, std::optional<py::dict> inputs, bool sample) {
             if (inputs) set_inputs(s, *inputs);
             s.stepper.step(dt);
             if (sample) s.sampler.sample(s.stepper.state());
             return s.stepper.state().t;
           },
           py::arg("dt"), py::arg("inputs") = py::none(), py::arg("sample") = false,
           "Advances by dt; returns the new time. NumericalError when the integrator fails (state: the last good one).")
      .def("set_inputs", &set_inputs, py::arg("inputs"))
      .def_property_readonly("inputs", [](const PySimulator& s) { return s.held; }, "the values held now, by load")
      .def_property_readonly("input_names", [](const PySimulator& s) { return s.stepper.input_names(); })
      .def_property(
          "t", [](const PySimulator& s) { return s.stepper.state().t; },
          [](PySimulator& s, double t) { s.stepper.set_state(t, s.stepper.state().q, s.stepper.state().u); })
      .def_property(
          "q", [](const PySimulator& s) { return Eigen::VectorXd(s.stepper.state().q); },
          [](PySimulator& s, const Eigen::VectorXd& q) { s.stepper.set_state(s.stepper.state().t, q, s.stepper.state().u); },
          "joint coordinates and modal coordinates, per body (a copy)")
      .def_property(
          "u", [](const PySimulator& s) { return Eigen::VectorXd(s.stepper.state().u); },
          [](PySimulator& s, const Eigen::VectorXd& u) { s.stepper.set_state(s.stepper.state().t, s.stepper.state().q, u); },
          "joint velocities and modal rates (a copy)")
      .def("set_state",
           [](PySimulator& s, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& u) { s.stepper.set_state(t, q, u); },
           py::arg("t"), py::arg("q"), py::arg("u"))
      .def("joint_q", [](const PySimulator& s, const std::string& j) {
        return Eigen::VectorXd(mb::joint_q(s.stepper.system(), s.stepper.state().q, s.joint(j)));
      }, py::arg("joint"), "the joint's coordinates (radians; quaternions w, x, y, z)")
      .def("joint_u", [](const PySimulator& s, const std::string& j) {
        return Eigen::VectorXd(mb::joint_u(s.stepper.system(), s.stepper.state().u, s.joint(j)));
      }, py::arg("joint"))
      .def("eta", [](const PySimulator& s, const std::string& b) {
        return Eigen::VectorXd(mb::eta(s.stepper.system(), s.stepper.state().q, s.body(b)));
      }, py::arg("body"))
      .def("eta_dot", [](const PySimulator& s, const std::string& b) {
        return Eigen::VectorXd(mb::eta_dot(s.stepper.system(), s.stepper.state().u, s.body(b)));
      }, py::arg("body"))
      .def("energy", [](PySimulator& s) {
        const mb::State& x = s.stepper.state();
        const mb::Energy e = mb::energy(s.stepper.system(), s.ws, x.t, x.q, x.u);
        py::dict d;
        d["kinetic"] = e.kinetic;
        d["strain"] = e.strain;
        d["gravity"] = e.gravity;
        d["total"] = e.total();
        return d;
      })
      .def("sample", [](PySimulator& s) { s.sampler.sample(s.stepper.state()); },
           "records the scene's output signals at the current state")
      .def("history", [](py::object self) {
        const auto& h = self.cast<const PySimulator&>().sampler.history();
        py::dict d = history_signals(h, self);
        d["time"] = view(h.time.data(), {static_cast<py::ssize_t>(h.time.size())}, {sizeof(double)}, self);
        // copies: the recorded vectors grow, and may move, as sampling goes on
        py::dict c;
        for (auto [k, v] : d) c[k] = py::module_::import("numpy").attr("array")(v);
        return c;
      }, "{\"time\": [nt], signal name: [nt, k]} of what sample() recorded (copies)")
      .def_property_readonly("last_stats", [](const PySimulator& s) { return stats_dict(s.stepper.last().stats); })
      .def_property_readonly("stats", [](const PySimulator& s) {
        py::dict d = stats_dict(s.stepper.total_stats());  // counts summed over the step() calls
        d["calls"] = s.stepper.steps_taken();
        return d;
      }, "integrator statistics summed over the steps, and the number of step() calls");

  // Scene.simulator(), here so that scene.cpp need not know the simulator.
  m.attr("Scene").cast<py::class_<PyScene, std::shared_ptr<PyScene>>>().def(
      "simulator", [](const PyScene& s) { return std::make_shared<PySimulator>(s.scene); },
      "A step-wise simulator of the scene at its initial state (fmbd.Simulator).");
}

}  // namespace fmbd::python
