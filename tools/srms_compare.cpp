// srms_compare: the SRMS locked-joint comparison (issue 6, the paper's Sec. V
// Example 1): runs the one-body truth scene and the three-body scenes of four
// component-mode families at several modal cuts, and reports each three-body
// model's error against the truth beside its shapes and run time:
//   nonaugmented, augmented   normal modes, cut at load time (scenes
//                              nonaugmented.yaml, augmented.yaml);
//   craig_bampton             fixed-interface modes plus constraint modes at
//                              each boom's outboard interface (issue 15);
//   residual_flexibility      free-interface modes plus residual-flexibility
//                              shapes at each boom's outboard interface.
// The last two are cut when generated (their static shapes have frequencies
// above any cut): their scenes name the 1000 Hz files
// "<body>.<set>-1000.h5", and at a cut of N Hz the set "<set>-N" is read
// instead, all of its shapes kept.
//
//   srms_compare --scenes meshes/srms/scenes --modal-dir out/srms/beam -o out/srms/beam/report
//                [--cut 100,300,1000] [--t-end 0.5] [--label beam] [--plot]
//                [--jacobian modal|difference-quotient]
//                [--models nonaugmented,augmented,craig_bampton,residual_flexibility]
//
// Signals, all at the same physical points of the two models:
//   payload rotation   Euler 1-2-3 angles of the payload frame (the W node frame)
//   payload position   the payload centre, W + R_WN (1.5, 0, 0), minus its start
//   E, W displacement  the deformed E and W nodes' positions minus their start
//   S rotation         Euler 1-2-3 angles of the shoulder node frame (reported, not gated)
// Error of a signal: max_t |x(t) - x_truth(t)|_inf / max_t |x_truth(t)|_inf
// over the window (the components of a signal share one scale, so a
// component that stays near zero in a planar motion does not divide by zero).
//
// Writes into the output folder: comparison.json, comparison.md, histories.csv
// (every model at the finest cut, for the plot), for several cuts also
// histories-coarsest.csv (the coarsest cut, where the models differ most) and,
// with --plot, comparison.png and comparison-coarsest.png
// (tools/plot_srms_comparison.py) and, for several cuts, work-precision.png,
// error against run time (tools/plot_srms_work_precision.py).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "tools/cli_parse.hpp"
#include "tools/report_files.hpp"
#include "core/errors.hpp"
#include "modes/modal_file.hpp"
#include "modes/mode_cut.hpp"
#include "scene/run.hpp"
#include "scene/scene.hpp"
#include "scene/scene_overrides.hpp"

namespace mb = fmbd::multibody;
namespace fs = std::filesystem;
using fmbd::msg;
using fmbd::tools::plot_to;
using fmbd::tools::write_file;

namespace {

constexpr double kPayloadCentre = 1.5;  // ft from W along the payload's x (meshes/srms/srms_common.yaml)

// The compared signals of one run, sampled at the run's output times.
struct Signals {
  std::vector<double> t;
  // per signal: nt rows of 3
  std::map<std::string, std::vector<Eigen::Vector3d>> x;
  double wall_seconds = 0;
  long steps = 0, rhs_evaluations = 0, jacobian_evaluations = 0, jacobian_rhs_evaluations = 0;
  std::string jacobian;              // the Newton Jacobian used
  std::map<std::string, int> modes;  // kept per flexible body
};

const std::vector<std::string> kSignals = {"payload rotation", "payload position", "E displacement", "W displacement",
                                           "S rotation"};
// The three-body families: the scenes of the same names in --scenes.
const std::vector<std::string> kModels = {"nonaugmented", "augmented", "craig_bampton", "residual_flexibility"};
const std::vector<std::string> kGated = {"payload rotation", "payload position", "E displacement", "W displacement"};

Eigen::Vector3d row3(const std::vector<double>& v, int width, int i, int offset = 0) {
  return Eigen::Vector3d(v[i * width + offset], v[i * width + offset + 1], v[i * width + offset + 2]);
}

Eigen::Matrix3d quaternion_rotation(const std::vector<double>& v, int i) {
  const Eigen::Quaterniond q(v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]);
  return q.normalized().toRotationMatrix();
}

