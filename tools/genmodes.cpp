// genmodes: a component spec (YAML) and its mesh in, one HDF5 modal file per
// mode set out (../shared/spec/modal-file.md), with a summary of the checks.
//
//   genmodes SPEC.yaml [--set NAME] [-o DIR] [--json] [--force] [--quiet]
//            [--views] [--export mbdyn] [--backend cholmod|slepc]
//   mpirun -n N genmodes SPEC.yaml --backend slepc ...   (the distributed eigen backend, README)
//
// --views (off by default: the view files hold every node's shapes, growing
// with the mesh, and only mbrun --views needs them) also writes
// <body>.<set>.modes.hdf (VTKHDF, ParaView) and <body>.<set>.modes.msh (gmsh),
// modes/mode_views.hpp; --export mbdyn writes <body>.<set>.fem for MBDyn's
// modal element, modes/mbdyn_export.hpp.
#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/files.hpp"
#include "fem/assembly.hpp"
#include "tools/cli_parse.hpp"
#include "core/errors.hpp"
#include "fem/mesh.hpp"
#include "fem/model_builder.hpp"
#include "modes/component_model.hpp"
#include "modes/component_spec.hpp"
#include "modes/gmsh_views.hpp"
#include "modes/mbdyn_export.hpp"
#include "modes/mode_views.hpp"
#include "modes/mode_views_from_model.hpp"
#include "modes/modal_file.hpp"
#include "modes/mode_set.hpp"
#include "multibody/outboard_inertia.hpp"
#ifdef FMBD_HAVE_SLEPC
#include "fem/slepc/eigen_jobs.hpp"
#include "fem/slepc/slepc_eigensolver.hpp"
#endif

namespace {

// 0.2.0: /geometric_stiffness load cases and rotary first- and second-order terms (issue 11);
// files of an older generator are recomputed, not taken as up to date.
constexpr const char* kGenerator = "fmbd genmodes 0.2.0";

std::vector<double> to_vec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

nlohmann::json report_json(const fmbd::modes::ModeSetReport& r) {
  nlohmann::json j;
  j["frequencies_hz"] = to_vec(r.frequency_hz);
  j["rigid_modes_found"] = r.rigid_frequency_hz.size();
  j["rigid_modes_expected"] = r.expected_rigid;
  j["rigid_frequencies_hz"] = to_vec(r.rigid_frequency_hz);
  j["residuals"] = to_vec(r.residual);
  for (const auto& c : r.joint_checks) j["joint_checks"].push_back({{"dof", c.dof}, {"body", c.body}, {"coupled", c.coupled}});
  j["completeness"] = {{"mass", {r.completeness.mass.x(), r.completeness.mass.y(), r.completeness.mass.z()}},
                       {"inertia", {r.completeness.inertia.x(), r.completeness.inertia.y(), r.completeness.inertia.z()}},
                       {"first_moment", r.completeness.first_moment}};
  j["rigid_elastic_condition"] = r.rigid_elastic_condition;
  j["warnings"] = r.warnings;
  j["notes"] = r.notes;
  j["dofs"] = r.num_dofs;
  j["reduced_dofs"] = r.num_reduced;
  j["seconds_eigen"] = r.seconds_eigen;
  j["seconds_integrals"] = r.seconds_integrals;
  j["geometric_stiffness_cases"] = r.geometric_stiffness_cases;
  j["seconds_geometric_stiffness"] = r.seconds_geometric_stiffness;
  return j;
}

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
  bool json = false, force = false, quiet = false, views = false;
  std::string export_format, backend_flag;
  app.add_option("spec", spec_path, "component spec (YAML)")->required();
  app.add_option("-s,--set", set_name, "compute only this mode set");
  app.add_option("-o,--output", out_dir, "folder for the modal files (default: .)");
  app.add_flag("-j,--json", json, "print the summary as JSON on stdout");
  app.add_flag("-f,--force", force, "recompute sets whose file is up to date");
  app.add_flag("-q,--quiet", quiet, "no progress lines");
  app.add_flag("-w,--views", views, "also write the mode shapes for ParaView (.modes.hdf) and gmsh (.modes.msh)");
  app.add_option("-e,--export", export_format, "also write the set for another program: mbdyn (.fem)")
      ->check(CLI::IsMember({"mbdyn"}));
  app.add_option("-b,--backend", backend_flag,
                 "eigen solver: cholmod (one machine) or slepc (PETSc/SLEPc under mpirun); default: the spec's "
                 "eigen_backend, else cholmod")
      ->check(CLI::IsMember({"cholmod", "slepc"}));
  if (const auto status = fmbd::tools::parse_or_usage(app, argc, argv, "genmodes")) return *status;

