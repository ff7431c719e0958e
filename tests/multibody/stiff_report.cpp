// stiff_report: runs the stiff and extreme cases of issue 7 item 2 and writes
// a markdown report of what happened in each (the tests
// tests/multibody/stiff_*_test.cpp check the same cases; this tool records
// the figures, over wider sweeps). Not a CTest case: it takes about a minute.
//
//   stiff_report [-o DIR] [--long-periods N]      writes DIR/stiff-report.md (default DIR: out)
//
// The models are those of tests/multibody/stiff_cases.hpp (closed-form beam modes).
#include <CLI/CLI.hpp>
#include <Eigen/LU>
#include <cfloat>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

#include "tools/cli_parse.hpp"
#include "tools/report_files.hpp"
#include "core/files.hpp"
#include "core/validate.hpp"
#include "core/errors.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/energy.hpp"
#include "multibody/integrate.hpp"
#include "multibody/kinematics.hpp"
#include "multibody/linearize.hpp"
#include "scene/run.hpp"
#include "stiff_cases.hpp"

namespace mb = fmbd::multibody;
namespace sc = stiffcases;
using beamtest::Bc;

namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

mb::IntegratorOptions adaptive(mb::Method m, double rtol) {
  mb::IntegratorOptions o;
  o.method = m;
  o.rtol = rtol;
  o.atol = rtol / 100;
  return o;
}

void cantilever(std::ostream& os) {
  os << "## 1. Cantilever modes on the pinned beam (paper Example 1), NM = 1..20\n\n"
     << "Torque bump (versine, 0.5 s) on the pin, runs to t = 2 s at rtol 1e-8. cond(M): engine (linearize) "
        "against the closed form of Eq. 32 (two eigenvalues of [[I0, |H|], [|H|, 1]], the rest 1). "
        "omega_max = lambda_NM^2. The angular momentum about the pin must equal the torque impulse 0.25. Last columns: "
        "cvode-bdf with max order 2 (A-stable) at rtol 1e-5, arkode-erk at rtol 1e-4.\n\n"
     << "| NM | HH^T/I0 | cond(M) | closed form | omega_max | bdf steps | bdf H_z err | erk steps | erk stiff | erk H_z err "
        "| bdf2 1e-5 steps | erk 1e-4 steps | erk 1e-4 stiff |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (int nm = 1; nm <= 20; ++nm) {
    const mb::System sys = mb::build_system(sc::pinned_beam(Bc::Cantilever, nm));
    const mb::Linearization lin = mb::linearize(sys, mb::initial_state(sys), {"tau"});
    os << "| " << nm << " | " << fmt("%.6f", sc::hh_over_i0(nm)) << " | " << fmt("%.4g", lin.mass_condition) << " | "
       << fmt("%.4g", sc::example1_condition(nm)) << " | " << fmt("%.0f", std::pow(beamtest::beam_root(Bc::Cantilever, nm), 2));
    for (mb::Method m : {mb::Method::CvodeBdf, mb::Method::ArkodeErk}) {
      const auto res = mb::integrate(sys, mb::initial_state(sys), 2.0, adaptive(m, 1e-8));
      mb::Workspace ws(sys);
      const double hz = mb::momentum(sys, ws, 2.0, res.final_state.q, res.final_state.u).angular_W.z();
      os << " | " << (res.complete ? std::to_string(res.stats.steps) : "STOPPED: " + res.message);
      if (m == mb::Method::ArkodeErk) os << " | " << (res.stats.stiff ? "yes" : "no");
      os << " | " << fmt("%.1e", std::abs(hz - 0.25) / 0.25);
    }
    mb::IntegratorOptions b2 = adaptive(mb::Method::CvodeBdf, 1e-5);
    b2.order = 2;
    const auto rb = mb::integrate(sys, mb::initial_state(sys), 2.0, b2);
    const auto re = mb::integrate(sys, mb::initial_state(sys), 2.0, adaptive(mb::Method::ArkodeErk, 1e-4));
    os << " | " << rb.stats.steps << " | " << re.stats.steps << " | " << (re.stats.stiff ? "yes" : "no") << " |\n";
  }
  os << "\n";
}

