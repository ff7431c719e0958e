#include "modes/mode_set.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "core/errors.hpp"
#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/eigensolver.hpp"
#include "fem/strain_energy.hpp"
#include "modes/basis_operators.hpp"
#include "modes/craig_bampton.hpp"
#include "modes/geometric_stiffness_cases.hpp"
#include "modes/modal_integrals.hpp"
#include "modes/mode_cut.hpp"
#include "modes/residual_flexibility.hpp"
#include "modes/ritz_basis.hpp"

namespace fmbd::modes {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kAxisTol = 1e-6;  // |a x b| below this: the same axis
const char* const kDofNames[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string axis_text(const Vec3& a) { return msg("(", a.x(), ", ", a.y(), ", ", a.z(), ")"); }

// Does a set of free rotation axes span exactly the axes of `want`?
bool same_span(const std::vector<Vec3>& have, const std::vector<Vec3>& want) {
  auto rank = [](const std::vector<Vec3>& v) {
    if (v.empty()) return 0;
    Eigen::MatrixXd A(3, v.size());
    for (size_t k = 0; k < v.size(); ++k) A.col(k) = v[k].normalized();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
    int r = 0;
    for (int k = 0; k < svd.singularValues().size(); ++k) r += svd.singularValues()(k) > kAxisTol;
    return r;
  };
  std::vector<Vec3> both = have;
  both.insert(both.end(), want.begin(), want.end());
  return rank(have) == rank(want) && rank(both) == rank(want);
}

// The warnings of paper Sec. III: boundary conditions that do not match the joint.
void check_joint_match(const ComponentSpec& spec, const ModeSetSpec& set, ModeSetReport& rep) {
  const InterfaceSpec& q = spec.inboard();
  BoundarySpec bc;  // default free
  bc.free_translations = bc.free_rotations = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  for (const auto& [name, b] : set.boundary)
    if (name == q.name) bc = b;
  const std::string& j = q.joint.type;
  const std::string where = msg("mode set '", set.name, "': interface '", q.name, "' sits on a ", j, " joint");
  const bool fixed = bc.free_translations.empty() && bc.free_rotations.empty();
  const bool free = bc.free_translations.size() == 3 && same_span(bc.free_rotations, {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()}) &&
                    same_span(bc.free_translations, {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()});
  if (j == "revolute") {
    if (!bc.free_translations.empty() || !same_span(bc.free_rotations, q.joint.axes))
      rep.warnings.push_back(msg("WARNING: ", where, " about ", axis_text(q.joint.axes[0]),
                                 " but the modes are not pinned about that axis (", bc.condition,
                                 "): the coupling l . h_i does not vanish, the system needs more modes and gains "
                                 "a stiff high frequency (paper Sec. III.A, Table 1); use pinned modes about the "
                                 "joint axis"));
  } else if (j == "spherical") {
    if (!bc.free_translations.empty() || bc.free_rotations.size() != 3)
      rep.warnings.push_back(msg("WARNING: ", where, " but the modes are not pinned about three axes (",
                                 bc.condition, "); use pinned modes free to rotate about x, y and z"));
  } else if (j == "free") {
    if (!free)
      rep.warnings.push_back(msg("WARNING: ", where, " but the modes are ", bc.condition,
                                 " there: rigid-elastic coupling and ill-conditioning follow (paper Sec. III.A); "
                                 "use free modes at the inboard interface"));
  } else if (j == "fixed" || j == "locked") {
    if (!fixed)
      rep.warnings.push_back(msg("WARNING: ", where, " but the modes are ", bc.condition,
                                 " there; a locked joint transmits every load: use fixed (clamped) modes, or "
                                 "free modes only when the body carries its own rigid DOFs"));
  }
  for (const auto& i : spec.interfaces) {
    if (i.role != "outboard") continue;
    bool aug = false;
    for (const auto& a : set.augmentation) aug = aug || a.interface == i.name;
    BoundarySpec ob;  // free unless the set says otherwise
    for (const auto& [name, b] : set.boundary)
      if (name == i.name) ob = b;
    for (const auto& c : set.craig_bampton) aug = aug || c.interface == i.name;  // static shapes load it
    for (const auto& r : set.residual_flexibility) aug = aug || r == i.name;
    if (!aug && ob.condition == "free")
      rep.notes.push_back(msg("mode set '", set.name, "': outboard interface '", i.name,
                              "' is free and not augmented; if bodies are attached there, its natural boundary "
                              "conditions are violated (paper Sec. III.B): augment it with their mass and inertia"));
  }
}

// An imported deck's constraint set (field `spc`, fem/fe_deck.hpp): each
// listed component fixed along the node's axes. At an interface node it
// becomes that interface's boundary condition (so the /boundary record, the
// joint checks and the load cases see it); elsewhere a node condition.
ModeSetSpec with_spc(const ComponentSpec& spec, const fem::Model& model, const ModeSetSpec& set,
                     std::vector<fem::NodeCondition>& others) {
  if (set.spc.empty()) return set;
  const auto it = model.spc_sets.find(set.spc);
  if (it == model.spc_sets.end())
    throw InputError(msg(set.at, ": mode set '", set.name, "': spc '", set.spc,
                         "' is not a constraint set of the model"));
  ModeSetSpec out = set;
  for (const auto& spc : it->second) {
    BoundarySpec b;
    for (int k = 0; k < 3; ++k) {
      if (!spc.fixed[k]) b.free_translations.push_back(spc.axes.col(k));
      if (!spc.fixed[3 + k]) b.free_rotations.push_back(spc.axes.col(k));
    }
    b.condition = b.free_translations.empty() && b.free_rotations.empty() ? "fixed" : "general";
    const InterfaceSpec* at = nullptr;
    for (const auto& i : spec.interfaces)
      if (interface_node(model, i) == spc.node) at = &i;
    if (!at) {
      others.push_back({spc.node, msg("spc ", set.spc), b.free_translations, b.free_rotations});
      continue;
    }
    for (const auto& [name, given] : set.boundary)
      if (name == at->name)
        throw InputError(msg(set.at, ": mode set '", set.name, "': interface '", name,
                             "' has a boundary condition and is constrained by spc '", set.spc,
                             "' too; expected one of them"));
    out.boundary.emplace_back(at->name, b);
  }
  return out;
}

}  // namespace

int interface_node(const fem::Model& model, const InterfaceSpec& i) {
  if (!i.node.group.empty()) {
    const std::vector<int>* found = nullptr;
    try {
      found = &model.node_set(i.node.group);
    } catch (const InputError& e) {
      throw InputError(msg("interface '", i.name, "': ", e.what()));
    }
    const auto& nodes = *found;
    if (nodes.size() != 1)
      throw InputError(msg(model.source, ": interface '", i.name, "': Physical group '", i.node.group, "' has ",
                           nodes.size(), " nodes, expected exactly one"));
    return nodes[0];
  }
  try {
    return model.node_index(i.node.node_id);
  } catch (const InputError& e) {
    throw InputError(msg("interface '", i.name, "': ", e.what()));
  }
}

int interface_node(const fem::Model& model, const ComponentSpec& spec, const std::string& name) {
  for (const auto& i : spec.interfaces)
    if (i.name == name) return interface_node(model, i);
  throw InternalError(msg(spec.path, ": no interface '", name, "'"));
}

ModeSetResult compute_mode_set(const ComponentSpec& spec, const fem::Model& model, const fem::SystemMatrices& KM,
                               const ModeSetSpec& set, const std::function<void(const std::string&)>& progress,
                               const EigenBackend& backend) {
  return compute_mode_set(spec, model, [&]() -> const fem::SystemMatrices& { return KM; }, set, progress, backend);
}

ModeSetResult compute_mode_set(const ComponentSpec& spec, const fem::Model& model,
                               const std::function<const fem::SystemMatrices&()>& KM_of, const ModeSetSpec& set_in,
                               const std::function<void(const std::string&)>& progress, const EigenBackend& backend) {
  std::vector<fem::NodeCondition> spc_conditions;
  const ModeSetSpec set = with_spc(spec, model, set_in, spc_conditions);
  ModeSetResult res;
  ModeSetReport& rep = res.report;
  ModalData& d = res.data;
  rep.name = set.name;
  const int q_node = interface_node(model, spec.inboard());

  // Boundary conditions at every interface (free unless the set says otherwise).
  std::vector<fem::NodeCondition> conds;
  for (const auto& [name, b] : set.boundary) {
    const InterfaceSpec* is = nullptr;
    for (const auto& i : spec.interfaces)
      if (i.name == name) is = &i;
    FMBD_CHECK(is);
    if (b.condition == "free") continue;
    conds.push_back(fem::NodeCondition{interface_node(model, *is), name, b.free_translations, b.free_rotations});
    d.boundary.push_back(BoundaryRecord{.interface = name, .condition = b.condition,
                                        .free_rotations = b.free_rotations, .free_translations = b.free_translations});
  }
  for (const auto& i : spec.interfaces) {
    bool listed = false;
    for (const auto& r : d.boundary) listed = listed || r.interface == i.name;
    if (!listed) {
      const std::vector<Vec3> all = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
      d.boundary.push_back(BoundaryRecord{.interface = i.name, .condition = "free", .free_rotations = all,
                                          .free_translations = all});
    }
  }
  for (const auto& c : spc_conditions) conds.push_back(c);
  if (!set.spc.empty()) d.attributes["spc"] = set.spc;
  const fem::Reduction red = fem::build_reduction(model, conds);
  // Craig-Bampton: the normal modes are those with the boundary DOFs fixed as well.
  std::vector<BoundaryDof> cb_dofs;
  std::vector<fem::NodeCondition> conds_eig = conds;
  for (const auto& c : set.craig_bampton) {
    const int node = interface_node(model, spec, c.interface);
    for (int a : c.dofs) cb_dofs.push_back({node, a, msg(c.interface, " ", kDofNames[a])});
    conds_eig.push_back(fixed_dofs_condition(node, c.dofs, c.interface));
  }
  const fem::Reduction red_eig = cb_dofs.empty() ? red : fem::build_reduction(model, conds_eig);
  rep.expected_rigid = red_eig.expected_rigid_modes;
  if (!red.eliminated_rotations.empty()) {
    // NASTRAN's AUTOSPC: rotations only rods reach, without stiffness or mass.
    std::string list;
    for (std::size_t k = 0; k < red.eliminated_rotations.size(); ++k) {
      if (k == 8) {
        list += msg(", ... (", red.eliminated_rotations.size() - k, " more)");
        break;
      }
      const auto& u = red.eliminated_rotations[k];
      list += msg(k ? ", " : "", "node id ", model.node_tags[u.node], " about (", u.axis.transpose(), ")");
    }
    rep.notes.push_back(msg("mode set '", set.name, "': ", red.eliminated_rotations.size(),
                            " rotation DOFs that no element resists (nodes only rods connect) were eliminated: ",
                            list));
  }
  rep.num_dofs = model.num_dofs();
  rep.num_reduced = red.num_reduced;

  // Augmentation: 6x6 masses at outboard nodes, in the eigenproblem only.
  std::vector<fem::PointMass> aug;
  for (const auto& a : set.augmentation) {
    if (!a.resolved)
      throw InputError(msg(a.at, ": mode set '", set.name, "': the augmentation at ", a.interface,
                           " comes from ", a.scene_path.empty() ? "rigid_of components" : "scene " + a.scene_path,
                           " and must be resolved first (modes::resolve_augmentations; genmodes does)"));
    aug.push_back({"augmentation at " + a.interface, interface_node(model, spec, a.interface), a.M});
    for (auto& r : d.boundary)
      if (r.interface == a.interface) {
        r.augmented = true;
        r.augmentation = a.M;
        d.attributes["augmentation_" + a.interface] = a.description;
      }
  }
  // The serial matrices, formed only where needed: the distributed backend
  // assembles its own pencil and sums the integrals element by element.
  std::optional<fem::SparseMatrix> Maug_store;
  auto Maug = [&]() -> const fem::SparseMatrix& {
    if (!Maug_store)
      Maug_store = aug.empty() ? KM_of().M : fem::SparseMatrix(KM_of().M + fem::assemble_point_masses(model, aug));
    return *Maug_store;
  };
  const int num_eig = red_eig.num_reduced;

  fem::EigenRequest req;
  // A count or cutoff must not split a degenerate multiplet (modes/mode_cut.hpp):
  // ask for a few modes more (a slightly higher cutoff) and trim to whole multiplets below.
  constexpr int kMultipletReserve = 4;
  const int max_elastic = num_eig - red_eig.expected_rigid_modes;
  req.num_modes =
      set.num_modes > 0 ? std::max(set.num_modes, std::min(set.num_modes + kMultipletReserve, max_elastic)) : 0;
  req.cutoff_hz = set.cutoff_hz > 0 ? set.cutoff_hz * (1 + 2 * kSameFrequencyTol) : 0.0;
  req.expected_rigid = red_eig.expected_rigid_modes;
  req.progress = progress;
  req.dof_label = [&](int i) { return fem::dof_label(model, red_eig.reduced_to_full[i]); };
  auto t0 = std::chrono::steady_clock::now();
  fem::EigenSolution sol;
  try {
    if (backend) {
      sol = backend.solve(red_eig.T, aug, req);
    } else {
      // T^T A T in one pass (fem::congruence), not two Eigen sparse products.
      const fem::SparseMatrix Kr = fem::congruence(red_eig.T, KM_of().K);
      const fem::SparseMatrix Mr = fem::congruence(red_eig.T, Maug());
      sol = fem::solve_eigen(Kr, Mr, req);
      fem::refine_rigid_eigenvalues(model, red_eig, Mr, sol);
    }
  } catch (const InputError& e) {
    throw InputError(msg(set.at, ": mode set '", set.name, "': ", e.what()));
  } catch (const NumericalError& e) {
    throw NumericalError(msg(spec.path, ": mode set '", set.name, "': ", e.what()));
  }
  {
    // The binding one of count and cutoff, each extended to whole multiplets.
    const Eigen::VectorXd f = sol.frequency_hz();
    const int found = static_cast<int>(f.size());
    ModeCut cut{found, ""};
    if (set.num_modes > 0) cut = cut_modes(f, CutRequest::modes(std::min(set.num_modes, found)));
    if (set.cutoff_hz > 0) {
      const ModeCut by_cutoff = cut_modes(f, CutRequest::cutoff(set.cutoff_hz));
      if (by_cutoff.kept < cut.kept) cut = by_cutoff;
    }
    if (!cut.note.empty()) sol.warnings.push_back(msg("mode set '", set.name, "': ", cut.note));
    sol.omega2 = sol.omega2.head(cut.kept).eval();
    sol.modes = sol.modes.leftCols(cut.kept).eval();
    if (sol.residual.size() > cut.kept) sol.residual = sol.residual.head(cut.kept).eval();
  }
  rep.warnings.insert(rep.warnings.end(), sol.warnings.begin(), sol.warnings.end());
  rep.rigid_frequency_hz = sol.rigid_omega2.array().abs().sqrt() / kTwoPi;
  rep.residual = sol.residual;
  Eigen::MatrixXd Phi = red_eig.T * sol.modes;
  // Craig-Bampton and residual-flexibility sets: static shapes added to the
  // normal modes, the basis orthogonalised (or kept raw).
  std::optional<RitzModes> ritz;
  Eigen::VectorXd ritz_residual;  // of the Ritz shapes, from their K Phi and M_aug Phi
  if (!set.craig_bampton.empty() || !set.residual_flexibility.empty()) {
    const std::string where = msg(set.at, ": mode set '", set.name, "'");
    const int n_normal = static_cast<int>(Phi.cols());
    // The distributed backend's products and factors, or the assembled matrices and CHOLMOD.
    const BasisOperators ops = backend.basis ? backend.basis(aug) : serial_basis_operators(model, KM_of().K, Maug());
    Eigen::MatrixXd statics;
    std::vector<std::string> static_labels;
    int rigid = 0;
    if (!cb_dofs.empty()) {
      if (progress) progress(msg("craig-bampton: ", cb_dofs.size(), " constraint modes"));
      statics = constraint_modes(model, ops, red, red_eig, cb_dofs, where);
      for (const auto& b : cb_dofs) static_labels.push_back("constraint mode " + b.label);
      rigid = red.expected_rigid_modes;  // spanned by the constraint modes (modes/craig_bampton.hpp)
    } else {
      std::vector<int> nodes;
      for (const auto& name : set.residual_flexibility) nodes.push_back(interface_node(model, spec, name));
      if (progress) progress(msg("residual flexibility: ", 6 * nodes.size(), " attachment shapes"));
      statics = residual_flexibility_shapes(model, ops, conds, red, q_node, interface_unit_loads(model, nodes), Phi,
                                            where);
      for (const auto& name : set.residual_flexibility)
        for (int a = 0; a < 6; ++a) static_labels.push_back(msg("residual-flexibility shape ", name, " ", kDofNames[a]));
    }
    Eigen::MatrixXd B(Phi.rows(), n_normal + statics.cols());
    B << Phi, statics;
    {
      const auto products = ops.products();
      ritz = set.raw_basis ? raw_basis(*products, B, where) : orthogonalise_basis(*products, B, rigid, where);
      // Residual of each shape in the full model, ||K phi - omega^2 M_aug phi|| / ||K phi||: not 0 for static shapes.
      const Eigen::MatrixXd KP = products->K_times(ritz->Phi), MP = products->M_times(ritz->Phi);
      ritz_residual.resize(ritz->Phi.cols());
      for (int j = 0; j < ritz->Phi.cols(); ++j)
        ritz_residual(j) = (KP.col(j) - ritz->omega2(j) * MP.col(j)).norm() / std::max(KP.col(j).norm(), 1e-300);
    }
    // What the shapes are, for the modal file's description.
    std::string held;  // the set's own conditions, then the Craig-Bampton DOFs held
    for (const auto& r : d.boundary)
      if (r.condition != "free") held += (held.empty() ? "" : "; ") + r.interface + " " + r.condition;
    for (const auto& c : set.craig_bampton) {
      held += (held.empty() ? "" : "; ") + c.interface;
      for (int a : c.dofs) held += std::string(" ") + kDofNames[a];
      held += " held";
    }
    const std::string normal_text =
        msg(n_normal, " ", cb_dofs.empty() ? "free-interface" : "fixed-interface", " normal modes (",
            held.empty() ? "every interface free" : held, ") within the cut");
    const std::string static_text =
        cb_dofs.empty()
            ? msg(statics.cols(), " residual-flexibility (attachment) shapes of ",
                  set.residual_flexibility.size(), " interface(s) with the kept modes' part removed (MacNeal 1971, "
                  "Rubin 1975)", red.expected_rigid_modes > 0 ? ", inertia-relief flexibility" : "")
            : msg(statics.cols(), " static constraint modes (Craig & Bampton 1968)");
    if (set.raw_basis) {
      std::string list;
      for (size_t j = 0; j < ritz->column.size(); ++j) {
        const int c = ritz->column[j];
        list += msg(j ? "; " : "", j + 1, ": ",
                    c < n_normal ? msg(cb_dofs.empty() ? "free" : "fixed", "-interface mode ", c + 1)
                                 : static_labels[c - n_normal]);
      }
      d.attributes["basis"] = "raw";
      d.attributes["shapes"] = msg("raw basis of ", normal_text, " and ", static_text,
                                   ", each of unit modal mass, ordered by Rayleigh quotient (frequency_hz); shape ",
                                   list);
    } else {
      d.attributes["basis"] = "orthogonalised";
      d.attributes["shapes"] =
          msg(ritz->omega2.size(), " eigenvectors of the reduced eigenproblem on ", normal_text, " and ", static_text,
              rigid > 0 ? msg("; the ", rigid, " rigid motions they span dropped") : std::string());
    }
    Phi = ritz->Phi;
    sol.omega2 = ritz->omega2;
    rep.residual = ritz_residual;
    rep.notes.push_back(msg("mode set '", set.name, "': ", d.attributes["shapes"]));
  }
  rep.seconds_eigen = seconds_since(t0);
  rep.frequency_hz = sol.omega2.cwiseMax(0.0).cwiseSqrt() / kTwoPi;
  const int nm = static_cast<int>(sol.omega2.size());

  // Modal data: frequencies, integrals of the body alone, interfaces, damping.
  t0 = std::chrono::steady_clock::now();
  if (progress) progress(msg("modal integrals: ", nm, " modes"));
  d.units = spec.units;
  d.body = spec.body;
  d.mode_set = set.name;
  d.frequency_hz = rep.frequency_hz;
  // The distributed backend: element sums over every rank's own items of the
  // modes T X, or of the full-DOF shapes of a Ritz basis (rank 0 adds them).
  const bool summed = static_cast<bool>(backend);
  if (summed) {
    finish_modal_integrals(ModalIntegralSums::unpack(ritz ? backend.full_integrals(Phi, q_node)
                                                          : backend.integrals(red_eig.T, sol.modes, q_node),
                                                     nm),
                           d);
  } else {
    compute_modal_integrals(model, KM_of().K, KM_of().M, spec.mass, Phi, q_node, d);
  }
  for (const auto& i : spec.interfaces)
    d.interfaces.push_back(interface_record(model, Phi, interface_node(model, i), q_node, i.name, i.role));
  d.modal_damping = Eigen::MatrixXd::Zero(nm, nm);
  if (!set.damping.empty()) {
    if (set.damping.size() != 1 && static_cast<int>(set.damping.size()) < nm)
      throw InputError(msg(set.at, ": mode set '", set.name, "': ", set.damping.size(),
                           " damping ratios for ", nm, " modes; give one ratio or one per mode"));
    // 2 zeta_i w_i in the modes' own normalisation (Phi^T M_aug Phi = I).
    if (ritz) {
      d.modal_damping = ritz_damping(*ritz, std::vector<double>(set.damping.begin(), set.damping.begin() + (set.damping.size() == 1 ? 1 : nm)));
    } else {
      for (int i = 0; i < nm; ++i)
        d.modal_damping(i, i) = 2.0 * set.damping[set.damping.size() == 1 ? 0 : i] * std::sqrt(sol.omega2(i));
    }
  }
  rep.seconds_integrals = seconds_since(t0);

  // Geometric stiffness of the unit load cases (paper Sec. IV.C), loading
  // every interface the set does not fix completely.
  if (set.geometric_stiffness && nm > 0) {
    t0 = std::chrono::steady_clock::now();
    std::vector<LoadedInterface> loaded;
    for (const auto& i : spec.interfaces)
      for (const auto& r : d.boundary)
        if (r.interface == i.name && !(r.free_translations.empty() && r.free_rotations.empty()))
          loaded.push_back({i.name, interface_node(model, i)});
    GeometricStiffnessResult gs;
    try {
      // The distributed backend's operators for modes T X, or for the full-DOF shapes of a Ritz basis.
      gs = backend.load_cases
               ? compute_geometric_stiffness_cases(
                     model, ritz ? backend.full_load_cases(red.T, Phi) : backend.load_cases(red.T, sol.modes), red, nm,
                     q_node, loaded, sol.omega2(0), progress)
               : compute_geometric_stiffness_cases(model, KM_of(), red, Phi, q_node, loaded, sol.omega2(0), progress);
    } catch (const NumericalError& e) {
      throw NumericalError(msg(spec.path, ": mode set '", set.name, "': ", e.what()));
    }
    d.geometric_stiffness = std::move(gs.cases);
    d.geometric_stiffness_relief = gs.relief;
    rep.geometric_stiffness_cases = static_cast<int>(d.geometric_stiffness.size());
    rep.seconds_geometric_stiffness = seconds_since(t0);
  }

  // Checks: joint coupling (Eqs. 27-28), completeness, conditioning.
  const Eigen::MatrixXd R = fem::rigid_body_modes(model, model.nodes[q_node]);
  Eigen::MatrixXd body(nm, 6);  // [alpha h]: the body alone
  body << d.alpha, d.h;
  // NM x 6, augmented metric; from the integrals' Phi^T M R and the
  // augmentation's point masses when they were summed (no serial M).
  Eigen::MatrixXd coupled;
  if (summed) {
    coupled = body;
    for (const auto& pm : aug) coupled += Phi.middleRows(6 * pm.node, 6).transpose() * (pm.M * R.middleRows(6 * pm.node, 6));
  } else {
    coupled = Phi.transpose() * (Maug() * R);
  }
  const InterfaceSpec& qi = spec.inboard();
  std::vector<std::pair<std::string, Eigen::Matrix<double, 6, 1>>> dofs;
  auto add_dof = [&](const std::string& label, const Vec3& g, bool rot) {
    Eigen::Matrix<double, 6, 1> v = Eigen::Matrix<double, 6, 1>::Zero();
    (rot ? v.tail<3>() : v.head<3>()) = g.normalized();
    dofs.emplace_back(label, v);
  };
  const std::string jt = qi.joint.type;
  if (jt == "free" || jt == "unspecified")
    for (int a = 0; a < 3; ++a) add_dof(msg("translation ", "xyz"[a]), Vec3::Unit(a), false);
  if (jt == "free" || jt == "spherical" || jt == "unspecified")
    for (int a = 0; a < 3; ++a) add_dof(msg("rotation about ", "xyz"[a]), Vec3::Unit(a), true);
  if (jt == "revolute") add_dof("rotation about " + axis_text(qi.joint.axes[0]), qi.joint.axes[0], true);
  const Mat6 G0 = summed ? Mat6(rigid_elastic_mass(d).topLeftCorner<6, 6>()) : Mat6(R.transpose() * (KM_of().M * R));
  for (const auto& [label, v] : dofs) {
    JointCheck c;
    c.dof = label;
    const double scale = std::sqrt(std::max(v.dot(G0 * v), 1e-300));
    if (nm > 0) {
      c.body = (body * v).cwiseAbs().maxCoeff() / scale;
      c.coupled = (coupled * v).cwiseAbs().maxCoeff() / scale;
    }
    rep.joint_checks.push_back(c);
  }
  for (int a = 0; a < 3; ++a) {
    rep.completeness.mass(a) = nm ? d.alpha.col(a).squaredNorm() / d.mass : 0.0;
    rep.completeness.inertia(a) = nm ? d.h.col(a).squaredNorm() / d.I_q(a, a) : 0.0;
  }
  const Mat3 S = G0.block<3, 3>(0, 3);
  if (S.norm() > 1e-12 * std::sqrt(d.mass * d.I_q.trace()) && nm > 0) {
    const Mat3 sum = d.alpha.transpose() * d.h;
    rep.completeness.first_moment = (sum.cwiseProduct(S)).sum() / S.squaredNorm();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(rigid_elastic_mass(d), Eigen::EigenvaluesOnly);
  const double lmin = es.eigenvalues().minCoeff(), lmax = es.eigenvalues().maxCoeff();
  rep.rigid_elastic_condition = lmin > 0 ? lmax / lmin : std::numeric_limits<double>::infinity();
  if (!(lmin > 0))
    rep.warnings.push_back(msg("WARNING: mode set '", set.name,
                               "': the rigid-elastic mass block is singular (smallest eigenvalue ", lmin,
                               "); the modes span a rigid motion (likely a full set of constrained modes)"));
  check_joint_match(spec, set, rep);
  res.Phi = std::move(Phi);
  return res;
}

}  // namespace fmbd::modes
