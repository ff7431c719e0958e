#pragma once
// Signals a study compares or reports, derived from a run's datasets
// (scene/output.hpp names them):
//   dataset        "B.I.position", "pivot.q", ...: the dataset itself;
//   point          p_WN + R_WN p_N: a point at the offset p_N (in the node
//                  frame N) on a body or node frame, from "<frame>.position"
//                  and "<frame>.quaternion" (w, x, y, z); e.g. the SRMS
//                  payload centre, W + R_WN (1.5, 0, 0);
// then, in this order: the selected components (by column name or index),
// change_from_start (x(t) - x(t_0), t_0 the first sample) and a unit factor
// (deg -> rad for the plots; the relative errors do not depend on it).
// A reference with other body names (a one-body truth model) reads the same
// signal through a rename of the leading body name ("lower_arm" -> "arm").
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scene/output.hpp"
#include "tools/study/metrics.hpp"

namespace fmbd::tools::study {

/// What a run's table reports of a signal it does not compare.
enum class Summary { None, Peak, IntegralOfNorm };

struct SignalDef {
  std::string name;     ///< as reported ("payload position"; the dataset text for a bare name)
  std::string dataset;  ///< "" for a point
  std::string frame;    ///< a point's frame: "B" or "B.I"
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<std::string> components;  ///< column names or indices; empty: all
  bool change_from_start = false;
  double unit_factor = 1;
  bool compared = true;  ///< compared with the reference; otherwise reported only (a summary)
  bool gated = true;     ///< counted in the run's error (the largest over the gated signals)
  Summary summary = Summary::None;
  Metric metric = Metric::MaxRelative;
  Scale scale = Scale::Shared;
};

/// "B.tip.position[y]" -> dataset "B.tip.position", component "y".
SignalDef signal_from_text(const std::string& text);

/// The same signal with the leading body name of its dataset or frame renamed.
SignalDef renamed(SignalDef def, const std::map<std::string, std::string>& bodies);

/// The signal's samples from a run's history; throws InputError naming
/// `where` and the dataset (listing what the run has) or the column.
Series derive(const multibody::TimeHistory& h, const SignalDef& def, const std::string& where);

/// Peak max_{i,c} |x| or integral of the 2-norm (trapezoidal rule) of a series.
double summarise(const Series& s, Summary what);

}  // namespace fmbd::tools::study
