// genmodes: a component spec (YAML) and its mesh in, one HDF5 modal file per
// mode set out (../shared/spec/modal-file.md), with a summary of the checks.
//
//   genmodes SPEC.yaml [--set NAME] [-o DIR] [--json] [--force] [--quiet]
//            [--views] [--export mbdyn|mbdyn-invariants] [--backend cholmod|slepc]
//   mpirun -n N genmodes SPEC.yaml --backend slepc ...   (the distributed eigen backend, README)
//
// The pipeline is tools/lib/genmodes_run.hpp (shared with the Python module).
// --views (off by default: the view files hold every node's shapes, growing
// with the mesh, and only mbrun --views needs them) also writes
// <body>.<set>.modes.hdf (VTKHDF, ParaView) and <body>.<set>.modes.msh (gmsh),
// modes/mode_views.hpp; --export mbdyn writes <body>.<set>.fem for MBDyn's
// modal element (MBDyn 1.7.3's record groups), --export mbdyn-invariants
// <body>.<set>.invariants.fem (groups 14-18 of MBDyn's development sources),
// modes/mbdyn_export.hpp.
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/errors.hpp"
#include "fem/huge_pages.hpp"
#include "tools/cli_parse.hpp"
#include "tools/lib/genmodes_run.hpp"
#include "modes/component_model.hpp"
#include "modes/modal_integrals.hpp"
#include "modes/mode_set.hpp"
#ifdef FMBD_HAVE_SLEPC
#include "fem/slepc/eigen_jobs.hpp"
#include "fem/slepc/slepc_eigensolver.hpp"
#endif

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
  fmbd::fem::reexec_with_huge_page_malloc(argv);  // large buffers fault 2 MiB at a time (fem/huge_pages.hpp)
  CLI::App app{"genmodes: component modes and modal integrals from a mesh and a component spec"};
  std::string spec_path, set_name, out_dir = ".";
  bool json = false, force = false, quiet = false, views = false;
  std::string export_format, backend_flag;
  app.add_option("spec", spec_path, "component spec (YAML)")->required();
  app.add_option("-s,--set", set_name, "compute only this mode set");
  app.add_option("-o,--output", out_dir, "output folder (default: .): <body>.<set>.h5 per mode set")
      ->type_name("DIR");
  app.add_flag("-j,--json", json, "print the summary as JSON on stdout");
  app.add_flag("-f,--force", force, "recompute sets whose file is up to date");
  app.add_flag("-q,--quiet", quiet, "no progress lines");
  app.add_flag("-w,--views", views, "also write the mode shapes for ParaView (.modes.hdf) and gmsh (.modes.msh)");
  app.add_option("-e,--export", export_format,
                 "also write the set for another program: mbdyn (.fem, MBDyn 1.7.3) or mbdyn-invariants "
                 "(.invariants.fem, MBDyn's development sources)")
      ->check(CLI::IsMember({"mbdyn", "mbdyn-invariants"}));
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
    std::optional<fmbd::fem::Model> model;       // the other ranks' model
    const fmbd::fem::Model* pipeline_model = nullptr;  // rank 0's, built by the pipeline
    const fmbd::fem::MassFormulation mass = spec.mass;
    if (backend == "slepc") {
#ifdef FMBD_HAVE_SLEPC
      session.emplace();
      if (session->rank() != 0) {  // the other ranks only join the eigen solves
        fmbd::fem::serve_eigen_jobs(
            [&]() -> const fmbd::fem::Model& {
              if (!model) model = fmbd::modes::build_component_model(spec);
              return *model;
            },
            spec.mass, [&](const Eigen::MatrixXd& rows, const std::vector<int>& node_row, int q, int first, int last) {
              return fmbd::modes::element_modal_integral_sums(*model, mass, {rows, &node_row}, q, first, last).pack();
            });
        return 0;
      }
      eigen_backend.solve = [&](const fmbd::fem::SparseMatrix& T, const std::vector<fmbd::fem::PointMass>& extra,
                                const fmbd::fem::EigenRequest& req) {
        if (session->size() > 1) fmbd::fem::broadcast_eigen_job(T, extra, req);
        return fmbd::fem::solve_eigen_slepc(*pipeline_model, mass, T, extra, req);
      };
      auto integral_sums = [&](const Eigen::MatrixXd& rows, const std::vector<int>& node_row, int qn, int first,
                               int last) {
        return fmbd::modes::element_modal_integral_sums(*pipeline_model, mass, {rows, &node_row}, qn, first, last).pack();
      };
      // (The lambdas below outlive this block: they hold its local ones by value.)
      eigen_backend.integrals = [&, integral_sums](const fmbd::fem::SparseMatrix& T, const Eigen::MatrixXd& X, int q) {
        return fmbd::fem::broadcast_element_sums_job(*pipeline_model, T, X, q, integral_sums);
      };
      eigen_backend.full_integrals = [&, integral_sums](const Eigen::MatrixXd& Phi, int q) {
        return fmbd::fem::broadcast_full_element_sums_job(*pipeline_model, Phi, q, integral_sums);
      };
      // Geometric stiffness: each rank's element masses and K_G, a MUMPS factor
      // of K_r; the modes T X, or a Ritz basis's full-DOF shapes Phi.
      auto load_cases = [&](const fmbd::fem::SparseMatrix& T, const Eigen::MatrixXd& X, bool full) {
        const fmbd::fem::Model& m = *pipeline_model;
        fmbd::modes::LoadCaseOperators ops;
        ops.mass_times_fields = [&m, mass](const fmbd::fem::Vec3& x_q, const std::vector<fmbd::fem::LinearField>& fields) {
          return fmbd::fem::broadcast_mass_fields_job(m, mass, x_q, fields);
        };
        ops.factor = [&m, mass, &T](double sigma) { return fmbd::fem::broadcast_static_factor_job(m, mass, T, sigma); };
        ops.project = [&m, &T, &X, full](const Eigen::MatrixXd& U) {
          return full ? fmbd::fem::broadcast_full_geometric_projection_job(m, X, T * U)
                      : fmbd::fem::broadcast_geometric_projection_job(m, T, X, U);
        };
        return ops;
      };
      eigen_backend.load_cases = [load_cases](const fmbd::fem::SparseMatrix& T, const Eigen::MatrixXd& X) {
        return load_cases(T, X, false);
      };
      eigen_backend.full_load_cases = [load_cases](const fmbd::fem::SparseMatrix& T, const Eigen::MatrixXd& Phi) {
        return load_cases(T, Phi, true);
      };
      // Craig-Bampton and residual-flexibility bases: the full K and M_aug and
      // MUMPS factors of their reductions across the ranks.
      eigen_backend.basis = [&](const std::vector<fmbd::fem::PointMass>& extra) {
        fmbd::modes::BasisOperators ops;
        ops.products = [&, extra] { return fmbd::fem::broadcast_full_products_job(*pipeline_model, mass, extra); };
        ops.stiffness_factor = [&](const fmbd::fem::Reduction& red) {
          return fmbd::fem::broadcast_static_factor_job(*pipeline_model, mass, red.T, 0.0);
        };
        return ops;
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
    fmbd::tools::GenmodesOptions options;
    options.set = set_name;
    options.out_dir = out_dir;
    options.force = force;
    options.views = views;
    options.export_format = export_format;
    options.eigen_backend = eigen_backend;
    options.model_ready = [&](const fmbd::fem::Model& m) { pipeline_model = &m; };
    nlohmann::json sets = nlohmann::json::array();
    const auto run = fmbd::tools::run_genmodes(std::move(spec), spec_path, options, progress, [&](const fmbd::tools::GenmodesSet& s) {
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
      j["extra_files"] = s.extra_files;
      sets.push_back(j);
      if (!json) print_summary(std::cout, *s.report, s.file);
    });
    nlohmann::json out;
    out["spec"] = spec_path;
    out["body"] = run.spec.body;
    out["units"] = run.spec.units;
    out["source_sha256"] = run.source_sha256;
    out["sets"] = sets;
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
      // One write: mpirun prints its MPI_ABORT banner while it forwards the
      // rank's stderr, and split into pieces the line could be cut by it.
      const std::string line =
          fmbd::msg("genmodes: error on MPI rank ", session->rank(), " of ", session->size(), ": ", e.what(), "\n");
      std::cerr.write(line.data(), static_cast<std::streamsize>(line.size()));
      std::cerr.flush();
      fmbd::fem::SlepcSession::abort_all();
    }
#endif
    std::cerr << "genmodes: error: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
