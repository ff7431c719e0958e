// The modal Newton Jacobian (multibody/rhs_jacobian.hpp) against central
// differences of the right-hand side F (a second algorithm), the neglected
// term against its own closed form, and integrations with both Jacobian
// choices against each other.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <random>

#include "core/errors.hpp"
#include "multibody/dynamics.hpp"
#include "multibody/integrate.hpp"
#include "multibody/rhs_jacobian.hpp"
#include "stiff_cases.hpp"

namespace mb = fmbd::multibody;
namespace sc = stiffcases;
using beamtest::Bc;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

// Forward differences with a sqrt(eps) step (the joint columns) and central
// differences with a 1e-6 step: truncation ~1e-8 of a column's scale in these
// nondimensional models (rho = L = EI = 1, states O(1)), plus rounding: u_dot
// solves M, so F carries ~eps cond(M) |F| of rounding, divided by the step.
constexpr double kDifferenceTolerance = 1e-6;   // per column, relative to max(|column|_inf, 1)
constexpr double kRoundingFactor = 10;          // times eps cond(M) |F|_inf / step
constexpr double kCentralStep = 1e-6;
const double kEps = std::numeric_limits<double>::epsilon();
// Two adaptive runs with different Newton matrices solve the same BDF equations
// to CVODE's Newton tolerance but take different steps: they differ by less than
// either's global error (against an independent explicit reference), and the
// coordinates q by a few rtol of their scale.
constexpr double kCoordinateAgreementFactor = 5;  // |q_modal - q_dq|_inf <= factor * rtol * max(|q|_inf, 1)
// Fixed-step DIRK: the same steps, Newton stopped at the driver's tolerances (rtol 1e-10).
constexpr double kFixedStepAgreement = 1e-8;
// Evaluations per Jacobian: n = nq + nv for the difference quotient, joint DOFs
// + 1 for the modal one (62 against 3 with 30 modes on a pin: 20.7x). In total,
// with ~60 steps of ~1.2 evaluations per Jacobian, (72 + 62) / (72 + 3) ~ 1.8x.
constexpr double kMinJacobianCostRatio = 15;
constexpr double kMinTotalCountRatio = 1.5;

VectorXd state_vector(const mb::System& sys, const VectorXd& q, const VectorXd& u) {
  VectorXd x(sys.nq() + sys.nv());
  x << q, u;
  return x;
}

MatrixXd central_jacobian(const mb::System& sys, double t, const VectorXd& x) {
  mb::Workspace ws(sys);
  const int n = static_cast<int>(x.size());
  MatrixXd J(n, n);
  VectorXd fp, fm;
  for (int k = 0; k < n; ++k) {
    const double h = kCentralStep * std::max(1.0, std::abs(x(k)));
    VectorXd xp = x, xm = x;
    xp(k) += h;
    xm(k) -= h;
    mb::state_derivative(sys, ws, t, xp, fp);
    mb::state_derivative(sys, ws, t, xm, fm);
    J.col(k) = (fp - fm) / (2 * h);
  }
  return J;
}

// The modal Jacobian at (t, x) with sqrt(eps) forward steps, and what the
// comparison allows per column: truncation plus the rounding of F over the
// steps of both difference quotients (the forward one only on joint columns).
struct Compared {
  MatrixXd J, R;
  VectorXd allowed_rounding;  // per column
  int evaluations = 0;
};
Compared compare_at(const mb::System& sys, double t, const VectorXd& x) {
  Compared c;
  mb::Workspace ws(sys);
  VectorXd f;
  mb::state_derivative(sys, ws, t, x, f);
  const double noise = kRoundingFactor * kEps * ws.last_condition * std::max(f.lpNorm<Eigen::Infinity>(), 1.0);
  const int n = static_cast<int>(x.size());
  VectorXd inc(n);
  c.allowed_rounding.resize(n);
  for (int k = 0; k < n; ++k) {
    inc(k) = std::sqrt(kEps) * std::max(1.0, std::abs(x(k)));
    c.allowed_rounding(k) = noise / (kCentralStep * std::max(1.0, std::abs(x(k))));
  }
  for (int k : mb::joint_columns(sys)) c.allowed_rounding(k) += noise / inc(k);
  c.evaluations = mb::modal_jacobian(sys, ws, t, x, f, inc, c.J);
  c.R = central_jacobian(sys, t, x);
  return c;
}

