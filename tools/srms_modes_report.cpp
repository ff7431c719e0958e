// srms_modes_report: the SRMS-like arm's modes report (issue 3 item 4, issue 4
// item 4) in markdown on stdout.
//
//   srms_modes_report [--specs meshes/srms] [--genmodes-json JSON ...] [--beam-only] [-o DIR]
//
// Prints the markdown on stdout and with -o writes it to DIR/modes-report.md.
//
// 1. Each boom clamped at its inboard node (upper arm at S, lower arm at E),
//    beam and shell models side by side, all modes below 1000 Hz. Shell modes
//    are sorted into beam-like modes (nonzero modal momentum alpha_i, h_i about
//    the clamp: bending, torsion, axial) and shell modes (zero momentum: the
//    cross-section deforms, n >= 2 circumferential waves, "ovalling"), and the
//    beam-like ones are paired with the beam model's modes family by family.
// 2. Per mode set, from `genmodes --json` outputs (--genmodes-json, one file per spec):
//    modes below 1000 Hz, rigid modes found / expected, DOFs, the inboard-joint
//    checks (paper Eqs. 27-28, body alone / with augmentation), eigen time.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fem/assembly.hpp"
#include "core/errors.hpp"
#include "fem/mesh.hpp"
#include "fem/model_builder.hpp"
#include "modes/component_model.hpp"
#include "modes/component_spec.hpp"
#include "modes/mode_set.hpp"
#include "tools/cli_parse.hpp"
#include "tools/report_files.hpp"

