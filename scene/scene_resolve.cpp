// Resolving a parsed scene: the flexible bodies' modal files are read here
// and nowhere in parsing, so that a scene can be parsed, edited (overrides,
// a subtree for outboard_inertia) and then resolved once.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "core/validate.hpp"
#include "core/yaml_fields.hpp"
#include "modes/modal_file.hpp"
#include "scene/scene.hpp"

namespace fmbd::multibody {
namespace {

[[noreturn]] void fail_at(const core::YamlFields& rd, int line0, const std::string& what) {
  throw InputError(rd.at_line(line0) + ": " + what);
}

// A per-mode list of the scene sized to the modes kept.
VectorXd sized(const core::YamlFields& rd, const Located<VectorXd>& v, int kept, const std::string& what) {
  if (v.value.size() != kept)
    fail_at(rd, v.line0, msg(what, ": expected ", kept, " numbers, found a list of ", v.value.size()));
  return v.value;
}

void resolve_flexible(const core::YamlFields& rd, const FlexibleRequest& r, BodySpec& b, const std::string& modal_dir,
                      const std::string& units, std::vector<std::string>& notes) {
  const std::string w = msg("body '", r.body, "'");
  const std::filesystem::path p = std::filesystem::path(r.modal_file.value).is_absolute()
                                      ? std::filesystem::path(r.modal_file.value)
                                      : std::filesystem::path(modal_dir) / r.modal_file.value;
  std::shared_ptr<modes::ModalData> data;
  try {
    data = std::make_shared<modes::ModalData>(modes::read_modal_file(p.string()));
  } catch (const InputError& e) {
    fail_at(rd, r.modal_file.line0, msg(w, ": modal_file: ", e.what()));
  }
  if (data->units != units)
    fail_at(rd, r.modal_file.line0,
            msg(w, ": modal_file ", p.string(), " has units '", data->units, "' but the scene has units '", units,
                "'; regenerate the modes in the scene's units or change the scene's"));
  const int avail = data->num_modes();
  // Either cut keeps whole degenerate multiplets (modes/mode_cut.hpp).
  modes::ModeCut cut{avail, ""};
  std::string how = "all";
  if (r.cut && r.cut->value.kind == modes::CutRequest::Kind::Count) {
    const int k = r.cut->value.count;
    if (k > avail) fail_at(rd, r.cut->line0, msg(w, ": modes: ", k, " asked for, but ", p.string(), " has only ", avail, " modes"));
    cut = modes::cut_modes(data->frequency_hz, r.cut->value);
    how = msg("modes: ", k);
  } else if (r.cut) {
    const double fc = r.cut->value.cutoff_hz;
    cut = modes::cut_modes(data->frequency_hz, r.cut->value);
    how = msg("cutoff_hz: ", fc);
    if (cut.kept == 0 && avail > 0)
      notes.push_back(msg("warning: ", rd.at_line(r.cut->line0), ": body ", r.body, ": cutoff_hz ", fc,
                          " Hz is below the first mode of ", p.string(), " (", data->frequency_hz(0),
                          " Hz): no mode is kept and the body is rigid; use modes: 0 to say so"));
  }
  const int kept = cut.kept;
  notes.push_back(msg("body ", r.body, ": ", p.string(), " (", avail, " modes, units ", data->units, "), ", kept,
                      " kept (", how, ")"));
  if (!cut.note.empty()) notes.push_back(msg("body ", r.body, ": ", cut.note));
  b.data = data;
  b.source = p.string();
  b.modes_kept = kept;
  if (r.damping) b.damping_ratio = VectorXd::Constant(kept, r.damping->value);
  if (r.damping_per_mode) b.damping_ratio = sized(rd, *r.damping_per_mode, kept, w + ": damping (one ratio per kept mode)");
  if (r.eta0) b.eta0 = sized(rd, *r.eta0, kept, w + ": eta0 (one per kept mode)");
  if (r.eta_dot0) b.eta_dot0 = sized(rd, *r.eta_dot0, kept, w + ": eta_dot0 (one per kept mode)");
}

std::vector<std::string> interfaces_of(const BodySpec& b) {
  std::vector<std::string> names;
  for (const auto& i : b.data->interfaces) names.push_back(i.name);
  return names;
}

}  // namespace

void resolve_scene(Scene& sc, const std::string& modal_dir) {
  FMBD_CHECK(!sc.resolved, "resolve_scene: ", sc.path, " is resolved already");
  const core::YamlFields rd{sc.path};
  std::map<std::string, BodySpec*> body;
  for (BodySpec& b : sc.spec.bodies) body[b.name] = &b;
  for (const FlexibleRequest& r : sc.flexible) resolve_flexible(rd, r, *body.at(r.body), modal_dir, sc.units, sc.notes);

  for (const InterfaceUse& u : sc.interface_uses) {
    const std::vector<std::string> names = interfaces_of(*body.at(u.body));
    if (!std::count(names.begin(), names.end(), u.interface))
      fail_at(rd, u.line0, msg(u.what, ": body '", u.body, "' has no interface '", u.interface, "' (it has: ",
                               join_names(names), ")"));
  }
  // "nodes": a Node signal without an interface stands for each of the body's.
  std::vector<SignalSpec> signals;
  for (const SignalSpec& s : sc.output.signals) {
    if (s.kind != SignalSpec::Kind::Node || !s.interface.empty()) {
      signals.push_back(s);
      continue;
    }
    for (const std::string& i : interfaces_of(*body.at(s.body))) {
      signals.push_back(s);
      signals.back().interface = i;
    }
  }
  sc.output.signals = std::move(signals);
  sc.resolved = true;
}

Scene parse_scene(const std::string& text, const std::string& name, const std::string& base_dir) {
  Scene sc = parse_scene_text(text, name);
  resolve_scene(sc, base_dir);
  return sc;
}

std::string modal_folder(const std::string& path, const std::string& modal_dir) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return !modal_dir.empty() ? modal_dir : dir.empty() ? "." : dir;
}

Scene read_scene(const std::string& path, const std::string& modal_dir) {
  return parse_scene(core::read_text_file(path, "scene"), path, modal_folder(path, modal_dir));
}

void check_scene_limits(const Scene& sc) {
  core::require_positive(sc.t_end, "t_end");
  const double dt = sc.output.interval > 0 ? sc.output.interval : sc.t_end / 1000;
  core::check_limit(std::ceil(sc.t_end / dt), core::kMaxSamples,
                    msg("output: interval ", dt, " over t_end ", sc.t_end));
}

System build_scene_system(const Scene& sc) {
  try {
    SystemSpec spec = sc.spec;
    spec.horizon = sc.t_end;  // the auto rules weigh the prescribed rates over the run
    return build_system(spec);
  } catch (const InputError& e) {
    // The source map: the engine names what failed, the scene knows its line.
    const ErrorSubject& who = e.subject();
    const std::map<std::string, int>* lines = who.kind == "joint"  ? &sc.joint_line
                                              : who.kind == "body" ? &sc.body_line
                                              : who.kind == "load" ? &sc.load_line
                                                                   : nullptr;
    int line = 0;
    if (lines)
      if (const auto it = lines->find(who.name); it != lines->end()) line = it->second;
    throw InputError(line > 0 ? msg(sc.path, ":", line, ": ", e.what()) : msg(sc.path, ": ", e.what()), who);
  }
}

}  // namespace fmbd::multibody
