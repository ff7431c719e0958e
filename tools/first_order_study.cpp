// first_order_study: when do the first-order modal terms matter? (issue 6
// item 5, the paper's Sec. V Example 2, Figs. 5 and 6.) Runs each case scene
// (the SRMS arm on a rigid spherical base, pitch joints at S and E, open-loop
// torques) with the first-order terms M_i, N_i, Y_ik (Eqs. 14, 15, 21) on and
// off, and compares the upper arm's y deflection at E:
//   relative RMS difference = rms(y_on - y_off) / rms(y_on)   over the run.
// A third run, first-order on at 1/100 of the tolerances, gives the
// integration's own share of that difference (the noise floor), so that a
// difference coming from a sensitive motion is not read as a term effect.
// Every run is also checked against the work-energy balance
//   E(t) - E(0) = W(t) = int_0^t sum_loads tau(s) . u_joint(s) ds
// (undamped, no gravity: the model is exactly Lagrangian whatever terms it
// keeps), integrated by the trapezoidal rule on the output samples.
//
//   first_order_study --scenes meshes/srms/example2 -m out/example2/modes -o out/example2/report
//                     [--cases large,small] [--cut 100] [--t-end T] [--interval DT] [--plot]
//
// Writes into the output folder: first_order.json, first_order.md,
// histories.csv (time; per case y_on, y_off) and, with --plot, first_order.png
// (tools/plot_first_order.py).
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.hpp"
#include "modes/mode_cut.hpp"
#include "scene/run.hpp"
#include "scene/scene.hpp"
#include "scene/scene_overrides.hpp"
#include "tools/cli_parse.hpp"
#include "tools/report_files.hpp"

namespace mb = fmbd::multibody;
namespace fs = std::filesystem;
using fmbd::msg;

