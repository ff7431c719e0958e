// mbsweep: the one study driver (issue 7 item 1, issue 16 item 4): a scene's
// (or several cases') model variants x modal cuts x integrator settings, each
// run compared against a reference on named signals (datasets or derived
// signals: a point on a node frame, change from start, components), with the
// error as max-relative or RMS, per component or on a shared scale, and a
// work-energy balance per run. The study file's format: docs/study.md; its
// parts: tools/study/ (study_file: parsing, study_runs: the runs and the
// reference, derived_signals, metrics, energy_balance, study_report).
//
//   mbsweep STUDY.yaml [-o DIR] [--truth SCENE.yaml] [--repeats N]
//           [--modal-dir DIR] [--plot | --no-plot] [--plot-script PY] [--python PY] [--quiet]
//
// Writes into DIR (default: the current folder; created when missing), NAME the
// study file's name without .yaml: NAME.csv, NAME.md, NAME.json
// (tools/study/study_report.hpp), with `histories: true` NAME-histories[-CUT].csv,
// and with --plot (the default) NAME.png (error against run time, log-log, by
// tools/plot_work_precision.py) or, when the study lists `plots`, those.
// Errors: one line on stderr naming the file and field, exit 1; a run that
// stops early is a row with complete = 0 and an empty error, and the exit is 2.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "tools/cli_parse.hpp"
#include "tools/report_files.hpp"
#include "tools/study/study_file.hpp"
#include "tools/study/study_report.hpp"
#include "tools/study/study_runs.hpp"

namespace fs = std::filesystem;
namespace study = fmbd::tools::study;
using fmbd::msg;