// Runs one scene with every flexible body cut at `cut_hz` (0 = as in the file).
struct Tolerances {
  double rtol = 0, atol = 0;  // 0 = the scene's
  std::string jacobian;       // "" = the scene's
};

// The modal file of a per-cut family at `cut_hz`: "<body>.<set>-<N>.h5" with
// N replaced by the cut ("upper_arm.craig-bampton-1000.h5" at 100 Hz:
// "upper_arm.craig-bampton-100.h5").
std::string per_cut_file(const std::string& path, double cut_hz) {
  const std::regex pattern(R"(^(.*-)[0-9]+\.h5$)");
  std::smatch m;
  if (!std::regex_match(path, m, pattern))
    throw fmbd::InputError(msg(path, ": expected a per-cut modal file named <body>.<set>-<cut>.h5"));
  return msg(m[1].str(), static_cast<long>(std::lround(cut_hz)), ".h5");
}

Signals run(const std::string& scene_path, const std::string& modal_dir, double cut_hz, double t_end,
            const Tolerances& tol, const std::string& wbody, const std::string& ebody, const std::string& sbody,
            bool per_cut = false) {
  mb::Scene sc = mb::read_scene(scene_path, modal_dir);
  mb::SceneOverrides o;
  o.t_end = t_end;
  if (tol.rtol > 0) o.rtol = tol.rtol;
  if (tol.atol > 0) o.atol = tol.atol;
  if (!tol.jacobian.empty()) o.jacobian = mb::jacobian_from_name(tol.jacobian);
  for (const auto& b : sc.spec.bodies) {
    if (b.source == "rigid" || !per_cut) continue;
    // Craig-Bampton and residual-flexibility sets are cut when generated (the
    // static shapes lie above any cut): the set generated at this cut, all of it.
    o.bodies[b.name].modal_file = std::filesystem::absolute(per_cut_file(b.source, cut_hz)).string();
  }
  // Otherwise whole degenerate multiplets only (modes/mode_cut.hpp); notes go to stderr.
  if (!per_cut && cut_hz > 0) o.cut_all = fmbd::modes::CutRequest::cutoff(cut_hz);
  const size_t notes = sc.notes.size();
  mb::apply_overrides(sc, o);
  for (size_t i = notes; i < sc.notes.size(); ++i) std::cerr << "srms_compare: " << sc.notes[i] << "\n";
  Signals s;
  s.jacobian = mb::jacobian_name(sc.integrator.jacobian);
  for (const auto& b : sc.spec.bodies)
    if (b.source != "rigid") s.modes[b.name] = b.modes_kept < 0 ? b.data->num_modes() : b.modes_kept;
  const mb::System sys = mb::build_scene_system(sc);
  const auto t0 = std::chrono::steady_clock::now();
  const mb::RunReport rep = mb::run_scene(sys, sc);
  s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!rep.result.complete)
    throw fmbd::NumericalError(msg(scene_path, " (cut ", cut_hz, " Hz): the run stopped early: ", rep.result.message));
  s.steps = rep.result.stats.steps;
  s.rhs_evaluations = rep.result.stats.rhs_evaluations;
  s.jacobian_evaluations = rep.result.stats.jacobian_evaluations;
  s.jacobian_rhs_evaluations = rep.result.stats.jacobian_rhs_evaluations;
  const mb::TimeHistory& h = rep.history;
  s.t = h.time;
  int wq = 0, we = 0, wp = 0, ww = 0, ws = 0;
  const auto& Wq = h.values_of(wbody + ".W.quaternion", wq);
  const auto& We = h.values_of(wbody + ".W.euler123", we);
  const auto& Wp = h.values_of(wbody + ".W.position", ww);
  const auto& Ep = h.values_of(ebody + ".E.position", wp);
  const auto& Se = h.values_of(sbody + ".S.euler123", ws);
  const int nt = h.samples();
  const Eigen::Vector3d c0 = row3(Wp, ww, 0) + quaternion_rotation(Wq, 0) * Eigen::Vector3d(kPayloadCentre, 0, 0);
  for (int i = 0; i < nt; ++i) {
    s.x["payload rotation"].push_back(row3(We, we, i) * (M_PI / 180));
    s.x["payload position"].push_back(row3(Wp, ww, i) + quaternion_rotation(Wq, i) * Eigen::Vector3d(kPayloadCentre, 0, 0) - c0);
    s.x["E displacement"].push_back(row3(Ep, wp, i) - row3(Ep, wp, 0));
    s.x["W displacement"].push_back(row3(Wp, ww, i) - row3(Wp, ww, 0));
    s.x["S rotation"].push_back(row3(Se, ws, i) * (M_PI / 180));
  }
  return s;
}