void mass_ratio(std::ostream& os) {
  os << "## 2. Payload-to-arm mass ratio, planar SRMS-like arm (shoulder, 2 flexible booms, wrist, rigid payload)\n\n"
     << "Accelerations against a long-double solve of the same M, f; energy drift over 1 s (no loads, rtol 1e-10); "
        "the monitor warns (accuracy) when the scaled cond(M) exceeds rtol / eps = "
     << fmt("%.3g", std::min(mb::kMassConditionLimit, mb::kConditionRtolFraction * 1e-10 / DBL_EPSILON))
     << " and declares the results not valid above " << fmt("%.3g", mb::kMassConditionLimit) << ".\n\n"
     << "| ratio | cond(M) | accel. error | cond eps | energy drift | steps | warnings |\n|---|---|---|---|---|---|---|\n";
  for (double ratio : {1e-3, 1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3, 1e4}) {
    const mb::System sys = mb::build_system(sc::srms_like(ratio));
    mb::State x = mb::initial_state(sys);
    for (int k = 0; k < sys.nv(); ++k) x.u(k) += 0.01 * (k + 1);
    mb::Workspace ws(sys);
    Eigen::VectorXd a;
    mb::forward_dynamics(sys, ws, 0, x.q, x.u, a);
    mb::equations_of_motion(sys, ws, 0, x.q, x.u);  // M, f of the composite formulation at this state
    using LMat = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
    const Eigen::Matrix<long double, Eigen::Dynamic, 1> ar = LMat(ws.M.cast<long double>()).partialPivLu().solve(ws.f.cast<long double>());
    const double err = static_cast<double>((a.cast<long double>() - ar).norm() / ar.norm());
    const double cond = mb::linearize(sys, x).mass_condition;
    const mb::Scene scene = sc::scene_of(sc::srms_like(ratio), 1.0, adaptive(mb::Method::CvodeBdf, 1e-10), 0.01, "srms-like");
    const mb::RunReport r = mb::run_scene(sys, scene);
    std::string warn;
    for (const auto& w : r.validity.warnings) warn += std::string(warn.empty() ? "" : "; ") + mb::validity_kind_name(w.kind) + fmt(" at t = %.2f", w.t);
    os << "| " << fmt("%.0e", ratio) << " | " << fmt("%.3e", cond) << " | " << fmt("%.1e", err) << " | "
       << fmt("%.1e", cond * DBL_EPSILON) << " | " << fmt("%.1e", r.energy.value) << " | " << r.result.stats.steps << " | "
       << (warn.empty() ? "none" : warn) << " |\n";
  }
  os << "\n";
}

void tube(std::ostream& os) {
  os << "## 3. Repeated bending frequencies of a circular tube: basis of each pair turned\n\n"
     << "Two cantilever pairs on a two-axis joint, torque bumps and an oblique tip force, first- and second-order "
        "terms on, rtol 1e-10, t = 2 s. Largest difference of the tip position in W, joint angles and energy over "
        "the run, relative to each signal's range, against the unturned basis.\n\n| angles (rad) | max rel. difference |\n|---|---|\n";
  auto run = [](const std::vector<double>& ang) {
    const mb::System sys = mb::build_system(sc::tube(ang));
    std::vector<Eigen::VectorXd> out;
    mb::Workspace ws(sys);
    std::vector<double> times;
    for (int k = 1; k < 40; ++k) times.push_back(2.0 * k / 40);
    mb::integrate(sys, mb::initial_state(sys), 2.0, adaptive(mb::Method::CvodeBdf, 1e-10), times, [&](const mb::State& x) {
      mb::update_kinematics(sys, ws, x.t, x.q, x.u, false);
      Eigen::VectorXd p(6);
      p << mb::interface_frame(sys, ws, x.q, x.u, 0, 1).p_WN, mb::joint_q(sys, x.q, 0), mb::energy(sys, ws, x.t, x.q, x.u).total();
      out.push_back(p);
    });
    return out;
  };
  const auto ref = run({0, 0});
  for (const auto& ang : std::vector<std::vector<double>>{{0.7, -1.1}, {M_PI / 4, M_PI / 2}, {2.0, 0.3}}) {
    const auto h = run(ang);
    double worst = 0;
    for (int c = 0; c < 6; ++c) {
      double lo = INFINITY, hi = -INFINITY, d = 0;
      for (size_t k = 0; k < ref.size() && k < h.size(); ++k) {
        lo = std::min(lo, ref[k](c));
        hi = std::max(hi, ref[k](c));
        d = std::max(d, std::abs(ref[k](c) - h[k](c)));
      }
      worst = std::max(worst, d / std::max(hi - lo, 1e-12));
    }
    os << "| " << fmt("%.3f", ang[0]) << ", " << fmt("%.3f", ang[1]) << " | " << fmt("%.1e", worst) << " |\n";
  }
  os << "\n";
}

