#pragma once
// Running a study (tools/study/study_file.hpp): every variant's scene and
// system built first (input errors before any long work), the reference run,
// then every variant x integrator setting, `repeats` times each (run time:
// the median of run_scene's wall time; steps and right-hand-side evaluations
// from the first repeat), each compared on the study's signals
// (tools/study/metrics.hpp) and, when asked, checked by the work-energy
// balance (tools/study/energy_balance.hpp).
// The reference, first found of:
//   a truth scene (--truth, or reference.scene / reference.bodies), run with
//     the reference integrator;
//   reference.variant: that variant's run in the same case and cut;
//   the finest variant (most modes kept in all, then more terms kept, then
//     the last listed), run with the reference integrator.
// The reference integrator is reference.integrator, else the scene's own when
// the study sweeps no integrator, else the tightest setting made 100 times
// tighter: an adaptive method's rtol and atol / 100 (cvode-bdf), or a fixed
// step / 4 with the same method.
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scene/run.hpp"
#include "tools/study/study_file.hpp"

namespace fmbd::tools::study {

/// One run of the study (or the reference run).
struct Row {
  const Variant* variant = nullptr;  ///< null for a truth reference
  std::string method, terms;
  std::map<std::string, int> modes;  ///< kept per flexible body, scene order
  std::vector<std::string> body_order;
  int modes_total = 0;
  IntegratorSetting setting;
  double wall_median = 0, wall_min = 0, cpu_median = 0;
  long steps = 0, rhs = 0, rejected = 0;
  bool complete = true, stiff = false, valid = true;
  double max_deflection_ratio = 0;
  std::vector<std::string> warnings;
  std::string message;
  double error = std::numeric_limits<double>::quiet_NaN();  ///< max over the gated signals
  std::vector<double> errors;                               ///< per signal (NaN for a reported one)
  std::vector<double> summaries;                            ///< per signal (NaN without a summary)
  double energy_balance = std::numeric_limits<double>::quiet_NaN();
  std::vector<Series> series;  ///< per signal, the run's derived samples
};

struct StudyResult {
  Row reference;      ///< a truth reference's run; or a copy of the reference variant's first row
  std::string reference_text;
  std::vector<Row> rows;
  bool any_failed = false;
};

using Say = std::function<void(const std::string&)>;

/// Runs the study; `truth` (a scene path, "" = none) overrides the file's
/// reference. Progress lines go to `say` (may be empty).
StudyResult run_study(const Study& st, const std::string& modal_dir, const std::string& truth, const Say& say);

}  // namespace fmbd::tools::study