double error_of(const Signals& a, const Signals& truth, const std::string& name) {
  FMBD_CHECK(a.t.size() == truth.t.size());
  double diff = 0, peak = 0;
  for (size_t i = 0; i < a.t.size(); ++i) {
    diff = std::max(diff, (a.x.at(name)[i] - truth.x.at(name)[i]).cwiseAbs().maxCoeff());
    peak = std::max(peak, truth.x.at(name)[i].cwiseAbs().maxCoeff());
  }
  return peak > 0 ? diff / peak : diff;
}

std::string fmt(double v, int prec = 3) {
  std::ostringstream os;
  os << std::setprecision(prec) << v;
  return os.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"srms_compare: SRMS locked-joint comparison, three-body models against the one-body truth"};
  std::string scenes = "meshes/srms/scenes", modal_dir, out_dir, label = "beam";
  std::vector<double> cuts{100, 300, 1000};
  std::vector<std::string> models_run = kModels;
  double t_end = 0.5;
  Tolerances tol;
  bool plot = false;
  app.add_option("--scenes", scenes, "folder with truth.yaml, nonaugmented.yaml, augmented.yaml, craig_bampton.yaml, residual_flexibility.yaml")
      ->check(CLI::ExistingDirectory);
  app.add_option("-m,--modal-dir", modal_dir, "folder of the modal files (genmodes output)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("-o,--output", out_dir,
                 "output folder: comparison.md, comparison.json, histories.csv, comparison.png, work-precision.png")
      ->type_name("DIR")
      ->required();
  app.add_option("--models", models_run, "three-body families to run, comma-separated (default: all four)")
      ->delimiter(',')
      ->check(CLI::IsMember(kModels));
  app.add_option("--cut", cuts, "modal cuts in Hz, comma-separated (the last is the finest; default 100,300,1000)")
      ->delimiter(',')
      ->check(fmbd::tools::positive("a cut > 0 Hz"));
  app.add_option("-t,--t-end", t_end, "simulated time [s]")->check(fmbd::tools::positive("a time > 0 s"));
  app.add_option("--label", label, "model family in the report (beam, shell)");
  app.add_option("--rtol", tol.rtol, "relative tolerance (default: the scenes')")
      ->check(fmbd::tools::number_in(0, 0.5, "a tolerance in (0, 0.5]", /*above=*/true));
  app.add_option("--atol", tol.atol, "absolute tolerance (default: the scenes')")
      ->check(fmbd::tools::positive("a tolerance > 0"));
  app.add_option("--jacobian", tol.jacobian, "Newton Jacobian (default: the scenes')")
      ->check(CLI::IsMember({"modal", "difference-quotient"}));
  app.add_flag("--plot,!--no-plot", plot, "write comparison.png and work-precision.png (python3, matplotlib); default --no-plot");
  if (const auto status = fmbd::tools::parse_or_usage(app, argc, argv, "srms_compare")) return *status;
  try {
    std::vector<std::string> inputs = fmbd::tools::files_in(modal_dir);
    inputs.push_back(scenes + "/truth.yaml");
    for (const std::string& model : models_run) inputs.push_back(scenes + "/" + model + ".yaml");
    fmbd::tools::prepare_report(out_dir, {"comparison.json", "comparison.md", "histories.csv", "comparison.png",
                                          "histories-coarsest.csv", "comparison-coarsest.png", "work-precision.png"},
                                inputs, "-o", "srms_compare");
    auto say = [](const std::string& s) { std::cerr << "srms_compare: " << s << std::endl; };

    say(msg("truth (", label, "): ", scenes, "/truth.yaml, t_end ", t_end, " s",
            tol.jacobian.empty() ? "" : ", Jacobian " + tol.jacobian));
    const Signals truth = run(scenes + "/truth.yaml", modal_dir, 0, t_end, tol, "arm", "arm", "arm");
    say(msg("  ", truth.wall_seconds, " s, ", truth.steps, " steps, ", truth.rhs_evaluations, " RHS, ",
            truth.jacobian_evaluations, " Jacobians, ", truth.modes.at("arm"), " modes"));

    nlohmann::json J;
    J["label"] = label;
    J["t_end"] = t_end;
    J["rtol"] = tol.rtol;  // 0: the scenes' own
    J["atol"] = tol.atol;
    J["jacobian"] = truth.jacobian;
    J["truth"] = {{"wall_seconds", truth.wall_seconds}, {"steps", truth.steps}, {"rhs_evaluations", truth.rhs_evaluations},
                  {"jacobian_evaluations", truth.jacobian_evaluations},
                  {"jacobian_rhs_evaluations", truth.jacobian_rhs_evaluations}, {"modes", truth.modes}};
    J["error_definition"] = "max_t |x - x_truth|_inf / max_t |x_truth|_inf over the window";
    J["runs"] = nlohmann::json::array();
    std::map<std::string, Signals> finest, coarsest;
    for (const std::string& model : models_run) {
      const bool per_cut = model == "craig_bampton" || model == "residual_flexibility";
      for (double cut : cuts) {
        say(msg(model, " at ", cut, " Hz"));
        const Signals s = run(scenes + "/" + model + ".yaml", modal_dir, cut, t_end, tol, "lower_arm", "upper_arm",
                              "upper_arm", per_cut);
        nlohmann::json r{{"model", model}, {"cut_hz", cut}, {"wall_seconds", s.wall_seconds}, {"steps", s.steps},
                         {"rhs_evaluations", s.rhs_evaluations}, {"jacobian_evaluations", s.jacobian_evaluations},
                         {"jacobian_rhs_evaluations", s.jacobian_rhs_evaluations},
                         {"modes", s.modes}};
        int total = 0;
        for (const auto& [b, k] : s.modes) total += k;
        r["modes_total"] = total;
        for (const auto& name : kSignals) r["error"][name] = error_of(s, truth, name);
        say(msg("  ", s.wall_seconds, " s, ", s.steps, " steps, ", s.rhs_evaluations, " RHS, ", s.jacobian_evaluations,
                " Jacobians; payload rotation error ",
                r["error"]["payload rotation"].get<double>()));
        J["runs"].push_back(r);
        if (cut == cuts.back()) finest[model] = s;
        if (cut == cuts.front()) coarsest[model] = s;
      }
    }

    // comparison.json
    write_file(out_dir + "/comparison.json", J.dump(2) + "\n");

    // comparison.md
    {
      std::ostringstream md;
      md << "### SRMS locked joints, " << label << " link models, " << t_end << " s\n\n"
         << "Error = max over the window of |three-body - truth| / the truth's peak (per signal, components "
            "sharing one scale). Truth: one flexible body, "
         << truth.modes.at("arm") << " modes, " << fmt(truth.wall_seconds) << " s run time, " << truth.steps
         << " steps, " << truth.rhs_evaluations << " RHS evaluations (with the Jacobians'). Newton Jacobian: "
         << truth.jacobian << ".\n\n"
         << "| model | cut (Hz) | shapes (upper+lower) | payload rotation | payload position | E displacement | "
            "W displacement | S rotation (not gated) | run time (s) | steps | RHS evaluations |\n"
         << "|---|---|---|---|---|---|---|---|---|---|---|\n";
      for (const auto& r : J["runs"]) {
        md << "| " << r["model"].get<std::string>() << " | " << r["cut_hz"].get<double>() << " | "
           << r["modes"]["upper_arm"].get<int>() << "+" << r["modes"]["lower_arm"].get<int>();
        for (const auto& name : kSignals) md << " | " << fmt(r["error"][name].get<double>());
        md << " | " << fmt(r["wall_seconds"].get<double>()) << " | " << r["steps"].get<long>() << " | "
           << r["rhs_evaluations"].get<long>() << " |\n";
      }
      write_file(out_dir + "/comparison.md", md.str());
      std::cout << md.str();
    }

    // histories.csv (the finest cut) and histories-coarsest.csv: time, then per
    // model (truth, then kModels) the 15 signal columns
    auto write_histories = [&](const std::string& name, double cut, const std::map<std::string, Signals>& at_cut) {
      std::ostringstream f;
      f << "# SRMS locked-joint comparison, " << label << ", cut " << cut << " Hz; angles rad, lengths ft\n";
      f << "time";
      std::vector<std::pair<std::string, const Signals*>> models{{"truth", &truth}};
      for (const auto& m : models_run) models.emplace_back(m, &at_cut.at(m));
      for (const auto& [m, s] : models)
        for (const auto& name : kSignals)
          for (const char* c : {"x", "y", "z"}) f << "," << m << ":" << name << ":" << c;
      f << "\n" << std::setprecision(12);
      for (size_t i = 0; i < truth.t.size(); ++i) {
        f << truth.t[i];
        for (const auto& [m, s] : models)
          for (const auto& name : kSignals)
            for (int c = 0; c < 3; ++c) f << "," << s->x.at(name)[i](c);
        f << "\n";
      }
      write_file(out_dir + "/" + name, f.str());
    };
    write_histories("histories.csv", cuts.back(), finest);
    if (cuts.size() > 1) write_histories("histories-coarsest.csv", cuts.front(), coarsest);
    if (plot) {
      const std::string py = fmbd::tools::plot_script(argv[0], "plot_srms_comparison.py");
      const std::string python = fmbd::tools::plot_python();
      const std::string cmd = python + " '" + py + "' '" + out_dir + "/histories.csv' '" + out_dir +
                              "/comparison.tmp.png' '" + label + "'";
      plot_to(cmd, out_dir + "/comparison.tmp.png", out_dir + "/comparison.png");
      say(msg("wrote ", out_dir, "/comparison.png"));
      if (cuts.size() > 1) {  // the coarsest cut, where the three-body models differ most
        const std::string cmd1 = python + " '" + py + "' '" + out_dir + "/histories-coarsest.csv' '" + out_dir +
                                 "/comparison-coarsest.tmp.png' '" + label + "'";
        plot_to(cmd1, out_dir + "/comparison-coarsest.tmp.png", out_dir + "/comparison-coarsest.png");
        say(msg("wrote ", out_dir, "/comparison-coarsest.png"));
      }
      if (cuts.size() > 1) {  // error against run time across the cuts
        const std::string wp = (fs::path(py).parent_path() / "plot_srms_work_precision.py").string();
        const std::string cmd2 = python + " '" + wp + "' '" + out_dir + "/comparison.json' '" + out_dir +
                                 "/work-precision.tmp.png'";
        plot_to(cmd2, out_dir + "/work-precision.tmp.png", out_dir + "/work-precision.png");
        say(msg("wrote ", out_dir, "/work-precision.png"));
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "srms_compare: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
