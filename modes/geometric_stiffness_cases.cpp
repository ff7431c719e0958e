// Unit load cases of the modal geometric stiffness; the math is in
// modes/geometric_stiffness_cases.hpp.
#include "modes/geometric_stiffness_cases.hpp"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "core/errors.hpp"
#include "fem/assembly.hpp"
#include "fem/cholmod_static_factor.hpp"
#include "fem/geometric_stiffness.hpp"
#include "fem/linear_field.hpp"
#include "modes/modal_layout.hpp"
#include "core/so3.hpp"

namespace fmbd::modes {

using core::skew;
namespace {

using Kind = GeometricStiffnessCase::Kind;

constexpr int kMaxRefinementSteps = 30;
constexpr int kProgressDofs = 10000;       // larger models report each case
constexpr double kReliefRoundoff = 1e-12;  // |f_r| / |f| below this: the load was relieved to round-off

// A load case: its record, and either a linear body force b0 + G rho or a unit
// nodal load at DOF `dof`.
struct LoadCase {
  GeometricStiffnessCase c;
  Vec3 b0 = Vec3::Zero();
  Mat3 G = Mat3::Zero();
  int dof = -1;
};


LoadCase make_case(Kind kind, int a, int b = 0, const std::string& interface = "") {
  LoadCase lc;
  lc.c.kind = kind;
  lc.c.a = a;
  lc.c.b = kind == Kind::AngularVelocityProduct ? b : 0;
  lc.c.interface = interface;
  lc.c.name = layout::case_name(lc.c);
  return lc;
}

std::vector<LoadCase> load_cases(const fem::Model& model, const std::vector<LoadedInterface>& interfaces) {
  std::vector<LoadCase> cases;
  const Mat3 I = Mat3::Identity();
  for (const auto& [a, b] : {std::pair{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}}) {
    LoadCase lc = make_case(Kind::AngularVelocityProduct, a, b);
    // -d[w x (w x rho)]/d(w_a w_b): rho - e_a rho_a (a = b), -(e_a rho_b + e_b
    // rho_a).
    lc.G = a == b ? Mat3(I - I.col(a) * I.col(a).transpose())
                  : Mat3(-(I.col(a) * I.col(b).transpose() + I.col(b) * I.col(a).transpose()));
    cases.push_back(lc);
  }
  for (int a = 0; a < 3; ++a) {
    LoadCase lc = make_case(Kind::AngularAcceleration, a);
    lc.G = -skew(I.col(a));  // -(e_a x rho)
    cases.push_back(lc);
  }
  for (int a = 0; a < 3; ++a) {
    LoadCase lc = make_case(Kind::LinearAcceleration, a);
    lc.b0 = -I.col(a);
    cases.push_back(lc);
  }
  for (const LoadedInterface& li : interfaces) {
    FMBD_CHECK(li.node >= 0 && li.node < model.num_nodes(), li.name);
    for (int a = 0; a < 6; ++a) {  // forces along x, y, z, then moments about them
      LoadCase lc = make_case(a < 3 ? Kind::InterfaceForce : Kind::InterfaceMoment, a % 3, 0, li.name);
      lc.dof = fem::kDofsPerNode * li.node + a;
      cases.push_back(lc);
    }
  }
  return cases;
}

std::string relief_text(int k) {
  if (k == 0) return "none (the set's boundary conditions fix every rigid motion)";
  return msg("inertia relief of ", k, " rigid motion", k > 1 ? "s" : "",
             " left free by the set's boundary conditions, by the body's own mass: f - M R (R^T M R)^-1 R^T f",
             k == 6 ? " (free-free)" : "");
}

}  // namespace

AdmittedRigid admitted_rigid_modes(const fem::Model& model, const fem::Reduction& red, int q_node,
                                   const std::string& where) {
  AdmittedRigid out;
  const int k = red.expected_rigid_modes;
  if (k == 0) return out;
  const Eigen::MatrixXd R = fem::rigid_body_modes(model, model.nodes[q_node]);
  const fem::SparseMatrix TtT = red.T.transpose() * red.T;
  Eigen::SimplicialLDLT<fem::SparseMatrix> ldlt(TtT);
  FMBD_CHECK(ldlt.info() == Eigen::Success, "the reduction T has dependent columns");
  const Eigen::MatrixXd X = ldlt.solve(Eigen::MatrixXd(red.T.transpose() * R));
  const Eigen::MatrixXd E = R - red.T * X;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(E.transpose() * E, R.transpose() * R);
  const Eigen::VectorXd mu = es.eigenvalues();  // ascending
  if (!(std::abs(mu(k - 1)) < kRigidTolerance) || (k < 6 && !(mu(k) > kRigidTolerance)))
    throw NumericalError(msg(
        where, ": the boundary conditions leave ", k,
        " rigid motions free, but the rigid modes about q that the reduction admits do not match (misfit eigenvalues ",
        mu.transpose(),
        "). Likely cause: rigid links or conditions whose free directions are nearly, not exactly, aligned"));
  const Eigen::MatrixXd C = es.eigenvectors().leftCols(k);
  out.full = R * C;
  out.reduced = X * C;
  out.C = C;
  return out;
}

LoadCaseOperators serial_load_case_operators(const fem::Model& model, const fem::SystemMatrices& KM,
                                             const fem::Reduction& red, const Eigen::MatrixXd& Phi) {
  LoadCaseOperators ops;
  ops.mass_times_fields = [&model, &KM](const Vec3& x_q, const std::vector<fem::LinearField>& fields) {
    Eigen::MatrixXd out(model.num_dofs(), fields.size());
    for (size_t f = 0; f < fields.size(); ++f) out.col(f) = KM.M * fem::linear_field_dofs(model, x_q, fields[f]);
    return out;
  };
  ops.factor = [&model, &KM, &red](double sigma) { return fem::cholmod_static_factor(model, KM.K, &KM.M, red, sigma); };
  ops.project = [&model, &red, &Phi](const Eigen::MatrixXd& U) {
    std::vector<Eigen::MatrixXd> out;
    // Only the DOFs K_G touches (the translations, for flat shells) enter;
    // the rows of Phi they select are the same for most cases.
    std::vector<int> Phi_active_rows;
    Eigen::MatrixXd Phi_active;
    bool have_active = false;
    for (int c = 0; c < U.cols(); ++c) {
      const Eigen::VectorXd u = red.T * U.col(c);
      const fem::SparseMatrix KG = fem::assemble_geometric_stiffness(model, u);
      std::vector<int> active;
      for (int j = 0; j < KG.outerSize(); ++j)
        if (KG.outerIndexPtr()[j + 1] > KG.outerIndexPtr()[j]) active.push_back(j);
      if (!have_active || active != Phi_active_rows) {
        Phi_active_rows = active;
        Phi_active = Phi(active, Eigen::all);
        have_active = true;
      }
      const Eigen::MatrixXd Y = Eigen::MatrixXd(KG * Phi)(active, Eigen::all);
      out.push_back(Phi_active.transpose() * Y);
    }
    return out;
  };
  return ops;
}

GeometricStiffnessResult compute_geometric_stiffness_cases(const fem::Model& model, const fem::SystemMatrices& KM,
                                                           const fem::Reduction& red, const Eigen::MatrixXd& Phi,
                                                           int q_node, const std::vector<LoadedInterface>& interfaces,
                                                           double omega2_first,
                                                           const std::function<void(const std::string&)>& progress) {
  FMBD_CHECK(Phi.rows() == model.num_dofs());
  return compute_geometric_stiffness_cases(model, serial_load_case_operators(model, KM, red, Phi), red,
                                           static_cast<int>(Phi.cols()), q_node, interfaces, omega2_first, progress);
}

GeometricStiffnessResult compute_geometric_stiffness_cases(const fem::Model& model, const LoadCaseOperators& ops,
                                                           const fem::Reduction& red, int nm, int q_node,
                                                           const std::vector<LoadedInterface>& interfaces,
                                                           double omega2_first,
                                                           const std::function<void(const std::string&)>& progress) {
  GeometricStiffnessResult res;
  if (nm == 0) return res;
  const std::string where = "geometric stiffness";
  const Vec3& x_q = model.nodes[q_node];
  std::vector<LoadCase> cases = load_cases(model, interfaces);
  const int nc = static_cast<int>(cases.size());
  const int k = red.expected_rigid_modes;
  res.rigid_relieved = k;
  res.relief = relief_text(k);
  if (progress)
    progress(msg("geometric stiffness: ", nc, " unit load cases, ", k == 0 ? "no" : std::to_string(k), " rigid motion",
                 k == 1 ? "" : "s", " relieved"));

  // Loads on the full DOFs, relieved.
  // The body forces' M d_b and, where rigid motions are free, M R of the six
  // rigid modes about q (linear fields too, fem/linear_field.hpp), in one pass.
  std::vector<fem::LinearField> fields;
  for (const LoadCase& lc : cases)
    if (lc.dof < 0) fields.push_back({lc.b0, lc.G});
  const int nb = static_cast<int>(fields.size());
  const AdmittedRigid rigid = admitted_rigid_modes(model, red, q_node, where);
  if (k > 0)
    for (int a = 0; a < 6; ++a)
      fields.push_back(a < 3 ? fem::LinearField{Vec3::Unit(a), Mat3::Zero()}
                             : fem::LinearField{Vec3::Zero(), skew(Vec3::Unit(a - 3))});
  const Eigen::MatrixXd MD = ops.mass_times_fields(x_q, fields);
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(model.num_dofs(), nc);
  for (int c = 0, b = 0; c < nc; ++c) {
    if (cases[c].dof >= 0)
      F(cases[c].dof, c) = 1.0;
    else
      F.col(c) = MD.col(b++);
  }
  if (k > 0) {
    const Eigen::MatrixXd MR = MD.middleCols(nb, 6) * rigid.C;
    const Eigen::MatrixXd RtMR = rigid.full.transpose() * MR;
    Eigen::MatrixXd Fr = F - MR * RtMR.ldlt().solve(rigid.full.transpose() * F);
    Eigen::MatrixXd W = rigid.full;
    for (int j = 0; j < k; ++j) W.col(j).normalize();
    for (int c = 0; c < nc; ++c) {
      const double scale = F.col(c).norm();
      const double off = (W.transpose() * Fr.col(c)).norm();
      // A rigid field (the accelerations) is relieved exactly: what is left is
      // round-off.
      if (Fr.col(c).norm() <= kReliefRoundoff * scale) Fr.col(c).setZero();
      if (scale > 0 && !(off <= kGeometricStiffnessRelief * scale))
        throw NumericalError(msg(where, ": load case ", cases[c].c.name, ": the relieved load is not orthogonal to ",
                                 "the free rigid motions (|R^T f_r| / |f| = ", off / scale, ", accepted ",
                                 kGeometricStiffnessRelief,
                                 "). Likely cause: an ill-conditioned rigid mass R^T M R (a body of nearly zero mass "
                                 "or inertia about a free axis)"));
    }
    F = Fr;
  }

  // One factor of K_r (+ sigma M_r where rigid motions are free).
  const double sigma = k > 0 ? kGeometricStiffnessShift * omega2_first : 0.0;
  FMBD_CHECK(k == 0 || sigma > 0, "omega_1^2 = ", omega2_first);
  fem::StaticFactor factored = ops.factor(sigma);
  if (!factored.solver)
    throw NumericalError(msg(where, ": the ", k > 0 ? "shifted " : "",
                             "constrained stiffness is singular or indefinite; the factorisation failed ",
                             factored.failure, ". Likely cause: a mechanism beyond the rigid motions the set leaves free"));
  fem::StaticSolver& factor = *factored.solver;

  Eigen::MatrixXd B = red.T.transpose() * F;
  if (k > 0) {
    // Exactly R_r^T B = 0; remove the round-off left by the relief, which the
    // iteration below could not reduce (it lies in the null space of K_r).
    const Eigen::MatrixXd RtR = rigid.reduced.transpose() * rigid.reduced;
    B -= rigid.reduced * RtR.ldlt().solve(rigid.reduced.transpose() * B);
  }
  Eigen::VectorXd b_norm(nc);
  for (int c = 0; c < nc; ++c) b_norm(c) = B.col(c).norm();
  const double K_norm = factor.K_norm1();  // ||K_r||_1 (= ||K_r||_inf), the scale of the backward error
  const Eigen::MatrixXd MrRr = k > 0 ? factor.M_times(rigid.reduced) : Eigen::MatrixXd();
  const Eigen::MatrixXd RrMRr = k > 0 ? Eigen::MatrixXd(rigid.reduced.transpose() * MrRr) : Eigen::MatrixXd();
  auto remove_rigid = [&](Eigen::MatrixXd& U) {
    if (k > 0) U -= rigid.reduced * RrMRr.ldlt().solve(MrRr.transpose() * U);
  };
  // Worst relative residual ||b - K u|| / ||b|| (drives the refinement) and
  // worst normwise backward error ||b - K u|| / (||K|| ||u|| + ||b||) (judges
  // the result: round-off of an ill-conditioned K_r leaves the first large).
  struct Residuals {
    double relative = 0, backward = 0;
  };
  auto residuals = [&](const Eigen::MatrixXd& U, Eigen::MatrixXd& Rm) {
    Rm = B - factor.K_times(U);
    Residuals r;
    for (int c = 0; c < nc; ++c) {
      if (b_norm(c) == 0) continue;
      const double rc = Rm.col(c).norm();
      r.relative = std::max(r.relative, rc / b_norm(c));
      r.backward = std::max(r.backward, rc / (K_norm * U.col(c).norm() + b_norm(c)));
    }
    return r;
  };
  Eigen::MatrixXd U = factor.solve(B);
  remove_rigid(U);
  Eigen::MatrixXd Rm;
  Residuals r = residuals(U, Rm);
  int steps = 0;
  while (r.relative > 1e-14 && steps < kMaxRefinementSteps) {
    Eigen::MatrixXd next_U = U + factor.solve(Rm);
    remove_rigid(next_U);
    Eigen::MatrixXd next_Rm;
    const Residuals next = residuals(next_U, next_Rm);
    if (!(next.relative < 0.5 * r.relative)) break;  // converged to round-off
    U = std::move(next_U);
    Rm = std::move(next_Rm);
    r = next;
    ++steps;
  }
  factored.solver.reset();  // the distributed factor's ranks move on to the projections
  const double residual = r.backward;
  res.max_residual = residual;
  res.refinement_steps = steps;
  if (!(residual <= kGeometricStiffnessResidual))
    throw NumericalError(msg(where,
                             ": the static solve of the unit load cases did not converge (worst backward error ||b - K "
                             "u|| / (||K|| ||u|| + ||b||) = ",
                             residual, " after ", steps, " refinement steps, accepted ", kGeometricStiffnessResidual,
                             "). Likely cause: ",
                             k > 0 ? "a mechanism beyond the rigid motions the set leaves free (the shifted factor "
                                     "hides it), or an ill-conditioned stiffness"
                                   : "an ill-conditioned stiffness (near-mechanism)"));

  // Project the geometric stiffness of each solution on the modes.
  std::vector<int> loaded_cases;
  for (int c = 0; c < nc; ++c)
    if (b_norm(c) != 0) loaded_cases.push_back(c);
  if (progress && model.num_dofs() >= kProgressDofs)
    progress(msg("geometric stiffness: projecting K_G of ", loaded_cases.size(), " loaded cases on ", nm, " modes"));
  const std::vector<Eigen::MatrixXd> projected = ops.project(U(Eigen::all, loaded_cases));
  FMBD_CHECK(projected.size() == loaded_cases.size());
  for (int c = 0, j = 0; c < nc; ++c) {
    GeometricStiffnessCase out = cases[c].c;
    if (b_norm(c) == 0) {
      out.K = Eigen::MatrixXd::Zero(nm, nm);  // e.g. a force at a pinned node
    } else {
      const Eigen::MatrixXd& Kc = projected[j++];
      out.K = 0.5 * (Kc + Kc.transpose());
    }
    res.cases.push_back(std::move(out));
  }
  return res;
}

}  // namespace fmbd::modes
