// Overrides of a parsed scene (mbrun's flags, the Python module's arguments).
#include "multibody/run_overrides.hpp"

#include <tuple>

#include "core/errors.hpp"
#include "core/validate.hpp"
#include "modes/mode_cut.hpp"

namespace fmbd::multibody {
namespace {

TermChoice term_from_name(const std::string& s, const std::string& what) {
  if (s == "on") return TermChoice::On;
  if (s == "off") return TermChoice::Off;
  if (s == "auto") return TermChoice::Auto;
  throw InputError(msg(what, ": expected on, off or auto, found '", s, "'"));
}

// Re-cuts body b from its modal file's full set; what the scene gave per kept
// mode must still fit.
void apply_cut(Scene& sc, BodySpec& b, const BodyCut& c, const std::string& what) {
  if (b.source == "rigid" || !b.data || b.data->num_modes() == 0)
    throw InputError(msg(what, ": body '", b.name, "' has no modes to cut"));
  if (c.modes && c.cutoff_hz) throw InputError(msg(what, ": body '", b.name, "': give either modes or cutoff_hz, not both"));
  if (!c.modes && !c.cutoff_hz) return;
  const int avail = b.data->num_modes();
  modes::CutRequest req;
  std::string how;
  if (c.modes) {
    if (*c.modes < 0 || *c.modes > avail)
      throw InputError(msg(what, ": body '", b.name, "': modes: expected a count from 0 to ", avail, " (the modes in ",
                           b.source, "), found ", *c.modes));
    req = modes::CutRequest::modes(*c.modes);
    how = msg("modes: ", *c.modes);
  } else {
    core::require_positive(*c.cutoff_hz, msg(what, ": body '", b.name, "': cutoff_hz"));
    req = modes::CutRequest::cutoff(*c.cutoff_hz);
    how = msg("cutoff_hz: ", *c.cutoff_hz);
  }
  const modes::ModeCut cut = modes::cut_modes(b.data->frequency_hz, req);
  const int kept = cut.kept;
  if (b.damping_ratio && b.damping_ratio->size() != kept) {
    const VectorXd& z = *b.damping_ratio;
    if (z.size() > 0 && (z.array() != z(0)).any())
      throw InputError(msg(what, ": body '", b.name, "': the scene gives one damping ratio per mode (", z.size(),
                           "); a cut to ", kept, " modes needs one ratio for all, or the scene edited"));
    b.damping_ratio = VectorXd::Constant(kept, z.size() ? z(0) : 0.0);
  }
  for (const auto* v : {&b.eta0, &b.eta_dot0})
    if (v->size() > 0 && v->size() != kept)
      throw InputError(msg(what, ": body '", b.name, "': the scene gives ", v->size(),
                           " initial modal values; a cut to ", kept, " modes does not fit them"));
  b.modes_kept = kept;
  sc.notes.push_back(msg("body ", b.name, ": override: ", kept, " of ", avail, " modes kept (", how, ")"));
  if (!cut.note.empty()) sc.notes.push_back(msg("body ", b.name, ": ", cut.note));
}

}  // namespace

void apply_run_overrides(Scene& sc, const RunOverrides& o, const OverrideNames& n) {
  if (o.t_end) sc.t_end = core::require_positive(*o.t_end, n.t_end);
  if (o.integrator) sc.integrator.method = method_from_name(*o.integrator);
  if (o.jacobian) sc.integrator.jacobian = jacobian_from_name(*o.jacobian);
  if (o.rtol) {
    sc.integrator.rtol = core::require_in_range(*o.rtol, 0, 0.5, n.rtol, "a relative tolerance in (0, 0.5]");
    if (!(*o.rtol > 0)) throw InputError(msg(n.rtol, ": expected a positive number, found ", *o.rtol));
  }
  if (o.atol) sc.integrator.atol = core::require_positive(*o.atol, n.atol);
  if (o.max_steps)
    sc.integrator.max_steps = core::require_count(*o.max_steps, 1, static_cast<long>(core::kMaxSteps.value()), n.max_steps);
  if (o.output_interval) sc.output.interval = core::require_positive(*o.output_interval, n.output_interval);
  for (const auto& [field, choice, name] :
       {std::tuple{&o.first_order, &BodySpec::first_order, n.first_order},
        std::tuple{&o.second_order, &BodySpec::second_order, n.second_order}}) {
    if (!*field) continue;
    const TermChoice t = term_from_name(**field, name);
    (field == &o.first_order ? sc.spec.first_order : sc.spec.second_order) = t;
    for (auto& b : sc.spec.bodies) b.*choice = t;  // for every body, its own choice too
  }
  for (const auto& [body, cut] : o.cuts) {
    BodySpec* b = nullptr;
    std::string names;
    for (auto& s : sc.spec.bodies) {
      if (s.name == body) b = &s;
      names += (names.empty() ? "" : ", ") + s.name;
    }
    if (!b) throw InputError(msg(n.cuts, ": no body '", body, "' in ", sc.path, " (bodies: ", names, ")"));
    apply_cut(sc, *b, cut, n.cuts);
  }
  check_scene_limits(sc);
}

}  // namespace fmbd::multibody
