#pragma once
// Writing report files so that nothing half-written ever sits under a final
// name: text goes to core::temporary_name(path) ("<path>.tmp-<pid>", which later
// runs clean up if this one is killed) and is renamed; plots are made by Debian's
// python3 (python3-matplotlib from tools/setup-deps) into a temporary name
// and renamed. Shared by the tools that write into an -o folder.
#include <cstdlib>
#include <filesystem>
#include <fstream>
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

/// Writes `text` to a temporary beside `path` and renames it; throws InputError
/// naming the path when either fails (the temporary is removed).
inline void write_file(const std::string& path, const std::string& text) {
  const std::string tmp = core::temporary_name(path);
  std::error_code ec;
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    f.close();
    if (!f) {
      std::filesystem::remove(tmp, ec);
      throw InputError(msg(path, ": cannot be written"));
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw InputError(msg(path, ": cannot be renamed from ", tmp, ": ", ec.message()));
  }
}

/// Debian's python3 (with matplotlib), not an earlier one on PATH.
inline std::string plot_python() {
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

/// The plot script `name` beside the program (installed) or in the source tree.
inline std::string plot_script(const char* argv0, const std::string& name) {
  const std::filesystem::path beside = std::filesystem::path(argv0).parent_path() / name;
  return std::filesystem::exists(beside) ? beside.string()
                                         : (std::filesystem::path(FMBD_SOURCE_DIR) / "tools" / name).string();
}

/// Runs a plotting command that writes `tmp`, then renames it to `path`.
inline void plot_to(const std::string& cmd, const std::string& tmp, const std::string& path) {
  if (std::system(cmd.c_str()) != 0 || !std::filesystem::exists(tmp)) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw InputError(msg("the plot failed (python3 with matplotlib, from tools/setup-deps): ", cmd));
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace fmbd::tools