// |A_k - R_k|_inf within the allowed error of column k.
::testing::AssertionResult column_agrees(const MatrixXd& A, const Compared& c, int k) {
  const double err = (A.col(k) - c.R.col(k)).lpNorm<Eigen::Infinity>();
  const double allowed = kDifferenceTolerance * std::max(c.R.col(k).lpNorm<Eigen::Infinity>(), 1.0) + c.allowed_rounding(k);
  if (err <= allowed) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "column " << k << ": error " << err << " > allowed " << allowed;
}

// The planar SRMS-like arm (three revolute joints, two flexible booms of nm
// pinned-free modes, a rigid payload) with 2% modal damping, at rest at random
// joint angles, every eta scaled by `eta_scale` (uniform in [-1, 1] before).
struct ArmAtRest {
  mb::System sys;
  VectorXd x;
};
ArmAtRest arm_at_rest(double eta_scale, int nm = 4) {
  mb::SystemSpec spec = sc::srms_like(1.0, nm);
  for (auto& b : spec.bodies)
    if (b.name != "payload") b.damping_ratio = VectorXd::Constant(nm, 0.02);
  ArmAtRest a{mb::build_system(spec), {}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  VectorXd q = a.sys.initial_q;
  for (size_t i = 0; i < a.sys.joints.size(); ++i) q(a.sys.layout.q_joint[i]) = U(rng);
  for (size_t i = 0; i < a.sys.bodies.size(); ++i)
    for (int k = 0; k < a.sys.bodies[i].nm; ++k) q(a.sys.layout.q_eta[i] + k) = eta_scale * U(rng);
  a.x = state_vector(a.sys, q, VectorXd::Zero(a.sys.nv()));
  return a;
}

bool is_modal_column(const mb::System& sys, int c) {
  for (size_t i = 0; i < sys.bodies.size(); ++i) {
    const int nm = sys.bodies[i].nm, qe = sys.layout.q_eta[i], ue = sys.nq() + sys.layout.u_eta[i];
    if ((c >= qe && c < qe + nm) || (c >= ue && c < ue + nm)) return true;
  }
  return false;
}

}  // namespace

// At rest, undeformed, unloaded, nothing is neglected (F = 0 there; the
// neglected terms vanish with eta, u and the loads), so every column agrees.
TEST(IntegratorJacobian, EveryColumnExactAtRestUndeformed) {
  const ArmAtRest a = arm_at_rest(0.0);
  const Compared c = compare_at(a.sys, 0.0, a.x);
  EXPECT_EQ(c.evaluations, 6 + 1);  // 3 joint angles + 3 rates, one mass matrix
  for (int k = 0; k < c.J.cols(); ++k) EXPECT_TRUE(column_agrees(c.J, c, k));
}

// Deformed at rest: the only neglected term of an eta column is
// -M^-1 (dM/deta_k) u_dot (f = -K_full eta exactly at rest, unloaded; the
// velocity terms are quadratic in u); the eta_dot and joint columns stay exact.
TEST(IntegratorJacobian, NeglectedTermAtRestIsTheMassMatrixDerivative) {
  const ArmAtRest a = arm_at_rest(0.01);
  const mb::System& sys = a.sys;
  const int nq = sys.nq(), nv = sys.nv();
  const Compared c = compare_at(sys, 0.0, a.x);
  mb::Workspace ws(sys);
  VectorXd f;
  mb::state_derivative(sys, ws, 0.0, a.x, f);
  const VectorXd u_dot = f.tail(nv);
  MatrixXd M, Mp, Mm;
  const VectorXd q = a.x.head(nq);
  mb::mass_matrix(sys, ws, 0.0, q, M);
  const Eigen::LLT<MatrixXd> llt(M);
  int exercised = 0;  // eta columns where the neglected term shows
  for (int k = 0; k < c.J.cols(); ++k) {
    MatrixXd Jk = c.J;
    if (k < nq && is_modal_column(sys, k)) {  // an eta column: add the neglected term, by differences of M
      VectorXd qp = q, qm = q;
      qp(k) += kCentralStep;
      qm(k) -= kCentralStep;
      mb::mass_matrix(sys, ws, 0.0, qp, Mp);
      mb::mass_matrix(sys, ws, 0.0, qm, Mm);
      Jk.col(k).tail(nv) -= llt.solve((Mp - Mm) / (2 * kCentralStep) * u_dot);
      if (!column_agrees(c.J, c, k)) ++exercised;
    }
    EXPECT_TRUE(column_agrees(Jk, c, k));
  }
  std::printf("the neglected term exceeds the differences' error in %d of %d eta columns\n", exercised, sys.nv() - 3);
  EXPECT_GT(exercised, 0) << "the state should exercise the neglected term";
}

