// fmbd.ModalData and fmbd.read_modal(): a modal file's contents with the
// paper's names (modes/modal_file.hpp; Eqs. 12-21), as read-only NumPy views.
#include <pybind11/stl.h>

#include "modes/modal_file.hpp"
#include "modes/modal_layout.hpp"
#include "python/bindings.hpp"

namespace fmbd::python {
namespace {

using modes::ModalData;
using namespace pybind11::literals;
using Self = const ModalData&;
constexpr py::ssize_t kD = sizeof(double);

// A read-only view of an Eigen member of the ModalData held by `self`.
template <class Member>
auto member_view(Member member, bool vector = false) {
  return [member, vector](py::object self) { return view(self.cast<Self>().*member, self, vector); };
}

py::dict interface_dict(const modes::Interface& i, py::object owner) {
  return py::dict("name"_a = i.name, "role"_a = i.role, "node"_a = i.node, "position"_a = view(i.position, owner, true),
                  "phi"_a = view(i.phi, owner), "phi_rot"_a = view(i.phi_rot, owner));
}

py::dict boundary_dict(const modes::BoundaryRecord& b, py::object) {
  auto axes = [](const std::vector<modes::Vec3>& list) {
    py::list l;
    for (const auto& v : list) l.append(py::make_tuple(v.x(), v.y(), v.z()));
    return l;
  };
  return py::dict("interface"_a = b.interface, "condition"_a = b.condition, "augmented"_a = b.augmented,
                  "augmentation"_a = py::array_t<double>({6, 6}, {kD, 6 * kD}, b.augmentation.data()),
                  "free_rotations"_a = axes(b.free_rotations), "free_translations"_a = axes(b.free_translations));
}

// A list of one dict per item of a ModalData list member (item_dict(item, owner)).
template <class Member, class ItemDict>
auto dict_list(Member member, ItemDict item_dict) {
  return [member, item_dict](py::object self) {
    py::list l;
    for (const auto& item : self.cast<Self>().*member) l.append(item_dict(item, self));
    return l;
  };
}

}  // namespace

void bind_modal(py::module_& m) {
  py::class_<ModalData, std::shared_ptr<ModalData>>(m, "ModalData", R"(One mode set of a component (a modal file).

Arrays are read-only views of the C++ data (np.array(x) copies); Y and P, stored
per pair of modes, are copied into [NM,NM,3] and [NM,NM,3,3] arrays when read.
Integrals are of phi itself about the inboard node q (the body frame origin):
mass m, r_qc (18), I_q (13), mu = modal_mass (17), alpha (19), h (20), M_i (14),
Y_ik (21), P_ik (16).)")
      .def_property_readonly("units", [](Self d) { return d.units; })
      .def_property_readonly("body", [](Self d) { return d.body; })
      .def_property_readonly("mode_set", [](Self d) { return d.mode_set; })
      .def_property_readonly("generator", [](Self d) { return d.generator; })
      .def_property_readonly("source_sha256", [](Self d) { return d.source_sha256; })
      .def_property_readonly("attributes", [](Self d) { return d.attributes; })
      .def_property_readonly("num_modes", &ModalData::num_modes)
      .def_property_readonly("mass", [](Self d) { return d.mass; }, "m, body alone")
      .def_property_readonly("r_qc", member_view(&ModalData::r_qc, true), "[3] centre of mass from q (18)")
      .def_property_readonly("I_q", member_view(&ModalData::I_q), "[3,3] rigid inertia about q (13)")
      .def_property_readonly("frequency_hz", member_view(&ModalData::frequency_hz, true), "[NM]")
      .def_property_readonly("mu", member_view(&ModalData::modal_mass), "[NM,NM] modal mass mu_ik (17)")
      .def_property_readonly("modal_mass", member_view(&ModalData::modal_mass), "[NM,NM] = mu")
      .def_property_readonly("modal_stiffness", member_view(&ModalData::modal_stiffness), "[NM,NM]")
      .def_property_readonly("modal_damping", member_view(&ModalData::modal_damping), "[NM,NM]")
      .def_property_readonly("alpha", member_view(&ModalData::alpha), "[NM,3] (19)")
      .def_property_readonly("h", member_view(&ModalData::h), "[NM,3] (20)")
      .def_property_readonly(
          "M",
          [](py::object self) {
            // std::vector<Mat3> is contiguous, each 3x3 column-major: (i, r, c) at 9 i + r + 3 c.
            const auto& M = self.cast<Self>().M;
            return view(M.empty() ? nullptr : M[0].data(), {static_cast<py::ssize_t>(M.size()), 3, 3},
                        {9 * kD, kD, 3 * kD}, self);
          },
          "[NM,3,3] M_i (14), a view")
      .def_property_readonly(
          "Y",
          [](Self d) {
            const py::ssize_t n = static_cast<py::ssize_t>(d.Y.size());
            py::array_t<double> a({n, n, py::ssize_t(3)});
            auto r = a.mutable_unchecked<3>();
            for (py::ssize_t i = 0; i < n; ++i)
              for (py::ssize_t k = 0; k < n; ++k)
                for (int c = 0; c < 3; ++c) r(i, k, c) = d.Y[i][k](c);
            return a;
          },
          "[NM,NM,3] Y_ik (21), a copy")
      .def_property_readonly(
          "P",
          [](Self d) {
            const py::ssize_t n = static_cast<py::ssize_t>(d.P.size());
            py::array_t<double> a({n, n, py::ssize_t(3), py::ssize_t(3)});
            auto r = a.mutable_unchecked<4>();
            for (py::ssize_t i = 0; i < n; ++i)
              for (py::ssize_t k = 0; k < n; ++k)
                for (int a1 = 0; a1 < 3; ++a1)
                  for (int b1 = 0; b1 < 3; ++b1) r(i, k, a1, b1) = d.P[i][k](a1, b1);
            return a;
          },
          "[NM,NM,3,3] P_ik (16), a copy")
      .def_property_readonly("first_includes_rotary", [](Self d) { return d.first_includes_rotary; })
      .def_property_readonly("second_includes_rotary", [](Self d) { return d.second_includes_rotary; })
      .def_property_readonly("interfaces", dict_list(&ModalData::interfaces, interface_dict),
                             "list of {name, role, node, position [3], phi [NM,3], phi_rot [NM,3]} (views)")
      .def(
          "interface", [](py::object self, const std::string& name) { return interface_dict(self.cast<Self>().interface(name), self); },
          py::arg("name"), "the interface of that name (InputError when absent)")
      .def_property_readonly("boundary", dict_list(&ModalData::boundary, boundary_dict),
                             "the boundary conditions the set was generated with, per interface")
      .def_property_readonly(
          "geometric_stiffness",
          [](py::object self) {
            py::dict d;
            for (const auto& c : self.cast<Self>().geometric_stiffness)
              d[py::str(c.name)] = py::dict("kind"_a = modes::layout::kind_text(c.kind), "interface"_a = c.interface,
                                            "K"_a = view(c.K, self));
            return d;
          },
          "{case name: {kind, interface, K [NM,NM] (a view)}}, empty when the file has none")
      .def_property_readonly("mesh_nodes", member_view(&ModalData::mesh_nodes), "[NN,3], empty when the file has no /mesh")
      .def(
          "mesh_shape",
          [](py::object self, int i) {
            const auto& s = self.cast<Self>().mesh_shapes;
            if (i < 0 || i >= static_cast<int>(s.size()))
              throw py::index_error(msg("mesh_shape: mode ", i, " of ", s.size(), " mesh shapes"));
            return view(s[i], self);
          },
          py::arg("i"), "[NN,6] shape of mode i at the mesh nodes (ux uy uz rx ry rz), a view")
      .def_property_readonly("num_mesh_shapes", [](Self d) { return d.mesh_shapes.size(); })
      .def("__repr__", [](Self d) {
        return msg("<fmbd.ModalData body '", d.body, "' set '", d.mode_set, "': ", d.num_modes(), " modes, units ",
                   d.units, ">");
      });

  m.def(
      "read_modal",
      [](const std::string& path) { return std::make_shared<ModalData>(modes::read_modal_file(path)); },
      py::arg("path"), "Reads and validates a modal file (InputError naming the file and dataset).");
}

}  // namespace fmbd::python
