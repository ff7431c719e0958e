#pragma once
// Error of a run's signal against the reference's (issue 7 item 1, issue 16 item 4).
//
// x_c(t) the run's component c at its sample times t_i in the window, r_c(t)
// the reference linearly interpolated onto them (exact where the two share
// sample times, as every SRMS and Example 2 run does):
//   max_relative, shared scale:   max_{i,c} |x_c - r_c| / max_{i,c} |r_c|
//     (srms_compare's and mbsweep's error: the components of a vector share
//     one scale, so a component that stays near zero does not divide by zero)
//   max_relative, per component:  max_c [ max_i |x_c - r_c| / max_i |r_c| ]
//   rms, shared scale:            sqrt( sum_{i,c} (x_c - r_c)^2 / sum_{i,c} r_c^2 )
//     (first_order_study's relative RMS difference rms(y_off - y_on) / rms(y_on))
//   rms, per component:           max_c sqrt( sum_i (x_c - r_c)^2 / sum_i r_c^2 )
// A zero scale leaves the absolute difference; no sample in the window gives NaN.
#include <string>
#include <vector>

namespace fmbd::tools::study {

enum class Metric { MaxRelative, Rms };
enum class Scale { Shared, PerComponent };

const char* metric_name(Metric m);
const char* scale_name(Scale s);

/// A signal's samples: time [nt] and row-major values [nt, width].
struct Series {
  std::vector<double> t;
  std::vector<double> x;
  std::vector<std::string> columns;
  int width() const { return static_cast<int>(columns.size()); }
  double at(int i, int c) const { return x[static_cast<size_t>(i) * columns.size() + c]; }
};

/// Column c of s at time t, linearly interpolated (held beyond the ends).
double interpolate(const Series& s, int c, double t);

/// The error of `run` against `ref` on the window [t0, t1] (both the same width).
double signal_error(const Series& run, const Series& ref, double t0, double t1, Metric metric, Scale scale);

}  // namespace fmbd::tools::study
