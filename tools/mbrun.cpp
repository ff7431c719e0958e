// mbrun: run an articulated flexible multibody scene (YAML), or linearise it.
//
//   mbrun SCENE.yaml [-o DIR] [--linearize] [--json] [--csv] [--t-end T]
//         [--integrator NAME] [--jacobian modal|difference-quotient] [--rtol X] [--atol X]
//         [--max-steps N] [--modal-dir DIR] [--views] [--quiet]
//
// A run writes into the folder DIR (default: the current folder; created when
// missing) NAME.h5, NAME the scene file's name without .yaml, with --csv also
// NAME.csv, with --views NAME.views.xdmf and NAME.views.h5 for ParaView
// (scene/run_views.hpp); prints the resolved options at start,
// progress on long runs (stderr), and a summary (or JSON with --json). A run
// that stops early writes what it has (complete = 0) and exits with 2.
// Errors: one line on stderr, exit 1.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "tools/cli_parse.hpp"
#include "tools/report_files.hpp"
#include "core/files.hpp"
#include "core/validate.hpp"
#include "core/errors.hpp"
#include "scene/run.hpp"
#include "scene/run_views.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/scene.hpp"

namespace mb = fmbd::multibody;

int main(int argc, char** argv) {
  CLI::App app{"mbrun: articulated flexible multibody dynamics of a scene"};
  std::string scene_path, out_dir = ".", integrator, jacobian, modal_dir;
  bool linearize = false, json = false, csv = false, quiet = false, views = false;
  std::optional<double> t_end, rtol, atol;
  std::optional<double> max_steps;  // read as a number so that an overflow is refused, not wrapped
  app.add_option("scene", scene_path, "scene file (YAML)")->required();
  app.add_option("-o,--output", out_dir,
                 "output folder (default: .): NAME.h5, NAME.csv, NAME.views.xdmf, NAME the scene file's stem")
      ->type_name("DIR");
  app.add_flag("-l,--linearize", linearize, "linearise at the initial state instead of running");
  app.add_flag("-j,--json", json, "print the summary as JSON on stdout");
  app.add_flag("-c,--csv", csv, "also write the time histories as CSV (NAME.csv)");
  app.add_option("-t,--t-end", t_end, "end time (overrides the scene's t_end)")
      ->check(fmbd::tools::positive("a time > 0 s"));
  app.add_option("-i,--integrator", integrator, "integrator (overrides the scene's)")
      ->check(CLI::IsMember({"cvode-bdf", "arkode-erk", "fixed-erk", "fixed-dirk", "generalized-alpha"}));
  app.add_option("--jacobian", jacobian, "Newton Jacobian of the implicit methods")
      ->check(CLI::IsMember({"modal", "difference-quotient"}));
  app.add_option("--rtol", rtol, "relative tolerance, in (0, 0.5]")
      ->check(fmbd::tools::number_in(0, 0.5, "a tolerance in (0, 0.5]", /*above=*/true));
  app.add_option("--atol", atol, "absolute tolerance")->check(fmbd::tools::positive("a tolerance > 0"));
  app.add_option("--max-steps", max_steps, "most integrator steps")
      ->check(fmbd::tools::number_in(1, fmbd::core::kMaxSteps.value(),
                                     fmbd::msg("a count from 1 to ", fmbd::core::kMaxSteps.value())));
  app.add_option("-m,--modal-dir", modal_dir, "folder of the scene's modal files (default: the scene's folder)")
      ->check(CLI::ExistingDirectory);
  app.add_flag("-w,--views", views,
               "also write the bodies' motion for ParaView (NAME.views.xdmf, .views.h5); flexible bodies need "
               "the mode views of genmodes --views beside their modal files");
  app.add_flag("-q,--quiet", quiet, "no options or progress lines");
  if (const auto status = fmbd::tools::parse_or_usage(app, argc, argv, "mbrun")) return *status;

  try {
    mb::Scene scene = mb::read_scene(scene_path, modal_dir);
    mb::SceneOverrides o;
    o.t_end = t_end;
    if (!integrator.empty()) o.method = mb::method_from_name(integrator);
    if (!jacobian.empty()) o.jacobian = mb::jacobian_from_name(jacobian);
    o.rtol = rtol;
    o.atol = atol;
    if (max_steps) o.max_steps = static_cast<long>(*max_steps);
    o.modal_dir = modal_dir;
    mb::apply_overrides(scene, o);
    const std::filesystem::path stem =
        (std::filesystem::path(out_dir) / std::filesystem::path(scene_path).stem()).lexically_normal();
    const std::string out_path = stem.string() + ".h5", csv_path = stem.string() + ".csv";
    const std::string views_path = mb::run_views_path(out_path);
    const std::string views_h5 = std::filesystem::path(views_path).replace_extension(".h5").string();
    if (views && linearize) throw fmbd::InputError("--views: a linearisation has no motion to draw; drop --linearize");
    if (views) mb::request_view_signals(scene);
    // Outputs checked before any work: -o a folder, no output an input (the
    // scene or a modal file it reads), stale temporaries of killed runs removed.
    if (!linearize) {
      std::vector<std::string> inputs{scene_path};
      for (const auto& b : scene.spec.bodies)
        if (b.source != "rigid") inputs.push_back(b.source);
      std::vector<std::string> outputs{out_path};
      if (csv) outputs.push_back(csv_path);
      if (views) outputs.insert(outputs.end(), {views_path, views_h5});
      for (auto& p : outputs) p = std::filesystem::path(p).filename().string();
      fmbd::tools::prepare_report(out_dir, outputs, inputs, "-o", "mbrun");
    }

    // Resolved options: on stdout for the text summary, on stderr when stdout carries JSON.
    std::ostream& info = json ? std::cerr : std::cout;
    const auto options = mb::resolved_options(scene, linearize ? "" : out_path);
    if (!quiet) {
      info << "mbrun: " << (linearize ? "linearize" : "run");
      for (const auto& [k, v] : options)
        if (!v.empty() && (!linearize || (k != "output" && k != "integrator" && k != "rtol" && k != "atol")))
          info << "\n  " << k << ": " << v;
      info << std::endl;
    }
    const mb::System sys = mb::build_scene_system(scene);
    // The views' meshes are read and checked before the run, so that a missing file costs no run time.
    std::vector<std::optional<fmbd::modes::ModeViews>> body_views;
    if (views) body_views = mb::load_body_views(scene, sys);

    if (linearize) {
      const mb::Linearization lin = mb::linearize(sys, mb::initial_state(sys), scene.linearize_inputs);
      for (int i : lin.unstable)
        std::cerr << "mbrun: warning: linearised mode " << i + 1 << " is unstable (omega^2 = " << lin.omega2(i)
                  << " < 0); the motion about this state diverges" << std::endl;
      if (json) {
        auto j = mb::linearization_json(sys, lin);
        j["options"] = options;
        std::cout << j.dump(2) << std::endl;
      } else {
        std::cout << mb::linearization_text(sys, lin);
      }
      return 0;
    }

    auto progress = [&](double t, double te) {
      if (!quiet) std::cerr << "mbrun: t = " << t << " / " << te << " (" << static_cast<int>(100 * t / te) << "%)" << std::endl;
    };
    const mb::RunReport rep = mb::run_scene(sys, scene, progress);
    auto attrs = options;
    attrs["terms"] = rep.terms;
    // A CSV of an earlier run never stays beside this run's .h5 (it would claim
    // its own complete flag): removed before the new files are published.
    if (std::ifstream old(csv_path); old) {
      std::string first;
      std::getline(old, first);
      old.close();
      if (first.rfind("# complete = ", 0) == 0) {
        std::error_code ec;
        std::filesystem::remove(csv_path, ec);
        if (!csv && !ec && !quiet)
          std::cerr << "mbrun: removed " << csv_path << ", the CSV of an earlier run (--csv writes one for this run)"
                    << std::endl;
      }
    }
    mb::write_history_hdf5(out_path, rep.history, scene.units, rep.result.complete, rep.result.message, attrs);
    if (csv) mb::write_history_csv(csv_path, rep.history, rep.result.complete);
    if (views) mb::write_run_views(views_path, sys, rep.history, body_views);
    if (json) {
      auto j = mb::summary_json(scene, rep);
      j["options"] = options;
      j["output"] = out_path;
      if (csv) j["csv"] = csv_path;
      if (views) j["views"] = views_path;
      std::cout << j.dump(2) << std::endl;
    } else {
      std::cout << mb::summary_text(scene, rep) << "  written: " << out_path << (csv ? ", " + csv_path : "")
                << (views ? ", " + views_path + " (" + views_h5 + ")" : "") << "\n";
    }
    if (!rep.result.complete) {
      std::cerr << "mbrun: error: the run stopped early: " << rep.result.message << " (partial output written, complete = 0)"
                << std::endl;
      return 2;
    }
  } catch (const std::exception& e) {
    std::string m = e.what();
    for (char& c : m)
      if (c == '\n') c = ' ';
    std::cerr << "mbrun: error: " << m << std::endl;
    return 1;
  }
  return 0;
}
