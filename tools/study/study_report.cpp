#include "tools/study/study_report.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/errors.hpp"

namespace fmbd::tools::study {

namespace {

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

bool any_cases(const Study& st) {
  for (const auto& v : st.variants)
    if (!v.case_name.empty()) return true;
  return false;
}
bool any_cuts(const Study& st) {
  for (const auto& v : st.variants)
    if (v.cut_hz) return true;
  return false;
}

const char* summary_name(Summary s) { return s == Summary::Peak ? "peak" : "integral of norm"; }

std::string modes_text(const Row& r) {  // "19+21", the flexible bodies in scene order
  std::string s;
  for (const auto& b : r.body_order) s += (s.empty() ? "" : "+") + std::to_string(r.modes.at(b));
  return s.empty() ? "0" : s;
}

std::string cut_text(const Variant& v) { return v.cut_hz ? fmt(*v.cut_hz, 6) : ""; }

std::string metric_text(const SignalDef& d) {
  return std::string(metric_name(d.metric)) + (d.scale == Scale::Shared ? "" : ", per component");
}

}  // namespace

std::string csv_text(const Study& st, const StudyResult& res) {
  std::ostringstream os;
  os << std::setprecision(10);
  os << "family,variant,case,cut_hz,modes,terms,method,rtol,atol,step,order,wall_median_s,wall_min_s,cpu_median_s,steps,"
        "rejected_steps,rhs_evaluations,complete,stiff,valid,error";
  for (const auto& s : st.signals)
    if (s.compared) os << "," << csv_field("error[" + s.name + "]");
  for (const auto& s : st.signals)
    if (s.summary != Summary::None) os << "," << csv_field(std::string(summary_name(s.summary)) + "[" + s.name + "]");
  if (st.energy_balance) os << ",energy_balance";
  os << ",message\n";
  for (const auto& r : res.rows) {
    const auto& o = r.setting.opt;
    os << csv_field(r.variant->name) << "," << csv_field(r.variant->label) << "," << csv_field(r.variant->case_name) << ","
       << cut_text(*r.variant) << "," << r.modes_total << "," << csv_field(r.terms) << "," << r.method << ","
       << (r.setting.fixed ? "" : fmt(o.rtol, 10)) << "," << (r.setting.fixed ? "" : fmt(o.atol, 10)) << ","
       << (r.setting.fixed ? fmt(o.step, 10) : "") << "," << o.order << "," << r.wall_median << "," << r.wall_min << ","
       << r.cpu_median << "," << r.steps << "," << r.rejected << "," << r.rhs << "," << (r.complete ? 1 : 0) << ","
       << (r.stiff ? 1 : 0) << "," << (r.valid ? 1 : 0) << "," << fmt(r.error, 6);
    for (size_t s = 0; s < st.signals.size(); ++s)
      if (st.signals[s].compared) os << "," << fmt(r.errors[s], 6);
    for (size_t s = 0; s < st.signals.size(); ++s)
      if (st.signals[s].summary != Summary::None) os << "," << (r.summaries.empty() ? "" : fmt(r.summaries[s], 6));
    if (st.energy_balance) os << "," << fmt(r.energy_balance, 6);
    os << "," << csv_field(r.message) << "\n";
  }
  return os.str();
}

std::string markdown_text(const Study& st, const StudyResult& res, const std::map<std::string, std::string>& options) {
  const bool cases = any_cases(st), cuts = any_cuts(st);
  std::ostringstream os;
  os << "# " << st.title << "\n\n";
  for (const auto& [k, v] : options) os << "- " << k << ": " << v << "\n";
  os << "- reference: " << res.reference_text;
  if (res.reference.variant == nullptr && res.reference.complete && !res.reference.body_order.empty())
    os << ": " << modes_text(res.reference) << " modes, " << fmt(res.reference.wall_median) << " s run time, "
       << res.reference.steps << " steps, " << res.reference.rhs << " RHS evaluations";
  os << "\n- error of a signal: ";
  std::set<std::string> metrics;
  for (const auto& s : st.signals)
    if (s.compared) metrics.insert(metric_text(s));
  for (const auto& m : metrics)
    os << (m == *metrics.begin() ? "" : "; ")
       << (m.rfind("rms", 0) == 0 ? "rms over the window of (x - x_ref) / rms of x_ref"
                                  : "max over the window of |x - x_ref| / the peak of |x_ref|")
       << (m.find("per component") != std::string::npos ? ", per component, the largest"
                                                         : " (the components sharing one scale)");
  os << "; error: the largest over the gated signals; run time: median of " << st.repeats
     << " repeat(s) (run_scene wall time; CPU: its CPU time, which a loaded machine inflates less)\n";
  if (st.energy_balance)
    os << "- energy balance: max_t |E - E0 - W| / max_t |E - E0|, W the work of the joint loads "
          "(tools/study/energy_balance.hpp)\n";
  os << "\n## Every run\n\n| variant |" << (cases ? " case |" : "") << (cuts ? " cut (Hz) |" : "")
     << " modes | terms | integrator | setting | error |";
  std::string align = "|---|" + std::string(cases ? "---|" : "") + (cuts ? "---:|" : "") + "---:|---|---|---|---:|";
  for (const auto& s : st.signals) {
    if (s.compared) os << " " << s.name << (s.gated ? "" : " (not gated)") << " |";
    if (s.summary != Summary::None) os << " " << s.name << " (" << summary_name(s.summary) << ") |";
    align += s.compared ? "---:|" : "";
    align += s.summary != Summary::None ? "---:|" : "";
  }
  if (st.energy_balance) {
    os << " energy balance |";
    align += "---:|";
  }
  os << " valid | run time [s] | CPU [s] | steps | RHS evals |\n" << align << "---|---:|---:|---:|---:|\n";
  for (const auto& r : res.rows) {
    os << "| " << r.variant->label << " |" << (cases ? " " + r.variant->case_name + " |" : "")
       << (cuts ? " " + cut_text(*r.variant) + " |" : "") << " " << modes_text(r) << " | " << r.terms << " | " << r.method
       << " | " << (r.setting.from_scene ? "the scene's: " : "") << r.setting.setting_text() << " | "
       << (r.complete ? fmt(r.error) : "failed: " + r.message) << " |";
    for (size_t s = 0; s < st.signals.size(); ++s) {
      if (st.signals[s].compared) os << " " << fmt(r.errors[s]) << " |";
      if (st.signals[s].summary != Summary::None) os << " " << (r.summaries.empty() ? "" : fmt(r.summaries[s], 4)) << " |";
    }
    if (st.energy_balance) os << " " << fmt(r.energy_balance, 2) << " |";
    os << " " << (r.valid ? "yes" : "**no**") << " | " << fmt(r.wall_median) << " | " << fmt(r.cpu_median) << " | "
       << r.steps << " | " << r.rhs << " |\n";
  }
  bool warned = false;
  for (const auto& r : res.rows)
    for (const auto& w : r.warnings) {
      os << (warned ? "" : "\nValidity warnings:\n") << "\n- " << r.variant->label
         << (cases ? ", case " + r.variant->case_name : "") << ": " << w;
      warned = true;
    }
  if (warned) os << "\n";
  if (st.settings.size() > 1) {
    // per variant and method: the tightest setting (the model error once the integrator error is small)
    os << "\n## Tightest setting per variant and integrator\n\n| variant | NM | integrator | setting | error | run time [s] | steps |\n"
          "|---|---:|---|---|---:|---:|---:|\n";
    std::map<std::tuple<std::string, std::string, std::string>, const Row*> best;
    std::vector<std::tuple<std::string, std::string, std::string>> order;
    for (const auto& r : res.rows) {
      auto key = std::make_tuple(r.variant->label, r.variant->case_name, r.method);
      auto it = best.find(key);
      if (it == best.end()) order.push_back(key);
      if (it == best.end() || r.setting.tightness < it->second->setting.tightness) best[key] = &r;
    }
    for (const auto& key : order) {
      const Row& r = *best[key];
      os << "| " << r.variant->label << (cases ? " (" + r.variant->case_name + ")" : "") << " | " << r.modes_total << " | "
         << r.method << " | " << r.setting.setting_text() << " | " << (r.complete ? fmt(r.error) : "failed") << " | "
         << fmt(r.wall_median) << " | " << r.steps << " |\n";
    }
  }
  return os.str();
}

std::string json_text(const Study& st, const StudyResult& res, const std::map<std::string, std::string>& options) {
  auto row_json = [&](const Row& r) {
    nlohmann::json j{{"method", r.method}, {"terms", r.terms}, {"modes", r.modes}, {"modes_total", r.modes_total},
                     {"wall_seconds", r.wall_median}, {"cpu_seconds", r.cpu_median}, {"steps", r.steps},
                     {"rhs_evaluations", r.rhs}, {"complete", r.complete}, {"valid", r.valid},
                     {"max_deflection_ratio", r.max_deflection_ratio}, {"warnings", r.warnings}};
    if (r.setting.fixed) {
      j["step"] = r.setting.opt.step;
    } else {
      j["rtol"] = r.setting.opt.rtol;
      j["atol"] = r.setting.opt.atol;
    }
    if (r.variant) {
      j["model"] = r.variant->name;
      j["variant"] = r.variant->label;
      if (!r.variant->case_name.empty()) j["case"] = r.variant->case_name;
      if (r.variant->cut_hz) j["cut_hz"] = *r.variant->cut_hz;
    }
    if (!std::isnan(r.error)) j["error_max"] = r.error;
    for (size_t s = 0; s < st.signals.size(); ++s) {
      if (s < r.errors.size() && !std::isnan(r.errors[s])) j["error"][st.signals[s].name] = r.errors[s];
      if (s < r.summaries.size() && !std::isnan(r.summaries[s])) j["summary"][st.signals[s].name] = r.summaries[s];
    }
    if (!std::isnan(r.energy_balance)) j["energy_balance"] = r.energy_balance;
    return j;
  };
  nlohmann::json J;
  J["study"] = st.path;
  J["title"] = st.title;
  J["options"] = options;
  J["reference_text"] = res.reference_text;
  J["reference"] = row_json(res.reference);
  for (const auto& s : st.signals)
    J["signals"].push_back({{"name", s.name}, {"compared", s.compared}, {"gated", s.gated}, {"metric", metric_name(s.metric)},
                            {"scale", scale_name(s.scale)}});
  J["runs"] = nlohmann::json::array();
  for (const auto& r : res.rows) J["runs"].push_back(row_json(r));
  return J.dump(2) + "\n";
}

std::map<std::string, std::string> histories_texts(const Study& st, const StudyResult& res, const std::string& name) {
  std::map<std::string, std::string> out;
  if (!st.histories) return out;
  // per cut (one file without cuts), the runs in study order
  std::vector<std::optional<double>> cuts;
  for (const auto& r : res.rows)
    if (std::find(cuts.begin(), cuts.end(), r.variant->cut_hz) == cuts.end() &&
        (st.history_cuts.empty() || (r.variant->cut_hz && std::find(st.history_cuts.begin(), st.history_cuts.end(),
                                                                    *r.variant->cut_hz) != st.history_cuts.end())))
      cuts.push_back(r.variant->cut_hz);
  const bool own_reference = res.reference.variant == nullptr;
  for (const auto& cut : cuts) {
    std::vector<std::pair<std::string, const Row*>> cols;
    if (own_reference) cols.emplace_back("reference", &res.reference);
    for (const auto& r : res.rows) {
      if (r.variant->cut_hz != cut || !r.complete) continue;
      std::string label = (r.variant->case_name.empty() ? "" : r.variant->case_name + "/") + r.variant->name;
      if (st.settings.size() > 1) label += " " + r.setting.label();
      cols.emplace_back(label, &r);
    }
    if (cols.empty()) continue;
    const std::vector<double>& t = cols.front().second->series.front().t;
    std::ostringstream f;
    f << "# " << st.title << (cut ? msg(", cut ", *cut, " Hz") : "") << "\n" << "time";
    for (const auto& [label, r] : cols)
      for (size_t s = 0; s < st.signals.size(); ++s)
        for (const auto& c : r->series[s].columns) f << "," << csv_field(label + ":" + st.signals[s].name + ":" + c);
    f << "\n" << std::setprecision(12);
    for (const auto& [label, r] : cols)
      if (r->series.front().t.size() != t.size())
        throw InputError(msg(st.path, ": histories: run '", label, "' has ", r->series.front().t.size(),
                             " samples, the first ", t.size(), " (expected the same t_end and interval everywhere)"));
    for (size_t i = 0; i < t.size(); ++i) {
      f << t[i];
      for (const auto& [label, r] : cols)
        for (const auto& s : r->series)
          for (int c = 0; c < s.width(); ++c) f << "," << s.at(static_cast<int>(i), c);
      f << "\n";
    }
    out[name + "-histories" + (cut ? msg("-", static_cast<long>(std::lround(*cut))) : "") + ".csv"] = f.str();
  }
  return out;
}

std::vector<std::string> output_names(const Study& st, const std::string& name, bool plot) {
  std::vector<std::string> n = {name + ".csv", name + ".md", name + ".json"};
  if (plot && st.plots.empty()) n.push_back(name + ".png");
  if (plot)
    for (const auto& p : st.plots) n.push_back(p.output);
  if (st.histories) {
    n.push_back(name + "-histories.csv");
    std::set<long> cuts;
    for (const auto& v : st.variants)
      if (v.cut_hz) cuts.insert(std::lround(*v.cut_hz));
    for (long c : cuts) n.push_back(msg(name, "-histories-", c, ".csv"));
  }
  return n;
}

}  // namespace fmbd::tools::study
