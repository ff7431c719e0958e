#include "scene/scene_overrides.hpp"

#include <algorithm>
#include <filesystem>

#include "core/errors.hpp"
#include "core/validate.hpp"
#include "modes/modal_file.hpp"

namespace fmbd::multibody {
namespace {

// A per-mode vector carried from `from` kept modes to `to`: cut, or extended
// when it is one value repeated (a scalar in the scene file).
VectorXd carried(const VectorXd& v, int to, const std::string& what) {
  if (v.size() == 0 || v.size() == to) return v;
  if (v.size() > to) return v.head(to).eval();
  if ((v.array() == v(0)).all()) return VectorXd::Constant(to, v(0));
  throw InputError(msg(what, ": the scene gives ", v.size(), " values (one per kept mode) but the override keeps ", to,
                       " modes; give the values for the new cut in the scene"));
}

void apply_body(Scene& sc, BodySpec& b, const BodyOverride& bo, const std::string& modal_dir) {
  const std::string w = msg("body '", b.name, "'");
  if (b.source == "rigid" && (bo.modal_file || bo.cut))
    throw InputError(msg(w, ": is rigid; a modal file or a cut applies to flexible bodies only"));
  const int before = b.modes_kept < 0 ? b.data->num_modes() : b.modes_kept;
  if (bo.modal_file) {
    std::filesystem::path p(*bo.modal_file);
    if (p.is_relative()) p = std::filesystem::path(modal_dir) / p;
    auto data = std::make_shared<modes::ModalData>(modes::read_modal_file(p.string()));
    if (data->units != sc.units)
      throw InputError(msg(w, ": modal_file ", p.string(), " has units '", data->units, "' but the scene has units '",
                           sc.units, "'"));
    b.data = std::move(data);
    b.source = p.string();
    b.modes_kept = -1;
  }
  if (bo.cut) {
    const int avail = b.data->num_modes();
    if (bo.cut->kind == modes::CutRequest::Kind::Count && bo.cut->count > avail)
      throw InputError(msg(w, ": modes: ", bo.cut->count, " asked for, but ", b.source, " has only ", avail, " modes"));
    const modes::ModeCut cut = modes::cut_modes(b.data->frequency_hz, *bo.cut);
    const std::string how = bo.cut->kind == modes::CutRequest::Kind::Count ? msg("modes: ", bo.cut->count)
                                                                            : msg("cutoff_hz: ", bo.cut->cutoff_hz);
    sc.notes.push_back(msg("body ", b.name, ": override: ", cut.kept, " of ", avail, " modes kept (", how, ")"));
    if (!cut.note.empty()) sc.notes.push_back(msg("body ", b.name, ": ", cut.note));
    b.modes_kept = cut.kept;
  }
  const int after = b.modes_kept < 0 ? b.data->num_modes() : b.modes_kept;
  if (after != before || bo.modal_file) {
    if (b.damping_ratio) b.damping_ratio = carried(*b.damping_ratio, after, w + ": damping");
    b.eta0 = carried(b.eta0, after, w + ": eta0");
    b.eta_dot0 = carried(b.eta_dot0, after, w + ": eta_dot0");
  }
  if (bo.first_order) b.first_order = bo.first_order;
  if (bo.second_order) b.second_order = bo.second_order;
  if (bo.geometric_stiffness) b.geometric_stiffness = bo.geometric_stiffness;
}

}  // namespace

void apply_overrides(Scene& sc, const SceneOverrides& o) {
  if (o.t_end) sc.t_end = core::require_positive(*o.t_end, "t_end");
  if (o.output_interval) sc.output.interval = core::require_positive(*o.output_interval, "output interval");
  IntegratorOptions& in = sc.integrator;
  if (o.method) in.method = *o.method;
  if (o.jacobian) in.jacobian = *o.jacobian;
  if (o.rtol) in.rtol = core::require_in_range(*o.rtol, 0, 0.5, "rtol", "a relative tolerance in (0, 0.5]");
  if (o.rtol && !(*o.rtol > 0)) throw InputError(msg("rtol: expected a positive number, found ", *o.rtol));
  if (o.atol) in.atol = core::require_positive(*o.atol, "atol");
  if (o.tolerance_scale != 1) {
    core::require_positive(o.tolerance_scale, "tolerance scale");
    in.rtol *= o.tolerance_scale;
    in.atol *= o.tolerance_scale;
  }
  if (o.max_steps)
    in.max_steps = core::require_count(static_cast<double>(*o.max_steps), 1,
                                       static_cast<long>(core::kMaxSteps.value()), "max_steps");
  auto system_term = [&](const std::optional<TermChoice>& c, TermChoice& spec, auto member) {
    if (!c) return;
    spec = *c;
    for (BodySpec& b : sc.spec.bodies) (b.*member).reset();
  };
  system_term(o.first_order, sc.spec.first_order, &BodySpec::first_order);
  system_term(o.second_order, sc.spec.second_order, &BodySpec::second_order);
  system_term(o.geometric_stiffness, sc.spec.geometric_stiffness, &BodySpec::geometric_stiffness);

  const std::string modal_dir = modal_folder(sc.path, o.modal_dir);
  for (const auto& [name, bo] : o.bodies) {
    const auto& bodies = sc.spec.bodies;
    if (std::none_of(bodies.begin(), bodies.end(), [&](const BodySpec& b) { return b.name == name; }))
      throw InputError(msg("body '", name, "': the scene ", sc.path, " has no such body (bodies: ",
                           join_names(bodies, [](const BodySpec& b) { return b.name; }), ")"));
  }
  for (BodySpec& b : sc.spec.bodies) {
    BodyOverride bo;
    if (o.cut_all && b.source != "rigid") bo.cut = o.cut_all;
    if (const auto it = o.bodies.find(b.name); it != o.bodies.end()) {
      bo.modal_file = it->second.modal_file;
      if (it->second.cut) bo.cut = it->second.cut;
      bo.first_order = it->second.first_order;
      bo.second_order = it->second.second_order;
      bo.geometric_stiffness = it->second.geometric_stiffness;
    }
    apply_body(sc, b, bo, modal_dir);
  }
  check_scene_limits(sc);
}

}  // namespace fmbd::multibody