void long_run(std::ostream& os, double periods) {
  const mb::System sys = mb::build_system(sc::free_beam());
  const double T = sc::free_beam_period();
  os << "## 4. Long run: free flexible body (tumbling free-free beam, first bending pair, first-order terms)\n\n"
     << "Energy drift max |E - E0|/E0 over " << periods << " periods of the lowest mode (T = " << fmt("%.4f", T)
     << " s), sampled 100 times.\n\n| integrator | settings | drift | steps | RHS evaluations | wall s |\n|---|---|---|---|---|---|\n";
  const mb::State x0 = mb::initial_state(sys);
  mb::Workspace ws(sys);
  const double E0 = mb::energy(sys, ws, 0, x0.q, x0.u).total();
  struct C { mb::Method m; double rtol, step; int order; };
  for (const C& c : std::vector<C>{{mb::Method::CvodeBdf, 1e-9, 0, 0}, {mb::Method::CvodeBdf, 1e-6, 0, 0},
                                   {mb::Method::ArkodeErk, 1e-9, 0, 0}, {mb::Method::ArkodeErk, 1e-6, 0, 0},
                                   {mb::Method::FixedErk, 0, 1.0 / 20, 4}, {mb::Method::FixedErk, 0, 1.0 / 80, 4}, {mb::Method::FixedDirk, 0, 1.0 / 20, 4},
                                   {mb::Method::FixedDirk, 0, 1.0 / 20, 2}}) {
    mb::IntegratorOptions o = c.rtol > 0 ? adaptive(c.m, c.rtol) : mb::IntegratorOptions{};
    o.method = c.m;
    o.order = c.order;
    o.step = c.step * T;
    o.land_on_outputs = false;
    std::vector<double> times;
    for (int k = 1; k < 100; ++k) times.push_back(periods * T * k / 100);
    double drift = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const auto res = mb::integrate(sys, x0, periods * T, o, times, [&](const mb::State& x) {
      drift = std::max(drift, std::abs(mb::energy(sys, ws, x.t, x.q, x.u).total() - E0) / std::abs(E0));
    });
    const std::string settings = c.rtol > 0 ? fmt("rtol %.0e", c.rtol) : fmt("step T/%.0f", 1 / c.step) + fmt(", order %.0f", c.order);
    os << "| " << mb::method_name(c.m) << " | " << settings << " | "
       << (res.complete ? fmt("%.2e", drift) : "STOPPED: " + res.message) << " | " << res.stats.steps << " | "
       << res.stats.rhs_evaluations << " | " << fmt("%.2f", seconds_since(t0)) << " |\n";
  }
  os << "\n";
}

