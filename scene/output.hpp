#pragma once
// Output signals, their sampling, and the time-history files (issue 5 item 6).
//
// Each SignalSpec expands to datasets of fixed width k, sampled into [nt, k]:
//   joint J:     "J.q" [nq] (angles rad, quaternion w,x,y,z), "J.u" [nv]
//   body B:      "B.position" [3] p_WB, "B.quaternion" [4] of R_WB (w >= 0),
//                "B.euler<seq>" [3] (deg)
//   node B.I:    "B.I.position" [3] p_WN (deformed), "B.I.quaternion" [4],
//                "B.I.euler<seq>" [3] (deg), "B.I.deflection" [3] and
//                "B.I.rotation" [3] (elastic, body axes)
//   modal B:     "B.eta" [nm], "B.eta_dot" [nm]
//   energy:      "energy" [4] (kinetic, strain, gravity, total)
//   momentum:    "momentum.linear" [3], "momentum.angular" [3] (about W's origin)
//
// HDF5 file: /time [nt], /signals/<name> [nt, k] with attributes `columns`
// (comma-separated) and `unit`; root attributes: format "fmbd-run", units,
// complete (int 0/1), stop_reason, and every resolved option as a string.
// CSV: one table, a header line `time,<name>[<column>],...`.
// Both are written to "<path>.tmp-<pid>" and renamed when complete.
#include <map>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "multibody/workspace.hpp"

namespace fmbd::multibody {

struct Signal {
  std::string name;
  std::vector<std::string> columns;
  std::string unit;
  int width() const { return static_cast<int>(columns.size()); }
};

/// The sampled histories: time [nt] and, per signal, nt rows of width k.
struct TimeHistory {
  std::vector<Signal> signals;
  std::vector<double> time;
  std::vector<std::vector<double>> values;  ///< per signal, row-major [nt, k]
  int samples() const { return static_cast<int>(time.size()); }
  /// The values [nt, k] (row-major) of the signal `name` and its width k;
  /// throws InputError naming the signal when the run did not sample it.
  const std::vector<double>& values_of(const std::string& name, int& width) const;
};

/// Expands the requested signals for `sys` (names checked by the scene layer;
/// throws InputError for names the system does not have).
class Sampler {
 public:
  Sampler(const System& sys, const OutputSpec& spec);
  const std::vector<Signal>& signals() const { return history_.signals; }
  /// Appends one row of every signal at state x (runs the kinematics).
  void sample(const State& x);
  const TimeHistory& history() const { return history_; }

 private:
  struct Item {
    SignalSpec::Kind kind;
    int index = -1, iface = -1;  // joint or body index, interface index
    std::string euler;
  };
  const System& sys_;
  Workspace ws_;
  std::vector<Item> items_;
  TimeHistory history_;
};

/// Times t0, t0 + dt, ... strictly below t_end (t_end itself is sampled by the integrator).
std::vector<double> sample_times(double t0, double t_end, double dt);

/// Writes the HDF5 time-history file atomically. `attributes` are stored as
/// root string attributes (the resolved options).
void write_history_hdf5(const std::string& path, const TimeHistory& h, const std::string& units, bool complete,
                        const std::string& stop_reason, const std::map<std::string, std::string>& attributes);
/// Writes the CSV table atomically; a first comment line "# complete = true|false".
void write_history_csv(const std::string& path, const TimeHistory& h, bool complete);

/// What a written HDF5 file holds (for tests and tools): signal names and shapes,
/// the complete flag and the root string attributes.
struct HistoryFileInfo {
  std::vector<std::string> signals;
  std::map<std::string, std::vector<unsigned long long>> shapes;
  int samples = 0;
  bool complete = false;
  std::map<std::string, std::string> attributes;
};
HistoryFileInfo read_history_info(const std::string& path);
/// Reads one dataset of the file ("time" or a signal name), row-major.
std::vector<double> read_history_signal(const std::string& path, const std::string& signal);

}  // namespace fmbd::multibody
