// The articulated-body recursion (multibody/articulated_body.hpp) against the
// composite formulation (multibody/dynamics.hpp), an identity: both solve the
// same equations M u_dot = f, so their accelerations agree to rounding, on
// random trees with every joint type, closed-form flexible beams
// (beam_modes.hpp) with first- and second-order terms and geometric stiffening
// (beam_stiffening.hpp), prescribed and locked joints, joints at deformed nodes.
#include "multibody/articulated_body.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cfloat>
#include <random>
#include <string>
#include <vector>

#include "beam_stiffening.hpp"
#include "core/errors.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/hinge_kinematics.hpp"
#include "multibody/kinematics.hpp"
#include "scene/scene.hpp"
#include "multibody/state.hpp"
#include "multibody/system.hpp"
#include "multibody/workspace.hpp"
#include "stiff_cases.hpp"

namespace {

namespace mb = fmbd::multibody;
using beamtest::Bc;
using Eigen::VectorXd;
using mb::Mat3;
using mb::Vec3;
using ::testing::HasSubstr;

// Both algorithms solve one linear system and differ only in round-off; the
// random trees avoid ill-posed joints (Tait-Bryan sequences away from 90
// degrees, orthonormal translation axes), so the bound needs no condition factor.
constexpr double kAgreement = 1e-10;  // relative, ||a_articulated - a_composite|| / ||a_composite||
constexpr int kRandomTrees = 60;
constexpr double kSolveFactor = 10;  // error of a solve against cond(M) eps
constexpr int kMaxBodies = 12;
// Size of the random symmetric matrices put in the load cases the closed form
// leaves zero (so that every stiffening term, inboard-node cases included, is
// exercised), against closed-form entries of order lambda^2 / 2.
constexpr double kStiffeningFill = 0.05;

struct Rng {
  std::mt19937 gen;
  explicit Rng(unsigned seed) : gen(seed) {}
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(gen); }
  int integer(int a, int b) { return std::uniform_int_distribution<int>(a, b)(gen); }  // [a, b]
  bool chance(double p) { return uniform(0, 1) < p; }
  Vec3 vec(double s) { return Vec3(uniform(-s, s), uniform(-s, s), uniform(-s, s)); }
  Vec3 unit() { return vec(1).normalized(); }
  Mat3 rotation() {
    return Eigen::Quaterniond(
               Eigen::Vector4d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)).normalized())
        .toRotationMatrix();
  }
  Eigen::MatrixXd symmetric(int n, double s) {
    Eigen::MatrixXd A(n, n);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < n; ++k) A(i, k) = uniform(-s, s);
    return 0.5 * (A + A.transpose());
  }
};

// A flexible beam of beam_modes.hpp: nm modes of type bc (bending pairs in y
// and z turned about x), with the closed-form geometric stiffness and small
// random symmetric matrices in the cases the closed form leaves zero (so that
// every term of the stiffening, inboard-node cases included, is exercised).
std::shared_ptr<fmbd::modes::ModalData> random_beam(Rng& r, int nm) {
  const Bc bc = std::vector<Bc>{Bc::Cantilever, Bc::PinnedFree, Bc::FreeFree}[r.integer(0, 2)];
  const double L = r.uniform(0.5, 2.0), rho = r.uniform(0.5, 2.0), EI = r.uniform(1.0, 5.0);
  const double angle = r.uniform(0, M_PI);
  std::vector<beamtest::BeamMode> modes;
  for (int k = 0; k < nm; ++k)
    modes.push_back({beamtest::Shape{bc, beamtest::beam_root(bc, k / 2 + 1), L}, 1 + k % 2, angle});
  auto d = beamtest::beam_data(modes, rho, L, EI, 1e-2 * rho * L);
  // The closed-form stiffening assumes modes with no deflection at q (beam_stiffening.hpp);
  // the free-free beam carries none, so its body matrix stays that of a real distribution.
  if (bc == Bc::FreeFree) return d;
  beamtest::add_beam_geometric_stiffness(*d, modes, rho, L);
  for (auto& c : d->geometric_stiffness)
    if (c.K.isZero(0)) c.K = r.symmetric(nm, kStiffeningFill);
  using Case = fmbd::modes::GeometricStiffnessCase;
  const char* ax = "xyz";
  for (int a = 0; a < 3; ++a) {
    d->geometric_stiffness.push_back(
        {std::string("q:force_") + ax[a], Case::Kind::InterfaceForce, a, a, "q", r.symmetric(nm, kStiffeningFill)});
    d->geometric_stiffness.push_back(
        {std::string("q:moment_") + ax[a], Case::Kind::InterfaceMoment, a, a, "q", r.symmetric(nm, kStiffeningFill)});
  }
  return d;
}

