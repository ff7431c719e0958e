// mbsweep: work-precision sweep of one scene (issue 7 item 1).
//
//   mbsweep SWEEP.yaml [-o DIR] [--truth SCENE.yaml] [--repeats N]
//           [--modal-dir DIR] [--no-plot] [--plot-script PY] [--python PY] [--quiet]
//
// Runs the scene of SWEEP.yaml for every model variant x integrator setting,
// `repeats` times each (run time: the median of run_scene's wall time; steps
// and right-hand-side evaluations from the first repeat), and measures the
// error of each run against a reference history on named output signals:
//   e_s = max_{t in window} |x_s(t) - x_ref,s(t)| / max_{t in window} |x_ref,s(t)|
// (x_ref linearly interpolated onto the run's sample times; a signal of width
// k: max over its columns, the peak over its columns), error = max_s e_s.
// The reference, first found of:
//   --truth SCENE     that scene, with the sweep's reference integrator;
//   reference.scene / reference.bodies in SWEEP.yaml (a truth model);
//   the finest variant (most modes kept in all, then more terms kept, then
//   the last listed), run with the reference integrator.
// The reference integrator is reference.integrator, else the tightest sweep
// setting made 100 times tighter: an adaptive method's rtol and atol / 100
// (cvode-bdf), or a fixed step / 4 with the same method.
// Writes into the folder DIR (default: the current folder; created when
// missing), NAME the sweep file's name without .yaml: NAME.csv (one row per
// run), NAME.md (the resolved options, every run, and per variant and method
// the tightest setting) and NAME.png (error against run time, log-log, by
// tools/plot_work_precision.py, skipped with --no-plot or when
// python3/matplotlib is missing).
//
// SWEEP.yaml (meshes/scenes/sweeps/pinned_beam.yaml is a complete one):
//   scene: ../pinned_beam_example1.yaml   # relative to the sweep file
//   t_end: 2                              # optional overrides of the scene
//   interval: 0.005
//   repeats: 3
//   window: [0, 2]                        # default: the whole run
//   signals: [pin.q, "beam.tip.position[y]"]   # dataset names (output.hpp), [column]
//   integrators:
//     - {method: cvode-bdf, rtol: [1e-4, 1e-6, 1e-8]}     # atol: scalar, list, or scaled from the scene's
//     - {method: fixed-erk, step: [1e-3, 5e-4], order: 4}
//     - {method: generalized-alpha, step: [1e-3, 5e-4], rho_inf: [0.8, 0.5]}  # each rho_inf a method
//   variants:                             # none: the scene as it is
//     - name: cantilever
//       bodies: {beam: {modal_file: planar_beam.cantilever.h5}}  # any scene body fields
//       modes: [1, 2, 5]                  # swept, applied to every body in `bodies`
//       first_order: [off]                # swept (off | on | auto), likewise
//       second_order: off
//       scene: other.yaml                 # optional, another scene for this variant
//   reference: {bodies: {beam: {modal_file: planar_beam.pinned.h5, modes: 20}},
//               integrator: {method: cvode-bdf, rtol: 1e-12, atol: 1e-14},
//               scene: truth.yaml, signals: [arm.W.euler123]}   # a truth model's names
//                                                               # for the same signals
// Errors: one line on stderr naming the file and field, exit 1; a run that
// stops early is a row with complete = 0 and an empty error, and the exit is 2.
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include "tools/cli_parse.hpp"
#include "tools/report_files.hpp"
#include "core/files.hpp"
#include "core/validate.hpp"
#include "core/yaml_fields.hpp"
#include "core/errors.hpp"
#include "scene/run.hpp"
#include "scene/scene.hpp"
#include "scene/scene_overrides.hpp"

namespace mb = fmbd::multibody;
namespace fs = std::filesystem;
using fmbd::InputError;
using fmbd::msg;