// With rates, through a free joint (a quaternion, gyroscopic terms): the
// differenced joint columns agree with central differences.
TEST(IntegratorJacobian, JointColumnsWithRatesThroughAQuaternion) {
  const mb::System sys = mb::build_system(sc::free_beam());
  const Compared c = compare_at(sys, 0.0, state_vector(sys, sys.initial_q, sys.initial_u));
  const std::vector<int> cols = mb::joint_columns(sys);
  EXPECT_EQ(cols.size(), 7u + 6u);
  EXPECT_EQ(c.evaluations, 13 + 1);
  for (int k : cols) EXPECT_TRUE(column_agrees(c.J, c, k));
}

// A prescribed joint: F does not depend on its coordinates, nor do its
// accelerations on the state; both Jacobians have zero there.
TEST(IntegratorJacobian, PrescribedJointColumnsAndRowsAreZero) {
  const mb::System sys = mb::build_system(sc::kane_spin_up(4.0, 3, mb::TermChoice::On));
  const double t = 5.0;
  VectorXd q = sys.initial_q, u = sys.initial_u;
  mb::apply_prescribed(sys, t, q, u);
  const Compared c = compare_at(sys, t, state_vector(sys, q, u));
  EXPECT_TRUE(mb::joint_columns(sys).empty());
  const int hub_q = sys.layout.q_joint[0], hub_u = sys.nq() + sys.layout.u_joint[0];
  for (int k : {hub_q, hub_u}) {
    EXPECT_EQ(c.J.col(k).lpNorm<Eigen::Infinity>(), 0.0);
    EXPECT_EQ(c.R.col(k).lpNorm<Eigen::Infinity>(), 0.0);
    EXPECT_EQ(c.J.row(k).lpNorm<Eigen::Infinity>(), 0.0);
    EXPECT_EQ(c.R.row(k).lpNorm<Eigen::Infinity>(), 0.0);
  }
}

// The paper's Example 1 beam with 30 pinned-free modes under the torque bump:
// both Jacobians give the same motion, the modal one for far fewer evaluations.
TEST(IntegratorJacobian, BothChoicesAgreeTheModalOneCheaper) {
  const mb::System sys = mb::build_system(sc::pinned_beam(Bc::PinnedFree, 30));
  const double t_end = 1.0;
  mb::IntegratorOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  mb::RunResult r[2];
  for (mb::Jacobian j : {mb::Jacobian::Modal, mb::Jacobian::DifferenceQuotient}) {
    opt.jacobian = j;
    mb::RunResult& res = r[j == mb::Jacobian::Modal ? 0 : 1];
    res = mb::integrate(sys, mb::initial_state(sys), t_end, opt);
    ASSERT_TRUE(res.complete) << res.message;
    std::printf("%s: %ld steps, %ld rhs (%ld for %ld jacobians), %ld nonlinear iterations (%ld failed)\n",
                mb::jacobian_name(j), res.stats.steps, res.stats.rhs_evaluations, res.stats.jacobian_rhs_evaluations,
                res.stats.jacobian_evaluations, res.stats.nonlinear_iterations, res.stats.nonlinear_failures);
  }
  // reference: explicit Runge-Kutta of order 8, no Newton iteration at all
  mb::IntegratorOptions ref_opt;
  ref_opt.method = mb::Method::ArkodeErk;
  ref_opt.order = 8;
  ref_opt.rtol = 1e-10;
  ref_opt.atol = 1e-12;
  const mb::RunResult ref = mb::integrate(sys, mb::initial_state(sys), t_end, ref_opt);
  ASSERT_TRUE(ref.complete) << ref.message;
  const VectorXd a = state_vector(sys, r[0].final_state.q, r[0].final_state.u);
  const VectorXd b = state_vector(sys, r[1].final_state.q, r[1].final_state.u);
  const VectorXd x = state_vector(sys, ref.final_state.q, ref.final_state.u);
  const double diff = (a - b).lpNorm<Eigen::Infinity>();
  const double err_a = (a - x).lpNorm<Eigen::Infinity>(), err_b = (b - x).lpNorm<Eigen::Infinity>();
  const int nq = sys.nq();
  const double q_diff = (a - b).head(nq).lpNorm<Eigen::Infinity>();
  std::printf("modal - difference-quotient %.3e (q %.3e); errors against the reference %.3e, %.3e\n", diff, q_diff,
              err_a, err_b);
  EXPECT_LT(diff, std::max(err_a, err_b));
  EXPECT_LT(q_diff, kCoordinateAgreementFactor * opt.rtol * std::max(x.head(nq).lpNorm<Eigen::Infinity>(), 1.0));
  const double per_jacobian_modal = double(r[0].stats.jacobian_rhs_evaluations) / r[0].stats.jacobian_evaluations;
  const double per_jacobian_dq = double(r[1].stats.jacobian_rhs_evaluations) / r[1].stats.jacobian_evaluations;
  EXPECT_EQ(per_jacobian_dq, sys.nq() + sys.nv());  // SUNDIALS' own count
  EXPECT_GT(per_jacobian_dq, kMinJacobianCostRatio * per_jacobian_modal);
  EXPECT_GT(double(r[1].stats.rhs_evaluations), kMinTotalCountRatio * r[0].stats.rhs_evaluations);
}