std::shared_ptr<fmbd::modes::ModalData> random_rigid(Rng& r, const std::string& name) {
  const Eigen::Vector3d semi(r.uniform(0.1, 1), r.uniform(0.1, 1), r.uniform(0.1, 1));  // box half-sides
  const double m = r.uniform(0.5, 3);
  Mat3 Ic = Mat3::Zero();
  Ic(0, 0) = m * (semi(1) * semi(1) + semi(2) * semi(2)) / 3;
  Ic(1, 1) = m * (semi(0) * semi(0) + semi(2) * semi(2)) / 3;
  Ic(2, 2) = m * (semi(0) * semi(0) + semi(1) * semi(1)) / 3;
  const Mat3 R = r.rotation();
  const Vec3 c = r.vec(0.5);
  const Mat3 I_q = R * Ic * R.transpose() + m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
  return mb::rigid_body_data(name, m, c, I_q, {{"tip", r.vec(1.0)}});
}

// A smooth prescribed motion of a joint with nv coordinates.
mb::PrescribedMotion random_motion(Rng& r, int nv) {
  const VectorXd a = VectorXd::NullaryExpr(nv, [&] { return r.uniform(-1, 1); });
  const VectorXd b = VectorXd::NullaryExpr(nv, [&] { return r.uniform(-1, 1); });
  const double w = r.uniform(0.5, 3);
  return [a, b, w](double t) {
    return mb::JointMotion{a + b * std::sin(w * t), b * w * std::cos(w * t), -b * w * w * std::sin(w * t)};
  };
}

// A random tree: parent[i] < i, joints among locked / revolute / Euler /
// translation / spherical / free, some prescribed, rigid and flexible bodies,
// joint and node loads, gravity, every term on.
mb::SystemSpec random_tree(Rng& r) {
  mb::SystemSpec spec;
  spec.first_order = spec.second_order = spec.geometric_stiffness = mb::TermChoice::On;
  spec.gravity_W = r.vec(10);
  const int nb = r.integer(1, kMaxBodies);
  for (int i = 0; i < nb; ++i) {
    mb::BodySpec b;
    b.name = "b" + std::to_string(i);
    b.data = r.chance(0.65) ? random_beam(r, r.integer(1, 4)) : random_rigid(r, b.name);
    if (b.data->modal_mass.size() > 0 && b.data->geometric_stiffness.empty())
      b.geometric_stiffness = mb::TermChoice::Off;
    spec.bodies.push_back(b);
    mb::JointSpec j;
    j.name = "j" + std::to_string(i);
    j.child_body = b.name;
    const int parent = i == 0 ? -1 : r.integer(-1, i - 1);
    if (parent >= 0) {
      j.parent_body = "b" + std::to_string(parent);
      j.parent_interface = r.chance(0.8) ? "tip" : "q";
    } else {
      j.p_WF = r.vec(1);
    }
    j.R_PF = r.rotation();
    j.R_BM = r.rotation();
    switch (r.integer(0, 5)) {
      case 0:
        j.type = mb::JointType::Locked;
        break;
      case 1:
        j.rotation_axes = {r.unit()};
        break;
      case 2: {  // a Tait-Bryan sequence about turned axes: singular only at a middle angle of 90 degrees
        const Mat3 R = r.rotation();
        j.rotation_axes = {R.col(0), R.col(1), R.col(2)};
        break;
      }
      case 3: {
        const Mat3 R = r.rotation();
        for (int k = r.integer(1, 3); k > 0; --k) j.translation_axes.push_back(R.col(k - 1));
        if (r.chance(0.5)) j.rotation_axes = {r.unit()};
        break;
      }
      case 4:
        j.type = mb::JointType::Spherical;
        break;
      default:
        j.type = mb::JointType::Free;
        break;
    }
    const int nv = j.type == mb::JointType::Spherical ? 3
                   : j.type == mb::JointType::Free
                       ? 6
                       : static_cast<int>(j.translation_axes.size() + j.rotation_axes.size());
    if (j.type == mb::JointType::Axes && r.chance(0.3)) j.prescribed = random_motion(r, nv);
    if (nv > 0 && !j.prescribed && r.chance(0.5))
      spec.joint_loads.push_back({"tau" + std::to_string(i), j.name,
                                  VectorXd::NullaryExpr(nv, [&] { return r.uniform(-2, 2); }),
                                  [](double t) { return 1.0 + 0.3 * t; }});
    spec.joints.push_back(j);
    if (r.chance(0.5)) {
      mb::NodeLoadSpec l;
      l.name = "push" + std::to_string(i);
      l.body = b.name;
      l.interface = "tip";
      l.force = r.vec(3);
      l.torque = r.vec(1);
      l.frame = r.chance(0.5) ? mb::LoadFrame::World : mb::LoadFrame::Body;
      l.profile = [](double) { return 1.0; };
      spec.node_loads.push_back(l);
    }
  }
  return spec;
}