namespace {

using namespace fmbd;

// |modal momentum| / sqrt(rigid mass or inertia) below this: a shell mode
// (the n >= 2 harmonics carry no net force or moment, to round-off).
constexpr double kZeroMomentum = 1e-6;
constexpr double kCutoffHz = 1000.0;
constexpr double kBendingAgreement = 0.03;  // issue 3 item 4: first bending pairs within 3%

enum class Family { Bending, Torsion, Axial, Shell };
const char* family_name(Family f) {
  switch (f) {
    case Family::Bending: return "bending";
    case Family::Torsion: return "torsion";
    case Family::Axial: return "axial";
    default: return "shell";
  }
}

struct Clamped {
  bool ok = false;
  std::string error;
  int dofs = 0, reduced = 0;
  double seconds = 0;
  std::vector<double> f;        // all elastic modes below the cutoff
  std::vector<Family> family;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Clamped clamped_modes(const std::string& spec_path) {
  Clamped out;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const modes::ComponentSpec spec = modes::read_component_spec(spec_path);
    const fem::Model model = modes::build_component_model(spec);
    const fem::SystemMatrices KM = fem::assemble(model, spec.mass);
    modes::ModeSetSpec set;
    set.name = "clamped-" + spec.inboard().name;
    modes::BoundarySpec fixed;
    fixed.condition = "fixed";
    set.boundary.emplace_back(spec.inboard().name, fixed);
    set.cutoff_hz = kCutoffHz;
    const modes::ModeSetResult r = modes::compute_mode_set(spec, model, KM, set);
    out.seconds = seconds_since(t0);
    out.dofs = r.report.num_dofs;
    out.reduced = r.report.num_reduced;
    const auto& d = r.data;
    const double sm = std::sqrt(d.mass);
    const fem::Vec3 si = d.I_q.diagonal().cwiseSqrt();
    for (int i = 0; i < d.num_modes(); ++i) {
      out.f.push_back(d.frequency_hz(i));
      const fem::Vec3 a = d.alpha.row(i).transpose() / sm;
      const fem::Vec3 h = d.h.row(i).transpose().cwiseQuotient(si);
      const double bending = a.y() * a.y() + a.z() * a.z() + h.y() * h.y() + h.z() * h.z();
      const double torsion = h.x() * h.x(), axial = a.x() * a.x();
      Family f = Family::Shell;
      if (std::sqrt(std::max({bending, torsion, axial})) > kZeroMomentum)
        f = bending >= std::max(torsion, axial) ? Family::Bending : (torsion >= axial ? Family::Torsion : Family::Axial);
      out.family.push_back(f);
    }
    out.ok = true;
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  return out;
}

std::vector<double> of_family(const Clamped& c, Family f) {
  std::vector<double> v;
  for (size_t i = 0; i < c.f.size(); ++i)
    if (c.family[i] == f) v.push_back(c.f[i]);
  return v;
}

std::string fixed(double x, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << x;
  return os.str();
}

void boom_report(std::ostream& os, const std::string& title, const Clamped& beam, const Clamped& shell) {
  os << "### " << title << "\n\n";
  if (!beam.ok) {
    os << "Beam model failed: " << beam.error << "\n\n";
    return;
  }
  os << "Beam model: " << beam.dofs << " DOFs (" << beam.reduced << " after constraints), " << beam.f.size()
     << " modes below " << kCutoffHz << " Hz, " << fixed(beam.seconds, 2) << " s.  \n";
  if (shell.ok) {
    os << "Shell model: " << shell.dofs << " DOFs (" << shell.reduced << " after constraints), " << shell.f.size()
       << " modes below " << kCutoffHz << " Hz (" << shell.f.size() - of_family(shell, Family::Shell).size()
       << " beam-like, " << of_family(shell, Family::Shell).size() << " shell modes), " << fixed(shell.seconds, 1)
       << " s.\n\n";
  } else {
    os << "Shell model: not available (" << shell.error << ").\n\n";
  }
  os << "| family | # | beam [Hz] | shell [Hz] | shell/beam - 1 |\n|---|---|---|---|---|\n";
  bool first_pair_ok = true;
  for (Family fam : {Family::Bending, Family::Torsion, Family::Axial}) {
    const auto b = of_family(beam, fam);
    const auto s = shell.ok ? of_family(shell, fam) : std::vector<double>{};
    for (size_t k = 0; k < std::max(b.size(), s.size()); ++k) {
      os << "| " << family_name(fam) << " | " << k + 1 << " | " << (k < b.size() ? fixed(b[k], 3) : "-") << " | "
         << (k < s.size() ? fixed(s[k], 3) : "-") << " | ";
      if (k < b.size() && k < s.size()) {
        const double rel = s[k] / b[k] - 1;
        os << fixed(100 * rel, 2) << " %";
        if (fam == Family::Bending && k < 2 && std::abs(rel) > kBendingAgreement) first_pair_ok = false;
      }
      os << " |\n";
    }
  }
  if (shell.ok) {
    const auto ov = of_family(shell, Family::Shell);
    os << "\nFirst shell (ovalling) mode: " << (ov.empty() ? std::string("none below the cutoff") : fixed(ov[0], 3) + " Hz")
       << ". First bending pair within " << 100 * kBendingAgreement << " %: " << (first_pair_ok ? "yes" : "NO")
       << ".\n\n";
  } else {
    os << "\n";
  }
}

void sets_report(std::ostream& os, const std::vector<std::string>& json_files) {
  os << "## Mode sets (genmodes)\n\n"
     << "| spec | set | DOFs (reduced) | modes | rigid found / expected | first f [Hz] | max residual | "
        "eigen + integrals [s] |\n|---|---|---|---|---|---|---|---|\n";
  std::ostringstream checks;
  for (const auto& file : json_files) {
    std::ifstream in(file);
    if (!in) throw InputError(msg(file, ": cannot open the genmodes --json output"));
    nlohmann::json j;
    try {
      in >> j;
    } catch (const std::exception& e) {
      throw InputError(msg(file, ": not JSON (", e.what(), ")"));
    }
    const std::string spec = std::filesystem::path(j.value("spec", file)).filename().string();
    for (const auto& s : j.at("sets")) {
      const auto f = s.at("frequencies_hz").get<std::vector<double>>();
      if (s.value("skipped", false)) {
        os << "| " << spec << " | " << s.at("name").get<std::string>() << " | (up to date, not rerun) | " << f.size()
           << " | | | | |\n";
        continue;
      }
      double maxres = 0;
      for (double r : s.at("residuals").get<std::vector<double>>()) maxres = std::max(maxres, r);
      os << "| " << spec << " | " << s.at("name").get<std::string>() << " | " << s.at("dofs").get<int>() << " ("
         << s.at("reduced_dofs").get<int>() << ") | " << f.size() << " | " << s.at("rigid_modes_found").get<int>()
         << " / " << s.at("rigid_modes_expected").get<int>() << " | " << (f.empty() ? "-" : fixed(f[0], 3)) << " | "
         << std::scientific << std::setprecision(1) << maxres << std::defaultfloat << " | "
         << fixed(s.at("seconds_eigen").get<double>() + s.at("seconds_integrals").get<double>(), 2) << " |\n";
      checks << "- " << spec << " / " << s.at("name").get<std::string>() << ":";
      if (!s.contains("joint_checks")) checks << " (the joint has no DOF)";
      else
        for (const auto& c : s.at("joint_checks"))
          checks << " " << c.at("dof").get<std::string>() << " " << std::scientific << std::setprecision(1)
                 << c.at("body").get<double>() << " / " << c.at("coupled").get<double>() << std::defaultfloat << ";";
      for (const auto& w : s.at("warnings")) checks << "\n  - " << w.get<std::string>();
      checks << "\n";
    }
  }
  os << "\nmodes: for a normal-mode set, every mode below 1000 Hz; for a Craig-Bampton (`craig-bampton-<cut>`) or "
        "residual-flexibility (`residual-<cut>`) set, its Ritz vectors for that cut. max residual: the largest "
        "||K phi - omega^2 M phi|| / ||K phi|| in the full model. For a normal-mode set it measures the eigen solver; "
        "a Ritz vector is not a mode of the full model, so its residual is large by design and says how far the "
        "vector is from one, not that anything failed.\n";
  os << "\nInboard-joint checks, max over the modes of |g . alpha_i| / sqrt(m) and |l . h_i| / sqrt(l . I_q . l) "
        "(paper Eqs. 27-28), body alone / with the augmentation (zero: the modes fit the joint):\n\n"
     << checks.str() << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"srms_modes_report: beam vs shell frequencies of the SRMS-like booms, and the mode sets' checks"};
  std::string dir = "meshes/srms";
  std::vector<std::string> json_files;
  std::string out_dir;
  bool beam_only = false;
  app.add_option("--specs", dir, "folder of the SRMS specs (default: meshes/srms)")->check(CLI::ExistingDirectory);
  app.add_option("--genmodes-json", json_files, "genmodes --json outputs to tabulate (one per spec)")
      ->check(CLI::ExistingFile);
  app.add_option("-o,--output", out_dir, "output folder: also write the markdown to modes-report.md in it")
      ->type_name("DIR");
  app.add_flag("--beam-only", beam_only, "skip the shell models");
  if (const auto status = fmbd::tools::parse_or_usage(app, argc, argv, "srms_modes_report")) return *status;
  try {
    const std::string out_path = out_dir.empty() ? "" : (std::filesystem::path(out_dir) / "modes-report.md").string();
    if (!out_dir.empty()) {  // before the work: a writable folder, the report not an input
      std::vector<std::string> inputs = fmbd::tools::files_in(dir);
      inputs.insert(inputs.end(), json_files.begin(), json_files.end());
      fmbd::tools::prepare_report(out_dir, {"modes-report.md"}, inputs, "-o", "srms_modes_report");
    }
    std::cerr << "srms_modes_report: specs in " << dir << (beam_only ? ", beam models only" : "") << ", "
              << json_files.size() << " genmodes outputs\n";
    std::ostringstream os;
    os << "# SRMS-like arm: modes report\n\nGenerated by `tools/srms_modes_report` from the specs in `meshes/srms/` "
          "(slug-ft-s). Cutoff " << kCutoffHz << " Hz everywhere.\n\n"
       << "## Booms clamped at the inboard node: beam vs shell\n\n"
       << "Each link's own model as specified (its housings included: the elbow housing at the upper boom's tip, "
          "the wrist housing at the lower boom's), clamped at its inboard joint node. Shell modes with zero modal "
          "momentum (|alpha_i|/sqrt(m), |h_i|/sqrt(I_q) below " << kZeroMomentum << ") are shell modes "
          "(cross-section deforming); the others are paired with the beam's in frequency order per family. "
          "Bending modes come in near-degenerate y/z pairs.\n\n";
    for (const auto& [link, title] : std::vector<std::pair<std::string, std::string>>{
             {"upper_arm", "Upper boom, clamped at S"}, {"lower_arm", "Lower boom (with the elbow bracket), clamped at E"}}) {
      std::cerr << "srms_modes_report: " << link << " beam\n";
      const Clamped beam = clamped_modes(dir + "/" + link + "_beam.yaml");
      Clamped shell;
      shell.error = "skipped (--beam-only)";
      if (!beam_only) {
        std::cerr << "srms_modes_report: " << link << " shell\n";
        shell = clamped_modes(dir + "/" + link + "_shell.yaml");
      }
      boom_report(os, title, beam, shell);
    }
    if (!json_files.empty()) sets_report(os, json_files);
    std::cout << os.str();
    if (!out_path.empty()) fmbd::core::write_text_file(out_path, os.str());
  } catch (const std::exception& e) {
    std::cerr << "srms_modes_report: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
