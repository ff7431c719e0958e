#pragma once
// The articulated flexible multibody model: a description (SystemSpec) that a
// scene parser fills in by names, and the immutable model (System) that
// build_system() checks and resolves it into. Algorithms are free functions
// over (const System&, Workspace&, t, q, u) in the other headers:
//   kinematics.hpp   body and interface-node poses and velocities
//   dynamics.hpp     mass matrix, generalized forces, forward dynamics
//   energy.hpp       kinetic / strain / gravity energy, linear and angular momentum
//   linearize.hpp    M, K, frequencies, modes, Phi^T B, cond(M)
//   integrate.hpp    CVODE BDF, ARKODE ERK, fixed-step; statistics
//
// Formulation (paper Sec. II, assumed-modes-paper.txt):
// - Body frame B of each body at the undeformed position of its inboard node q,
//   axes of the component model. Elastic field u = sum_i phi_i eta_i (Eq. 9).
// - Joint j connects a frame F fixed at the DEFORMED node p of the parent (or
//   a frame fixed in the inertial frame W) to a frame M fixed at the DEFORMED
//   inboard node q of the child (Eqs. 2-6): the node translations
//   phi(r_p) eta and small rotations theta = phi_rot(r_p)^T eta enter exactly,
//   the rotation of a node frame being exp([theta]) (so q -> configuration is
//   holonomic and the equations below follow exactly from it).
// - Kinetic energy of body b (Eq. 22 with integrals of phi itself about q):
//     T_b = 1/2 x^T M_b(eta) x,  x = (v_WBo_B, w_WB_B, eta_dot)
//     M_b = [ m U        -[s]x       alpha^T ]    s = m r_qc + sum alpha_i eta_i
//           [ [s]x        I_q(eta)    H(eta)  ]    I_q(eta) = I_qR (13)
//           [ alpha       H^T         mu      ]      + sum (M_i + M_i^T) eta_i   [first order]
//                                                     + sum P_ik eta_i eta_k      [second order]
//     column k of H = h_k + sum_i Y_ik eta_i  (Y_ik first order)
// - Equations: Boltzmann-Hamel per body projected with the exact partial
//   velocities (Kane): M(q) u_dot = f(q, u, t), M = sum J_b^T M_b J_b,
//   symmetric positive definite. Modal stiffness K and damping D act on eta.
// Whatever terms are kept, the model is exactly Lagrangian: energy and
// momentum of the unloaded, undamped system are conserved.
#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "modes/modal_file.hpp"

