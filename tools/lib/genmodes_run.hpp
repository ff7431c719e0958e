#pragma once
// The genmodes pipeline behind the genmodes program and the Python module's
// fmbd.genmodes(): read the component spec, resolve augmentations taken from
// scenes, skip sets whose file is up to date, mesh, assemble, compute and
// write each mode set (atomically, modes/modal_file.hpp).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "modes/component_spec.hpp"
#include "modes/modal_file.hpp"
#include "modes/mode_set.hpp"

namespace fmbd::tools {

// 0.2.0: /geometric_stiffness load cases and rotary first- and second-order terms (issue 11);
// files of an older generator are recomputed, not taken as up to date.
inline constexpr const char* kGenmodesGenerator = "fmbd genmodes 0.2.0";

struct GenmodesOptions {
  std::string set;            ///< only this mode set ("" = all)
  std::string out_dir = ".";  ///< folder of the modal files
  bool force = false;         ///< recompute sets whose file is up to date
  bool views = false;         ///< also the mode views (.modes.hdf, .modes.msh; modes/mode_views.hpp)
  std::string export_format;  ///< also this export: "", "mbdyn" (.fem) or "mbdyn-invariants" (.invariants.fem), modes/mbdyn_export.hpp
  modes::EigenBackend eigen_backend;  ///< empty: CHOLMOD (the SLEPc backend under MPI: genmodes --backend)
  /// Called once the FE model is built (the SLEPc backend assembles its share of it).
  std::function<void(const fem::Model&)> model_ready;
};

/// One mode set: its file and data, and the checks when it was computed.
struct GenmodesSet {
  std::string name, file;
  bool skipped = false;                          ///< the file was up to date; `data` read from it
  std::shared_ptr<const modes::ModalData> data;  ///< what the file holds
  std::optional<modes::ModeSetReport> report;    ///< empty when skipped
  std::vector<std::string> extra_files;          ///< view and export files written
};

struct GenmodesRun {
  modes::ComponentSpec spec;
  std::string source_sha256;
  std::vector<GenmodesSet> sets;
};

using GenmodesProgress = std::function<void(const std::string&)>;

/// Runs the pipeline; `on_set` is called as each set is done. Throws
/// InputError / NumericalError whose messages name the spec, line and set.
GenmodesRun run_genmodes(const std::string& spec_path, const GenmodesOptions& options,
                         const GenmodesProgress& progress = {},
                         const std::function<void(const GenmodesSet&)>& on_set = {});
/// The same on a spec already read (genmodes reads it first to choose the backend).
GenmodesRun run_genmodes(modes::ComponentSpec spec, const std::string& spec_path, const GenmodesOptions& options,
                         const GenmodesProgress& progress = {},
                         const std::function<void(const GenmodesSet&)>& on_set = {});

/// The checks of a computed set as JSON (genmodes --json, the Python module's
/// diagnostics): frequencies_hz, rigid modes found and expected, residuals,
/// joint_checks, completeness, rigid_elastic_condition, warnings, notes, sizes, times.
nlohmann::json mode_set_report_json(const modes::ModeSetReport& report);

}  // namespace fmbd::tools