namespace {

constexpr double kReferenceTightening = 100;  // reference rtol, atol = tightest / this
constexpr double kReferenceStepDivisor = 4;   // fixed methods: reference step = smallest / this
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// ------------------------------------------------------------ sweep file

// Messages "SWEEP:LINE: field: what".
using Where = fmbd::core::YamlFields;

// A variant's changes to the scene's bodies (the scene layer's overrides).
using BodyChanges = std::map<std::string, mb::BodyOverride>;

// The method's name, with rho_inf for generalized-alpha: runs that differ in it
// are different methods in the tables and the plot.
std::string method_text(const mb::IntegratorOptions& o) {
  return o.method == mb::Method::GeneralizedAlpha ? msg(mb::method_name(o.method), " rho_inf=", o.rho_inf)
                                                  : std::string(mb::method_name(o.method));
}

struct IntegratorSetting {
  mb::IntegratorOptions opt;
  bool fixed = false;
  double tightness = 0;  // rtol or step: smaller is tighter
  std::string label() const {
    return fixed ? msg(method_text(opt), " h=", opt.step) : msg(method_text(opt), " rtol=", opt.rtol);
  }
};

struct Variant {
  std::string name;        // as in the file
  std::string label;       // name plus the swept values
  std::string scene_path;  // resolved
  BodyChanges bodies;      // the variant's body fields
  std::optional<int> modes;
  std::string first_order, second_order;  // "" = as the scene says
  int index = 0;           // order listed
};

struct Sweep {
  std::string path, dir, scene_path;
  std::optional<double> t_end, interval;
  int repeats = 3;
  std::optional<std::pair<double, double>> window;
  std::vector<std::string> signals;
  std::vector<IntegratorSetting> settings;
  std::vector<Variant> variants;
  // reference
  std::string ref_scene_path;  // "" = none named
  BodyChanges ref_bodies;
  std::string ref_bodies_text;  // as written, for the report
  std::optional<IntegratorSetting> ref_integrator;
  std::vector<std::string> ref_signals;  // the signals' names in the reference (a truth model's bodies); "" = same
};

std::string resolve(const std::string& dir, const std::string& p) {
  return fs::path(p).is_absolute() ? p : (fs::path(dir) / p).lexically_normal().string();
}

std::string term_text(const Where& w, const YAML::Node& n, const std::string& what) {
  const std::string s = n.as<std::string>();
  if (s != "on" && s != "off" && s != "auto") w.fail(n, msg(what, ": expected on, off or auto, found '", s, "'"));
  return s;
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
        IntegratorSetting is{o, true, 0};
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
    IntegratorSetting is{o, false, 0};
    is.opt.rtol = w.positive(rtols[i], what + ".rtol");
    // without atol: the scene's atol scaled with rtol, keeping the scene's ratio
    is.opt.atol = atols.empty() ? base.atol * is.opt.rtol / base.rtol
                                : w.positive(atols[atols.size() == 1 ? 0 : i], what + ".atol");
    is.tightness = is.opt.rtol;
    out.push_back(is);
  }
  return out;
}