namespace {

// Runs a plotting command that writes `tmp` (ending .png for matplotlib); renamed to `png` when complete.
bool draw(const std::string& cmd, const std::string& tmp, const std::string& png) {
  const int rc = std::system(cmd.c_str());
  std::error_code ec;
  if (rc == 0 && fs::exists(tmp)) fs::rename(tmp, png, ec);
  const bool drawn = rc == 0 && !ec && fs::exists(png);
  fs::remove(tmp, ec);
  if (!drawn) std::cerr << "mbsweep: warning: the plot was not made (" << cmd << " exited with " << rc << ")\n";
  return drawn;
}

std::string substitute(std::string s, const std::string& key, const std::string& value) {
  for (size_t at = s.find(key); at != std::string::npos; at = s.find(key, at + value.size())) s.replace(at, key.size(), value);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mbsweep: a study of a scene's model variants, modal cuts and integrators against a reference"};
  std::string sweep_path, out_dir = ".", truth, modal_dir, plot_script, python;
  std::optional<int> repeats;
  bool plot = true, quiet = false;
  app.add_option("sweep", sweep_path, "study file (YAML, docs/study.md)")->required();
  app.add_option("-o,--output", out_dir,
                 "output folder (default: .): NAME.csv, NAME.md, NAME.json, NAME.png, NAME the study file's stem")
      ->type_name("DIR");
  app.add_option("-r,--truth", truth, "reference scene (a truth model), run with the reference integrator");
  app.add_option("-n,--repeats", repeats, "repeats of each run (the median run time is kept)")
      ->check(fmbd::tools::at_least(1, "a count >= 1"));
  app.add_option("-m,--modal-dir", modal_dir, "folder of the modal files (default: each scene's folder)")
      ->check(CLI::ExistingDirectory);
  app.add_option("-p,--plot-script", plot_script,
                 "the work-precision plotting script (default: plot_work_precision.py beside this tool's source)")
      ->check(CLI::ExistingFile);
  app.add_option("--python", python, "python3 with matplotlib (default: /usr/bin/python3 when present, else python3)");
  app.add_flag("--plot,!--no-plot", plot, "draw the plots (default) or not");
  app.add_flag("-q,--quiet", quiet, "no options or progress lines");
  if (const auto status = fmbd::tools::parse_or_usage(app, argc, argv, "mbsweep")) return *status;

  try {
    study::Study st = study::read_study(sweep_path, modal_dir);
    if (repeats) st.repeats = *repeats;
    const std::string name = fs::path(sweep_path).stem().string();
    const std::string prefix = (fs::path(out_dir) / name).lexically_normal().string();
    // The outputs checked before any run: -o a writable folder, no output an input.
    std::vector<std::string> inputs = {sweep_path, st.scene_path, truth};
    for (const auto& v : st.variants) inputs.push_back(v.scene_path);
    if (!modal_dir.empty()) {
      const auto modal = fmbd::tools::files_in(modal_dir);
      inputs.insert(inputs.end(), modal.begin(), modal.end());
    }
    fmbd::tools::prepare_report(out_dir, study::output_names(st, name, plot), inputs, "-o", "mbsweep");
    if (python.empty()) python = fmbd::tools::plot_python();
    if (plot_script.empty()) plot_script = (fs::path(FMBD_SOURCE_DIR) / "tools" / "plot_work_precision.py").string();

    std::map<std::string, std::string> options = {
        {"sweep", sweep_path}, {"scene", st.scene_path}, {"repeats", msg(st.repeats)},
        {"variants", msg(st.variants.size())}, {"integrator settings", msg(st.settings.size())},
        {"output", prefix + ".csv, " + prefix + ".md, " + prefix + ".json"}};
    std::string sig_list;
    for (const auto& s : st.signals) sig_list += (sig_list.empty() ? "" : ", ") + s.name;
    options["signals"] = sig_list;
    if (st.t_end) options["t_end"] = msg(*st.t_end);
    if (st.interval) options["interval"] = msg(*st.interval);
    if (st.window) options["window"] = msg("[", st.window->first, ", ", st.window->second, "]");
    if (!modal_dir.empty()) options["modal_dir"] = modal_dir;
    if (!quiet) {
      std::cerr << "mbsweep:";
      for (const auto& [k, v] : options) std::cerr << "\n  " << k << ": " << v;
      std::cerr << std::endl;
    }
    const study::Say say = quiet ? study::Say{} : study::Say([](const std::string& s) { std::cerr << "mbsweep: " << s << std::endl; });
    const study::StudyResult res = study::run_study(st, modal_dir, truth, say);

    const std::string csv = prefix + ".csv";
    fmbd::core::write_text_file(csv, study::csv_text(st, res));
    fmbd::core::write_text_file(prefix + ".md", study::markdown_text(st, res, options));
    fmbd::core::write_text_file(prefix + ".json", study::json_text(st, res, options));
    std::cout << "mbsweep: " << res.rows.size() << " runs; written: " << csv << ", " << prefix << ".md, " << prefix << ".json";
    for (const auto& [file, text] : study::histories_texts(st, res, name)) {
      fmbd::core::write_text_file((fs::path(out_dir) / file).string(), text);
      std::cout << ", " << (fs::path(out_dir) / file).string();
    }
    if (plot && st.plots.empty()) {
      const std::string png = prefix + ".png", tmp = fmbd::core::temporary_name(png) + ".png";
      if (draw(msg("'", python, "' '", plot_script, "' '", csv, "' '", tmp, "' --title '", name, "'"), tmp, png))
        std::cout << ", " << png;
    }
    if (plot)
      for (const auto& p : st.plots) {
        const std::string png = (fs::path(out_dir) / p.output).string(), tmp = fmbd::core::temporary_name(png) + ".png";
        std::string cmd = msg("'", python, "' '", p.script, "'");
        for (const auto& a : p.args)
          cmd += " '" + substitute(substitute(substitute(a, "{dir}", out_dir), "{name}", name), "{output}", tmp) + "'";
        if (draw(cmd, tmp, png)) std::cout << ", " << png;
      }
    std::cout << std::endl;
    if (res.any_failed) {
      std::cerr << "mbsweep: some runs stopped early (complete = 0 in " << csv << ")" << std::endl;
      return 2;
    }
  } catch (const std::exception& e) {
    std::string m = e.what();
    for (char& c : m)
      if (c == '\n') c = ' ';
    std::cerr << "mbsweep: error: " << m << std::endl;
    return 1;
  }
  return 0;
}