  auto progress = [&](const std::string& line) {
    if (!quiet) std::cerr << "genmodes: " << line << std::endl;
  };
#ifdef FMBD_HAVE_SLEPC
  std::optional<fmbd::fem::SlepcSession> session;  // only for --backend slepc
#endif
  fmbd::modes::EigenBackend eigen_backend;  // empty: CHOLMOD
  try {
    fmbd::modes::ComponentSpec spec = fmbd::modes::read_component_spec(spec_path);
    const std::string backend = backend_flag.empty() ? spec.eigen_backend : backend_flag;
    std::optional<fmbd::fem::Model> model;
    std::optional<fmbd::fem::SystemMatrices> KM;
    if (backend == "slepc") {
#ifdef FMBD_HAVE_SLEPC
      session.emplace();
      if (session->rank() != 0) {  // the other ranks only join the eigen solves
        fmbd::fem::serve_eigen_jobs(
            [&]() -> const fmbd::fem::Model& {
              if (!model) model = fmbd::modes::build_component_model(spec);
              return *model;
            },
            spec.mass);
        return 0;
      }
      eigen_backend = [&](const fmbd::fem::SparseMatrix& T, const std::vector<fmbd::fem::PointMass>& extra,
                          const fmbd::fem::SparseMatrix& Kr, const fmbd::fem::SparseMatrix& Mr,
                          const fmbd::fem::EigenRequest& req) {
        if (session->size() > 1) fmbd::fem::broadcast_eigen_job(T, extra, req);
        return fmbd::fem::solve_eigen_slepc(*model, spec.mass, T, extra, req, &Kr, &Mr);
      };
      progress(fmbd::msg("eigen backend: SLEPc Krylov-Schur with MUMPS on ", session->size(), " MPI rank",
                         session->size() > 1 ? "s" : ""));
#else
      throw fmbd::InputError(fmbd::msg(
          backend_flag.empty() ? spec_path + ": eigen_backend: slepc" : std::string("--backend slepc"),
          ": this genmodes was built without the SLEPc backend (PETSc/SLEPc not found at configure time); "
          "install petsc-dev and slepc-dev (tools/setup-deps) and reconfigure, or use the cholmod backend"));
#endif
    }
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec || !std::filesystem::is_directory(out_dir))
      throw fmbd::InputError(fmbd::msg("output folder '", out_dir, "' cannot be created: ", ec.message()));
    // Augmentations from a scene (issue 6 item 1): the inertia outboard of the
    // node, the outboard bodies' modal files read from the output folder.
    for (auto& set : spec.mode_sets) {
      if (!set_name.empty() && set.name != set_name) continue;
      for (auto& a : set.augmentation) {
        if (!a.needs_scene()) continue;
        fmbd::multibody::OutboardInertia oi;
        try {
          oi = fmbd::multibody::outboard_inertia(a.scene_path, a.scene_body, a.interface, out_dir);
        } catch (const fmbd::InputError& e) {
          throw fmbd::InputError(fmbd::msg(spec_path, ":", a.line, ": mode set '", set.name, "': augmentation at ",
                                           a.interface, ": ", e.what()));
        }
        a.M = oi.M;
        a.description = oi.description;
        spec.sources.insert(spec.sources.end(), oi.sources.begin() + 1, oi.sources.end());
        progress(fmbd::msg("mode set '", set.name, "': augmentation at ", a.interface, " ", oi.description));
      }
    }
    const std::string hash = fmbd::modes::source_sha256(spec);
    progress(fmbd::msg("spec ", spec_path, ", body '", spec.body, "', units ", spec.units, ", mesh ", spec.mesh_path,
                       ", output ", out_dir, force ? ", --force" : "", views ? ", --views" : "",
                       export_format.empty() ? "" : ", --export " + export_format));

    std::vector<const fmbd::modes::ModeSetSpec*> sets;
    if (!set_name.empty()) sets.push_back(&spec.mode_set(set_name));
    else
      for (const auto& s : spec.mode_sets) sets.push_back(&s);
    auto file_of = [&](const fmbd::modes::ModeSetSpec& set) {
      return (std::filesystem::path(out_dir) / (spec.body + "." + set.name + ".h5")).string();
    };
    // The view and export files of a set, beside its modal file.
    auto extras_of = [&](const std::string& file) {
      std::vector<std::string> extra;
      if (views) extra = {fmbd::modes::mode_views_path(file), fmbd::modes::mode_views_msh_path(file)};
      if (export_format == "mbdyn") extra.push_back(fmbd::modes::mbdyn_fem_path(file));
      return extra;
    };
    // Every output checked before any work: never one of the inputs (the spec,
    // its mesh, include and rigid_of sources), never a folder; temporaries that
    // killed runs left beside it are removed and named.
    {
      std::vector<std::string> inputs{spec_path, spec.mesh_path};
      inputs.insert(inputs.end(), spec.sources.begin(), spec.sources.end());
      for (const auto* set : sets) {
        std::vector<std::string> files = extras_of(file_of(*set));
        files.insert(files.begin(), file_of(*set));
        for (const std::string& file : files) {
          fmbd::core::require_output_file(file, "output");
          fmbd::core::refuse_output_onto_inputs(file, inputs, "output");
          for (const auto& stale : fmbd::core::remove_stale_temporaries(file))
            progress("removed " + stale + ", left by a run that no longer runs");
        }
      }
    }