mb::TermChoice term_choice(const std::string& t) {
  return t == "on" ? mb::TermChoice::On : t == "off" ? mb::TermChoice::Off : mb::TermChoice::Auto;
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

Sweep read_sweep(const std::string& path, const std::string& modal_dir) {
  Sweep s;
  s.path = path;
  const std::string d = fs::path(path).parent_path().string();
  s.dir = d.empty() ? "." : d;
  Where w{path};
  YAML::Node root;
  try {
    const std::string text = fmbd::core::read_text_file(path, "sweep");
    fmbd::core::refuse_duplicate_keys(text, [&](int line0) { return msg(path, ":", line0 + 1); });
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(msg(path, ":", e.mark.line + 1, ": not valid YAML: ", e.msg));
  }
  w.only(root, "the sweep", {"description", "scene", "t_end", "interval", "repeats", "window", "signals",
                             "integrators", "variants", "reference"});
  if (!root["scene"]) w.fail(root, "missing field 'scene' (the scene file to sweep)");
  s.scene_path = resolve(s.dir, root["scene"].as<std::string>());
  const mb::Scene base = mb::read_scene(s.scene_path, modal_dir);  // checks it, gives integrator defaults
  if (root["t_end"]) s.t_end = w.positive(root["t_end"], "t_end");
  if (root["interval"]) s.interval = w.positive(root["interval"], "interval");
  if (root["repeats"]) s.repeats = static_cast<int>(w.positive(root["repeats"], "repeats"));
  if (root["window"]) {
    const YAML::Node n = root["window"];
    if (!n.IsSequence() || n.size() != 2) w.fail(n, "window: expected [t_start, t_end]");
    s.window = {w.number(n[0], "window[0]"), w.number(n[1], "window[1]")};
    if (!(s.window->second > s.window->first)) w.fail(n, "window: expected t_start < t_end");
  }
  if (!root["signals"]) w.fail(root, "missing field 'signals' (output datasets to compare, e.g. [pin.q])");
  for (const auto& e : w.scalars(root["signals"], "signals")) s.signals.push_back(e.as<std::string>());
  if (!root["integrators"] || !root["integrators"].IsSequence() || root["integrators"].size() == 0)
    w.fail(root, "integrators: expected a list of {method, rtol | step, ...}");
  int k = 0;
  for (const auto& n : root["integrators"]) {
    auto v = parse_integrator(w, n, msg("integrators[", k++, "]"), base.integrator);
    s.settings.insert(s.settings.end(), v.begin(), v.end());
  }
  const YAML::Node vs = root["variants"];
  if (!vs || (vs.IsSequence() && vs.size() == 0)) {
    Variant v;
    v.name = v.label = "scene";
    v.scene_path = s.scene_path;
    s.variants.push_back(v);
  } else {
    if (!vs.IsSequence()) w.fail(vs, "variants: expected a list of {name, bodies, modes, ...}");
    int vi = 0;
    for (const auto& n : vs) {
      const std::string what = msg("variants[", vi, "]");
      w.only(n, what, {"name", "scene", "bodies", "modes", "first_order", "second_order"});
      if (!n["name"]) w.fail(n, what + ": missing field 'name'");
      Variant v;
      v.name = n["name"].as<std::string>();
      for (const Variant& other : s.variants)
        if (other.name == v.name)
          w.fail(n["name"], msg(what, ": name: variant '", v.name, "' is named twice (expected a new name; the ",
                                "rows and the plot tell variants apart by name)"));
      v.scene_path = n["scene"] ? resolve(s.dir, n["scene"].as<std::string>()) : s.scene_path;
      if (n["bodies"]) v.bodies = body_changes(w, n["bodies"], what + ".bodies");
      if ((n["modes"] || n["first_order"] || n["second_order"]) && v.bodies.size() == 0)
        w.fail(n, what + ": modes / first_order / second_order apply to the bodies in 'bodies'; name them there");
      std::vector<std::optional<int>> modes = {std::nullopt};
      if (n["modes"]) {
        modes.clear();
        for (const auto& m : w.scalars(n["modes"], what + ".modes")) {
          const double x = w.number(m, what + ".modes");
          if (x < 0 || x != std::floor(x)) w.fail(m, msg(what, ".modes: expected counts >= 0, found ", x));
          modes.push_back(static_cast<int>(x));
        }
      }
      std::vector<std::string> fo = {""}, so = {""};
      if (n["first_order"]) {
        fo.clear();
        for (const auto& t : w.scalars(n["first_order"], what + ".first_order")) fo.push_back(term_text(w, t, what + ".first_order"));
      }
      if (n["second_order"]) {
        so.clear();
        for (const auto& t : w.scalars(n["second_order"], what + ".second_order")) so.push_back(term_text(w, t, what + ".second_order"));
      }
      for (const auto& m : modes)
        for (const auto& f : fo)
          for (const auto& g : so) {
            Variant x = v;
            x.modes = m;
            x.first_order = f;
            x.second_order = g;
            x.label = v.name + (m ? msg(" NM=", *m) : "") + (f.empty() ? "" : " fo=" + f) + (g.empty() ? "" : " so=" + g);
            x.index = static_cast<int>(s.variants.size());
            s.variants.push_back(x);
          }
      ++vi;
    }
  }
  if (root["reference"]) {
    const YAML::Node r = root["reference"];
    w.only(r, "reference", {"scene", "bodies", "integrator", "signals"});
    if (r["signals"]) {
      // The same physical signals under the truth model's names (e.g. arm.W.euler123
      // for lower_arm.W.euler123), one per entry of `signals`.
      if (!r["signals"].IsSequence() || r["signals"].size() != s.signals.size())
        w.fail(r["signals"], msg("reference.signals: expected a list of ", s.signals.size(),
                                 " names, one per entry of 'signals'"));
      for (const auto& e : r["signals"]) s.ref_signals.push_back(e.as<std::string>());
    }
    if (r["scene"]) s.ref_scene_path = resolve(s.dir, r["scene"].as<std::string>());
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

// ------------------------------------------------------------ the scene of a variant

// The scene with the variant's changes applied by the scene layer
// (scene/scene_overrides.hpp: every check of the scene's own fields applies).
mb::Scene variant_scene(const Sweep& sw, const std::string& scene_path, const BodyChanges& bodies,
                        const std::optional<int>& modes, const std::string& fo, const std::string& so,
                        const std::string& label, const std::string& modal_dir) {
  mb::SceneOverrides o;
  o.modal_dir = modal_dir;
  o.bodies = bodies;
  for (auto& [name, b] : o.bodies) {
    if (modes) b.cut = fmbd::modes::CutRequest::modes(*modes);
    if (!fo.empty()) b.first_order = term_choice(fo);
    if (!so.empty()) b.second_order = term_choice(so);
  }
  o.t_end = sw.t_end;
  o.output_interval = sw.interval;
  try {
    mb::Scene sc = mb::read_scene(scene_path, modal_dir);
    mb::apply_overrides(sc, o);
    return sc;
  } catch (const InputError& e) {
    throw InputError(msg(sw.path, ": variant '", label, "': ", e.what()));
  }
}

int total_modes(const mb::System& sys) {
  int n = 0;
  for (const auto& b : sys.bodies) n += b.nm;
  return n;
}
int terms_kept(const mb::System& sys) {
  int n = 0;
  for (const auto& b : sys.bodies) n += (b.first_order ? 1 : 0) + (b.second_order ? 2 : 0);
  return n;
}
std::string terms_short(const mb::System& sys) {  // "fo/so" per flexible body
  std::string s;
  for (const auto& b : sys.bodies)
    if (b.nm > 0) s += (s.empty() ? "" : " ") + b.name + ":" + (b.first_order ? "1" : "-") + (b.second_order ? "2" : "-");
  return s.empty() ? "rigid" : s;
}

// ------------------------------------------------------------ signals and errors

struct SignalRef {
  std::string text;     // as given
  int signal = -1;      // index into history.signals
  int column = -1;      // -1 = all columns
};

SignalRef find_signal(const mb::TimeHistory& h, const std::string& text, const std::string& sweep_path) {
  SignalRef r;
  r.text = text;
  std::string name = text, col;
  const auto lb = text.find('[');
  if (lb != std::string::npos) {
    if (text.back() != ']') throw InputError(msg(sweep_path, ": signals: '", text, "': expected NAME or NAME[COLUMN]"));
    name = text.substr(0, lb);
    col = text.substr(lb + 1, text.size() - lb - 2);
  }
  for (size_t i = 0; i < h.signals.size(); ++i)
    if (h.signals[i].name == name) r.signal = static_cast<int>(i);
  if (r.signal < 0) {
    std::string names;
    for (const auto& s : h.signals) names += (names.empty() ? "" : ", ") + s.name;
    throw InputError(msg(sweep_path, ": signals: '", name, "' is not an output of the scene (it has: ", names,
                         "); add it to the scene's output.signals"));
  }
  if (!col.empty()) {
    const auto& cols = h.signals[r.signal].columns;
    for (size_t c = 0; c < cols.size(); ++c)
      if (cols[c] == col) r.column = static_cast<int>(c);
    if (r.column < 0 && !col.empty() && std::all_of(col.begin(), col.end(), ::isdigit)) r.column = std::stoi(col);
    if (r.column < 0 || r.column >= static_cast<int>(cols.size())) {
      std::string list;
      for (const auto& c : cols) list += (list.empty() ? "" : ", ") + c;
      throw InputError(msg(sweep_path, ": signals: '", text, "': no column '", col, "' (columns: ", list, ")"));
    }
  }
  return r;
}

// Value of column c of signal s at time t by linear interpolation of h.
double interpolate(const mb::TimeHistory& h, int s, int c, double t) {
  const auto& T = h.time;
  const int k = h.signals[s].width();
  const auto& V = h.values[s];
  if (T.empty()) return kNaN;
  if (t <= T.front()) return V[c];
  if (t >= T.back()) return V[(T.size() - 1) * k + c];
  const size_t j = std::upper_bound(T.begin(), T.end(), t) - T.begin();  // T[j-1] <= t < T[j]
  const double a = (t - T[j - 1]) / (T[j] - T[j - 1]);
  return (1 - a) * V[(j - 1) * k + c] + a * V[j * k + c];
}

// e_s of the header; NaN when the run has no sample in the window.
double signal_error(const mb::TimeHistory& run, const SignalRef& rs, const mb::TimeHistory& ref, const SignalRef& fs_,
                    double t0, double t1) {
  const int k = run.signals[rs.signal].width();
  const int kr = ref.signals[fs_.signal].width();
  if (rs.column < 0 && k != kr) return kNaN;  // widths differ (modal signals of different NM)
  double diff = 0, peak = 0;
  int n = 0;
  for (size_t i = 0; i < run.time.size(); ++i) {
    const double t = run.time[i];
    if (t < t0 - 1e-12 || t > t1 + 1e-12) continue;
    ++n;
    for (int c = 0; c < k; ++c) {
      if (rs.column >= 0 && c != rs.column) continue;
      const double x = run.values[rs.signal][i * k + c];
      const double xr = interpolate(ref, fs_.signal, rs.column >= 0 ? fs_.column : c, t);
      diff = std::max(diff, std::abs(x - xr));
    }
  }
  for (size_t i = 0; i < ref.time.size(); ++i) {
    const double t = ref.time[i];
    if (t < t0 - 1e-12 || t > t1 + 1e-12) continue;
    for (int c = 0; c < kr; ++c)
      if (fs_.column < 0 || c == fs_.column) peak = std::max(peak, std::abs(ref.values[fs_.signal][i * kr + c]));
  }
  if (n == 0) return kNaN;
  return peak > 0 ? diff / peak : diff;
}

// ------------------------------------------------------------ runs

struct Row {
  std::string family, variant, method, terms;  // family: the variant's name in the file
  int modes = 0;
  IntegratorSetting setting;
  double wall_median = 0, wall_min = 0, cpu_median = 0;
  long steps = 0, rhs = 0, rejected = 0;
  bool complete = true, stiff = false;
  std::string message;
  double error = kNaN;
  std::vector<double> errors;
  mb::TimeHistory history;  // of the first repeat
};

Row run_repeats(const mb::System& sys, mb::Scene sc, const IntegratorSetting& is, int repeats) {
  sc.integrator = is.opt;
  Row r;
  r.setting = is;
  std::vector<double> walls, cpus;
  for (int k = 0; k < repeats; ++k) {
    mb::RunReport rep = mb::run_scene(sys, sc);
    walls.push_back(rep.wall_seconds);
    cpus.push_back(rep.cpu_seconds);
    if (k == 0) {
      r.steps = rep.result.stats.steps;
      r.rhs = rep.result.stats.rhs_evaluations;
      r.rejected = rep.result.stats.rejected_steps;
      r.complete = rep.result.complete;
      r.stiff = rep.result.stats.stiff;
      r.message = rep.result.complete ? rep.result.stats.note : rep.result.message;
      r.history = std::move(rep.history);
      if (!r.complete) break;  // a failed run is not repeated
    }
  }
  std::sort(walls.begin(), walls.end());
  const size_t m = walls.size();
  r.wall_median = m % 2 ? walls[m / 2] : 0.5 * (walls[m / 2 - 1] + walls[m / 2]);
  r.wall_min = walls.front();
  std::sort(cpus.begin(), cpus.end());
  r.cpu_median = m % 2 ? cpus[m / 2] : 0.5 * (cpus[m / 2 - 1] + cpus[m / 2]);
  return r;
}

// ------------------------------------------------------------ outputs

std::string fmt(double v, int prec = 3) {
  if (std::isnan(v)) return "";
  std::ostringstream os;
  os << std::setprecision(prec) << v;
  return os.str();
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_text(const std::vector<Row>& rows, const std::vector<std::string>& signals) {
  std::ostringstream os;
  os << std::setprecision(10);
  os << "family,variant,modes,terms,method,rtol,atol,step,order,wall_median_s,wall_min_s,cpu_median_s,steps,rejected_steps,rhs_evaluations,"
        "complete,stiff,error";
  for (const auto& s : signals) os << "," << csv_field("error[" + s + "]");
  os << ",message\n";
  for (const auto& r : rows) {
    const auto& o = r.setting.opt;
    os << csv_field(r.family) << "," << csv_field(r.variant) << "," << r.modes << "," << csv_field(r.terms) << "," << r.method << ","
       << (r.setting.fixed ? "" : fmt(o.rtol, 10)) << "," << (r.setting.fixed ? "" : fmt(o.atol, 10)) << ","
       << (r.setting.fixed ? fmt(o.step, 10) : "") << "," << o.order << "," << r.wall_median << "," << r.wall_min << "," << r.cpu_median << ","
       << r.steps << "," << r.rejected << "," << r.rhs << "," << (r.complete ? 1 : 0) << "," << (r.stiff ? 1 : 0) << ","
       << fmt(r.error, 6);
    for (double e : r.errors) os << "," << fmt(e, 6);
    os << "," << csv_field(r.message) << "\n";
  }
  return os.str();
}

std::string setting_text(const IntegratorSetting& s) {
  return s.fixed ? msg("h = ", s.opt.step) : msg("rtol = ", s.opt.rtol, ", atol = ", s.opt.atol);
}

std::string markdown_text(const Sweep& sw, const std::vector<Row>& rows, const std::string& ref_text,
                          const std::map<std::string, std::string>& options) {
  std::ostringstream os;
  os << "# Work-precision sweep: " << sw.path << "\n\n";
  for (const auto& [k, v] : options) os << "- " << k << ": " << v << "\n";
  os << "- reference: " << ref_text << "\n";
  os << "- error: max over signals of max_t |x - x_ref| / max_t |x_ref| on the window; run time: median of "
     << sw.repeats << " repeats (run_scene wall time; CPU: its CPU time, which a loaded machine inflates less)\n\n";
  os << "## Every run\n\n| variant | NM | terms | integrator | setting | error |";
  for (const auto& s : sw.signals) os << " " << s << " |";
  os << " run time [s] | CPU [s] | steps | RHS evals |\n|---|---:|---|---|---|---:|";
  for (size_t s = 0; s < sw.signals.size(); ++s) os << "---:|";
  os << "---:|---:|---:|---:|\n";
  for (const auto& r : rows) {
    os << "| " << r.variant << " | " << r.modes << " | " << r.terms << " | " << r.method << " | " << setting_text(r.setting)
       << " | " << (r.complete ? fmt(r.error) : "failed: " + r.message) << " |";
    for (double e : r.errors) os << " " << fmt(e) << " |";
    os << " " << fmt(r.wall_median) << " | " << fmt(r.cpu_median) << " | " << r.steps << " | " << r.rhs << " |\n";
  }
  // per variant and method: the tightest setting (the model error once the integrator error is small)
  os << "\n## Tightest setting per variant and integrator\n\n| variant | NM | integrator | setting | error | run time [s] | steps |\n"
        "|---|---:|---|---|---:|---:|---:|\n";
  std::map<std::pair<std::string, std::string>, const Row*> best;
  std::vector<std::pair<std::string, std::string>> order;
  for (const auto& r : rows) {
    auto key = std::make_pair(r.variant, r.method);
    auto it = best.find(key);
    if (it == best.end()) order.push_back(key);
    if (it == best.end() || r.setting.tightness < it->second->setting.tightness) best[key] = &r;
  }
  for (const auto& key : order) {
    const Row& r = *best[key];
    os << "| " << r.variant << " | " << r.modes << " | " << r.method << " | " << setting_text(r.setting) << " | "
       << (r.complete ? fmt(r.error) : "failed") << " | " << fmt(r.wall_median) << " | " << r.steps << " |\n";
  }
  return os.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mbsweep: error against run time of a scene over integrators, tolerances and model variants"};
  std::string sweep_path, out_dir = ".", truth, modal_dir, plot_script, python;
  std::optional<int> repeats;
  bool plot = true, quiet = false;
  app.add_option("sweep", sweep_path, "sweep file (YAML)")->required();
  app.add_option("-o,--output", out_dir,
                 "output folder (default: .): NAME.csv, NAME.md, NAME.png, NAME the sweep file's stem")
      ->type_name("DIR");
  app.add_option("-r,--truth", truth, "reference scene (a truth model), run with the reference integrator");
  app.add_option("-n,--repeats", repeats, "repeats of each run (the median run time is kept)")
      ->check(fmbd::tools::at_least(1, "a count >= 1"));
  app.add_option("-m,--modal-dir", modal_dir, "folder of the modal files (default: each scene's folder)")
      ->check(CLI::ExistingDirectory);
  app.add_option("-p,--plot-script", plot_script, "the plotting script (default: plot_work_precision.py beside this tool's source)")
      ->check(CLI::ExistingFile);
  app.add_option("--python", python, "python3 with matplotlib (default: /usr/bin/python3 when present, else python3)");
  app.add_flag("--plot,!--no-plot", plot, "write NAME.png (default) or not");
  app.add_flag("-q,--quiet", quiet, "no options or progress lines");
  if (const auto status = fmbd::tools::parse_or_usage(app, argc, argv, "mbsweep")) return *status;

  try {
    Sweep sw = read_sweep(sweep_path, modal_dir);
    if (repeats) sw.repeats = *repeats;
    const std::string name = fs::path(sweep_path).stem().string();
    const std::string prefix = (fs::path(out_dir) / name).lexically_normal().string();
    // The outputs checked before any run: -o a writable folder, no output an input.
    fmbd::tools::prepare_report(out_dir, {name + ".csv", name + ".md", name + ".png"},
                                {sweep_path, sw.scene_path, truth}, "-o", "mbsweep");
    // the system python first: it has python3-matplotlib where a PATH python may not
    if (python.empty()) python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    if (plot_script.empty()) plot_script = (fs::path(__FILE__).parent_path() / "plot_work_precision.py").string();

    // the reference integrator: given, else 100x tighter than the tightest setting
    IntegratorSetting ref_is;
    if (sw.ref_integrator) {
      ref_is = *sw.ref_integrator;
    } else {
      const IntegratorSetting* tight = nullptr;
      for (const auto& s : sw.settings)
        if (!s.fixed && (!tight || s.tightness < tight->tightness)) tight = &s;
      if (tight) {
        ref_is = *tight;
        ref_is.opt.method = mb::Method::CvodeBdf;
        ref_is.opt.rtol = std::max(1e-13, tight->opt.rtol / kReferenceTightening);
        ref_is.opt.atol = tight->opt.atol / kReferenceTightening;
        ref_is.tightness = ref_is.opt.rtol;
      } else {
        for (const auto& s : sw.settings)
          if (!tight || s.tightness < tight->tightness) tight = &s;
        ref_is = *tight;
        ref_is.opt.step = tight->opt.step / kReferenceStepDivisor;
        ref_is.tightness = ref_is.opt.step;
      }
    }

    std::map<std::string, std::string> options = {
        {"sweep", sweep_path}, {"scene", sw.scene_path}, {"repeats", msg(sw.repeats)},
        {"variants", msg(sw.variants.size())}, {"integrator settings", msg(sw.settings.size())},
        {"output", prefix + ".csv, " + prefix + ".md" + (plot ? ", " + prefix + ".png" : "")}};
    std::string sig_list;
    for (const auto& s : sw.signals) sig_list += (sig_list.empty() ? "" : ", ") + s;
    options["signals"] = sig_list;
    if (sw.t_end) options["t_end"] = msg(*sw.t_end);
    if (sw.interval) options["interval"] = msg(*sw.interval);
    if (sw.window) options["window"] = msg("[", sw.window->first, ", ", sw.window->second, "]");
    if (!modal_dir.empty()) options["modal_dir"] = modal_dir;
    if (!quiet) {
      std::cerr << "mbsweep:";
      for (const auto& [k, v] : options) std::cerr << "\n  " << k << ": " << v;
      std::cerr << std::endl;
    }

    // every variant's scene and system first: input errors before any long work
    struct Built {
      mb::Scene scene;
      mb::System sys;
    };
    std::vector<Built> built;
    for (const auto& v : sw.variants) {
      mb::Scene sc = variant_scene(sw, v.scene_path, v.bodies, v.modes, v.first_order, v.second_order, v.label, modal_dir);
      mb::System sys = mb::build_scene_system(sc);
      built.push_back({std::move(sc), std::move(sys)});
    }

    // the reference
    std::string ref_text;
    mb::Scene ref_scene;
    std::optional<mb::System> ref_sys;
    if (!truth.empty()) {
      ref_scene = mb::read_scene(truth, modal_dir);
      mb::SceneOverrides o;
      o.t_end = sw.t_end;
      o.output_interval = sw.interval;
      mb::apply_overrides(ref_scene, o);
      ref_text = "truth scene " + truth;
    } else if (!sw.ref_scene_path.empty()) {
      ref_scene = variant_scene(sw, sw.ref_scene_path, sw.ref_bodies, std::nullopt, "", "", "reference", modal_dir);
      ref_text = "truth model " + sw.ref_scene_path + (sw.ref_bodies.empty() ? "" : " with " + sw.ref_bodies_text);
      for (char& c : ref_text)
        if (c == '\n') c = ' ';
    } else {
      size_t f = 0;  // finest: most modes, then most terms, then last listed
      for (size_t i = 1; i < built.size(); ++i) {
        const int a = total_modes(built[i].sys), b = total_modes(built[f].sys);
        if (a > b || (a == b && terms_kept(built[i].sys) >= terms_kept(built[f].sys))) f = i;
      }
      ref_scene = built[f].scene;
      ref_text = "finest variant '" + sw.variants[f].label + "'";
    }
    ref_sys.emplace(mb::build_scene_system(ref_scene));
    ref_text += " (" + method_text(ref_is.opt) + ", " + setting_text(ref_is) + ")";
    if (!quiet) std::cerr << "mbsweep: reference: " << ref_text << std::endl;
    Row ref = run_repeats(*ref_sys, ref_scene, ref_is, 1);
    if (!ref.complete) throw fmbd::NumericalError("the reference run stopped early: " + ref.message);
    const double t0 = sw.window ? sw.window->first : ref.history.time.front();
    const double t1 = sw.window ? sw.window->second : ref.history.time.back();
    std::vector<SignalRef> ref_sigs;
    for (size_t k = 0; k < sw.signals.size(); ++k)
      ref_sigs.push_back(find_signal(ref.history, sw.ref_signals.empty() ? sw.signals[k] : sw.ref_signals[k],
                                     sw.path + " (reference)"));

    std::vector<Row> rows;
    const size_t total = built.size() * sw.settings.size();
    bool any_failed = false;
    for (size_t v = 0; v < built.size(); ++v) {
      for (const auto& is : sw.settings) {
        Row r = run_repeats(built[v].sys, built[v].scene, is, sw.repeats);
        r.variant = sw.variants[v].label;
        r.family = sw.variants[v].name;
        r.method = method_text(is.opt);
        r.modes = total_modes(built[v].sys);
        r.terms = terms_short(built[v].sys);
        if (r.complete) {
          r.error = 0;
          for (size_t s = 0; s < sw.signals.size(); ++s) {
            const SignalRef rs = find_signal(r.history, sw.signals[s], sw.path);
            const double e = signal_error(r.history, rs, ref.history, ref_sigs[s], t0, t1);
            r.errors.push_back(e);
            r.error = std::isnan(e) || std::isnan(r.error) ? kNaN : std::max(r.error, e);
          }
        } else {
          any_failed = true;
          r.errors.assign(sw.signals.size(), kNaN);
        }
        r.history = {};
        if (!quiet)
          std::cerr << "mbsweep: [" << rows.size() + 1 << "/" << total << "] " << r.variant << ", " << is.label() << ": "
                    << fmt(r.wall_median) << " s, " << r.steps << " steps, "
                    << (r.complete ? "error " + fmt(r.error) : "stopped: " + r.message) << std::endl;
        rows.push_back(std::move(r));
      }
    }

    const std::string csv = prefix + ".csv", md = prefix + ".md", png = prefix + ".png";
    fmbd::core::write_text_file(csv, csv_text(rows, sw.signals));
    fmbd::core::write_text_file(md, markdown_text(sw, rows, ref_text, options));
    std::cout << "mbsweep: " << rows.size() << " runs; written: " << csv << ", " << md;
    if (plot) {
      // drawn into a temporary (ending .png for matplotlib), renamed when complete
      const std::string tmp = fmbd::core::temporary_name(png) + ".png";
      const std::string cmd = msg("'", python, "' '", plot_script, "' '", csv, "' '", tmp, "' --title '", name, "'");
      const int rc = std::system(cmd.c_str());
      std::error_code ec;
      if (rc == 0) fs::rename(tmp, png, ec);
      const bool drawn = rc == 0 && !ec;
      fs::remove(tmp, ec);
      if (drawn) std::cout << ", " << png;
      else std::cerr << "\nmbsweep: warning: the plot was not made (" << cmd << " exited with " << rc << ")";
    }
    std::cout << std::endl;
    if (any_failed) {
      std::cerr << "mbsweep: some runs stopped early (complete = 0 in " << csv << ")" << std::endl;
      return 2;
    }
  } catch (const std::exception& e) {
    std::string m = e.what();
    for (char& c : m)
      if (c == '\n') c = ' ';
    std::cerr << "mbsweep: error: " << m << std::endl;
    return 1;
  }
  return 0;
}
