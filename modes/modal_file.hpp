#pragma once
// The modal file (../shared/spec/modal-file.md): the data passed from the FE
// stage to the multibody stage, and the project's single reader and writer.
// Symbols follow the paper (Eqs. 12-21); integrals are of phi_i itself, about
// the inboard node q (the body frame origin).
//
// In the file every matrix is float64 and row-major (the last index varies
// fastest), whatever Eigen's storage order: `M` is /first/M [NM,3,3] with
// element (i,r,c) = M[i](r,c); `Y[i][k]` is /first/Y [NM,NM,3]; `P[i][k]` is
// /second/P [NM,NM,3,3]; `mesh_shapes[i]` is row i of /mesh/shapes [NM,NN,6].
// Interfaces and boundary records are read back in the order written.
//
// For NM = 0 (rigid body only) the per-mode matrices may be left empty (0x0).
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fmbd::modes {

inline constexpr const char* kModalFormat = "fmbd-modal";  ///< root attribute `format`
inline constexpr int kModalVersion = 1;                     ///< root attribute `version`
/// modal_mass, modal_stiffness and I_q must satisfy
/// max|A - A^T| <= kSymmetryTolerance * max|A|.
inline constexpr double kSymmetryTolerance = 1e-9;

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Interface {
  std::string name;              ///< group name under /interfaces: non-empty, no '/'
  std::string role;              ///< attribute role: "inboard" (exactly one) or "outboard"
  long node = 0;                 ///< FE node id (scalar int64 dataset `node`)
  Vec3 position = Vec3::Zero();  ///< undeformed position from q
  MatrixXd phi;                  ///< [NM,3] translation of each mode at the node
  MatrixXd phi_rot;              ///< [NM,3] small rotation of each mode at the node
};

/// What was used to generate the set, per interface: group
/// /boundary/<interface> with attributes `condition` (string) and `augmented`
/// (int 0/1), datasets `free_rotations` [k,3], `free_translations` [k,3] and
/// `augmentation` [6,6].
struct BoundaryRecord {
  std::string interface;              ///< name of an entry of ModalData::interfaces
  std::string condition;              ///< "fixed", "pinned", "free" or "general" (the free axes below)
  std::vector<Vec3> free_rotations;   ///< pin axes, body axes
  std::vector<Vec3> free_translations;
  bool augmented = false;
  /// 6x6 rigid mass matrix of the augmentation about the node, DOF order
  /// (ux, uy, uz, rx, ry, rz) in body axes; zero when not augmented.
  Eigen::Matrix<double, 6, 6> augmentation = Eigen::Matrix<double, 6, 6>::Zero();
};

/// One unit load case of the optional group /geometric_stiffness (paper Sec.
/// IV.C and its refs. 6 and 17): K = Phi^T K_G(sigma_c) Phi [NM,NM], symmetric,
/// with sigma_c the static stress field of the body alone under the unit load
/// (the set's boundary conditions; the rigid motions they leave free relieved by
/// the body's own inertia). A body whose load factors are lambda_c has the
/// modal stiffness  K + sum_c lambda_c K_c. The unit loads, in body axes, with
/// rho the undeformed position from q (d'Alembert: the inertial cases are the
/// body forces per unit mass of a unit value of the factor):
///   AngularVelocityProduct (a, b), a <= b, factor w_a w_b:
///       body force -d[w x (w x rho)]/d(w_a w_b): rho - e_a rho_a (a = b),
///       -(e_a rho_b + e_b rho_a) (a != b); names omega_xx omega_yy omega_zz
///       omega_xy omega_yz omega_xz
///   AngularAcceleration a, factor wdot_a: body force -(e_a x rho); alpha_x ..
///   LinearAcceleration a, factor (a_q - g)_a, the acceleration of the frame
///       origin minus gravity: body force -e_a; accel_x ..
///   InterfaceForce a at node `interface`: a unit force e_a applied to the
///       body there, factor the force on the body; <interface>:force_x ..
///   InterfaceMoment a: a unit moment about e_a; <interface>:moment_x ..
/// In the file: one dataset /geometric_stiffness/<name> [NM,NM] per case with
/// string attributes `kind` ("angular_velocity_product", "angular_acceleration",
/// "linear_acceleration", "interface_force", "interface_moment"), `axes` ("x"
/// or "xy") and, for interface cases, `interface`; the group's string attribute
/// `load_cases` lists the names in order, comma-separated; `relief` says how
/// the free rigid motions were relieved.
/// The group is optional (format version 1 either way): a file without it is
/// valid, and a body without it has no stiffening terms. The reader checks
/// that every dataset of the group is listed in `load_cases` and every listed
/// name is present, the shape [NM,NM], finiteness, symmetry to
/// kSymmetryTolerance, that `kind` is one of the five texts, `axes` fits the
/// kind, `interface` names an entry of /interfaces, and that the name is the
/// one the attributes give (omega_xz for kind angular_velocity_product, axes
/// xz, ...). Computed by modes/geometric_stiffness_cases.hpp.
struct GeometricStiffnessCase {
  enum class Kind { AngularVelocityProduct, AngularAcceleration, LinearAcceleration, InterfaceForce, InterfaceMoment };
  std::string name;       ///< dataset name (see above)
  Kind kind = Kind::LinearAcceleration;
  int a = 0, b = 0;       ///< axes 0..2 (b only for products, a <= b)
  std::string interface;  ///< interface cases: the node's interface name
  MatrixXd K;             ///< [NM,NM]
};

struct ModalData {
  // root attributes
  std::string format = kModalFormat;
  int version = kModalVersion;
  std::string units;               ///< the reader exposes it; mixing units is the caller's check
  std::string body;
  std::string mode_set;
  std::string generator;
  std::string source_sha256;

  // /rigid
  double mass = 0;                 ///< m, body alone
  Vec3 r_qc = Vec3::Zero();        ///< (18)
  Mat3 I_q = Mat3::Zero();         ///< I_qR (13)

  // /modes
  VectorXd frequency_hz;           ///< [NM]
  MatrixXd modal_mass;             ///< [NM,NM] mu_ik (17)
  MatrixXd modal_stiffness;        ///< [NM,NM]
  MatrixXd modal_damping;          ///< [NM,NM]

  // /zeroth
  MatrixXd alpha;                  ///< [NM,3] (19)
  MatrixXd h;                      ///< [NM,3] (20)

  // /first, /second
  std::vector<Mat3> M;             ///< [NM] of 3x3, M_i (14)
  std::vector<std::vector<Vec3>> Y;   ///< [NM][NM] Y_ik (21)
  std::vector<std::vector<Mat3>> P;   ///< [NM][NM] P_ik (16)
  /// Attribute `includes_rotary_terms` (int 0/1) on /first and /second:
  /// whether section and shell rotary terms are in M, Y and P.
  bool first_includes_rotary = false;
  bool second_includes_rotary = false;

  std::vector<Interface> interfaces;
  std::vector<BoundaryRecord> boundary;

  // optional /geometric_stiffness (empty when absent)
  std::vector<GeometricStiffnessCase> geometric_stiffness;
  std::string geometric_stiffness_relief;  ///< group attribute `relief`

  // optional /mesh
  MatrixXd mesh_nodes;                   ///< [NN,3], empty when absent
  std::vector<MatrixXd> mesh_shapes;     ///< [NM] of [NN,6], columns (ux, uy, uz, rx, ry, rz); empty when absent

  /// Any further string attributes recorded at the root (e.g. options used);
  /// names must differ from the seven above. Craig-Bampton and
  /// residual-flexibility sets (modes/ritz_basis.hpp) write `basis`
  /// ("orthogonalised": eigenvectors of the reduced eigenproblem, modal
  /// stiffness diag((2 pi f)^2); "raw": the basis as built, each shape of unit
  /// modal mass, modal_stiffness full and positive semi-definite with diagonal
  /// (2 pi f)^2, f the shapes' Rayleigh quotients) and `shapes`, which says
  /// which shapes are which. Without `basis` the shapes are normal modes.
  std::map<std::string, std::string> attributes;

  int num_modes() const { return static_cast<int>(frequency_hz.size()); }
  const Interface& interface(const std::string& name) const;  ///< throws InputError
  const Interface& inboard() const;
};

/// Validates `data` (validate_modal_data), then writes `path` atomically: to
/// "<path>.tmp-<pid>" in the same folder, flushed, closed and synced, then
/// renamed. Throws InputError naming the path when the data are invalid or
/// the folder is missing or not writable; on any failure the temporary is
/// removed and a previous file under `path` is left as it was.
void write_modal_file(const std::string& path, const ModalData& data);

/// Reads and validates `path`: format, version, every shape against NM,
/// finiteness, symmetry of modal_mass, modal_stiffness and I_q, positive
/// definiteness of the rigid inertia, exactly one inboard interface. Throws
/// InputError naming the file and the dataset ("modal file a.h5: dataset
/// /first/M: expected shape [3,3,3], found [3,3]"); a file that is not HDF5
/// or is truncated gets "not an HDF5 file or truncated". Units are not
/// checked: compare ModalData::units across files.
ModalData read_modal_file(const std::string& path);
/// The same from the bytes of a modal file in memory (HDF5's core driver, no
/// file on disk); `name` stands for the file in messages. The fuzz harness
/// reads its edited files this way.
ModalData read_modal_file_image(const std::string& bytes, const std::string& name);
namespace h5 {
class Group;
}
/// The same on a file the caller has open (core/hdf5_io.hpp), e.g. one it
/// edited in memory; `name` stands for the file in messages.
ModalData read_modal_root(const h5::Group& root, const std::string& name);

/// The same checks on data in memory; `where` starts each message. Also:
/// mass > 0, the inboard interface at the origin, interface names unique and
/// usable as HDF5 names, each boundary record naming an interface.
void validate_modal_data(const ModalData& data, const std::string& where);

}  // namespace fmbd::modes
