// The genmodes pipeline (genmodes_run.hpp), moved out of tools/genmodes.cpp so
// that the program and the Python module run the same steps.
#include "tools/lib/genmodes_run.hpp"

#include <filesystem>

#include "core/errors.hpp"
#include "core/files.hpp"
#include "fem/assembly.hpp"
#include "modes/augmentation.hpp"
#include "modes/component_model.hpp"
#include "modes/gmsh_views.hpp"
#include "modes/mbdyn_export.hpp"
#include "modes/mode_views.hpp"
#include "modes/mode_views_from_model.hpp"
#include "modes/nodal_lumped_mass.hpp"
#include "scene/outboard_inertia.hpp"

namespace fmbd::tools {

GenmodesRun run_genmodes(const std::string& spec_path, const GenmodesOptions& opt, const GenmodesProgress& progress,
                         const std::function<void(const GenmodesSet&)>& on_set) {
  return run_genmodes(modes::read_component_spec(spec_path), spec_path, opt, progress, on_set);
}

GenmodesRun run_genmodes(modes::ComponentSpec spec_in, const std::string& spec_path, const GenmodesOptions& opt,
                         const GenmodesProgress& progress_in, const std::function<void(const GenmodesSet&)>& on_set) {
  auto progress = [&](const std::string& line) {
    if (progress_in) progress_in(line);
  };
  const std::string& out_dir = opt.out_dir;
  const std::string& set_name = opt.set;
  GenmodesRun run;
  modes::ComponentSpec& spec = run.spec;
  spec = std::move(spec_in);
  core::require_output_folder(out_dir, "output folder");
  // The resolve step: rigid_of components meshed, from_scene augmentations
  // (issue 6 item 1) from the scene with the outboard bodies' modal files
  // read from the output folder.
  const multibody::SceneOutboardInertia scene_inertia(out_dir);
  modes::resolve_augmentations(spec, &scene_inertia, set_name);
  for (const auto& set : spec.mode_sets)
    if (set_name.empty() || set.name == set_name)
      for (const auto& a : set.augmentation)
        if (!a.scene_path.empty() || !a.rigid_of.empty())
          progress(msg("mode set '", set.name, "': augmentation at ", a.interface, " ", a.description));
  const std::string hash = modes::source_sha256(spec);
  run.source_sha256 = hash;
  progress(msg("spec ", spec_path, ", body '", spec.body, "', units ", spec.units, ", mesh ", spec.mesh_path, ", output ",
               out_dir, opt.force ? ", --force" : "", opt.views ? ", --views" : "",
               opt.export_format.empty() ? "" : ", --export " + opt.export_format));

  std::vector<const modes::ModeSetSpec*> sets;
  if (!set_name.empty()) sets.push_back(&spec.mode_set(set_name));
  else
    for (const auto& s : spec.mode_sets) sets.push_back(&s);
  auto file_of = [&](const modes::ModeSetSpec& set) {
    return (std::filesystem::path(out_dir) / (spec.body + "." + set.name + ".h5")).string();
  };
  // The view and export files of a set, beside its modal file.
  auto extras_of = [&](const std::string& file) {
    std::vector<std::string> extra;
    if (opt.views) extra = {modes::mode_views_path(file), modes::mode_views_msh_path(file)};
    if (opt.export_format == "mbdyn") extra.push_back(modes::mbdyn_fem_path(file, modes::MbdynFlavour::Release));
    if (opt.export_format == "mbdyn-invariants")
      extra.push_back(modes::mbdyn_fem_path(file, modes::MbdynFlavour::Invariants));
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
        core::require_output_file(file, "output");
        core::refuse_output_onto_inputs(file, inputs, "output");
        for (const auto& stale : core::remove_stale_temporaries(file))
          progress("removed " + stale + ", left by a run that no longer runs");
      }
    }
  }

  std::optional<fem::Model> model;
  std::optional<fem::SystemMatrices> KM;
  for (const auto* set : sets) {
    GenmodesSet out;
    out.name = set->name;
    out.file = file_of(*set);
    // A set whose view or export files are asked for and missing is recomputed
    // (they need the shapes over the whole mesh, which the modal file does not hold).
    bool extras_present = true;
    for (const std::string& extra : extras_of(out.file)) extras_present = extras_present && std::filesystem::exists(extra);
    if (!opt.force && extras_present && std::filesystem::exists(out.file)) {
      try {
        auto old = std::make_shared<modes::ModalData>(modes::read_modal_file(out.file));
        if (old->source_sha256 == hash && old->generator == kGenmodesGenerator) {
          progress(msg("mode set '", set->name, "': ", out.file, " is up to date (same source hash); skipped"));
          out.skipped = true;
          out.data = std::move(old);
          if (on_set) on_set(out);
          run.sets.push_back(std::move(out));
          continue;
        }
      } catch (const InputError& e) {
        progress(msg("existing ", out.file, " is not usable (", e.what(), "); recomputing"));
      }
    }
    if (!model) {
      progress("reading mesh " + spec.mesh_path);
      model = modes::build_component_model(spec);
      if (opt.model_ready) opt.model_ready(*model);
      progress(msg("model: ", model->num_nodes(), " nodes, ", model->beams.size(), " beams, ", model->shells.size(),
                   " shells, ", model->masses.size(), " masses, ", model->rigid_links.size(),
                   " rigid links", opt.eigen_backend ? "" : "; assembling"));
      // The distributed backend assembles its pencil across the ranks and sums
      // the integrals element by element: rank 0 never forms the serial K and
      // M (modes/mode_set.hpp EigenBackend), which the check below enforces.
      if (!opt.eigen_backend) KM = fem::assemble(*model, spec.mass);
    }
    auto system_matrices = [&]() -> const fem::SystemMatrices& {
      FMBD_CHECK(KM, "mode set '", set->name, "': the distributed backend asked for the serial K and M on rank 0");
      return *KM;
    };
    // Solver failures (e.g. "eigen decomposition failed" for E = 1e-300) name the spec and set.
    auto with_where = [&](const std::string& m) {
      return m.rfind(spec_path, 0) == 0 ? m : msg(set->at, ": mode set '", set->name, "': ", m);
    };
    auto res = [&] {
      try {
        return modes::compute_mode_set(spec, *model, system_matrices, *set, progress, opt.eigen_backend);
      } catch (const NumericalError& e) {
        throw NumericalError(with_where(e.what()));
      } catch (const InputError& e) {
        throw InputError(with_where(e.what()));
      } catch (const InternalError&) {
        throw;
      } catch (const std::exception& e) {  // a solver library's own exception
        throw NumericalError(with_where(
            msg("the eigen solution failed (", e.what(),
                "); check the material values and sections for sizes far from the rest (e.g. E = 1e-300)")));
      }
    }();
    res.data.generator = kGenmodesGenerator;
    res.data.source_sha256 = hash;
    res.data.attributes["spec"] = spec_path;
    res.data.attributes["mass_matrix"] = spec.mass == fem::MassFormulation::Lumped ? "lumped" : "consistent";
    modes::write_modal_file(out.file, res.data);
    if (opt.views || !opt.export_format.empty()) {
      const modes::ModeViews v = modes::make_mode_views(*model, res.Phi, res.data);
      if (opt.views) {
        modes::write_mode_views(modes::mode_views_path(out.file), v);
        modes::write_mode_views_msh(modes::mode_views_msh_path(out.file), v);
      }
      if (opt.export_format == "mbdyn") {
        const modes::NodalLumpedMass lumped = modes::nodal_lumped_mass(*model);
        modes::write_mbdyn_fem(modes::mbdyn_fem_path(out.file, modes::MbdynFlavour::Release), res.data, v,
                               modes::MbdynFlavour::Release, &lumped);
      }
      if (opt.export_format == "mbdyn-invariants")
        modes::write_mbdyn_fem(modes::mbdyn_fem_path(out.file, modes::MbdynFlavour::Invariants), res.data, v,
                               modes::MbdynFlavour::Invariants, nullptr);
      out.extra_files = extras_of(out.file);
      for (const std::string& extra : out.extra_files) progress(msg("mode set '", set->name, "': wrote ", extra));
    }
    out.data = std::make_shared<const modes::ModalData>(std::move(res.data));
    out.report = std::move(res.report);
    if (on_set) on_set(out);
    run.sets.push_back(std::move(out));
  }
  return run;
}

namespace {
std::vector<double> to_vec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

}  // namespace

nlohmann::json mode_set_report_json(const fmbd::modes::ModeSetReport& r) {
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

}  // namespace fmbd::tools