// A random state: joint coordinates, unit quaternions, eta and eta_dot. |eta| <= 0.002:
// the stiffening's inertia terms (ds, dI) come without their velocity-squared
// counterparts, so with these cases (closed form plus fills) M_b of a short
// beam with high modes turned indefinite at |eta| = 0.005 in a few seeds
// (both algorithms then refuse the state: a limit of the model, not of either).
mb::State random_state(Rng& r, const mb::System& sys) {
  mb::State x = mb::initial_state(sys);
  const mb::Layout& L = sys.layout;
  for (size_t i = 0; i < sys.bodies.size(); ++i) {
    const mb::JointModel& j = sys.joints[i];
    for (int k = 0; k < j.nq; ++k) x.q(L.q_joint[i] + k) = r.uniform(-1, 1);
    for (int k = 0; k < j.nv; ++k) x.u(L.u_joint[i] + k) = r.uniform(-1.5, 1.5);
    const int quat = j.type == mb::JointType::Spherical ? 0 : j.type == mb::JointType::Free ? 3 : -1;
    if (quat >= 0) x.q.segment(L.q_joint[i] + quat, 4).normalize();
    for (int k = 0; k < sys.bodies[i].nm; ++k) {
      x.q(L.q_eta[i] + k) = r.uniform(-0.002, 0.002);
      x.u(L.u_eta[i] + k) = r.uniform(-0.5, 0.5);
    }
  }
  return x;
}

// ||a_articulated - a_composite|| / ||a_composite|| at (t, q, u).
double disagreement(mb::System sys, double t, const VectorXd& q, const VectorXd& u) {
  mb::Workspace ws(sys);
  VectorXd a_c, a_a;
  sys.dynamics = mb::DynamicsAlgorithm::Composite;
  mb::forward_dynamics(sys, ws, t, q, u, a_c);
  sys.dynamics = mb::DynamicsAlgorithm::Articulated;
  mb::forward_dynamics(sys, ws, t, q, u, a_a);
  EXPECT_TRUE(a_a.allFinite());
  return (a_a - a_c).norm() / std::max(a_c.norm(), 1e-300);
}

std::string numerical_error(const mb::System& sys, double t, const VectorXd& q, const VectorXd& u) {
  mb::Workspace ws(sys);
  VectorXd a;
  try {
    mb::articulated_forward_dynamics(sys, ws, t, q, u, a);
  } catch (const fmbd::NumericalError& e) {
    return e.what();
  }
  return "";
}