namespace fmbd::multibody {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// ----------------------------------------------------------------- description

/// Which higher-order modal terms a body keeps (zeroth order is always kept).
enum class TermChoice { Off, On, Auto };

/// Joint kinds. `Axes` covers locked (no axes), revolute (one rotation axis),
/// Euler sequences (Eq. 7: rotation axes l_1..l_NR, intrinsic: l_k is fixed
/// in the frame reached after rotations 1..k-1, l_1 in F) and translations
/// (Eq. 8: axes g_1..g_NT in F, applied before the rotations).
/// Spherical: unit quaternion q = (w, x, y, z) of R_FM, velocities w_FM_M.
/// Free: q = (p_FM_F (3), quaternion (4)), u = (v = d/dt p_FM_F (3), w_FM_M (3)).
/// Quaternions are normalised wherever they are used, so no rotation is singular.
enum class JointType { Locked, Axes, Spherical, Free };

/// A prescribed joint motion: joint coordinates, rates and accelerations at
/// time t (sizes nq = nv of the joint). Only for Locked/Axes joints.
struct JointMotion {
  VectorXd q, v, vdot;
};
using PrescribedMotion = std::function<JointMotion(double t)>;

struct JointSpec {
  std::string name;
  JointType type = JointType::Axes;
  std::vector<Vec3> translation_axes;  ///< g_i in F (unit vectors, normalised on build)
  std::vector<Vec3> rotation_axes;     ///< l_i (unit vectors, normalised on build)
  std::string parent_body;             ///< "" = inertial frame W
  std::string parent_interface;        ///< interface of the parent (ignored for W)
  Vec3 p_WF = Vec3::Zero();            ///< position of F in W when the parent is W
  Mat3 R_PF = Mat3::Identity();        ///< F in the parent's interface frame (or in W)
  std::string child_body;
  Mat3 R_BM = Mat3::Identity();        ///< M in the child's inboard-node frame
  VectorXd q0, u0;                     ///< initial coordinates/rates (empty = zero / identity quaternion)
  PrescribedMotion prescribed;         ///< empty = free DOFs
};

struct BodySpec {
  std::string name;
  /// Rigid bodies: modal data with NM = 0 (mass, r_qc, I_q and the interfaces'
  /// positions only); use rigid_body_data() to make one. Flexible: a modal file.
  std::shared_ptr<const modes::ModalData> data;
  std::string source = "";       ///< file name, for messages
  int modes_kept = -1;           ///< first NM modes kept; -1 = all
  std::optional<VectorXd> damping_ratio;  ///< override: D = diag(2 zeta_i sqrt(k_ii mu_ii))
  std::optional<TermChoice> first_order;  ///< unset = SystemSpec::first_order
  std::optional<TermChoice> second_order; ///< unset = SystemSpec::second_order
  std::optional<TermChoice> geometric_stiffness; ///< unset = SystemSpec::geometric_stiffness
  VectorXd eta0, eta_dot0;                ///< initial modal coordinates/rates (empty = zero)
};

/// A scalar time profile (constant, pulse, ... built by the scene layer).
using Profile = std::function<double(double t)>;

/// A generalized force on joint DOFs: tau = profile(t) * direction
/// (direction has nv entries of the joint: torques about the rotation axes,
/// forces along the translation axes; free/spherical: the torque in M axes).
struct JointLoadSpec {
  std::string name;
  std::string joint;
  VectorXd direction;
  Profile profile;
};

enum class LoadFrame { World, Body };

/// A force and torque at the deformed interface node of a body:
/// profile(t) * (force, torque), expressed in W or in the body axes B.
struct NodeLoadSpec {
  std::string name;
  std::string body;
  std::string interface;
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
  LoadFrame frame = LoadFrame::World;
  Profile profile;
};

/// How forward_dynamics solves M u_dot = f: Articulated (the default) runs the
/// order-n articulated-body recursion (articulated_body.hpp); Composite
/// assembles M = sum J_b^T M_b J_b and factorises it (dynamics.hpp), the
/// reference implementation, the same accelerations to rounding.
enum class DynamicsAlgorithm { Composite, Articulated };

struct SystemSpec {
  std::vector<BodySpec> bodies;
  std::vector<JointSpec> joints;  ///< exactly one per body (its inboard joint)
  std::vector<JointLoadSpec> joint_loads;
  std::vector<NodeLoadSpec> node_loads;
  Vec3 gravity_W = Vec3::Zero();
  TermChoice first_order = TermChoice::Auto;
  TermChoice second_order = TermChoice::Auto;  ///< Auto: on with first order or stiffening, else off
  /// Geometric stiffening from the modal file's /geometric_stiffness (body_inertia.hpp).
  /// Auto: on when the softening or the stiffening at the largest known rates
  /// exceeds kStiffeningAutoFraction of the body's first modal stiffness.
  TermChoice geometric_stiffness = TermChoice::Auto;
  /// The time span the run will cover (the scene's t_end): the auto rules look
  /// at the prescribed joint rates over [0, horizon]. 0 = the initial state only.
  double horizon = 0;
  std::string units;                           ///< when set, every modal file must match
  DynamicsAlgorithm dynamics = DynamicsAlgorithm::Articulated;
};

// ------------------------------------------------------------------ the model

struct InterfaceModel {
  std::string name;
  Vec3 position = Vec3::Zero();  ///< undeformed, from q, body axes
  MatrixXd phi;                  ///< [NM,3]
  MatrixXd phi_rot;              ///< [NM,3]
  /// Geometric stiffness of unit forces / moments along body axis a at the
  /// node ([NM,NM] each; empty = no such case, e.g. a clamped node): used when
  /// the body's geometric_stiffness is on, as the node's second-order
  /// displacement -1/2 eta^T K eta (body_inertia.hpp, kinematics.hpp).
  std::vector<MatrixXd> KG_force, KG_moment;
  bool has_stiffening() const { return !KG_force.empty(); }
  /// False when the node does not move with the modes (phi = phi_rot = 0, no
  /// stiffening: e.g. a clamped node), so the kinematics can skip it.
  bool moves = true;
};

struct BodyModel {
  std::string name;
  std::string source;
  int parent = -1;         ///< body index, -1 = inertial frame; parent < own index
  int joint = -1;          ///< index of the inboard joint (== body index)
  // zeroth order
  double mass = 0;
  Vec3 r_qc = Vec3::Zero();
  Mat3 I_qR = Mat3::Zero();
  int nm = 0;              ///< modes kept
  MatrixXd alpha, h;       ///< [NM,3] (19), (20)
  MatrixXd mu, K, D;       ///< [NM,NM] (17), stiffness, damping
  // first and second order (empty when not kept)
  bool first_order = false, second_order = false;
  std::vector<Mat3> M;                   ///< [NM] (14)
  std::vector<std::vector<Vec3>> Y;      ///< [NM][NM] (21)
  std::vector<std::vector<Mat3>> P;      ///< [NM][NM] (16)
  bool rotary_first = false, rotary_second = false;  ///< the file's includes_rotary_terms on /first, /second
  // geometric stiffening (body_inertia.hpp): the file's load cases (zero
  // matrices for cases the file lacks, empty when it has none), used when on
  bool geometric_stiffness = false;
  bool has_geometric_data() const { return !KG_omega.empty(); }
  std::vector<MatrixXd> KG_omega;    ///< [6] of [NM,NM]: w_a w_b products xx yy zz xy yz xz
  std::vector<MatrixXd> KG_angular;  ///< [3]: angular accelerations
  std::vector<MatrixXd> KG_linear;   ///< [3]: frame acceleration minus gravity
  /// The kept integrals stacked for matrix-vector evaluation, made once by
  /// build_system (prepare_inertia_terms, body_inertia.hpp); empty when not kept.
  MatrixXd M_stack;                  ///< [9, NM] column i = vec(M_i + M_i^T)
  std::vector<MatrixXd> Y_axis;      ///< [3] of [NM, NM]: (Y^a)_ik = (Y_ik)_a
  MatrixXd P_stack;                  ///< [9 NM, NM] column k = (vec P_0k; vec P_1k; ...)
  MatrixXd KG_stack;                 ///< [12 NM, NM] KG_omega (6), KG_angular (3), KG_linear (3)
  std::vector<InterfaceModel> interfaces;
  int inboard = 0;                       ///< index of q in interfaces
  double characteristic_length = 0;      ///< largest interface/centre distance from q
  int interface_index(const std::string& name) const;  ///< -1 when absent
};

struct JointModel {
  std::string name;
  JointType type = JointType::Axes;
  std::vector<Vec3> translation_axes, rotation_axes;
  int parent = -1;            ///< body index or -1 (W)
  int parent_interface = -1;  ///< index into the parent's interfaces
  Vec3 p_WF = Vec3::Zero();
  Mat3 R_PF = Mat3::Identity(), R_BM = Mat3::Identity();
  int child = -1;
  int nq = 0, nv = 0;
  PrescribedMotion prescribed;
};

struct JointLoadModel {
  std::string name;
  int joint = -1;
  VectorXd direction;
  Profile profile;
};

struct NodeLoadModel {
  std::string name;
  int body = -1, interface = -1;
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  LoadFrame frame = LoadFrame::World;
  Profile profile;
};

/// Layout of q and u: per body (in tree order) its joint coordinates then its
/// modal coordinates: q = [q_j0, eta_0, q_j1, eta_1, ...], u likewise with the
/// joint velocities and eta_dot.
struct Layout {
  std::vector<int> q_joint, u_joint;  ///< start of joint i's coordinates/velocities
  std::vector<int> q_eta, u_eta;      ///< start of body i's eta in q / eta_dot in u
  int nq = 0, nv = 0;
  std::vector<int> free_dofs;         ///< velocity indices not prescribed
};

/// What the term selection did, per body, and why (issue 5 item 3).
struct TermReport {
  struct Entry {
    std::string body;
    bool first_order = false, second_order = false, geometric_stiffness = false;
    std::string reason;
  };
  std::vector<Entry> entries;
  std::vector<std::string> warnings;  ///< inconsistent choices, with the reason
  std::string text() const;  ///< one line per body, then the warnings
};

/// Threshold for `auto` first-order terms (paper Secs. IV.A and VI, guideline 3).
/// With A the span of the rotation axes of the body's chain to ground (at the
/// initial state), the terms are kept when the chain rotates about two or more
/// non-parallel directions AND the modes are non-planar with respect to A:
///   max_i |A^T (M_i + M_i^T) A| / sqrt(|I_q| mu_ii)  or
///   max_ik |A^T Y_ik| / sqrt(mu_ii mu_kk)
/// exceeds this value. Both ratios are dimensionless (the modal mass carries
/// the normalisation); 1e-3 means a first-order inertia change below 0.1% of
/// the rigid inertia per unit of modal amplitude is treated as negligible.
constexpr double kFirstOrderAutoThreshold = 1e-3;
/// The rates the auto rules weigh (guideline 3: first-order terms "when the
/// rotational rates are considerably large"): w_max, the largest angular rate
/// of the body at the initial state and over the prescribed joint motions in
/// [0, horizon]; first order is kept only when also (w_max / w_1)^2 exceeds
/// this, w_1 the body's first modal frequency (the ratio of the centrifugal
/// to the elastic modal force). When nothing is known of the rates (a run from
/// rest driven by loads) the geometric rule alone decides, and the report says so.
constexpr double kFirstOrderRateThreshold = 1e-3;
/// Auto geometric stiffening: kept when the change of the body's effective
/// modal stiffness by softening (second-order terms, outboard bodies riding
/// its nodes) or by stiffening, at the largest known rates, exceeds this
/// fraction of its smallest modal stiffness (1% changes frequencies by 0.5%).
constexpr double kStiffeningAutoFraction = 1e-2;

struct System {
  std::vector<BodyModel> bodies;   ///< tree order: bodies[i].parent < i
  std::vector<JointModel> joints;  ///< joints[i] is the inboard joint of bodies[i]
  std::vector<JointLoadModel> joint_loads;
  std::vector<NodeLoadModel> node_loads;
  Vec3 gravity_W = Vec3::Zero();
  Layout layout;
  TermReport terms;
  std::string units;
  VectorXd initial_q, initial_u;   ///< from the description's q0/u0/eta0/eta_dot0
  DynamicsAlgorithm dynamics = DynamicsAlgorithm::Articulated;
  int body_index(const std::string& name) const;   ///< -1 when absent
  int joint_index(const std::string& name) const;  ///< -1 when absent
  int nq() const { return layout.nq; }
  int nv() const { return layout.nv; }
};

/// Checks the description and resolves it: unknown body/interface names, a
/// body with no or two inboard joints, loops, more modes than the data hold,
/// unit mismatch, wrong sizes of axes/initial values/directions, NaN/Inf.
/// Throws InputError naming the body/joint/load and the field.
System build_system(const SystemSpec& spec);

/// Modal data of a rigid body (NM = 0): mass, centre from q, inertia about q,
/// and named interface positions (the first is the inboard node q at 0).
std::shared_ptr<modes::ModalData> rigid_body_data(
    const std::string& name, double mass, const Vec3& r_qc, const Mat3& I_q,
    const std::vector<std::pair<std::string, Vec3>>& outboard_interfaces = {});

}  // namespace fmbd::multibody
