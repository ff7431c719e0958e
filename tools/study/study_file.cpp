#include "tools/study/study_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <regex>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "core/validate.hpp"
#include "core/yaml_fields.hpp"

namespace fmbd::tools::study {

namespace fs = std::filesystem;
using Where = fmbd::core::YamlFields;

std::string method_text(const mb::IntegratorOptions& o) {
  return o.method == mb::Method::GeneralizedAlpha ? msg(mb::method_name(o.method), " rho_inf=", o.rho_inf)
                                                  : std::string(mb::method_name(o.method));
}

std::string IntegratorSetting::label() const {
  if (from_scene) return "the scene's integrator";
  return fixed ? msg(method_text(opt), " h=", opt.step) : msg(method_text(opt), " rtol=", opt.rtol);
}

std::string IntegratorSetting::setting_text() const {
  return fixed ? msg("h = ", opt.step) : msg("rtol = ", opt.rtol, ", atol = ", opt.atol);
}

std::string per_cut_file(const std::string& path, double cut_hz) {
  const std::regex pattern(R"(^(.*-)[0-9]+\.h5$)");
  std::smatch m;
  if (!std::regex_match(path, m, pattern))
    throw InputError(msg(path, ": expected a per-cut modal file named <body>.<set>-<cut>.h5"));
  return msg(m[1].str(), static_cast<long>(std::lround(cut_hz)), ".h5");
}

namespace {

std::string resolve(const std::string& dir, const std::string& p) {
  return fs::path(p).is_absolute() ? p : (fs::path(dir) / p).lexically_normal().string();
}

std::string term_text(const Where& w, const YAML::Node& n, const std::string& what) {
  const std::string s = w.text(n, what);
  if (s != "on" && s != "off" && s != "auto") w.fail(n, msg(what, ": expected on, off or auto, found '", s, "'"));
  return s;
}

mb::TermChoice term_choice(const std::string& t) {
  return t == "on" ? mb::TermChoice::On : t == "off" ? mb::TermChoice::Off : mb::TermChoice::Auto;
}

template <class E>
E choice(const Where& w, const YAML::Node& n, const std::string& what, const std::vector<std::pair<const char*, E>>& names) {
  const std::string s = w.text(n, what);
  std::string list;
  for (const auto& [name, value] : names) {
    if (s == name) return value;
    list += (list.empty() ? "" : ", ") + std::string(name);
  }
  w.fail(n, msg(what, ": expected one of ", list, ", found '", s, "'"));
}

Metric metric_of(const Where& w, const YAML::Node& n, const std::string& what) {
  return choice<Metric>(w, n, what, {{"max_relative", Metric::MaxRelative}, {"rms", Metric::Rms}});
}
Scale scale_of(const Where& w, const YAML::Node& n, const std::string& what) {
  return choice<Scale>(w, n, what, {{"shared", Scale::Shared}, {"per_component", Scale::PerComponent}});
}

std::vector<IntegratorSetting> parse_integrator(const Where& w, const YAML::Node& n, const std::string& what,
                                                const mb::IntegratorOptions& base) {
  w.only(n, what, {"method", "rtol", "atol", "step", "order", "max_step", "max_steps", "rho_inf"});
  if (!n["method"]) w.fail(n, what + ": missing field 'method'");
  mb::IntegratorOptions o = base;
  try {
    o.method = mb::method_from_name(n["method"].as<std::string>());
  } catch (const InputError& e) {
    w.fail(n["method"], what + ".method: " + e.what());
  }
  if (n["order"]) o.order = static_cast<int>(w.positive(n["order"], what + ".order"));
  if (n["max_step"]) o.max_step = w.positive(n["max_step"], what + ".max_step");
  if (n["max_steps"]) o.max_steps = static_cast<long>(w.positive(n["max_steps"], what + ".max_steps"));
  const bool galpha = o.method == mb::Method::GeneralizedAlpha;
  const bool fixed = o.method == mb::Method::FixedErk || o.method == mb::Method::FixedDirk || galpha;
  // generalized-alpha: rho_inf a value or a list, each crossed with every step
  std::vector<double> rhos = {o.rho_inf};
  if (n["rho_inf"]) {
    if (!galpha) w.fail(n["rho_inf"], what + ": rho_inf is for generalized-alpha only");
    rhos.clear();
    for (const auto& r : w.scalars(n["rho_inf"], what + ".rho_inf")) {
      const double v = w.number(r, what + ".rho_inf");
      if (!(v >= 0 && v <= 1)) w.fail(r, msg(what, ".rho_inf: expected a number in [0, 1], found ", v));
      rhos.push_back(v);
    }
  }
  std::vector<IntegratorSetting> out;
  if (fixed) {
    if (!n["step"]) w.fail(n, what + ": a fixed-step method needs 'step' (a value or a list)");
    if (n["rtol"]) w.fail(n["rtol"], what + ": rtol has no meaning for a fixed-step method; give 'step'");
    for (double rho : rhos)
      for (const auto& s : w.scalars(n["step"], what + ".step")) {
        IntegratorSetting is{o, true, false, 0};
        is.opt.rho_inf = rho;
        is.opt.step = w.positive(s, what + ".step");
        is.tightness = is.opt.step;
        out.push_back(is);
      }
    return out;
  }
  if (n["step"]) w.fail(n["step"], what + ": an adaptive method takes 'rtol' (and 'atol'), not 'step'");
  if (!n["rtol"]) w.fail(n, what + ": an adaptive method needs 'rtol' (a value or a list)");
  const auto rtols = w.scalars(n["rtol"], what + ".rtol");
  std::vector<YAML::Node> atols;
  if (n["atol"]) {
    atols = w.scalars(n["atol"], what + ".atol");
    if (atols.size() != 1 && atols.size() != rtols.size())
      w.fail(n["atol"], msg(what, ".atol: expected one value or ", rtols.size(), " (one per rtol), found ", atols.size()));
  }
  for (size_t i = 0; i < rtols.size(); ++i) {
    IntegratorSetting is{o, false, false, 0};
    is.opt.rtol = w.positive(rtols[i], what + ".rtol");
    // without atol: the scene's atol scaled with rtol, keeping the scene's ratio
    is.opt.atol = atols.empty() ? base.atol * is.opt.rtol / base.rtol
                                : w.positive(atols[atols.size() == 1 ? 0 : i], what + ".atol");
    is.tightness = is.opt.rtol;
    out.push_back(is);
  }
  return out;
}

// {BODY: {modal_file, modes | cutoff_hz, first_order, second_order, geometric_stiffness}}:
// the body fields a variant may change, checked as the scene's own.
BodyChanges body_changes(const Where& w, const YAML::Node& n, const std::string& what) {
  if (!n.IsMap()) w.fail(n, what + ": expected a map {BODY: {field: value, ...}}");
  BodyChanges out;
  for (const auto& kv : n) {
    const std::string name = w.key(kv.first, what);
    const std::string wb = what + "." + name;
    const YAML::Node f = kv.second;
    w.only(f, wb, {"modal_file", "modes", "cutoff_hz", "first_order", "second_order", "geometric_stiffness"});
    mb::BodyOverride& b = out[name];
    if (f["modal_file"]) b.modal_file = w.text(f["modal_file"], wb + ".modal_file");
    if (f["modes"] && f["cutoff_hz"]) w.fail(f, wb + ": give either 'modes' or 'cutoff_hz', not both");
    if (f["modes"]) {
      const long k = w.integer(f["modes"], wb + ".modes");
      if (k < 0 || k > 1000000) w.fail(f["modes"], msg(wb, ".modes: expected a count in [0, 1e6], found ", k));
      b.cut = fmbd::modes::CutRequest::modes(static_cast<int>(k));
    }
    if (f["cutoff_hz"]) b.cut = fmbd::modes::CutRequest::cutoff(w.positive(f["cutoff_hz"], wb + ".cutoff_hz"));
    if (f["first_order"]) b.first_order = term_choice(term_text(w, f["first_order"], wb + ".first_order"));
    if (f["second_order"]) b.second_order = term_choice(term_text(w, f["second_order"], wb + ".second_order"));
    if (f["geometric_stiffness"])
      b.geometric_stiffness = term_choice(term_text(w, f["geometric_stiffness"], wb + ".geometric_stiffness"));
  }
  return out;
}

// A signal: a dataset name ("pin.q", "beam.tip.position[y]") or a map
// {name, dataset | point: {frame, offset}, components, change_from_start,
//  unit_factor, compare, summary, metric, scale}.
SignalDef parse_signal(const Where& w, const YAML::Node& n, const std::string& what, Metric metric, Scale scale) {
  SignalDef d;
  if (n.IsScalar()) {
    try {
      d = signal_from_text(n.as<std::string>());
    } catch (const InputError& e) {
      w.fail(n, e.what());
    }
    d.metric = metric;
    d.scale = scale;
    return d;
  }
  if (!n.IsMap()) w.fail(n, msg(what, ": expected a dataset name or a map {name, dataset | point, ...}, found ", Where::found(n)));
  w.only(n, what, {"name", "dataset", "point", "components", "change_from_start", "unit_factor", "compare", "gated",
                   "summary", "metric", "scale"});
  if (n["dataset"] && n["point"]) w.fail(n, what + ": give either 'dataset' or 'point', not both");
  if (!n["dataset"] && !n["point"]) w.fail(n, what + ": missing field 'dataset' or 'point'");
  if (n["dataset"]) d.dataset = w.text(n["dataset"], what + ".dataset");
  if (n["point"]) {
    const YAML::Node p = n["point"];
    if (!p.IsMap()) w.fail(p, msg(what, ".point: expected a map {frame: BODY.NODE, offset: [x, y, z]}, found ", Where::found(p)));
    w.only(p, what + ".point", {"frame", "offset"});
    d.frame = w.text(w.required(p, "frame", what + ".point"), what + ".point.frame");
    d.offset = w.vec3(w.required(p, "offset", what + ".point"), what + ".point.offset");
  }
  d.name = n["name"] ? w.text(n["name"], what + ".name") : (d.dataset.empty() ? d.frame + " point" : d.dataset);
  if (n["components"])
    for (const auto& c : w.scalars(n["components"], what + ".components")) d.components.push_back(w.text(c, what + ".components"));
  if (n["change_from_start"]) d.change_from_start = w.flag(n["change_from_start"], what + ".change_from_start");
  if (n["unit_factor"]) d.unit_factor = w.positive(n["unit_factor"], what + ".unit_factor");
  if (n["compare"]) d.compared = w.flag(n["compare"], what + ".compare");
  if (n["gated"]) d.gated = w.flag(n["gated"], what + ".gated");
  if (!d.compared) d.gated = false;
  if (n["summary"])
    d.summary = choice<Summary>(w, n["summary"], what + ".summary",
                                {{"peak", Summary::Peak}, {"integral_of_norm", Summary::IntegralOfNorm}});
  if (!d.compared && d.summary == Summary::None)
    w.fail(n, what + ": a signal with compare: false needs a 'summary' (peak or integral_of_norm) to report");
  d.metric = n["metric"] ? metric_of(w, n["metric"], what + ".metric") : metric;
  d.scale = n["scale"] ? scale_of(w, n["scale"], what + ".scale") : scale;
  return d;
}

std::vector<std::string> terms_of(const Where& w, const YAML::Node& n, const std::string& what) {
  std::vector<std::string> out;
  for (const auto& t : w.scalars(n, what)) out.push_back(term_text(w, t, what));
  return out;
}

// A variant's fields, expanded over its swept modes, terms and cuts.
void add_variants(const Where& w, const YAML::Node& n, const std::string& what, Study& s,
                  const std::vector<std::pair<std::string, std::string>>& cases, const std::vector<double>& study_cuts) {
  w.only(n, what, {"name", "scene", "bodies", "modes", "first_order", "second_order", "terms", "tolerance_scale",
                   "cut_hz", "per_cut_files"});
  Variant v;
  v.name = w.text(w.required(n, "name", what), what + ".name");
  for (const Variant& other : s.variants)
    if (other.name == v.name)
      w.fail(n["name"], msg(what, ": name: variant '", v.name, "' is named twice (expected a new name; the ",
                            "rows and the plot tell variants apart by name)"));
  if (n["scene"] && !cases.empty()) w.fail(n["scene"], what + ".scene: the study's cases give the scenes; drop it here");
  if (n["bodies"]) v.bodies = body_changes(w, n["bodies"], what + ".bodies");
  if ((n["modes"] || n["first_order"] || n["second_order"]) && v.bodies.empty())
    w.fail(n, what + ": modes / first_order / second_order apply to the bodies in 'bodies'; name them there "
                     "(or use 'terms' for every body)");
  if (n["terms"]) {
    const YAML::Node t = n["terms"];
    w.only(t, what + ".terms", {"first_order", "second_order", "geometric_stiffness"});
    if (t["first_order"]) v.all_first_order = term_choice(term_text(w, t["first_order"], what + ".terms.first_order"));
    if (t["second_order"]) v.all_second_order = term_choice(term_text(w, t["second_order"], what + ".terms.second_order"));
    if (t["geometric_stiffness"])
      v.all_geometric_stiffness = term_choice(term_text(w, t["geometric_stiffness"], what + ".terms.geometric_stiffness"));
  }
  if (n["tolerance_scale"]) v.tolerance_scale = w.positive(n["tolerance_scale"], what + ".tolerance_scale");
  if (n["per_cut_files"]) v.per_cut_files = w.flag(n["per_cut_files"], what + ".per_cut_files");
  std::vector<std::optional<double>> cuts;
  if (n["cut_hz"])
    for (const auto& c : w.scalars(n["cut_hz"], what + ".cut_hz")) cuts.push_back(w.positive(c, what + ".cut_hz"));
  else
    for (double c : study_cuts) cuts.push_back(c);
  if (cuts.empty()) {
    if (v.per_cut_files) w.fail(n, what + ": per_cut_files needs cut_hz (here or study-wide)");
    cuts.push_back(std::nullopt);
  }
  std::vector<std::optional<int>> modes = {std::nullopt};
  if (n["modes"]) {
    modes.clear();
    for (const auto& m : w.scalars(n["modes"], what + ".modes")) {
      const double x = w.number(m, what + ".modes");
      if (x < 0 || x != std::floor(x)) w.fail(m, msg(what, ".modes: expected counts >= 0, found ", x));
      modes.push_back(static_cast<int>(x));
    }
  }
  const std::vector<std::string> fo = n["first_order"] ? terms_of(w, n["first_order"], what + ".first_order")
                                                       : std::vector<std::string>{""};
  const std::vector<std::string> so = n["second_order"] ? terms_of(w, n["second_order"], what + ".second_order")
                                                        : std::vector<std::string>{""};
  const std::vector<std::pair<std::string, std::string>> in =
      cases.empty() ? std::vector<std::pair<std::string, std::string>>{
                          {"", n["scene"] ? resolve(s.dir, w.text(n["scene"], what + ".scene")) : s.scene_path}}
                    : cases;
  for (const auto& [case_name, scene] : in)
    for (const auto& m : modes)
      for (const auto& f : fo)
        for (const auto& g : so)
          for (const auto& cut : cuts) {
            Variant x = v;
            x.case_name = case_name;
            x.scene_path = scene;
            x.modes = m;
            x.first_order = f;
            x.second_order = g;
            x.cut_hz = cut;
            x.label = v.name + (m ? msg(" NM=", *m) : "") + (f.empty() ? "" : " fo=" + f) + (g.empty() ? "" : " so=" + g) +
                      (cut && (n["cut_hz"] || !study_cuts.empty()) ? msg(" cut=", *cut) : "");
            s.variants.push_back(x);
          }
}

}  // namespace

Study read_study(const std::string& path, const std::string& modal_dir) {
  Study s;
  s.path = path;
  const std::string d = fs::path(path).parent_path().string();
  s.dir = d.empty() ? "." : d;
  Where w{path};
  YAML::Node root;
  try {
    const std::string text = fmbd::core::read_text_file(path, "study");
    fmbd::core::refuse_duplicate_keys(text, [&](int line0) { return msg(path, ":", line0 + 1); });
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(msg(path, ":", e.mark.line + 1, ": not valid YAML: ", e.msg));
  }
  if (!root.IsMap()) throw InputError(msg(path, ": expected a map of study fields, found ", Where::found(root)));
  w.only(root, "the sweep", {"description", "title", "scene", "cases", "t_end", "interval", "repeats", "window",
                             "signals", "metric", "scale", "integrators", "variants", "cut_hz", "reference",
                             "energy_balance", "histories", "plots"});
  if (root["scene"] && root["cases"]) w.fail(root["cases"], "cases: give either 'scene' or 'cases', not both");
  if (!root["scene"] && !root["cases"]) w.fail(root, "missing field 'scene' (the scene file to sweep) or 'cases'");
  std::vector<std::pair<std::string, std::string>> cases;
  if (root["cases"]) {
    const YAML::Node c = root["cases"];
    if (!c.IsSequence() || c.size() == 0) w.fail(c, msg("cases: expected a list of {name, scene}, found ", Where::found(c)));
    for (size_t i = 0; i < c.size(); ++i) {
      const std::string what = msg("cases[", i, "]");
      w.only(c[i], what, {"name", "scene"});
      const std::string name = w.text(w.required(c[i], "name", what), what + ".name");
      for (const auto& other : cases)
        if (other.first == name) w.fail(c[i]["name"], msg(what, ".name: case '", name, "' is named twice"));
      cases.emplace_back(name, resolve(s.dir, w.text(w.required(c[i], "scene", what), what + ".scene")));
    }
    s.scene_path = cases.front().second;
  } else {
    s.scene_path = resolve(s.dir, w.text(root["scene"], "scene"));
  }
  const mb::Scene base = mb::read_scene(s.scene_path, modal_dir);  // checks it, gives integrator defaults
  for (size_t i = 1; i < cases.size(); ++i) mb::read_scene(cases[i].second, modal_dir);
  s.title = root["title"] ? w.text(root["title"], "title") : fs::path(path).stem().string();
  if (root["t_end"]) s.t_end = w.positive(root["t_end"], "t_end");
  if (root["interval"]) s.interval = w.positive(root["interval"], "interval");
  if (root["repeats"]) s.repeats = static_cast<int>(w.positive(root["repeats"], "repeats"));
  if (root["window"]) {
    const YAML::Node n = root["window"];
    if (!n.IsSequence() || n.size() != 2) w.fail(n, "window: expected [t_start, t_end]");
    s.window = {w.number(n[0], "window[0]"), w.number(n[1], "window[1]")};
    if (!(s.window->second > s.window->first)) w.fail(n, "window: expected t_start < t_end");
  }
  const Metric metric = root["metric"] ? metric_of(w, root["metric"], "metric") : Metric::MaxRelative;
  const Scale scale = root["scale"] ? scale_of(w, root["scale"], "scale") : Scale::Shared;
  if (!root["signals"]) w.fail(root, "missing field 'signals' (output datasets to compare, e.g. [pin.q])");
  {
    const YAML::Node sg = root["signals"];
    const std::vector<YAML::Node> list = sg.IsSequence() ? std::vector<YAML::Node>(sg.begin(), sg.end())
                                                         : w.scalars(sg, "signals");
    for (size_t i = 0; i < list.size(); ++i) {
      s.signals.push_back(parse_signal(w, list[i], msg("signals[", i, "]"), metric, scale));
      for (size_t j = 0; j + 1 < s.signals.size(); ++j)
        if (s.signals[j].name == s.signals.back().name)
          w.fail(list[i], msg("signals[", i, "]: signal '", s.signals.back().name, "' is named twice"));
    }
    if (s.signals.empty()) w.fail(sg, "signals: expected at least one signal");
  }
  if (root["integrators"]) {
    const YAML::Node in = root["integrators"];
    if (!in.IsSequence() || in.size() == 0) w.fail(in, "integrators: expected a list of {method, rtol | step, ...}");
    int k = 0;
    for (const auto& n : in) {
      auto v = parse_integrator(w, n, msg("integrators[", k++, "]"), base.integrator);
      s.settings.insert(s.settings.end(), v.begin(), v.end());
    }
  } else {  // each scene's own integrator
    IntegratorSetting own{base.integrator, false, true, 0};
    s.settings.push_back(own);
  }
  if (root["energy_balance"]) s.energy_balance = w.flag(root["energy_balance"], "energy_balance");
  if (root["histories"]) {  // true, or the cuts whose histories are written
    const YAML::Node h = root["histories"];
    if (h.IsSequence()) {
      s.histories = true;
      for (const auto& c : w.scalars(h, "histories")) s.history_cuts.push_back(w.positive(c, "histories"));
    } else {
      s.histories = w.flag(h, "histories");
    }
  }
  std::vector<double> study_cuts;
  if (root["cut_hz"])
    for (const auto& c : w.scalars(root["cut_hz"], "cut_hz")) study_cuts.push_back(w.positive(c, "cut_hz"));
  const YAML::Node vs = root["variants"];
  if (!vs || (vs.IsSequence() && vs.size() == 0)) {
    YAML::Node n;
    n["name"] = "scene";
    add_variants(w, n, "the scene", s, cases, study_cuts);
  } else {
    if (!vs.IsSequence()) w.fail(vs, "variants: expected a list of {name, bodies, modes, ...}");
    for (size_t vi = 0; vi < vs.size(); ++vi) add_variants(w, vs[vi], msg("variants[", vi, "]"), s, cases, study_cuts);
  }
  if (root["plots"]) {
    const YAML::Node p = root["plots"];
    if (!p.IsSequence()) w.fail(p, msg("plots: expected a list of {script, args, output}, found ", Where::found(p)));
    for (size_t i = 0; i < p.size(); ++i) {
      const std::string what = msg("plots[", i, "]");
      w.only(p[i], what, {"script", "args", "output"});
      Plot pl;
      pl.script = resolve(s.dir, w.text(w.required(p[i], "script", what), what + ".script"));
      if (!fs::exists(pl.script)) w.fail(p[i]["script"], msg(what, ".script: no file '", pl.script, "'"));
      if (p[i]["args"])
        for (const auto& a : w.scalars(p[i]["args"], what + ".args")) pl.args.push_back(w.text(a, what + ".args"));
      pl.output = w.text(w.required(p[i], "output", what), what + ".output");
      if (pl.output.find('/') != std::string::npos || fs::path(pl.output).extension() != ".png")
        w.fail(p[i]["output"], msg(what, ".output: expected a file name NAME.png in the output folder, found '", pl.output, "'"));
      s.plots.push_back(pl);
    }
  }
  if (root["reference"]) {
    const YAML::Node r = root["reference"];
    w.only(r, "reference", {"scene", "bodies", "integrator", "signals", "rename", "variant"});
    if (r["variant"]) {
      if (r["scene"] || r["bodies"])
        w.fail(r, "reference: a variant as the reference takes no 'scene' or 'bodies' of its own");
      s.ref_variant = w.text(r["variant"], "reference.variant");
      bool found = false;
      for (const Variant& v : s.variants) found = found || v.name == s.ref_variant;
      if (!found) w.fail(r["variant"], msg("reference.variant: expected the name of a variant, found '", s.ref_variant, "'"));
      if (s.settings.size() > 1)
        w.fail(r["variant"], "reference.variant: the variant's own runs are compared setting by setting; "
                             "expected one integrator setting, found " + msg(s.settings.size()));
    }
    if (r["signals"] && r["rename"]) w.fail(r, "reference: give either 'signals' or 'rename', not both");
    if (r["signals"]) {
      // The same physical signals under the truth model's names (e.g. arm.W.euler123
      // for lower_arm.W.euler123), one per entry of `signals`.
      if (!r["signals"].IsSequence() || r["signals"].size() != s.signals.size())
        w.fail(r["signals"], msg("reference.signals: expected a list of ", s.signals.size(),
                                 " names, one per entry of 'signals'"));
      for (size_t i = 0; i < s.signals.size(); ++i) {
        SignalDef d = parse_signal(w, r["signals"][i], msg("reference.signals[", i, "]"), metric, scale);
        d.name = s.signals[i].name;
        s.ref_signals.push_back(d);
      }
    }
    if (r["rename"]) {  // the reference's body names: {lower_arm: arm, upper_arm: arm}
      const YAML::Node m = r["rename"];
      if (!m.IsMap()) w.fail(m, msg("reference.rename: expected a map {BODY: REFERENCE_BODY}, found ", Where::found(m)));
      std::map<std::string, std::string> names;
      for (const auto& kv : m) names[w.key(kv.first, "reference.rename")] = w.text(kv.second, "reference.rename");
      for (const auto& sig : s.signals) s.ref_signals.push_back(renamed(sig, names));
    }
    if (r["scene"]) s.ref_scene_path = resolve(s.dir, w.text(r["scene"], "reference.scene"));
    if (r["bodies"]) {
      s.ref_bodies = body_changes(w, r["bodies"], "reference.bodies");
      s.ref_bodies_text = YAML::Dump(r["bodies"]);
      if (s.ref_scene_path.empty()) s.ref_scene_path = s.scene_path;
    }
    if (r["integrator"]) {
      auto v = parse_integrator(w, r["integrator"], "reference.integrator", base.integrator);
      if (v.size() != 1) w.fail(r["integrator"], "reference.integrator: expected one setting, not a list");
      s.ref_integrator = v[0];
    }
  }
  return s;
}

mb::Scene variant_scene(const Study& st, const Variant& v, const std::string& modal_dir) {
  mb::SceneOverrides o;
  o.modal_dir = modal_dir;
  o.bodies = v.bodies;
  for (auto& [name, b] : o.bodies) {
    if (v.modes) b.cut = fmbd::modes::CutRequest::modes(*v.modes);
    if (!v.first_order.empty()) b.first_order = term_choice(v.first_order);
    if (!v.second_order.empty()) b.second_order = term_choice(v.second_order);
  }
  o.first_order = v.all_first_order;
  o.second_order = v.all_second_order;
  o.geometric_stiffness = v.all_geometric_stiffness;
  o.tolerance_scale = v.tolerance_scale;
  o.t_end = st.t_end;
  o.output_interval = st.interval;
  try {
    mb::Scene sc = mb::read_scene(v.scene_path, modal_dir);
    if (v.cut_hz && v.per_cut_files) {
      // Craig-Bampton and residual-flexibility sets are cut when generated (the
      // static shapes lie above any cut): the set generated at this cut, all of it.
      for (const auto& b : sc.spec.bodies)
        if (b.source != "rigid" && !o.bodies[b.name].modal_file)
          o.bodies[b.name].modal_file = fs::absolute(per_cut_file(b.source, *v.cut_hz)).string();
    } else if (v.cut_hz) {
      o.cut_all = fmbd::modes::CutRequest::cutoff(*v.cut_hz);  // whole degenerate multiplets (modes/mode_cut.hpp)
    }
    mb::apply_overrides(sc, o);
    return sc;
  } catch (const InputError& e) {
    throw InputError(msg(st.path, ": variant '", v.label, "'", v.case_name.empty() ? "" : ", case '" + v.case_name + "'",
                         ": ", e.what()));
  }
}

}  // namespace fmbd::tools::study
