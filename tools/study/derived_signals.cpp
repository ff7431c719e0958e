#include "tools/study/derived_signals.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace fmbd::tools::study {

SignalDef signal_from_text(const std::string& text) {
  SignalDef d;
  d.name = text;
  d.dataset = text;
  const auto lb = text.find('[');
  if (lb != std::string::npos) {
    if (text.back() != ']') throw InputError(msg("signals: '", text, "': expected NAME or NAME[COLUMN]"));
    d.dataset = text.substr(0, lb);
    d.components = {text.substr(lb + 1, text.size() - lb - 2)};
  }
  return d;
}

SignalDef renamed(SignalDef def, const std::map<std::string, std::string>& bodies) {
  auto rename = [&](std::string& name) {
    const auto dot = name.find('.');
    const auto it = bodies.find(name.substr(0, dot));
    if (it != bodies.end()) name = it->second + (dot == std::string::npos ? "" : name.substr(dot));
  };
  rename(def.dataset);
  rename(def.frame);
  return def;
}

namespace {

Series dataset_series(const multibody::TimeHistory& h, const std::string& name, const std::string& where) {
  for (size_t i = 0; i < h.signals.size(); ++i)
    if (h.signals[i].name == name) return Series{h.time, h.values[i], h.signals[i].columns};
  std::string names;
  for (const auto& s : h.signals) names += (names.empty() ? "" : ", ") + s.name;
  throw InputError(msg(where, ": signals: '", name, "' is not an output of the scene (it has: ", names,
                       "); add it to the scene's output.signals"));
}

}  // namespace

Series derive(const multibody::TimeHistory& h, const SignalDef& def, const std::string& where) {
  Series s;
  if (def.frame.empty()) {
    s = dataset_series(h, def.dataset, where);
  } else {
    const Series p = dataset_series(h, def.frame + ".position", where);
    const Series q = dataset_series(h, def.frame + ".quaternion", where);
    s.t = p.t;
    s.columns = {"x", "y", "z"};
    s.x.resize(3 * p.t.size());
    for (int i = 0; i < static_cast<int>(p.t.size()); ++i) {
      const Eigen::Quaterniond R_WN(q.at(i, 0), q.at(i, 1), q.at(i, 2), q.at(i, 3));
      const Eigen::Vector3d p_WP = Eigen::Vector3d(p.at(i, 0), p.at(i, 1), p.at(i, 2)) +
                                   R_WN.normalized().toRotationMatrix() * def.offset;
      for (int c = 0; c < 3; ++c) s.x[3 * i + c] = p_WP(c);
    }
  }
  if (!def.components.empty()) {
    std::vector<int> cols;
    for (const std::string& c : def.components) {
      int k = -1;
      for (int j = 0; j < s.width(); ++j)
        if (s.columns[j] == c) k = j;
      if (k < 0 && !c.empty() && std::all_of(c.begin(), c.end(), ::isdigit)) k = std::stoi(c);
      if (k < 0 || k >= s.width()) {
        std::string list;
        for (const auto& n : s.columns) list += (list.empty() ? "" : ", ") + n;
        throw InputError(msg(where, ": signals: '", def.name, "': no column '", c, "' (columns: ", list, ")"));
      }
      cols.push_back(k);
    }
    Series sel{s.t, {}, {}};
    for (int k : cols) sel.columns.push_back(s.columns[k]);
    for (int i = 0; i < static_cast<int>(s.t.size()); ++i)
      for (int k : cols) sel.x.push_back(s.at(i, k));
    s = std::move(sel);
  }
  const int k = s.width();
  const std::vector<double> start(s.x.begin(), s.x.begin() + std::min<size_t>(k, s.x.size()));
  for (size_t j = 0; j < s.x.size(); ++j) {
    if (def.change_from_start) s.x[j] -= start[j % k];
    s.x[j] *= def.unit_factor;
  }
  return s;
}

double summarise(const Series& s, Summary what) {
  double v = 0;
  if (what == Summary::Peak)
    for (double x : s.x) v = std::max(v, std::abs(x));
  if (what == Summary::IntegralOfNorm) {
    auto norm = [&](int i) {
      double n2 = 0;
      for (int c = 0; c < s.width(); ++c) n2 += s.at(i, c) * s.at(i, c);
      return std::sqrt(n2);
    };
    for (int i = 1; i < static_cast<int>(s.t.size()); ++i) v += 0.5 * (s.t[i] - s.t[i - 1]) * (norm(i) + norm(i - 1));
  }
  return v;
}

}  // namespace fmbd::tools::study