TEST(ArticulatedBody, RandomTreesAgreeWithComposite) {
  double worst = 0;
  int bodies = 0, flexible = 0, prescribed = 0, quaternion = 0, at_inboard = 0;
  for (int seed = 1; seed <= kRandomTrees; ++seed) {
    Rng r(seed);
    const mb::System sys = mb::build_system(random_tree(r));
    for (const auto& b : sys.bodies) flexible += b.nm > 0;
    for (const auto& j : sys.joints) {
      prescribed += static_cast<bool>(j.prescribed);
      quaternion += j.nq != j.nv;
      at_inboard += j.parent >= 0 && j.parent_interface == sys.bodies[j.parent].inboard;
    }
    bodies += static_cast<int>(sys.bodies.size());
    for (int k = 0; k < 2; ++k) {
      const mb::State x = random_state(r, sys);
      const double e = disagreement(sys, r.uniform(0, 2), x.q, x.u);
      EXPECT_LT(e, kAgreement) << "seed " << seed << ", " << sys.bodies.size() << " bodies";
      worst = std::max(worst, e);
    }
  }
  // the sample covers what it claims to
  EXPECT_GT(flexible, bodies / 3);
  EXPECT_GT(prescribed, 10);
  EXPECT_GT(quaternion, 20);
  EXPECT_GT(at_inboard, 5);
  RecordProperty("worst_relative_disagreement", std::to_string(worst));
  std::printf("random trees: %d bodies (%d flexible), %d prescribed and %d quaternion joints, worst %.3g\n", bodies,
              flexible, prescribed, quaternion, worst);
}

// The order-n kinematics against the full-Jacobian pass (kinematics.hpp), two
// independent codings of the same kinematics: poses, velocities, velocity
// products, and the hinge blocks through J_c = Phi_c J_p + H_c E_c.
TEST(ArticulatedBody, HingeKinematicsMatchesTheFullJacobians) {
  double worst = 0;
  for (int seed = 201; seed <= 230; ++seed) {
    Rng r(seed);
    const mb::System sys = mb::build_system(random_tree(r));
    const mb::State x = random_state(r, sys);
    const double t = r.uniform(0, 2);
    mb::Workspace full(sys), lean(sys);
    mb::update_kinematics(sys, full, t, x.q, x.u, true);
    mb::hinge_kinematics(sys, lean, t, x.q, x.u);
    for (size_t c = 0; c < sys.bodies.size(); ++c) {
      const auto& J = full.J[c];
      const double scale = 1 + J.norm() + full.Jdot_u[c].norm();
      double e = (full.frames[c].R_WB - lean.frames[c].R_WB).norm() + (full.frames[c].p_WB - lean.frames[c].p_WB).norm();
      e += (full.x[c] - lean.x[c]).norm() / scale + (full.Jdot_u[c] - lean.Jdot_u[c]).norm() / scale;
      // J_c from the hinge blocks: rigid rows X_c J_p (+) Hr_c in z_c's columns, modal rows E_c
      const auto& h = lean.hinges[c];
      Eigen::MatrixXd Jc = Eigen::MatrixXd::Zero(J.rows(), J.cols());
      const int P = sys.joints[c].parent;
      if (P >= 0) Jc.topRows(6) = h.X * full.J[P];
      const int z0 = sys.layout.u_joint[c], nz = static_cast<int>(h.Hr.cols());
      Jc.block(0, z0, 6, nz) += h.Hr;
      for (int k = 0; k < sys.bodies[c].nm; ++k) Jc(6 + k, sys.layout.u_eta[c] + k) = 1;
      e += (Jc - J).norm() / scale;
      EXPECT_LT(e, 1e-12) << "seed " << seed << ", body " << c;
      worst = std::max(worst, e);
    }
  }
  std::printf("hinge kinematics against the full Jacobians: worst %.3g\n", worst);
}

// The order-n inverse dynamics (free_dof_force with the articulated
// algorithm: -(M u_dot_p - f)) against the composite M and f, and M u_dot - f
// at random accelerations against ws.M, ws.f.
TEST(ArticulatedBody, InverseDynamicsMatchesCompositeForces) {
  double worst = 0;
  for (int seed = 301; seed <= 320; ++seed) {
    Rng r(seed);
    mb::System sys = mb::build_system(random_tree(r));
    const mb::State x = random_state(r, sys);
    const double t = r.uniform(0, 2);
    mb::Workspace ws(sys);
    sys.dynamics = mb::DynamicsAlgorithm::Composite;
    const VectorXd F_ref = mb::free_dof_force(sys, ws, t, x.q, x.u);
    VectorXd a(sys.nv());
    for (int k = 0; k < sys.nv(); ++k) a(k) = r.uniform(-1, 1);
    const VectorXd tau_ref = ws.M * a - ws.f;  // free_dof_force left M, f of this state
    sys.dynamics = mb::DynamicsAlgorithm::Articulated;
    const VectorXd F = mb::free_dof_force(sys, ws, t, x.q, x.u);
    VectorXd tau;
    mb::articulated_inverse_dynamics(sys, ws, t, x.q, x.u, a, tau);
    const double e = std::max((F - F_ref).norm() / (1 + F_ref.norm()), (tau - tau_ref).norm() / (1 + tau_ref.norm()));
    EXPECT_LT(e, kAgreement) << "seed " << seed;
    worst = std::max(worst, e);
  }
  std::printf("inverse dynamics against the composite M, f: worst %.3g\n", worst);
}

