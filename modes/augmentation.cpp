#include "modes/augmentation.hpp"

#include <filesystem>

#include "core/errors.hpp"
#include "fem/constraints.hpp"
#include "fem/mesh.hpp"
#include "fem/model_builder.hpp"
#include "modes/component_model.hpp"
#include "modes/component_spec.hpp"
#include "modes/mode_set.hpp"

namespace fmbd::modes {
namespace {

// Specs being read through rigid_of on this thread, to refuse a cycle
// (A needs B's rigid mass, B needs A's) instead of recursing forever.
thread_local std::vector<std::string> g_reading;

std::string canonical(const std::string& p) {
  std::error_code ec;
  const auto c = std::filesystem::weakly_canonical(p, ec);
  return ec ? p : c.string();
}

std::string vec_text(const fem::Vec3& v) { return msg("(", v.x(), ", ", v.y(), ", ", v.z(), ")"); }

}  // namespace

fem::Mat6 rigid_mass_about(const fem::Model& model, const fem::SparseMatrix& M, const fem::Vec3& point) {
  const Eigen::MatrixXd R = fem::rigid_body_modes(model, point);
  const Eigen::MatrixXd MR = M * R;
  fem::Mat6 out = R.transpose() * MR;
  return 0.5 * (out + out.transpose());  // exact symmetry for the file's check
}

RigidProperties rigid_properties(const fem::Mat6& M) {
  RigidProperties p;
  p.mass = M.topLeftCorner<3, 3>().trace() / 3.0;
  FMBD_CHECK(p.mass > 0, "rigid mass matrix with zero mass");
  const fem::Mat3 C = M.bottomLeftCorner<3, 3>() / p.mass;  // m [c]x
  p.centre = fem::Vec3(C(2, 1), C(0, 2), C(1, 0));
  p.inertia_centre = M.bottomRightCorner<3, 3>() + p.mass * C * C;  // I_P = I_c - m [c]x [c]x
  return p;
}

RigidMass rigid_mass_of(const RigidSource& src, const std::string& interface_name) {
  const std::string key = canonical(src.spec_path);
  for (const auto& s : g_reading)
    if (s == key) {
      std::string chain;
      for (const auto& t : g_reading) chain += t + " -> ";
      throw InputError(msg(src.spec_path, ": rigid_of forms a cycle (", chain, key,
                           "): a component cannot be augmented with its own rigid mass"));
    }
  g_reading.push_back(key);
  struct Pop {
    ~Pop() { g_reading.pop_back(); }
  } pop;

  const ComponentSpec spec = read_component_spec(src.spec_path);
  const fem::Model model = build_component_model(spec);
  fem::SparseMatrix M = fem::assemble(model, spec.mass).M;

  RigidMass out;
  out.sources = {spec.path, spec.mesh_path};
  out.sources.insert(out.sources.end(), spec.sources.begin(), spec.sources.end());

  // The interface to take the 6x6 about.
  const InterfaceSpec* at = nullptr;
  const std::string want = src.about.empty() ? interface_name : src.about;
  for (const auto& i : spec.interfaces)
    if (i.name == want) at = &i;
  if (!at && !src.about.empty()) {
    std::string names;
    for (const auto& i : spec.interfaces) names += (names.empty() ? "" : ", ") + i.name;
    throw InputError(msg(spec.path, ": rigid_of: no interface named '", src.about, "' (interfaces: ", names, ")"));
  }
  if (!at) at = &spec.inboard();
  out.interface = at->name;
  out.point = model.nodes[interface_node(model, *at)];

  std::string extra;
  if (!src.mode_set.empty()) {
    const ModeSetSpec& set = spec.mode_set(src.mode_set);  // throws listing the sets
    std::vector<fem::PointMass> aug;
    for (const auto& a : set.augmentation) {
      for (const auto& i : spec.interfaces)
        if (i.name == a.interface) aug.push_back({"augmentation at " + a.interface, interface_node(model, i), a.M});
      extra += msg("; plus its mode set '", set.name, "' augmentation at ", a.interface, " (", a.description, ")");
    }
    if (!aug.empty()) M = M + fem::assemble_point_masses(model, aug);
  }
  out.M = rigid_mass_about(model, M, out.point);
  const RigidProperties p = rigid_properties(out.M);
  out.description = msg("rigid mass of ", spec.path, " (body '", spec.body, "') about its interface '", at->name,
                        "' at ", vec_text(out.point), ": mass ", p.mass, ", centre at ", vec_text(p.centre),
                        " from it", extra);
  return out;
}

}  // namespace fmbd::modes
