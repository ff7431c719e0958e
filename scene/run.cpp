// The run layer: integration with sampling, drift of the conserved quantities,
// summaries (text and JSON), and the linearisation report.
#include "scene/run.hpp"

#include <chrono>
#include <ctime>
#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "multibody/energy.hpp"

namespace fmbd::multibody {
namespace {

const char* term_name(TermChoice c) { return c == TermChoice::On ? "on" : c == TermChoice::Off ? "off" : "auto"; }

std::string num(double v) { return msg(v); }

// Why energy / momentum are or are not conserved by the scene's model.
void conservation_conditions(const System& sys, Drift& energy, Drift& linear, Drift& angular) {
  std::string external, damped;  // loads and prescribed motion do work; damping dissipates
  if (!sys.joint_loads.empty() || !sys.node_loads.empty()) external = "loads act";
  for (const auto& j : sys.joints)
    if (j.prescribed && external.empty()) external = "joint '" + j.name + "' is prescribed";
  for (const auto& b : sys.bodies)
    if (b.nm > 0 && b.D.size() > 0 && b.D.cwiseAbs().maxCoeff() > 0 && damped.empty())
      damped = "body '" + b.name + "' is damped";
  energy.meaningful = external.empty() && damped.empty();
  energy.why = !external.empty() ? external : !damped.empty() ? damped : "no loads, damping or prescribed motion";
  // internal damping leaves momentum alone; gravity does not
  const std::string ext = !external.empty() ? external : sys.gravity_W.norm() > 0 ? "gravity acts" : "";
  bool all_free = true, all_free_or_spherical_at_origin = true;
  std::string root_why;
  for (const auto& j : sys.joints) {
    if (j.parent >= 0) continue;
    if (j.type != JointType::Free) {
      all_free = false;
      root_why = "joint '" + j.name + "' holds a body to world";
    }
    if (!(j.type == JointType::Free || (j.type == JointType::Spherical && j.p_WF.norm() == 0)))
      all_free_or_spherical_at_origin = false;
  }
  linear.meaningful = ext.empty() && all_free;
  linear.why = !ext.empty() ? ext : all_free ? "free root joints, no external force" : root_why;
  angular.meaningful = ext.empty() && all_free_or_spherical_at_origin;
  angular.why = !ext.empty() ? ext
                : all_free_or_spherical_at_origin ? "free or origin-centred spherical root joints, no external torque"
                                                  : root_why;
}

}  // namespace

RunReport run_scene(const System& sys, const Scene& sc, const ProgressCallback& progress) {
  RunReport rep;
  rep.terms = sys.terms.text();
  conservation_conditions(sys, rep.energy, rep.linear_momentum, rep.angular_momentum);
  const State x0 = initial_state(sys, 0.0);
  const double dt = sc.output.interval > 0 ? sc.output.interval : sc.t_end / 1000;
  Sampler sampler(sys, sc.output);
  Workspace ws(sys);
  const std::vector<double> times = sample_times(x0.t, sc.t_end, dt);
  ValidityMonitor monitor(sys, sc.integrator, static_cast<int>(times.size()) + 2);
  // conserved quantities at every sample
  double e0 = 0, g0 = 0, e_scale = 0, e_dev = 0;
  Vec3 p0 = Vec3::Zero(), h0 = Vec3::Zero();
  double p_scale = 0, h_scale = 0, p_dev = 0, h_dev = 0;
  bool first = true;
  double last_t = -INFINITY;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  auto last_report = start;
  auto on_sample = [&](const State& x) {
    sampler.sample(x);
    monitor.check(x);
    last_t = x.t;
    const Energy e = energy(sys, ws, x.t, x.q, x.u);
    const Momentum m = momentum(sys, ws, x.t, x.q, x.u);
    if (first) {
      e0 = e.total(); g0 = e.gravity; p0 = m.linear_W; h0 = m.angular_W;
      first = false;
    }
    e_scale = std::max(e_scale, std::abs(e.kinetic) + std::abs(e.strain) + std::abs(e.gravity - g0));
    e_dev = std::max(e_dev, std::abs(e.total() - e0));
    p_scale = std::max(p_scale, m.linear_W.norm());
    h_scale = std::max(h_scale, m.angular_W.norm());
    p_dev = std::max(p_dev, (m.linear_W - p0).norm());
    h_dev = std::max(h_dev, (m.angular_W - h0).norm());
    const auto now = std::chrono::steady_clock::now();
    if (progress && std::chrono::duration<double>(now - last_report).count() > 1.0) {
      progress(x.t, sc.t_end);
      last_report = now;
    }
  };
  rep.result = integrate(sys, x0, sc.t_end, sc.integrator, times, on_sample);
  if (!rep.result.complete && rep.result.final_state.t > last_t && rep.result.final_state.q.allFinite() &&
      rep.result.final_state.u.allFinite())
    on_sample(rep.result.final_state);  // the last good state, where the run stopped
  rep.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rep.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  rep.history = sampler.history();
  rep.validity = monitor.report();
  rep.energy.value = e_scale > 0 ? e_dev / e_scale : 0;
  rep.linear_momentum.value = p_scale > 0 ? p_dev / p_scale : 0;
  rep.angular_momentum.value = h_scale > 0 ? h_dev / h_scale : 0;
  return rep;
}

std::map<std::string, std::string> resolved_options(const Scene& sc, const std::string& output_path) {
  const IntegratorOptions& o = sc.integrator;
  std::map<std::string, std::string> a;
  a["scene"] = sc.path;
  a["output"] = output_path;
  a["units"] = sc.units;
  a["t_end"] = num(sc.t_end);
  a["integrator"] = method_name(o.method);
  a["rtol"] = num(o.rtol);
  a["atol"] = num(o.atol);
  a["step"] = num(o.step);
  a["max_step"] = num(o.max_step);
  a["order"] = num(o.order);
  a["max_steps"] = num(static_cast<double>(o.max_steps));
  a["jacobian"] = jacobian_name(o.jacobian);
  a["sample_interval"] = num(sc.output.interval > 0 ? sc.output.interval : sc.t_end / 1000);
  a["euler"] = sc.output.euler;
  a["first_order"] = term_name(sc.spec.first_order);
  a["second_order"] = term_name(sc.spec.second_order);
  const Vec3& g = sc.spec.gravity_W;
  a["gravity"] = msg("[", g.x(), ", ", g.y(), ", ", g.z(), "]");
  std::string notes;
  for (const auto& n : sc.notes) notes += (notes.empty() ? "" : "; ") + n;
  a["bodies"] = notes;
  return a;
}

std::string summary_text(const Scene& sc, const RunReport& r) {
  std::ostringstream os;
  os.precision(6);
  const IntegratorStats& s = r.result.stats;
  os << "mbrun: " << sc.path << ": "
     << (r.result.complete ? msg("complete to t = ", r.result.final_state.t)
                           : msg("STOPPED EARLY at t = ", r.result.final_state.t, ": ", r.result.message))
     << (r.validity.valid() ? "" : msg("; RESULTS NOT VALID from t = ", r.validity.first_invalidating()->t, " (",
                                       r.validity.warnings.size(), " warning", r.validity.warnings.size() > 1 ? "s" : "",
                                       " below)"))
     << "\n";
  for (const auto& w : r.validity.warnings)
    os << "  WARNING (" << validity_kind_name(w.kind) << (w.invalidates ? "" : ", accuracy") << "): " << w.text << "\n";
  os << "  validity: largest elastic deflection " << r.validity.max_deflection_ratio << " of the body length"
     << (r.validity.max_deflection_body.empty() ? "" : msg(" (body '", r.validity.max_deflection_body, "', t = ",
                                                          r.validity.max_deflection_time, ")"))
     << ", limit " << kDeflectionLimit << "; largest mass-matrix condition " << r.validity.max_mass_condition << " ("
     << r.validity.max_scaled_condition << " scaled, limit " << r.validity.condition_limit << ")\n";
  os << "  integrator " << method_name(sc.integrator.method) << ": steps " << s.steps << ", rejected "
     << s.rejected_steps << ", RHS evaluations " << s.rhs_evaluations << " (" << s.jacobian_rhs_evaluations
     << " for Jacobians), Jacobian evaluations "
     << s.jacobian_evaluations << ", nonlinear iterations " << s.nonlinear_iterations << " (" << s.nonlinear_failures
     << " failed), mean step " << s.mean_step << ", last step " << s.last_step << "\n";
  if (!s.note.empty()) os << "  note: " << s.note << "\n";
  os << "  run time " << r.wall_seconds << " s (CPU " << r.cpu_seconds << " s); " << r.history.samples() << " samples of " << r.history.signals.size()
     << " signals\n";
  os << "  modal terms:\n";
  std::istringstream terms(r.terms);
  for (std::string line; std::getline(terms, line);) os << "    " << line << "\n";
  auto drift = [&](const char* name, const Drift& d) {
    os << "  " << name << ": ";
    if (d.meaningful) os << "drift " << d.value << " (relative; " << d.why << ")\n";
    else os << "not conserved (" << d.why << "), drift not checked\n";
  };
  drift("energy", r.energy);
  drift("linear momentum", r.linear_momentum);
  drift("angular momentum", r.angular_momentum);
  return os.str();
}

// The JSON fields are the members' names (omega_max and a warning's mode stay out).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(IntegratorStats, steps, rejected_steps, rhs_evaluations, jacobian_evaluations,
                                   jacobian_rhs_evaluations, nonlinear_iterations, nonlinear_failures, mean_step,
                                   last_step, stiff, note)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ValidityWarning, body, interface, t, value, limit, text, invalidates)