// M^-1 B by the recursion's passes (articulated_solve, used by the modal
// Newton Jacobian) against the composite M factorised by Cholesky, on the
// free DOFs of random trees; prescribed rows zero.
TEST(ArticulatedBody, SolveMatchesTheCompositeMassMatrix) {
  double worst = 0;
  for (int seed = 401; seed <= 430; ++seed) {
    Rng r(seed);
    mb::System sys = mb::build_system(random_tree(r));
    const mb::State x = random_state(r, sys);
    const double t = r.uniform(0, 2);
    mb::Workspace ws(sys);
    Eigen::MatrixXd B(sys.nv(), 3), X, M;
    for (int i = 0; i < B.rows(); ++i)
      for (int k = 0; k < B.cols(); ++k) B(i, k) = r.uniform(-1, 1);
    VectorXd a;
    mb::articulated_forward_dynamics(sys, ws, t, x.q, x.u, a);
    mb::articulated_solve(sys, ws, B, X);
    mb::mass_matrix(sys, ws, t, ws.q, M);
    const std::vector<int>& F = sys.layout.free_dofs;
    const int nf = static_cast<int>(F.size());
    Eigen::MatrixXd Mff(nf, nf), Bff(nf, B.cols()), Xff(nf, B.cols());
    for (int i = 0; i < nf; ++i) {
      Bff.row(i) = B.row(F[i]);
      Xff.row(i) = X.row(F[i]);
      for (int k = 0; k < nf; ++k) Mff(i, k) = M(F[i], F[k]);
    }
    const Eigen::MatrixXd X_ref = Eigen::LLT<Eigen::MatrixXd>(Mff).solve(Bff);
    const double e = (Xff - X_ref).norm() / X_ref.norm();
    EXPECT_LT(e, kAgreement) << "seed " << seed;
    // rows of prescribed DOFs stay zero
    EXPECT_NEAR(X.norm(), Xff.norm(), 1e-14 * Xff.norm()) << "seed " << seed;
    worst = std::max(worst, e);
  }
  std::printf("articulated solve against the composite M: worst %.3g\n", worst);
}

// Every body's terms on and off in turn, so that the rigid-only and
// zeroth-order paths are checked as well as the full one.
TEST(ArticulatedBody, RandomTreesAgreeWithTermsOff) {
  for (int seed = 101; seed <= 110; ++seed) {
    Rng r(seed);
    mb::SystemSpec spec = random_tree(r);
    spec.first_order = spec.second_order = spec.geometric_stiffness = mb::TermChoice::Off;
    const mb::System sys = mb::build_system(spec);
    const mb::State x = random_state(r, sys);
    EXPECT_LT(disagreement(sys, 0.3, x.q, x.u), kAgreement) << "seed " << seed;
  }
}

