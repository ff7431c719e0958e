#pragma once
// The unit load cases of /geometric_stiffness (modes/modal_file.hpp,
// GeometricStiffnessCase; paper Sec. IV.C) for one mode set: for each case c
// a static solution u_c of the body alone under the unit load, and
//   K_c = Phi^T K_G(u_c) Phi   (symmetrised; fem/geometric_stiffness.hpp),
// so that a body whose load factors are lambda_c has the modal stiffness
// K + sum_c lambda_c K_c.
//
// Cases, in this order (names as in modal_file.hpp):
//   omega_xx omega_yy omega_zz omega_xy omega_yz omega_xz, alpha_x..z,
//   accel_x..z, then for each loaded interface <name>:force_x..z and
//   <name>:moment_x..z. Interfaces are loaded unless the set fixes their node
//   completely (a load there goes straight into the support).
//
// Inertial loads. Each inertial case is a body force per unit mass linear in
// rho = x - x_q: b(rho) = b_0 + G rho (modal_file.hpp lists b for each). Its
// nodal DOF vector d_b has translations b(rho_n) and rotations the field's
// rigid rotation, the axial vector of (G - G^T)/2; the load is f = M d_b with
// M the body's own FE mass (concentrated masses of the model included, the
// set's augmentation not: it stands for other bodies). For a rigid field (the
// accelerations) M d_b is the exact consistent inertia load, rotary inertia
// included; for the strain-like angular-velocity fields it is exact for
// translations and converges with the mesh for the section rotations.
//
// Boundary conditions and relief. The solve uses the set's own conditions
// (fem/constraints.hpp). Where they leave rigid motions free (free sets: 6;
// pinned: the rotation about the pin axis; Reduction::expected_rigid_modes),
// the admitted rigid modes R (those of fem::rigid_body_modes about q that lie
// in the range of the reduction) relieve each load by the body's own inertia,
//   f_r = f - M R (R^T M R)^-1 R^T f,
// which is what the body's rigid acceleration under f does (d'Alembert), so
// R^T f_r = 0 and K_r u = T^T f_r has solutions. A particular one comes from
// the shifted factor K_r + sigma M_r (sigma = kGeometricStiffnessShift *
// omega_1^2) and iterative refinement u <- u + (K_r + sigma M_r)^-1 (b - K_r
// u), whose error shrinks by sigma / (omega_k^2 + sigma) per step in each
// elastic mode k; rigid components are projected out (they carry no strain).
// Because the acceleration fields are rigid, their relieved loads vanish
// exactly (a free-free body is not stressed by accelerating as a whole): a
// relieved load below 1e-12 of the load is round-off and taken as zero. One
// factorisation serves every case.
//
// Errors: NumericalError when the factorisation fails (a mechanism beyond the
// expected rigid motions), the admitted rigid modes do not match the
// reduction's count, the relieved load is not orthogonal to them, or the
// static residual stays above kGeometricStiffnessResidual.
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "fem/assembly.hpp"
#include "fem/constraints.hpp"
#include "fem/linear_field.hpp"
#include "fem/static_solver.hpp"
#include "fem/model.hpp"
#include "modes/modal_file.hpp"

