// genmodes: a component spec (YAML) and its mesh in, one HDF5 modal file per
// mode set out (../shared/spec/modal-file.md), with a summary of the checks.
//
//   genmodes SPEC.yaml [--set NAME] [-o DIR] [--json] [--force] [--quiet]
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "tools/cli_parse.hpp"
#include "tools/lib/genmodes_run.hpp"
#include "modes/mode_set.hpp"

namespace {

using fmbd::tools::mode_set_report_json;

std::vector<double> to_vec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

void print_summary(std::ostream& os, const fmbd::modes::ModeSetReport& r, const std::string& file) {
  os << "mode set '" << r.name << "' -> " << file << "\n";
  os << "  DOFs " << r.num_dofs << " (" << r.num_reduced << " after constraints); eigen " << r.seconds_eigen
     << " s, integrals " << r.seconds_integrals << " s\n";
  if (r.geometric_stiffness_cases > 0)
    os << "  geometric stiffness: " << r.geometric_stiffness_cases << " unit load cases, "
       << r.seconds_geometric_stiffness << " s\n";
  else
    os << "  geometric stiffness: not computed (geometric_stiffness: false or no elastic modes)\n";
  os << "  rigid modes: " << r.rigid_frequency_hz.size() << " found and removed (" << r.expected_rigid
     << " implied by the constraints)\n";
  os << "  elastic modes: " << r.frequency_hz.size();
  if (r.residual.size()) os << ", max residual " << r.residual.maxCoeff();
  os << "\n  frequencies [Hz]:";
  for (int i = 0; i < r.frequency_hz.size(); ++i) {
    if (i == 12) {
      os << " ... " << r.frequency_hz(r.frequency_hz.size() - 1);
      break;
    }
    os << " " << r.frequency_hz(i);
  }
  os << "\n  inboard-joint coupling, max over modes (Eqs. 27-28), body alone / with augmentation:\n";
  for (const auto& c : r.joint_checks) os << "    " << c.dof << ": " << c.body << " / " << c.coupled << "\n";
  if (r.joint_checks.empty()) os << "    (the joint has no DOF)\n";
  const auto& c = r.completeness;
  os << "  completeness (Hughes): mass " << c.mass.transpose() << ", inertia " << c.inertia.transpose()
     << ", first moment " << c.first_moment << "\n";
  os << "  condition number of the rigid-elastic mass block: " << r.rigid_elastic_condition << "\n";
  for (const auto& w : r.warnings) os << "  " << w << "\n";
  for (const auto& n : r.notes) os << "  note: " << n << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"genmodes: component modes and modal integrals from a mesh and a component spec"};
  std::string spec_path, set_name, out_dir = ".";
  bool json = false, force = false, quiet = false;
  app.add_option("spec", spec_path, "component spec (YAML)")->required();
  app.add_option("-s,--set", set_name, "compute only this mode set");
  app.add_option("-o,--output", out_dir, "folder for the modal files (default: .)");
  app.add_flag("-j,--json", json, "print the summary as JSON on stdout");
  app.add_flag("-f,--force", force, "recompute sets whose file is up to date");
  app.add_flag("-q,--quiet", quiet, "no progress lines");
  if (const auto status = fmbd::tools::parse_or_usage(app, argc, argv, "genmodes")) return *status;

  auto progress = [&](const std::string& line) {
    if (!quiet) std::cerr << "genmodes: " << line << std::endl;
  };
  try {
    fmbd::tools::GenmodesOptions options;
    options.set = set_name;
    options.out_dir = out_dir;
    options.force = force;
    nlohmann::json sets = nlohmann::json::array();
    const auto run = fmbd::tools::run_genmodes(spec_path, options, progress, [&](const fmbd::tools::GenmodesSet& s) {
      if (s.skipped) {
        sets.push_back({{"name", s.name}, {"file", s.file}, {"skipped", true},
                        {"frequencies_hz", to_vec(s.data->frequency_hz)}});
        if (!json && quiet) std::cout << "mode set '" << s.name << "' up to date: " << s.file << "\n";
        return;
      }
      auto j = mode_set_report_json(*s.report);
      j["name"] = s.name;
      j["file"] = s.file;
      j["skipped"] = false;
      sets.push_back(j);
      if (!json) print_summary(std::cout, *s.report, s.file);
    });
    nlohmann::json out;
    out["spec"] = spec_path;
    out["body"] = run.spec.body;
    out["units"] = run.spec.units;
    out["source_sha256"] = run.source_sha256;
    out["sets"] = sets;
    if (json) std::cout << out.dump(2) << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "genmodes: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
