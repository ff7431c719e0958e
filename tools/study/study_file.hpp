#pragma once
// The study file read by mbsweep (issue 7 item 1, issue 16 item 4): a scene
// (or several cases), model variants, integrator settings and modal cuts
// swept, each run compared on named signals against a reference. Parsing reads
// the text (core::YamlFields: every message "FILE:LINE: field: expected ...,
// found ..."); the scenes are read to check them and for their defaults.
// The format is documented in docs/study.md.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "scene/scene_overrides.hpp"
#include "tools/study/derived_signals.hpp"

namespace fmbd::tools::study {

namespace mb = fmbd::multibody;

/// One integrator setting; `from_scene`: the scene's own integrator, unchanged.
struct IntegratorSetting {
  mb::IntegratorOptions opt;
  bool fixed = false, from_scene = false;
  double tightness = 0;  ///< rtol or step: smaller is tighter
  std::string label() const;
  std::string setting_text() const;  ///< "rtol = 1e-06, atol = 1e-09", "h = 0.001", "the scene's"
};
/// The method's name, with rho_inf for generalized-alpha (a different method in the tables).
std::string method_text(const mb::IntegratorOptions& o);

using BodyChanges = std::map<std::string, mb::BodyOverride>;

/// One run's model: a variant of the file crossed with a case, a swept mode
/// count, term choices and a modal cut.
struct Variant {
  std::string name;        ///< as in the file (the family: rows and curves by it)
  std::string label;       ///< name plus the swept values
  std::string case_name;   ///< "" without cases
  std::string scene_path;  ///< resolved
  BodyChanges bodies;      ///< the variant's body fields (modes, terms applied to these)
  std::optional<int> modes;
  std::string first_order, second_order;  ///< per body in `bodies`; "" = as the scene says
  std::optional<mb::TermChoice> all_first_order, all_second_order, all_geometric_stiffness;  ///< system-wide
  double tolerance_scale = 1;
  std::optional<double> cut_hz;  ///< every flexible body cut here
  bool per_cut_files = false;    ///< at cut N read "<body>.<set>-N.h5" instead of cutting
};

struct Plot {
  std::string script;             ///< resolved
  std::vector<std::string> args;  ///< "{dir}" = the output folder, "{name}" = the study's name
  std::string output;             ///< a file name in the output folder
};

struct Study {
  std::string path, dir, scene_path, title;
  std::optional<double> t_end, interval;
  int repeats = 3;
  std::optional<std::pair<double, double>> window;
  std::vector<SignalDef> signals;
  std::vector<IntegratorSetting> settings;
  std::vector<Variant> variants;
  bool energy_balance = false;
  bool histories = false;  ///< write NAME-histories[-CUT].csv
  std::vector<double> history_cuts;  ///< only at these cuts (empty: every cut)
  std::vector<Plot> plots;
  // the reference: a truth scene, a named variant (per case), or the finest variant
  std::string ref_scene_path;
  BodyChanges ref_bodies;
  std::string ref_bodies_text;
  std::optional<IntegratorSetting> ref_integrator;
  std::vector<SignalDef> ref_signals;  ///< the same signals under the reference's names; empty = same
  std::string ref_variant;             ///< a variant's name: its run in the same case and cut
};

/// Reads and checks the study file; modal_dir as for mb::read_scene.
Study read_study(const std::string& path, const std::string& modal_dir);

/// The modal file of a per-cut family at `cut_hz`: "<body>.<set>-<N>.h5" with N
/// replaced by the cut ("upper_arm.craig-bampton-1000.h5" at 100 Hz:
/// "upper_arm.craig-bampton-100.h5"); throws InputError for another name.
std::string per_cut_file(const std::string& path, double cut_hz);

/// The scene of a variant, its changes applied by the scene layer
/// (scene/scene_overrides.hpp: every check of the scene's own fields applies).
mb::Scene variant_scene(const Study& st, const Variant& v, const std::string& modal_dir);

}  // namespace fmbd::tools::study
