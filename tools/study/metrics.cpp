#include "tools/study/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace fmbd::tools::study {

const char* metric_name(Metric m) { return m == Metric::Rms ? "rms" : "max_relative"; }
const char* scale_name(Scale s) { return s == Scale::PerComponent ? "per_component" : "shared"; }

double interpolate(const Series& s, int c, double t) {
  const auto& T = s.t;
  if (T.empty()) return std::numeric_limits<double>::quiet_NaN();
  const int last = static_cast<int>(T.size()) - 1;
  if (t <= T.front()) return s.at(0, c);
  if (t >= T.back()) return s.at(last, c);
  const int j = static_cast<int>(std::upper_bound(T.begin(), T.end(), t) - T.begin());  // T[j-1] <= t < T[j]
  const double a = (t - T[j - 1]) / (T[j] - T[j - 1]);
  return (1 - a) * s.at(j - 1, c) + a * s.at(j, c);
}

namespace {

constexpr double kWindowSlack = 1e-12;  // s: a sample on the window's edge is inside

bool inside(double t, double t0, double t1) { return t >= t0 - kWindowSlack && t <= t1 + kWindowSlack; }

double ratio(double diff, double scale) { return scale > 0 ? diff / scale : diff; }

}  // namespace

double signal_error(const Series& run, const Series& ref, double t0, double t1, Metric metric, Scale scale) {
  FMBD_CHECK(run.width() == ref.width());
  const int k = run.width();
  // per component: the largest difference (or sum of squares) over the run's samples
  std::vector<double> diff(k, 0.0), peak(k, 0.0);
  int n = 0;
  for (int i = 0; i < static_cast<int>(run.t.size()); ++i) {
    if (!inside(run.t[i], t0, t1)) continue;
    ++n;
    for (int c = 0; c < k; ++c) {
      const double d = run.at(i, c) - interpolate(ref, c, run.t[i]);
      if (metric == Metric::Rms) {
        const double r = interpolate(ref, c, run.t[i]);
        diff[c] += d * d;
        peak[c] += r * r;  // rms: the reference at the same times
      } else {
        diff[c] = std::max(diff[c], std::abs(d));
      }
    }
  }
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  if (metric == Metric::MaxRelative)  // the reference's peak over its own samples in the window
    for (int i = 0; i < static_cast<int>(ref.t.size()); ++i)
      if (inside(ref.t[i], t0, t1))
        for (int c = 0; c < k; ++c) peak[c] = std::max(peak[c], std::abs(ref.at(i, c)));
  if (scale == Scale::Shared) {
    double d = 0, p = 0;
    for (int c = 0; c < k; ++c) {
      d = metric == Metric::Rms ? d + diff[c] : std::max(d, diff[c]);
      p = metric == Metric::Rms ? p + peak[c] : std::max(p, peak[c]);
    }
    return metric == Metric::Rms ? std::sqrt(ratio(d, p)) : ratio(d, p);
  }
  double e = 0;
  for (int c = 0; c < k; ++c) e = std::max(e, metric == Metric::Rms ? std::sqrt(ratio(diff[c], peak[c])) : ratio(diff[c], peak[c]));
  return e;
}

}  // namespace fmbd::tools::study