nlohmann::json integrator_stats_json(const IntegratorStats& s) { return s; }

nlohmann::json summary_json(const Scene& sc, const RunReport& r) {
  const IntegratorStats& s = r.result.stats;
  nlohmann::json j;
  j["scene"] = sc.path;
  j["complete"] = r.result.complete;
  j["message"] = r.result.message;
  j["t_final"] = r.result.final_state.t;
  j["integrator"] = integrator_stats_json(s);
  j["integrator"]["method"] = method_name(sc.integrator.method);
  j["integrator"]["jacobian"] = jacobian_name(sc.integrator.jacobian);
  j["run_seconds"] = r.wall_seconds;
  j["cpu_seconds"] = r.cpu_seconds;
  j["samples"] = r.history.samples();
  for (const auto& sig : r.history.signals) j["signals"].push_back(sig.name);
  auto drift = [](const Drift& d) {
    return nlohmann::json{{"meaningful", d.meaningful}, {"value", d.value}, {"why", d.why}};
  };
  j["energy_drift"] = drift(r.energy);
  j["linear_momentum_drift"] = drift(r.linear_momentum);
  j["angular_momentum_drift"] = drift(r.angular_momentum);
  j["valid"] = r.validity.valid();
  j["warnings"] = nlohmann::json::array();
  for (const auto& w : r.validity.warnings) {
    j["warnings"].push_back(w);
    j["warnings"].back()["kind"] = validity_kind_name(w.kind);
  }
  j["validity"] = {{"max_deflection_ratio", r.validity.max_deflection_ratio},
                   {"max_deflection_body", r.validity.max_deflection_body},
                   {"max_deflection_time", r.validity.max_deflection_time},
                   {"deflection_limit", kDeflectionLimit},
                   {"max_mass_condition", r.validity.max_mass_condition},
                   {"max_scaled_mass_condition", r.validity.max_scaled_condition},
                   {"condition_limit", r.validity.condition_limit},
                   {"checks", r.validity.checks}};
  j["options"] = resolved_options(sc, "");
  return j;
}