namespace {

constexpr double kDeg = 180.0 / M_PI;

// What one run gives the study, at the run's output samples.
struct Run {
  std::vector<double> t, y;   // upper arm's elastic deflection at E along its y axis [ft]
  double wall_seconds = 0;
  long steps = 0;
  double base_turn_deg = 0;     // int |w_base| dt
  double shoulder_max_deg = 0;  // max |q - q0|
  double elbow_max_deg = 0;
  double energy_balance = 0;    // max_t |E - E0 - W| / max_t |E - E0|
  double max_deflection_ratio = 0;
  std::string max_deflection_body;
  std::vector<std::string> warnings;
  bool valid = true;
  std::map<std::string, int> modes;
};

std::vector<double> column(const mb::TimeHistory& h, const std::string& name, int c) {
  int w = 0;
  const auto& v = h.values_of(name, w);
  FMBD_CHECK(c < w);
  std::vector<double> out(h.samples());
  for (int i = 0; i < h.samples(); ++i) out[i] = v[i * w + c];
  return out;
}

double max_abs_change(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m = std::max(m, std::abs(v - x.front()));
  return m;
}

struct Options {
  double cut_hz = 0, t_end = 0, rtol = 0, atol = 0;
  double tolerance_factor = 1;  // rtol, atol multiplied by it
  double interval = 0;          // output sampling; 0 = the scenes'
  // Geometric stiffening in every run (issue 11: "first order on" against
  // "first order off" as the paper means them, both with the consistent
  // second-order and stiffening terms); auto = the scenes' rule.
  mb::TermChoice stiffening = mb::TermChoice::On;
};

void extract(const mb::Scene& sc, const mb::RunReport& rep, Run& r);

Run run(const std::string& path, const std::string& modal_dir, mb::TermChoice first_order, const Options& o) {
  mb::Scene sc = mb::read_scene(path, modal_dir);
  mb::SceneOverrides ov;
  if (o.t_end > 0) ov.t_end = o.t_end;
  if (o.interval > 0) ov.output_interval = o.interval;
  if (o.rtol > 0) ov.rtol = o.rtol;
  if (o.atol > 0) ov.atol = o.atol;
  ov.tolerance_scale = o.tolerance_factor;
  ov.first_order = first_order;  // the system-wide choices rule
  ov.geometric_stiffness = o.stiffening;
  // Whole degenerate multiplets only (modes/mode_cut.hpp); notes go to stderr.
  if (o.cut_hz > 0) ov.cut_all = fmbd::modes::CutRequest::cutoff(o.cut_hz);
  const size_t notes = sc.notes.size();
  mb::apply_overrides(sc, ov);
  for (size_t i = notes; i < sc.notes.size(); ++i) std::cerr << "first_order_study: " << sc.notes[i] << "\n";
  Run r;
  for (const auto& b : sc.spec.bodies)
    if (b.source != "rigid") r.modes[b.name] = b.modes_kept < 0 ? b.data->num_modes() : b.modes_kept;
  const mb::System sys = mb::build_scene_system(sc);
  const mb::RunReport rep = mb::run_scene(sys, sc, [&](double t, double te) {
    std::cerr << "first_order_study:   t = " << t << " / " << te << "\n";
  });
  if (!rep.result.complete)
    throw fmbd::NumericalError(msg(path, " (first order ", first_order == mb::TermChoice::On ? "on" : "off",
                                   "): the run stopped early: ", rep.result.message));
  r.wall_seconds = rep.wall_seconds;
  r.steps = rep.result.stats.steps;
  try {
    extract(sc, rep, r);
  } catch (const fmbd::InputError& e) {
    throw fmbd::InputError(msg(path, ": ", e.what()));
  }
  return r;
}

// The study's quantities from one run's histories (throws InputError for a
// signal the scene does not sample).
void extract(const mb::Scene& sc, const mb::RunReport& rep, Run& r) {
  const mb::TimeHistory& h = rep.history;
  r.t = h.time;
  r.y = column(h, "upper_arm.E.deflection", 1);
  const int nt = h.samples();
  // Rotations.
  {
    const auto wx = column(h, "base.u", 0), wy = column(h, "base.u", 1), wz = column(h, "base.u", 2);
    for (int i = 1; i < nt; ++i)
      r.base_turn_deg += 0.5 * (r.t[i] - r.t[i - 1]) *
                         (std::hypot(wx[i], wy[i], wz[i]) + std::hypot(wx[i - 1], wy[i - 1], wz[i - 1])) * kDeg;
    r.shoulder_max_deg = max_abs_change(column(h, "shoulder.q", 0)) * kDeg;
    r.elbow_max_deg = max_abs_change(column(h, "elbow.q", 0)) * kDeg;
  }
  // Work-energy balance: power of every joint load, tau(t) = profile(t) * direction.
  {
    const auto E = column(h, "energy", 3);
    std::vector<double> power(nt, 0.0);
    for (const auto& l : sc.spec.joint_loads) {
      std::vector<std::vector<double>> u;
      for (int c = 0; c < l.direction.size(); ++c) u.push_back(column(h, l.joint + ".u", c));
      for (int i = 0; i < nt; ++i) {
        const double p = l.profile(r.t[i]);
        for (int c = 0; c < l.direction.size(); ++c) power[i] += p * l.direction(c) * u[c][i];
      }
    }
    // Trapezoidal rule on the samples: its error, about h^2/12 of the power's
    // second derivative, is what the balance measures at coarse sampling
    // (--interval refines it); Simpson's rule is worse here, the power carries
    // modal oscillations close to the sampling's Nyquist frequency.
    double W = 0, worst = 0, scale = 0;
    for (int i = 1; i < nt; ++i) {
      W += 0.5 * (r.t[i] - r.t[i - 1]) * (power[i] + power[i - 1]);
      worst = std::max(worst, std::abs(E[i] - E[0] - W));
      scale = std::max(scale, std::abs(E[i] - E[0]));
    }
    r.energy_balance = scale > 0 ? worst / scale : worst;
  }
  r.max_deflection_ratio = rep.validity.max_deflection_ratio;
  r.max_deflection_body = rep.validity.max_deflection_body;
  r.valid = rep.validity.valid();
  for (const auto& w : rep.validity.warnings) r.warnings.push_back(w.text);
}

double relative_rms_difference(const Run& a, const Run& ref) {
  FMBD_CHECK(a.y.size() == ref.y.size());
  double d = 0, n = 0;
  for (size_t i = 0; i < a.y.size(); ++i) {
    d += (a.y[i] - ref.y[i]) * (a.y[i] - ref.y[i]);
    n += ref.y[i] * ref.y[i];
  }
  return n > 0 ? std::sqrt(d / n) : std::sqrt(d);
}

double rms(const std::vector<double>& y) {
  double s = 0;
  for (double v : y) s += v * v;
  return y.empty() ? 0 : std::sqrt(s / y.size());
}

std::string fmt(double v, int prec = 3) {
  std::ostringstream os;
  os << std::setprecision(prec) << v;
  return os.str();
}

nlohmann::json to_json(const Run& r) {
  return {{"wall_seconds", r.wall_seconds},     {"steps", r.steps},
          {"base_turn_deg", r.base_turn_deg},   {"shoulder_max_deg", r.shoulder_max_deg},
          {"elbow_max_deg", r.elbow_max_deg},   {"energy_balance", r.energy_balance},
          {"rms_y_ft", rms(r.y)},               {"max_deflection_ratio", r.max_deflection_ratio},
          {"max_deflection_body", r.max_deflection_body}, {"valid", r.valid},
          {"warnings", r.warnings},             {"modes", r.modes}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"first_order_study: the upper arm's deflection with and without first-order modal terms"};
  std::string scenes = "meshes/srms/example2", modal_dir, out_dir;
  std::vector<std::string> cases{"large", "small"};
  Options opt;
  opt.cut_hz = 100;
  bool plot = false;
  app.add_option("--scenes", scenes, "folder with one scene per case (<case>.yaml)")->check(CLI::ExistingDirectory);
  app.add_option("-m,--modal-dir", modal_dir, "folder of the modal files (genmodes output)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("-o,--output", out_dir, "output folder: first_order.md, first_order.json, histories.csv, first_order.png")
      ->type_name("DIR")
      ->required();
  app.add_option("--cases", cases, "cases, comma-separated (scene names without .yaml; default large,small)")
      ->delimiter(',');
  app.add_option("--cut", opt.cut_hz, "keep each flexible body's modes up to this frequency [Hz]; 0 = the scenes'")
      ->check(fmbd::tools::at_least(0, "a frequency >= 0 Hz"));
  app.add_option("-t,--t-end", opt.t_end, "simulated time [s] (default: the scenes')")
      ->check(fmbd::tools::positive("a time > 0 s"));
  app.add_option("--interval", opt.interval, "output sampling interval [s] (default: the scenes')")
      ->check(fmbd::tools::at_least(0, "a time >= 0 s"));
  app.add_option("--rtol", opt.rtol, "relative tolerance (default: the scenes')")
      ->check(fmbd::tools::number_in(0, 0.5, "a tolerance in (0, 0.5]", /*above=*/true));
  app.add_option("--atol", opt.atol, "absolute tolerance (default: the scenes')")
      ->check(fmbd::tools::positive("a tolerance > 0"));
  app.add_flag("--plot,!--no-plot", plot, "write first_order.png (python3, matplotlib); default --no-plot");
  std::string stiffening = "on";
  app.add_option("--stiffening", stiffening, "geometric stiffening in every run: on (default), off or auto")
      ->check(CLI::IsMember({"on", "off", "auto"}));
  if (const auto status = fmbd::tools::parse_or_usage(app, argc, argv, "first_order_study")) return *status;
  try {
    std::erase(cases, std::string());
    if (cases.empty()) throw fmbd::InputError("--cases: expected at least one case");
    for (const auto& c : cases)
      if (!fs::exists(scenes + "/" + c + ".yaml"))
        throw fmbd::InputError(msg("--cases: no scene '", scenes, "/", c, ".yaml'"));
    std::vector<std::string> inputs = fmbd::tools::files_in(modal_dir);
    for (const auto& c : cases) inputs.push_back(scenes + "/" + c + ".yaml");
    fmbd::tools::prepare_report(out_dir, {"first_order.json", "first_order.md", "histories.csv", "first_order.png"},
                                inputs, "-o", "first_order_study");
    auto say = [](const std::string& s) { std::cerr << "first_order_study: " << s << std::endl; };

    opt.stiffening = stiffening == "on" ? mb::TermChoice::On : stiffening == "off" ? mb::TermChoice::Off : mb::TermChoice::Auto;
    nlohmann::json J;
    J["cut_hz"] = opt.cut_hz;
    J["geometric_stiffness"] = stiffening;
    J["definition"] = "rms(y_on - y_off) / rms(y_on), y = upper arm's elastic deflection at E along its y axis";
    J["noise_definition"] = "rms(y_on - y_on at tolerances / 100) / rms(y_on)";
    J["energy_balance_definition"] = "max_t |E - E0 - W| / max_t |E - E0|, W = work of the joint torques";
    std::map<std::string, std::pair<Run, Run>> histories;
    for (const auto& c : cases) {
      const std::string path = scenes + "/" + c + ".yaml";
      say(msg(c, ": first-order terms on (", path, ")"));
      const Run on = run(path, modal_dir, mb::TermChoice::On, opt);
      say(msg(c, ": first-order terms off"));
      const Run off = run(path, modal_dir, mb::TermChoice::Off, opt);
      say(msg(c, ": first-order terms on, tolerances / 100 (noise floor)"));
      Options tight = opt;
      tight.tolerance_factor = 0.01;
      const Run ref = run(path, modal_dir, mb::TermChoice::On, tight);
      const double diff = relative_rms_difference(off, on), noise = relative_rms_difference(ref, on);
      say(msg(c, ": relative RMS difference ", diff, " (noise floor ", noise, ")"));
      double d2 = 0, peak_on = 0, peak_off = 0;
      for (size_t i = 0; i < on.y.size(); ++i) {
        d2 += (off.y[i] - on.y[i]) * (off.y[i] - on.y[i]);
        peak_on = std::max(peak_on, std::abs(on.y[i]));
        peak_off = std::max(peak_off, std::abs(off.y[i]));
      }
      J["cases"][c] = {{"scene", path},           {"relative_rms_difference", diff},
                       {"rms_difference_ft", std::sqrt(d2 / on.y.size())},
                       {"peak_y_on_ft", peak_on}, {"peak_y_off_ft", peak_off},
                       {"valid", on.valid && off.valid},
                       {"noise_floor", noise},    {"t_end", on.t.back()},
                       {"first_order_on", to_json(on)}, {"first_order_off", to_json(off)},
                       {"first_order_on_tight", to_json(ref)}};
      histories.emplace(c, std::make_pair(on, off));
    }
    fmbd::tools::write_file(out_dir + "/first_order.json", J.dump(2) + "\n");

    std::ostringstream md;
    md << "### SRMS Example 2: first-order terms, cut " << opt.cut_hz << " Hz\n\n"
       << "Relative RMS difference of the upper arm's y deflection at E, first-order terms off against on: "
          "rms(y_off - y_on) / rms(y_on). Noise floor: the same between first-order-on runs at the scene's "
          "tolerances and at 1/100 of them. Energy balance: max |E - E0 - W| / max |E - E0| (W the torques' work).\n\n"
       << "| case | relative RMS difference | noise floor | base turn (deg) | shoulder (deg) | elbow (deg) | "
          "rms difference (in) | peak y on / off (in) | max deflection / L | energy balance on / off | "
          "valid | run time on / off (s) |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& c : cases) {
      const auto& k = J["cases"][c];
      const auto& on = k["first_order_on"];
      const auto& off = k["first_order_off"];
      md << "| " << c << " | " << fmt(k["relative_rms_difference"].get<double>()) << " | "
         << fmt(k["noise_floor"].get<double>(), 2) << " | " << fmt(on["base_turn_deg"].get<double>(), 4) << " | "
         << fmt(on["shoulder_max_deg"].get<double>(), 4) << " | " << fmt(on["elbow_max_deg"].get<double>(), 4) << " | "
         << fmt(12 * k["rms_difference_ft"].get<double>()) << " | " << fmt(12 * k["peak_y_on_ft"].get<double>())
         << " / " << fmt(12 * k["peak_y_off_ft"].get<double>()) << " | "
         << fmt(std::max(on["max_deflection_ratio"].get<double>(), off["max_deflection_ratio"].get<double>()), 2)
         << " | " << fmt(on["energy_balance"].get<double>(), 2) << " / " << fmt(off["energy_balance"].get<double>(), 2)
         << " | " << (k["valid"].get<bool>() ? "yes" : "**no**") << " | " << fmt(on["wall_seconds"].get<double>()) << " / " << fmt(off["wall_seconds"].get<double>()) << " |\n";
    }
    md << "\nRotations are those of the first-order-on run (base: accumulated angle, joints: largest excursion).\n";
    for (const auto& c : cases)
      for (const char* run_name : {"first_order_on", "first_order_off"})
        for (const auto& w : J["cases"][c][run_name]["warnings"])
          md << "\n- " << c << ", " << run_name << ": " << w.get<std::string>();
    md << "\n";
    fmbd::tools::write_file(out_dir + "/first_order.md", md.str());
    std::cout << md.str();

    {
      std::ostringstream f;
      f << "# SRMS Example 2, upper arm y deflection at E [ft], cut " << opt.cut_hz << " Hz\n";
      f << "time";
      for (const auto& c : cases) f << "," << c << ":on," << c << ":off";
      f << "\n" << std::setprecision(12);
      const size_t nt = histories.at(cases.front()).first.t.size();
      for (const auto& c : cases)
        if (histories.at(c).first.t.size() != nt)
          throw fmbd::InputError("the cases must share t_end and the output interval, for histories.csv");
      for (size_t i = 0; i < nt; ++i) {
        f << histories.at(cases.front()).first.t[i];
        for (const auto& c : cases) f << "," << histories.at(c).first.y[i] << "," << histories.at(c).second.y[i];
        f << "\n";
      }
      fmbd::tools::write_file(out_dir + "/histories.csv", f.str());
    }
    if (plot) {
      const std::string cmd = fmbd::tools::plot_python() + " '" + fmbd::tools::plot_script(argv[0], "plot_first_order.py") +
                              "' '" + out_dir + "/histories.csv' '" + out_dir + "/first_order.json' '" + out_dir +
                              "/first_order.tmp.png'";
      fmbd::tools::plot_to(cmd, out_dir + "/first_order.tmp.png", out_dir + "/first_order.png");
      say(msg("wrote ", out_dir, "/first_order.png"));
    }
  } catch (const std::exception& e) {
    std::cerr << "first_order_study: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