void kane(std::ostream& os) {
  const double w1 = sc::kane_omega1();
  os << "## 5. Spin-up (Kane, Ryan and Banerjee 1987)\n\n"
     << "L = 10 m, rho A = 1.2 kg/m, EI = 14000 N m^2, 3 in-plane cantilever modes, hub rate prescribed "
        "(spin_up, T = 15 s), run to 30 s at rtol 1e-8. omega_1 = lambda_1^2 sqrt(EI/(rho A L^4)) = "
     << fmt("%.4f", w1) << " rad/s (lambda_1 = 1.87510; the brief's 3.757 was an arithmetic slip: 1.875^2 x 1.0801 = 3.797). "
        "t* = time at which omega(t) = omega_1. 'softening' = second-order terms kept without geometric stiffening "
        "(the conventional linear model, which Kane et al. showed to diverge); 'zeroth' = second order and "
        "stiffening off; 'stiffened' = geometric stiffening on (issue 11, multibody/body_inertia.hpp) with the "
        "second-order terms it pairs with: the consistent model, bounded at every speed (its peak tip deflection "
        "and residual vibration agree with an independent linear stiffened Ritz model to 1e-4, "
        "tests/multibody/geometric_stiffening_test.cpp).\n\n"
     << "| Omega_s | model | t* | softening warning t | deflection warning t | max deflection / L | complete | summary line |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  struct Model {
    const char* name;
    mb::TermChoice second, stiffening;
  };
  const Model models[] = {{"softening", mb::TermChoice::On, mb::TermChoice::Off},
                          {"zeroth", mb::TermChoice::Off, mb::TermChoice::Off},
                          {"stiffened", mb::TermChoice::Auto, mb::TermChoice::On}};
  for (double Os : {2.0, 3.5, 4.0, 6.0, 8.0, 10.0})
    for (const Model& m : models) {
      const mb::Scene scene = sc::scene_of(sc::kane_spin_up(Os, 3, m.second, m.stiffening), 30.0,
                                           adaptive(mb::Method::CvodeBdf, 1e-8), 0.05, "kane");
      const mb::System sys = mb::build_scene_system(scene);
      const mb::RunReport r = mb::run_scene(sys, scene);
      double ts = NAN;
      if (Os > w1) {
        double a = 0, b = sc::kKaneT;
        for (int i = 0; i < 100; ++i) ((sc::kane_rate(Os, 0.5 * (a + b)) < w1) ? a : b) = 0.5 * (a + b);
        ts = a;
      }
      const auto* s = r.validity.first(mb::ValidityKind::Softening);
      const auto* d = r.validity.first(mb::ValidityKind::Deflection);
      std::string first_line = mb::summary_text(scene, r);
      first_line = first_line.substr(0, first_line.find('\n'));
      os << "| " << Os << " | " << m.name << " | " << (std::isnan(ts) ? "-" : fmt("%.2f", ts)) << " | "
         << (s ? fmt("%.2f", s->t) : "none") << " | " << (d ? fmt("%.2f", d->t) : "none") << " | "
         << fmt("%.3g", r.validity.max_deflection_ratio) << " | " << (r.result.complete ? "yes" : "no") << " | `"
         << first_line << "` |\n";
    }
  os << "\n";
}

// Wright, Smith, Thresher and Wang (1982), J. Appl. Mech. 49: the first two
// flapwise frequencies of the rotating uniform cantilever, hub radius 0,
// nondimensional (omega sqrt(rho A L^4 / EI)) at Omega_bar = 0..12.
constexpr double kWrightFlap[13][2] = {{3.5160, 22.0345}, {3.6816, 22.1810}, {4.1373, 22.6149}, {4.7973, 23.3203},
                                       {5.5850, 24.2734}, {6.4495, 25.4461}, {7.3604, 26.8091}, {8.2996, 28.3341},
                                       {9.2568, 29.9954}, {10.2257, 31.7705}, {11.2023, 33.6404}, {12.1843, 35.5887},
                                       {13.1702, 37.6031}};

Eigen::VectorXd rotor_frequencies(const sc::Rotor& r) {
  const mb::System sys = mb::build_system(sc::rotor_spec(r));
  return mb::linearize(sys, mb::initial_state(sys)).omega2.cwiseMax(0.0).cwiseSqrt();
}

void rotating_cantilever(std::ostream& os) {
  os << "## 6. Rotating cantilever (geometric stiffening)\n\n"
     << "Uniform cantilever (EI = rho A = L = 1), 12 closed-form cantilever modes per plane with the closed-form load "
        "cases (tests/multibody/beam_stiffening.hpp), hub spun at a constant rate, `mbrun --linearize` about the steady "
        "spin (prescribed rate held). Flapwise (modes out of the plane of rotation) against the published values of "
        "Wright et al. (1982; the second at Omega = 11 is printed 35.5887 where two converged computations give "
        "35.58897); lead-lag (in the plane) follows omega_lag^2 = omega_flap^2 - Omega^2 for this model.\n\n"
     << "| Omega | flap 1 | Wright | rel. diff | flap 2 | Wright | rel. diff | lag 1 | sqrt(flap1^2 - Omega^2) |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (int W : {0, 1, 2, 4, 6, 8, 10, 12}) {
    sc::Rotor flap;
    flap.dir = 2;
    flap.stiffening = mb::TermChoice::On;
    flap.spin = sc::constant_spin(W);
    sc::Rotor lag = flap;
    lag.dir = 1;
    const Eigen::VectorXd f = rotor_frequencies(flap), l = rotor_frequencies(lag);
    os << "| " << W << " | " << fmt("%.5f", f(0)) << " | " << kWrightFlap[W][0] << " | "
       << fmt("%.1e", f(0) / kWrightFlap[W][0] - 1) << " | " << fmt("%.4f", f(1)) << " | " << kWrightFlap[W][1]
       << " | " << fmt("%.1e", f(1) / kWrightFlap[W][1] - 1) << " | " << fmt("%.5f", l(0)) << " | "
       << fmt("%.5f", std::sqrt(f(0) * f(0) - W * W)) << " |\n";
  }
  os << "\nWhat `auto` chose for the issue's scene (unit cantilever, 1 kg tip body, hub spun at 3 rad/s about the "
        "normal of the bending plane), from the term report:\n\n";
  sc::Rotor r;
  r.tip_mass = 1;
  r.modes = 4;
  r.spin = sc::constant_spin(3.0);
  const mb::System sys = mb::build_system(sc::rotor_spec(r));
  std::istringstream text(sys.terms.text());
  for (std::string line; std::getline(text, line);) os << "- `" << line << "`\n";
  os << "\n";
}