// A chain: prescribed revolute at W -> free-free beam -> locked joint at the
// beam's deformed tip -> cantilever beam -> revolute -> rigid payload ->
// locked -> pinned-free beam on a prescribed two-axis joint.
TEST(ArticulatedBody, ChainWithPrescribedAndLockedJoints) {
  Rng r(7);
  mb::SystemSpec spec;
  spec.first_order = spec.second_order = spec.geometric_stiffness = mb::TermChoice::On;
  spec.gravity_W = Vec3(0, -9.81, 0);
  const auto beam = beamtest::two_plane_beam;
  const std::vector<std::shared_ptr<fmbd::modes::ModalData>> data = {
      beam(Bc::FreeFree, 3), beam(Bc::Cantilever, 4),
      mb::rigid_body_data("payload", 2.0, Vec3(0.2, 0.1, 0), 0.3 * Mat3::Identity(), {{"tip", Vec3(0.4, 0, 0)}}),
      beam(Bc::PinnedFree, 2),
      mb::rigid_body_data("last", 0.5, Vec3(0.1, 0, 0), 0.02 * Mat3::Identity(), {{"tip", Vec3(0.2, 0, 0)}})};
  for (size_t i = 0; i < data.size(); ++i) {
    mb::BodySpec b;
    b.name = "b" + std::to_string(i);
    b.data = data[i];
    spec.bodies.push_back(b);
    mb::JointSpec j;
    j.name = "j" + std::to_string(i);
    j.child_body = b.name;
    if (i > 0) {
      j.parent_body = "b" + std::to_string(i - 1);
      j.parent_interface = "tip";
    }
    j.R_PF = r.rotation();
    switch (i) {
      case 0:
        j.rotation_axes = {Vec3::UnitZ()};
        j.prescribed = random_motion(r, 1);
        break;
      case 1:
        j.type = mb::JointType::Locked;
        break;
      case 2:
        j.rotation_axes = {Vec3::UnitY()};
        break;
      case 3:
        j.rotation_axes = {Vec3::UnitZ(), Vec3::UnitX()};
        j.prescribed = random_motion(r, 2);
        break;
      default:
        j.type = mb::JointType::Locked;
        break;
    }
    spec.joints.push_back(j);
  }
  spec.joint_loads.push_back({"tau", "j2", VectorXd::Ones(1), [](double) { return 0.7; }});
  const mb::System sys = mb::build_system(spec);
  for (int k = 0; k < 5; ++k) {
    const mb::State x = random_state(r, sys);
    EXPECT_LT(disagreement(sys, 0.2 * k, x.q, x.u), kAgreement) << "state " << k;
  }
}

TEST(ArticulatedBody, SrmsLikeArmAgreesWithComposite) {
  Rng r(11);
  for (double ratio : {0.1, 1.0, 10.0}) {
    mb::SystemSpec spec = stiffcases::srms_like(ratio, 3);
    spec.first_order = mb::TermChoice::On;
    const mb::System sys = mb::build_system(spec);
    const mb::State x0 = mb::initial_state(sys);
    EXPECT_LT(disagreement(sys, 0, x0.q, x0.u), kAgreement) << "ratio " << ratio;
    const mb::State x = random_state(r, sys);
    EXPECT_LT(disagreement(sys, 0, x.q, x.u), kAgreement) << "ratio " << ratio;
  }
}

// The SRMS-like arm over payload/arm mass ratios 1e-3 .. 1e4 (cond(M) up to
// ~1e7): the recursion's error against a long-double solve of the composite
// M u_dot = f stays within the conditioning bound a Cholesky solve has.
TEST(ArticulatedBody, AccuracyAcrossMassRatiosIsBoundedByTheConditioning) {
  using LVec = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
  for (double ratio : {1e-3, 1e-2, 1e-1, 1.0, 1e1, 1e2, 1e3, 1e4}) {
    mb::System sys = mb::build_system(stiffcases::srms_like(ratio));
    sys.dynamics = mb::DynamicsAlgorithm::Articulated;
    mb::State x = mb::initial_state(sys);
    for (int k = 0; k < sys.nv(); ++k) x.u(k) += 0.01 * (k + 1);  // every DOF moving: velocity terms in f
    mb::Workspace ws(sys);
    mb::equations_of_motion(sys, ws, 0, x.q, x.u);
    const LVec a_ref = ws.M.cast<long double>().partialPivLu().solve(ws.f.cast<long double>());
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(ws.M).eigenvalues();
    const double cond = ev(ev.size() - 1) / ev(0);
    VectorXd a;
    mb::forward_dynamics(sys, ws, 0, x.q, x.u, a);
    const double err = static_cast<double>((a.cast<long double>() - a_ref).norm() / a_ref.norm());
    std::printf("ratio %7.0e: cond(M) = %.3e, |a - a_ref|/|a_ref| = %.2e, cond eps = %.2e\n", ratio, cond, err,
                cond * DBL_EPSILON);
    EXPECT_LT(err, kSolveFactor * cond * DBL_EPSILON) << "ratio " << ratio << ", cond " << cond;
  }
}

