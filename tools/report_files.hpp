#pragma once
// Preparing an -o report folder: the output names checked before any work,
// inputs never overwritten, temporaries of dead runs removed. The reports
// themselves are written through core::write_text_file (a temporary, then a
// rename), so nothing half-written ever sits under a final name; plots come
// from Debian's python3 (python3-matplotlib from tools/setup-deps).
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "core/files.hpp"
#include "core/errors.hpp"

namespace fmbd::tools {

/// The regular files directly in `folder` (the inputs a tool may read there).
inline std::vector<std::string> files_in(const std::string& folder) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec))
    if (e.is_regular_file(ec)) out.push_back(e.path().string());
  return out;
}

/// Before any work (every tool's -o, README "Command-line conventions"):
/// `folder` (option `what`, created when missing) is a writable folder, none of
/// the output files `names` in it is one of `inputs`, and temporaries of dead
/// runs beside them are removed and named (by `tool`).
inline void prepare_report(const std::string& folder, const std::vector<std::string>& names,
                           const std::vector<std::string>& inputs, const std::string& what, const std::string& tool) {
  core::require_output_folder(folder, what);
  for (const std::string& name : names) {
    const std::string path = (std::filesystem::path(folder) / name).lexically_normal().string();
    core::require_output_file(path, what);
    core::refuse_output_onto_inputs(path, inputs, what);
    for (const auto& stale : core::remove_stale_temporaries(path))
      std::cerr << tool << ": removed " << stale << ", left by a run that no longer runs" << std::endl;
  }
}

/// Debian's python3 (with matplotlib), not an earlier one on PATH.
inline std::string plot_python() {
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

}  // namespace fmbd::tools