void monitor(std::ostream& os) {
  os << "## 7. Linear-validity monitor (every run)\n\n"
     << "Clamped beam (EI = L = 1, 4 modes, 5% damping), tip force ramped to Fmax over 20 s, run 12 s. Deflection limit "
     << mb::kDeflectionLimit << " L; quasi-static crossing t_c = 0.1 x 3 EI x 20 / Fmax.\n\n"
     << "| Fmax | t_c | warning t | max deflection / L | F(12) L^2/(3EI) |\n|---|---|---|---|---|\n";
  for (double F : {0.3, 0.6, 1.2}) {
    const mb::Scene scene = sc::scene_of(sc::clamped_beam(F, 20), 12.0, adaptive(mb::Method::CvodeBdf, 1e-8), 0.02, "clamped");
    const mb::System sys = mb::build_system(scene.spec);
    const mb::RunReport r = mb::run_scene(sys, scene);
    const auto* w = r.validity.first(mb::ValidityKind::Deflection);
    const double tc = 0.1 * 3 * 20 / F;
    os << "| " << F << " | " << (tc <= 12 ? fmt("%.3f", tc) : "-") << " | " << (w ? fmt("%.3f", w->t) : "none") << " | "
       << fmt("%.4f", r.validity.max_deflection_ratio) << " | " << fmt("%.4f", F * 12 / 20 / 3) << " |\n";
  }
  os << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"stiff_report: the stiff and extreme cases of issue 7 item 2, as a markdown report"};
  std::string out_dir = "out";
  double periods = 1e4;
  app.add_option("-o,--output", out_dir, "output folder (default: out): stiff-report.md")
      ->type_name("DIR");
  app.add_option("-p,--long-periods", periods, "periods of the lowest mode in the long run")
      ->check(fmbd::tools::number_in(1, 1e7, "a number of periods from 1 to 1e7"));  // 1e300 would never end
  if (const auto status = fmbd::tools::parse_or_usage(app, argc, argv, "stiff_report")) return *status;
  try {
    const std::string out = (std::filesystem::path(out_dir) / "stiff-report.md").string();
    fmbd::tools::prepare_report(out_dir, {"stiff-report.md"}, {}, "-o", "stiff_report");
    std::cout << "stiff_report: output " << out << ", long-run periods " << periods << std::endl;
    const auto t0 = std::chrono::steady_clock::now();
    std::ostringstream os;
    os << "# Stiff and extreme cases (issue 7 item 2)\n\nWritten by stiff_report (tests/multibody/stiff_report.cpp); the same cases are checked by "
          "tests/multibody/stiff_*_test.cpp.\n\n";
    const std::vector<std::pair<const char*, std::function<void(std::ostream&)>>> parts = {
        {"cantilever modes", cantilever}, {"mass ratios", mass_ratio}, {"tube", tube},
        {"long run", [&](std::ostream& s) { long_run(s, periods); }}, {"spin-up", kane}, {"rotating cantilever", rotating_cantilever}, {"monitor", monitor}};
    for (const auto& [name, f] : parts) {
      const auto t = std::chrono::steady_clock::now();
      f(os);
      std::cout << "stiff_report: " << name << " done (" << fmt("%.1f", seconds_since(t)) << " s)" << std::endl;
    }
    os << "Total run time " << fmt("%.1f", seconds_since(t0)) << " s.\n";
    fmbd::core::write_text_file(out, os.str());
    std::cout << "stiff_report: written " << out << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "stiff_report: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
