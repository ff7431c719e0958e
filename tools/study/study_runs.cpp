#include "tools/study/study_runs.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "tools/study/energy_balance.hpp"

namespace fmbd::tools::study {

namespace {

constexpr double kReferenceTightening = 100;  // reference rtol, atol = tightest / this
constexpr double kReferenceStepDivisor = 4;   // fixed methods: reference step = smallest / this
const double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Built {
  mb::Scene scene;
  mb::System sys;
};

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

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t m = v.size();
  return m % 2 ? v[m / 2] : 0.5 * (v[m / 2 - 1] + v[m / 2]);
}

// Runs `repeats` times (a failed run is not repeated); the history of the first.
Row run_repeats(const Built& b, const IntegratorSetting& is, int repeats, const Say& say, mb::TimeHistory& history) {
  mb::Scene sc = b.scene;
  if (!is.from_scene) sc.integrator = is.opt;
  Row r;
  r.setting = is;
  r.setting.opt = sc.integrator;
  r.method = method_text(sc.integrator);
  r.terms = terms_short(b.sys);
  for (const auto& body : sc.spec.bodies) {
    if (body.source == "rigid") continue;
    const int k = b.sys.bodies[b.sys.body_index(body.name)].nm;
    r.modes[body.name] = k;
    r.body_order.push_back(body.name);
    r.modes_total += k;
  }
  mb::ProgressCallback progress;
  if (say) progress = [&](double t, double te) { say(msg("  t = ", t, " / ", te, " s")); };
  std::vector<double> walls, cpus;
  for (int k = 0; k < repeats; ++k) {
    mb::RunReport rep = mb::run_scene(b.sys, sc, k == 0 ? progress : mb::ProgressCallback{});
    walls.push_back(rep.wall_seconds);
    cpus.push_back(rep.cpu_seconds);
    if (k == 0) {
      r.steps = rep.result.stats.steps;
      r.rhs = rep.result.stats.rhs_evaluations;
      r.rejected = rep.result.stats.rejected_steps;
      r.complete = rep.result.complete;
      r.stiff = rep.result.stats.stiff;
      r.message = rep.result.complete ? rep.result.stats.note : rep.result.message;
      r.valid = rep.validity.valid();
      r.max_deflection_ratio = rep.validity.max_deflection_ratio;
      for (const auto& w : rep.validity.warnings) r.warnings.push_back(w.text);
      history = std::move(rep.history);
      if (!r.complete) break;
    }
  }
  r.wall_median = median(walls);
  r.wall_min = *std::min_element(walls.begin(), walls.end());
  r.cpu_median = median(cpus);
  return r;
}

// The study's derived signals, summaries and energy balance of a complete run.
void derive_all(const Study& st, const std::vector<SignalDef>& defs, const mb::Scene& sc, const mb::TimeHistory& h,
                const std::string& where, Row& r) {
  for (const SignalDef& d : defs) {
    r.series.push_back(derive(h, d, where));
    r.summaries.push_back(d.summary == Summary::None ? kNaN : summarise(r.series.back(), d.summary));
  }
  if (st.energy_balance) {
    try {
      r.energy_balance = run_energy_balance(sc, h);
    } catch (const InputError& e) {
      throw InputError(msg(where, ": energy_balance: ", e.what()));
    }
  }
}

IntegratorSetting reference_integrator(const Study& st) {
  if (st.ref_integrator) return *st.ref_integrator;
  if (st.settings.size() == 1 && st.settings[0].from_scene) return st.settings[0];
  const IntegratorSetting* tight = nullptr;
  for (const auto& s : st.settings)
    if (!s.fixed && (!tight || s.tightness < tight->tightness)) tight = &s;
  IntegratorSetting ref;
  if (tight) {
    ref = *tight;
    ref.opt.method = mb::Method::CvodeBdf;
    ref.opt.rtol = std::max(1e-13, tight->opt.rtol / kReferenceTightening);
    ref.opt.atol = tight->opt.atol / kReferenceTightening;
    ref.tightness = ref.opt.rtol;
  } else {
    for (const auto& s : st.settings)
      if (!tight || s.tightness < tight->tightness) tight = &s;
    ref = *tight;
    ref.opt.step = tight->opt.step / kReferenceStepDivisor;
    ref.tightness = ref.opt.step;
  }
  return ref;
}

}  // namespace