namespace {
nlohmann::json matrix_json(const MatrixXd& A) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < A.rows(); ++r) {
    std::vector<double> row(A.cols());
    for (int c = 0; c < A.cols(); ++c) row[c] = A(r, c);
    rows.push_back(row);
  }
  return rows;
}
nlohmann::json terms_json(const System& sys) {
  nlohmann::json t = nlohmann::json::array();
  for (const auto& e : sys.terms.entries)
    t.push_back({{"body", e.body}, {"first_order", e.first_order}, {"second_order", e.second_order}, {"reason", e.reason}});
  return t;
}
}  // namespace

nlohmann::json linearization_json(const System& sys, const Linearization& lin) {
  nlohmann::json j;
  j["frequencies_hz"] = std::vector<double>(lin.frequencies_hz.data(), lin.frequencies_hz.data() + lin.frequencies_hz.size());
  j["omega2"] = std::vector<double>(lin.omega2.data(), lin.omega2.data() + lin.omega2.size());
  j["unstable_modes"] = nlohmann::json::array();
  for (int i : lin.unstable)
    j["unstable_modes"].push_back({{"mode", i + 1}, {"omega2", lin.omega2(i)}, {"growth_rate", std::sqrt(-lin.omega2(i))}});
  j["influence"] = nlohmann::json::object();
  for (size_t c = 0; c < lin.input_names.size(); ++c) {
    const VectorXd col = lin.influence.col(static_cast<int>(c));
    j["influence"][lin.input_names[c]] = std::vector<double>(col.data(), col.data() + col.size());
  }
  j["mass_matrix_condition"] = lin.mass_condition;
  j["dof_names"] = lin.dof_names;
  j["mass_matrix"] = matrix_json(lin.M);
  j["stiffness_matrix"] = matrix_json(lin.K);
  j["damping_matrix"] = matrix_json(lin.C);
  j["modes"] = matrix_json(lin.modes);
  j["stiffness_asymmetry"] = lin.stiffness_asymmetry;
  j["method"] = lin.method;
  j["terms"] = terms_json(sys);
  return j;
}

std::string linearization_text(const System& sys, const Linearization& lin) {
  std::ostringstream os;
  os.precision(8);
  os << "linearisation at the initial state: " << lin.dofs.size() << " free DOFs\n";
  os << "  frequencies [Hz]:";
  for (int i = 0; i < lin.frequencies_hz.size(); ++i) os << " " << lin.frequencies_hz(i);
  os << "\n";
  for (int i : lin.unstable)
    os << "  warning: mode " << i + 1 << " is unstable: omega^2 = " << lin.omega2(i)
       << " < 0 (growth rate " << std::sqrt(-lin.omega2(i)) << " 1/s; listed as 0 Hz above)\n";
  os << "  condition number of the mass matrix: " << lin.mass_condition << "\n";
  os << "  stiffness asymmetry ||K - K^T|| / ||K||: " << lin.stiffness_asymmetry << "\n";
  for (size_t c = 0; c < lin.input_names.size(); ++c) {
    os << "  influence Phi^T B of '" << lin.input_names[c] << "':";
    for (int r = 0; r < lin.influence.rows(); ++r) os << " " << lin.influence(r, static_cast<int>(c));
    os << "\n";
  }
  os << "  modal terms:\n";
  std::istringstream terms(sys.terms.text());
  for (std::string line; std::getline(terms, line);) os << "    " << line << "\n";
  os << "  method: " << lin.method << "\n";
  return os.str();
}

}  // namespace fmbd::multibody