// The fixed-step DIRK path (ARKODE) takes the same Jacobian choice.
TEST(IntegratorJacobian, FixedStepDirkAgreesWithEitherJacobian) {
  const mb::System sys = mb::build_system(sc::pinned_beam(Bc::Cantilever, 10));
  mb::IntegratorOptions opt;
  opt.method = mb::Method::FixedDirk;
  opt.step = 1e-3;
  VectorXd x[2];
  long rhs[2];
  for (mb::Jacobian j : {mb::Jacobian::Modal, mb::Jacobian::DifferenceQuotient}) {
    opt.jacobian = j;
    const mb::RunResult res = mb::integrate(sys, mb::initial_state(sys), 0.5, opt);
    ASSERT_TRUE(res.complete) << res.message;
    const int i = j == mb::Jacobian::Modal ? 0 : 1;
    x[i] = state_vector(sys, res.final_state.q, res.final_state.u);
    rhs[i] = res.stats.rhs_evaluations;
    std::printf("fixed-dirk %s: %ld steps, %ld rhs, %ld jacobians\n", mb::jacobian_name(j), res.stats.steps,
                res.stats.rhs_evaluations, res.stats.jacobian_evaluations);
  }
  EXPECT_LT((x[0] - x[1]).lpNorm<Eigen::Infinity>(), kFixedStepAgreement * std::max(x[1].lpNorm<Eigen::Infinity>(), 1.0));
  EXPECT_LT(rhs[0], rhs[1]);
}

// The modal columns' M^-1 [K D] from the articulated recursion against the
// formed composite M (two algorithms), on the damped arm deformed and moving.
TEST(IntegratorJacobian, RecursionAndCompositeMassSolvesAgree) {
  ArmAtRest a = arm_at_rest(0.01, 5);
  for (int k = 0; k < a.sys.nv(); ++k) a.x(a.sys.nq() + k) = 0.3 * std::cos(1.0 + k);
  MatrixXd J[2];
  int evaluations[2];
  for (int pass = 0; pass < 2; ++pass) {
    a.sys.dynamics = pass == 0 ? mb::DynamicsAlgorithm::Articulated : mb::DynamicsAlgorithm::Composite;
    mb::Workspace ws(a.sys);
    VectorXd f;
    mb::state_derivative(a.sys, ws, 0.1, a.x, f);
    const VectorXd inc = VectorXd::Constant(a.x.size(), 1e-7);
    evaluations[pass] = mb::modal_jacobian(a.sys, ws, 0.1, a.x, f, inc, J[pass]);
  }
  EXPECT_EQ(evaluations[0], evaluations[1]);
  int modal = 0;
  for (int c = 0; c < J[0].cols(); ++c) {
    if (!is_modal_column(a.sys, c)) continue;
    ++modal;
    EXPECT_LT((J[0].col(c) - J[1].col(c)).norm(), 1e-10 * std::max(J[1].col(c).norm(), 1.0)) << "column " << c;
  }
  EXPECT_EQ(modal, 4 * 5);  // two booms, eta and eta_dot columns
}

TEST(IntegratorJacobian, NamesRoundTripAndBadNameIsNamed) {
  for (mb::Jacobian j : {mb::Jacobian::Modal, mb::Jacobian::DifferenceQuotient})
    EXPECT_EQ(mb::jacobian_from_name(mb::jacobian_name(j)), j);
  try {
    mb::jacobian_from_name("analytic");
    FAIL() << "expected an InputError";
  } catch (const fmbd::InputError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("expected modal or difference-quotient, found 'analytic'"));
  }
}