namespace fmbd::modes {

/// sigma / omega_1^2 of the shifted factor for sets with free rigid motions.
inline constexpr double kGeometricStiffnessShift = 1e-2;
/// Largest accepted normwise backward error ||b - K_r u|| / (||K_r|| ||u|| +
/// ||b||) of a load case's static solve (a mechanism or severe
/// ill-conditioning).
inline constexpr double kGeometricStiffnessResidual = 1e-10;
/// Largest accepted ||R^T f_r|| / (||R|| ||f||) of a relieved load (columns of
/// R normalised).
inline constexpr double kGeometricStiffnessRelief = 1e-9;

/// Generalized eigenvalue of the reduction's misfit below which a rigid mode
/// counts as admitted by it.
inline constexpr double kRigidTolerance = 1e-12;

/// The k = red.expected_rigid_modes rigid motions about q that the reduction
/// admits, R_full = T R_red exactly. With X the least-squares reduced
/// coordinates of the six rigid modes R (T^T T X = T^T R), a combination R c
/// is admitted when its misfit (R - T X) c vanishes: the generalized
/// eigenvectors of (E^T E, R^T R) with eigenvalue ~0. Empty for k = 0; throws
/// NumericalError (starting with `where`) when the misfits do not separate.
struct AdmittedRigid {
  Eigen::MatrixXd full;     ///< num_dofs x k
  Eigen::MatrixXd reduced;  ///< num_reduced x k
  Eigen::MatrixXd C;        ///< 6 x k: full = R C with R = fem::rigid_body_modes about q
};
AdmittedRigid admitted_rigid_modes(const fem::Model& model, const fem::Reduction& red, int q_node,
                                   const std::string& where);

/// An interface loaded by the force and moment cases.
struct LoadedInterface {
  std::string name;  ///< interface name (the case names' prefix)
  int node = -1;     ///< node index
};

struct GeometricStiffnessResult {
  std::vector<GeometricStiffnessCase> cases;  ///< in the order above
  std::string relief;                         ///< for ModalData::geometric_stiffness_relief
  int rigid_relieved = 0;                     ///< rigid motions relieved (0..6)
  double max_residual = 0;                    ///< worst backward error of the static solves
  int refinement_steps = 0;                   ///< iterative refinement steps taken
};

/// What the cases need of the body's matrices, so that the same steps run on
/// the assembled K and M (serial_load_case_operators: CHOLMOD) or across the
/// ranks of the distributed backend (genmodes --backend slepc: each rank's
/// element masses and K_G, a MUMPS factor of the PETSc K_r; fem/slepc).
struct LoadCaseOperators {
  /// M d_f for each linear field f about x_q (fem/linear_field.hpp), the
  /// body's own M: num_dofs x fields.
  std::function<Eigen::MatrixXd(const Vec3& x_q, const std::vector<fem::LinearField>& fields)> mass_times_fields;
  /// K_r + sigma M_r factorised (the set's reduction).
  std::function<fem::StaticFactor(double sigma)> factor;
  /// Phi^T K_G(T u_c) Phi (NM x NM, not symmetrised) for each column u_c of
  /// U (reduced coordinates).
  std::function<std::vector<Eigen::MatrixXd>(const Eigen::MatrixXd& U)> project;
};

/// The operators on the assembled K and M, for full-DOF modes Phi; they
/// refer to their arguments, which must outlive them.
LoadCaseOperators serial_load_case_operators(const fem::Model& model, const fem::SystemMatrices& KM,
                                             const fem::Reduction& red, const Eigen::MatrixXd& Phi);

/// The same cases with given operators, for NM modes.
GeometricStiffnessResult compute_geometric_stiffness_cases(
    const fem::Model& model, const LoadCaseOperators& ops, const fem::Reduction& red, int nm, int q_node,
    const std::vector<LoadedInterface>& interfaces, double omega2_first,
    const std::function<void(const std::string&)>& progress = {});

/// Computes every case for one set. `KM`: the body's own K and M (no
/// augmentation); `red`: the set's reduction; `Phi`: full-DOF modes
/// (num_dofs x NM); `q_node`: the inboard node; `omega2_first`: the set's
/// lowest elastic eigenvalue (rad^2/s^2, sets the shift). NM = 0 gives no
/// cases. `progress` receives a line per case for large models.
GeometricStiffnessResult compute_geometric_stiffness_cases(
    const fem::Model& model, const fem::SystemMatrices& KM, const fem::Reduction& red, const Eigen::MatrixXd& Phi,
    int q_node, const std::vector<LoadedInterface>& interfaces, double omega2_first,
    const std::function<void(const std::string&)>& progress = {});

}  // namespace fmbd::modes