StudyResult run_study(const Study& st, const std::string& modal_dir, const std::string& truth, const Say& say) {
  auto note = [&](const std::string& s) {
    if (say) say(s);
  };
  std::vector<Built> built;
  for (const auto& v : st.variants) {
    mb::Scene sc = variant_scene(st, v, modal_dir);
    for (const auto& n : sc.notes) note(n);
    mb::System sys = mb::build_scene_system(sc);
    built.push_back({std::move(sc), std::move(sys)});
  }
  StudyResult out;
  const IntegratorSetting ref_is = reference_integrator(st);
  const std::vector<SignalDef>& ref_defs = st.ref_signals.empty() ? st.signals : st.ref_signals;

  // A reference run of its own (a truth model, or the finest variant).
  std::optional<Built> ref_built;
  if (!truth.empty()) {
    mb::Scene sc = mb::read_scene(truth, modal_dir);
    mb::SceneOverrides o;
    o.t_end = st.t_end;
    o.output_interval = st.interval;
    mb::apply_overrides(sc, o);
    ref_built.emplace(Built{sc, mb::build_scene_system(sc)});
    out.reference_text = "truth scene " + truth;
  } else if (!st.ref_scene_path.empty()) {
    Variant v;
    v.name = v.label = "reference";
    v.scene_path = st.ref_scene_path;
    v.bodies = st.ref_bodies;
    mb::Scene sc = variant_scene(st, v, modal_dir);
    ref_built.emplace(Built{sc, mb::build_scene_system(sc)});
    out.reference_text = "truth model " + st.ref_scene_path + (st.ref_bodies.empty() ? "" : " with " + st.ref_bodies_text);
    for (char& c : out.reference_text)
      if (c == '\n') c = ' ';
  } else if (st.ref_variant.empty()) {
    size_t f = 0;  // finest: most modes, then most terms, then last listed
    for (size_t i = 1; i < built.size(); ++i) {
      int a = 0, b = 0;
      for (const auto& body : built[i].sys.bodies) a += body.nm;
      for (const auto& body : built[f].sys.bodies) b += body.nm;
      if (a > b || (a == b && terms_kept(built[i].sys) >= terms_kept(built[f].sys))) f = i;
    }
    ref_built.emplace(Built{built[f].scene, mb::build_scene_system(built[f].scene)});
    out.reference_text = "finest variant '" + st.variants[f].label + "'";
  } else {
    out.reference_text = "variant '" + st.ref_variant + "' (in each case and cut)";
  }
  if (ref_built) {
    out.reference_text += " (" + (ref_is.from_scene ? std::string("the scene's integrator ") + method_text(ref_built->scene.integrator)
                                                    : method_text(ref_is.opt)) +
                          ", " + (ref_is.from_scene ? IntegratorSetting{ref_built->scene.integrator}.setting_text()
                                                    : ref_is.setting_text()) + ")";
    note("reference: " + out.reference_text);
    mb::TimeHistory h;
    out.reference = run_repeats(*ref_built, ref_is, 1, say, h);
    if (!out.reference.complete) throw NumericalError("the reference run stopped early: " + out.reference.message);
    derive_all(st, ref_defs, ref_built->scene, h, st.path + " (reference)", out.reference);
  } else {
    note("reference: " + out.reference_text);
  }

  // Every run.
  const size_t total = built.size() * st.settings.size();
  for (size_t v = 0; v < built.size(); ++v)
    for (const auto& is : st.settings) {
      mb::TimeHistory h;
      Row r = run_repeats(built[v], is, st.repeats, say, h);
      r.variant = &st.variants[v];
      if (r.complete) derive_all(st, st.signals, built[v].scene, h, st.path, r);
      else out.any_failed = true;
      note(msg("[", out.rows.size() + 1, "/", total, "] ", r.variant->label,
               r.variant->case_name.empty() ? "" : ", case " + r.variant->case_name, ", ", is.label(), ": ", r.wall_median,
               " s, ", r.steps, " steps", r.complete ? "" : ", stopped: " + r.message));
      out.rows.push_back(std::move(r));
    }

  // Errors against the reference.
  auto reference_of = [&](const Row& r) -> const Row* {
    if (st.ref_variant.empty()) return &out.reference;
    for (const Row& o : out.rows)
      if (o.variant->name == st.ref_variant && o.variant->case_name == r.variant->case_name &&
          o.variant->cut_hz == r.variant->cut_hz)
        return &o;
    return nullptr;
  };
  for (Row& r : out.rows) {
    const Row* ref = reference_of(r);
    r.errors.assign(st.signals.size(), kNaN);
    if (!r.complete || !ref || !ref->complete) continue;
    const double t0 = st.window ? st.window->first : ref->series.front().t.front();
    const double t1 = st.window ? st.window->second : ref->series.front().t.back();
    r.error = 0;
    for (size_t s = 0; s < st.signals.size(); ++s) {
      const SignalDef& d = st.signals[s];
      if (!d.compared) continue;
      const Series& a = r.series[s];
      const Series& b = ref->series[s];
      const double e = a.width() == b.width() ? signal_error(a, b, t0, t1, d.metric, d.scale) : kNaN;  // modal signals of different NM
      r.errors[s] = e;
      if (!d.gated) continue;
      r.error = std::isnan(e) || std::isnan(r.error) ? kNaN : std::max(r.error, e);
    }
  }
  if (!st.ref_variant.empty()) {
    for (const Row& r : out.rows)
      if (r.variant->name == st.ref_variant) {
        out.reference = r;
        break;
      }
  }
  return out;
}

}  // namespace fmbd::tools::study