    nlohmann::json out;
    out["spec"] = spec_path;
    out["body"] = spec.body;
    out["units"] = spec.units;
    out["source_sha256"] = hash;
    out["sets"] = nlohmann::json::array();

    for (const auto* set : sets) {
      const std::string file = file_of(*set);
      // A set whose view or export files are asked for and missing is recomputed
      // (they need the shapes over the whole mesh, which the modal file does not hold).
      bool extras_present = true;
      for (const std::string& extra : extras_of(file)) extras_present = extras_present && std::filesystem::exists(extra);
      if (!force && extras_present && std::filesystem::exists(file)) {
        try {
          const auto old = fmbd::modes::read_modal_file(file);
          if (old.source_sha256 == hash && old.generator == kGenerator) {
            progress(fmbd::msg("mode set '", set->name, "': ", file, " is up to date (same source hash); skipped"));
            out["sets"].push_back({{"name", set->name}, {"file", file}, {"skipped", true},
                                   {"frequencies_hz", to_vec(old.frequency_hz)}});
            if (!json && quiet) std::cout << "mode set '" << set->name << "' up to date: " << file << "\n";
            continue;
          }
        } catch (const fmbd::InputError& e) {
          progress(fmbd::msg("existing ", file, " is not usable (", e.what(), "); recomputing"));
        }
      }
      if (!model) {
        progress("reading mesh " + spec.mesh_path);
        model = fmbd::modes::build_component_model(spec);
        progress(fmbd::msg("model: ", model->num_nodes(), " nodes, ", model->beams.size(), " beams, ",
                           model->shells.size(), " shells, ", model->masses.size(), " masses, ",
                           model->rigid_links.size(), " rigid links; assembling"));
        KM = fmbd::fem::assemble(*model, spec.mass);
      }
      // Solver failures (e.g. "eigen decomposition failed" for E = 1e-300) name the spec and set.
      auto with_where = [&](const std::string& m) {
        return m.rfind(spec_path, 0) == 0 ? m : fmbd::msg(spec_path, ":", set->line, ": mode set '", set->name, "': ", m);
      };
      auto res = [&] {
        try {
          return fmbd::modes::compute_mode_set(spec, *model, *KM, *set, progress, eigen_backend);
        } catch (const fmbd::NumericalError& e) {
          throw fmbd::NumericalError(with_where(e.what()));
        } catch (const fmbd::InputError& e) {
          throw fmbd::InputError(with_where(e.what()));
        } catch (const fmbd::InternalError&) {
          throw;
        } catch (const std::exception& e) {  // a solver library's own exception
          throw fmbd::NumericalError(with_where(fmbd::msg(
              "the eigen solution failed (", e.what(), "); check the material values and sections for sizes "
              "far from the rest (e.g. E = 1e-300)")));
        }
      }();
      res.data.generator = kGenerator;
      res.data.source_sha256 = hash;
      res.data.attributes["spec"] = spec_path;
      res.data.attributes["mass_matrix"] = spec.mass == fmbd::fem::MassFormulation::Lumped ? "lumped" : "consistent";
      fmbd::modes::write_modal_file(file, res.data);
      nlohmann::json extra_files = nlohmann::json::array();
      if (views || !export_format.empty()) {
        const fmbd::modes::ModeViews v = fmbd::modes::make_mode_views(*model, res.Phi, res.data);
        if (views) {
          fmbd::modes::write_mode_views(fmbd::modes::mode_views_path(file), v);
          fmbd::modes::write_mode_views_msh(fmbd::modes::mode_views_msh_path(file), v);
        }
        if (export_format == "mbdyn") fmbd::modes::write_mbdyn_fem(fmbd::modes::mbdyn_fem_path(file), res.data, v);
        for (const std::string& extra : extras_of(file)) {
          progress(fmbd::msg("mode set '", set->name, "': wrote ", extra));
          extra_files.push_back(extra);
        }
      }
      auto j = report_json(res.report);
      j["name"] = set->name;
      j["file"] = file;
      j["skipped"] = false;
      j["extra_files"] = extra_files;
      out["sets"].push_back(j);
      if (!json) print_summary(std::cout, res.report, file);
    }
    out["eigen_backend"] = backend;
#ifdef FMBD_HAVE_SLEPC
    if (session && session->size() > 1) fmbd::fem::broadcast_no_more_jobs();
    if (session) out["mpi_ranks"] = session->size();
#endif
    if (json) std::cout << out.dump(2) << std::endl;
  } catch (const std::exception& e) {
#ifdef FMBD_HAVE_SLEPC
    // The other ranks wait in a collective call: end them all, never hang.
    if (session && session->size() > 1) {
      std::cerr << "genmodes: error on MPI rank " << session->rank() << " of " << session->size() << ": " << e.what()
                << std::endl;
      fmbd::fem::SlepcSession::abort_all();
    }
#endif
    std::cerr << "genmodes: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