TEST(ArticulatedBody, SceneChoosesTheAlgorithm) {
  const std::string scene = R"(units: SI
bodies:
  - {name: bar, type: rigid, mass: 2.0, centre: [0.5, 0, 0], inertia: [0.1, 0.2, 0.25]}
joints:
  - {name: pivot, type: revolute, parent: world, child: bar, axis: [0, 0, 1]}
t_end: 1
)";
  // the order-n recursion is the default; the composite formulation is the reference behind the option
  EXPECT_EQ(mb::build_scene_system(mb::parse_scene(scene, "s.yaml", ".")).dynamics, mb::DynamicsAlgorithm::Articulated);
  EXPECT_EQ(
      mb::build_scene_system(mb::parse_scene(scene + "dynamics: {algorithm: articulated}\n", "s.yaml", ".")).dynamics,
      mb::DynamicsAlgorithm::Articulated);
  EXPECT_EQ(
      mb::build_scene_system(mb::parse_scene(scene + "dynamics: {algorithm: composite}\n", "s.yaml", ".")).dynamics,
      mb::DynamicsAlgorithm::Composite);
  std::string err;
  try {
    mb::parse_scene(scene + "dynamics: {algorithm: fast}\n", "s.yaml", ".");
  } catch (const fmbd::InputError& e) {
    err = e.what();
  }
  EXPECT_THAT(err, HasSubstr("s.yaml:7"));
  EXPECT_THAT(err, HasSubstr("dynamics: algorithm: expected articulated or composite, found 'fast'"));
}

TEST(ArticulatedBody, ErrorMessages) {
  // NaN state
  const mb::System sys = mb::build_system(stiffcases::srms_like(1.0));
  mb::State x = mb::initial_state(sys);
  x.u(1) = NAN;
  EXPECT_THAT(numerical_error(sys, 0.5, x.q, x.u), HasSubstr("t = 0.5: the state holds NaN or Inf"));
  // a leaf with no inertia about its joint axis: its block D is zero
  mb::SystemSpec spec = stiffcases::srms_like(1.0);
  mb::BodySpec point;
  point.name = "point";
  point.data = mb::rigid_body_data("point", 1.0, Vec3::Zero(), Mat3::Zero());
  spec.bodies.push_back(point);
  mb::JointSpec pin;
  pin.name = "spin";
  pin.rotation_axes = {Vec3::UnitZ()};
  pin.parent_body = "payload";
  pin.parent_interface = "q";
  pin.child_body = "point";
  spec.joints.push_back(pin);
  const mb::System bad = mb::build_system(spec);
  const mb::State y = mb::initial_state(bad);
  const std::string m = numerical_error(bad, 0, y.q, y.u);
  EXPECT_THAT(m, HasSubstr("the articulated inertia of body 'point'"));
  EXPECT_THAT(m, HasSubstr("joint 'spin'"));
  EXPECT_THAT(m, HasSubstr("not positive definite"));
  EXPECT_THAT(m, HasSubstr("no inertia about or along a joint axis"));
  // finite equations, accelerations that overflow
  mb::SystemSpec tiny;
  mb::BodySpec t;
  t.name = "tiny";
  Mat3 I = Mat3::Identity();
  I(2, 2) = 1e-200;
  t.data = mb::rigid_body_data("tiny", 1.0, Vec3::Zero(), I);
  tiny.bodies.push_back(t);
  mb::JointSpec j;
  j.name = "pin";
  j.rotation_axes = {Vec3::UnitZ()};
  j.child_body = "tiny";
  tiny.joints.push_back(j);
  tiny.joint_loads.push_back({"tau", "pin", VectorXd::Ones(1), [](double) { return 1e300; }});
  const mb::System over = mb::build_system(tiny);
  const mb::State z = mb::initial_state(over);
  EXPECT_THAT(numerical_error(over, 0, z.q, z.u), HasSubstr("accelerations are NaN or Inf"));
}

}  // namespace
