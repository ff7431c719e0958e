#pragma once
// One mode set of a component: boundary conditions at the interfaces,
// augmentation masses at outboard interfaces, the eigen solution, the modal
// integrals, and the checks the user needs to judge the set (paper Sec. III).
#include <functional>
#include <string>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/eigensolver.hpp"
#include "fem/model.hpp"
#include "modes/basis_operators.hpp"
#include "modes/component_spec.hpp"
#include "modes/geometric_stiffness_cases.hpp"
#include "modes/modal_file.hpp"

namespace fmbd::modes {

/// Coupling of each inboard-joint DOF with the modes (paper Eqs. 27-28):
/// max_i |g . alpha_i| / sqrt(m) for a translation g, max_i |l . h_i| /
/// sqrt(l . I_q . l) for a rotation l. Zero when the modes satisfy the joint's
/// boundary condition. `coupled` uses the augmented mass (outboard bodies
/// included), which vanishes for correctly augmented sets (paper Eq. 34).
struct JointCheck {
  std::string dof;     ///< e.g. "translation x", "rotation about (0, 0, 1)"
  double body = 0;     ///< body alone
  double coupled = 0;  ///< with the augmentation masses
};

/// Hughes' completeness identities: sums over the elastic modes of the modal
/// momentum coefficients against the rigid mass, first moment and inertia
/// (each ratio tends to 1 as the set grows for modes constrained at q).
struct Completeness {
  Vec3 mass = Vec3::Zero();     ///< sum_i (alpha_i . e_a)^2 / m
  Vec3 inertia = Vec3::Zero();  ///< sum_i (h_i . e_a)^2 / I_q,aa
  double first_moment = 0;      ///< <sum_i alpha_i h_i^T, S> / <S, S>, S = T^T M R (0 when S = 0)
};

struct ModeSetReport {
  std::string name;
  Eigen::VectorXd frequency_hz;
  Eigen::VectorXd rigid_frequency_hz;
  int expected_rigid = 0;
  Eigen::VectorXd residual;
  std::vector<JointCheck> joint_checks;
  Completeness completeness;
  double rigid_elastic_condition = 0;  ///< condition number of rigid_elastic_mass()
  std::vector<std::string> warnings;
  std::vector<std::string> notes;
  int num_dofs = 0, num_reduced = 0;
  double seconds_eigen = 0, seconds_integrals = 0;
  int geometric_stiffness_cases = 0;       ///< unit load cases written (0 when the set skips them)
  double seconds_geometric_stiffness = 0;  ///< their static solve, K_G assemblies and projections
};

struct ModeSetResult {
  ModalData data;
  ModeSetReport report;
  /// The retained shapes over every FE DOF [6 NN, NM] (node n: rows 6n..6n+5),
  /// rigid-link dependents recovered by the constraint transformation: what
  /// the view files and exports show (modes/mode_views.hpp).
  Eigen::MatrixXd Phi;
};

/// Resolves an interface's node (a one-node Physical group or a node id).
int interface_node(const fem::Model& model, const InterfaceSpec& i);
/// The node of the spec's interface `name` (the parser checked that it exists).
int interface_node(const fem::Model& model, const ComponentSpec& spec, const std::string& name);

/// A backend that assembles the pencil itself (fem/slepc/slepc_eigensolver.hpp):
/// `solve` gets the set's elimination map T, the extra (augmentation) masses
/// and the request, and returns the solution (rigid eigenvalues refined);
/// `integrals`, for the modes T X of the last solve (X: n_r x NM), the modal
/// integrals' element sums over every item (ModalIntegralSums::pack, summed).
/// With it, compute_mode_set forms no serial K or M (nor T^T K T, T^T M T)
/// for any set: the Craig-Bampton and residual-flexibility bases come from
/// `basis` (products with the full K and M_aug, static factors of their
/// reductions), their integrals from `full_integrals` and their geometric
/// stiffness from `full_load_cases`, all across the ranks. Empty:
/// fem::solve_eigen (CHOLMOD) on the serial matrices.
struct EigenBackend {
  std::function<fem::EigenSolution(const fem::SparseMatrix& T, const std::vector<fem::PointMass>& extra_masses,
                                   const fem::EigenRequest& req)>
      solve;
  std::function<std::vector<double>(const fem::SparseMatrix& T, const Eigen::MatrixXd& X, int q_node)> integrals;
  /// The geometric-stiffness load cases' operators for the modes T X of a set
  /// without Ritz shapes (empty: the serial ones on the assembled K and M).
  std::function<LoadCaseOperators(const fem::SparseMatrix& T, const Eigen::MatrixXd& X)> load_cases;
  /// The static shapes' and Ritz reduction's operators for a set with these
  /// augmentation masses (in M_aug only).
  std::function<BasisOperators(const std::vector<fem::PointMass>& extra_masses)> basis;
  /// `integrals` for full-DOF shapes Phi (num_dofs x NM): a Ritz basis.
  std::function<std::vector<double>(const Eigen::MatrixXd& Phi, int q_node)> full_integrals;
  /// `load_cases` for full-DOF shapes Phi, the static solves in T's reduction.
  std::function<LoadCaseOperators(const fem::SparseMatrix& T, const Eigen::MatrixXd& Phi)> full_load_cases;
  explicit operator bool() const { return static_cast<bool>(solve); }
};

/// Computes the set. K and M are the body's own assembled matrices.
ModeSetResult compute_mode_set(const ComponentSpec& spec, const fem::Model& model, const fem::SystemMatrices& KM,
                               const ModeSetSpec& set, const std::function<void(const std::string&)>& progress = {},
                               const EigenBackend& backend = {});

/// The same with the matrices assembled only when asked for (`KM` is called
/// at most where the set needs them: always without a backend).
ModeSetResult compute_mode_set(const ComponentSpec& spec, const fem::Model& model,
                               const std::function<const fem::SystemMatrices&()>& KM, const ModeSetSpec& set,
                               const std::function<void(const std::string&)>& progress, const EigenBackend& backend);

}  // namespace fmbd::modes
