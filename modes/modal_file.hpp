#pragma once
// The modal file (../shared/spec/modal-file.md): the data passed from the FE
// stage to the multibody stage, and the project's single reader and writer.
// Symbols follow the paper (Eqs. 12-21); integrals are of phi_i itself, about
// the inboard node q (the body frame origin).
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fmbd::modes {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Interface {
  std::string name;
  std::string role;              ///< "inboard" (exactly one) or "outboard"
  long node = 0;                 ///< FE node id
  Vec3 position = Vec3::Zero();  ///< undeformed position from q
  MatrixXd phi;                  ///< [NM,3] translation of each mode at the node
  MatrixXd phi_rot;              ///< [NM,3] small rotation of each mode at the node
};

/// What was used to generate the set, per interface (the /boundary group).
struct BoundaryRecord {
  std::string interface;
  std::string condition;              ///< "fixed", "pinned", "free"
  std::vector<Vec3> free_rotations;   ///< pin axes
  std::vector<Vec3> free_translations;
  bool augmented = false;
  Eigen::Matrix<double, 6, 6> augmentation = Eigen::Matrix<double, 6, 6>::Zero();  ///< 6x6 about the node
};

struct ModalData {
  // root attributes
  std::string format = "fmbd-modal";
  int version = 1;
  std::string units;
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
  bool first_includes_rotary = false;   ///< attribute on /first
  bool second_includes_rotary = false;  ///< attribute on /second

  std::vector<Interface> interfaces;
  std::vector<BoundaryRecord> boundary;

  // optional /mesh
  MatrixXd mesh_nodes;                   ///< [NN,3], empty when absent
  std::vector<MatrixXd> mesh_shapes;     ///< [NM] of [NN,6]

  /// Any further string attributes recorded at the root (e.g. options used).
  std::map<std::string, std::string> attributes;

  int num_modes() const { return static_cast<int>(frequency_hz.size()); }
  const Interface& interface(const std::string& name) const;  ///< throws InputError
  const Interface& inboard() const;
};

/// Writes `path` atomically (temporary name in the same folder, renamed on
/// success). Throws InputError when the folder cannot be written.
void write_modal_file(const std::string& path, const ModalData& data);

/// Reads and validates `path`: format, version, every shape against NM,
/// finiteness, symmetry of modal_mass, modal_stiffness and I_q, positive
/// definiteness of the rigid inertia, exactly one inboard interface. Throws
/// InputError naming the file and the dataset.
ModalData read_modal_file(const std::string& path);

/// The same checks on data in memory; `where` names it in messages.
void validate_modal_data(const ModalData& data, const std::string& where);

}  // namespace fmbd::modes
