// Payload-to-arm mass ratios from 1e-3 to 1e4 on a planar SRMS-like arm
// (stiff_cases.hpp: shoulder, two flexible booms, wrist, rigid payload).
// References: (1) the accelerations solved in long double from the same M and
// f (a second algorithm): the engine's error must stay within a small multiple
// of cond(M) eps, the bound of a backward-stable Cholesky solve, i.e. no loss
// beyond what the conditioning explains; (2) energy (conservation law: no
// loads, no gravity) over a run; (3) the diagnostic: the validity monitor
// warns about conditioning where accuracy is at risk (the heavy extreme)
// and not at ratio 1; the light extreme is ill-scaled, not ill-conditioned.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cfloat>

#include "multibody/dynamics.hpp"
#include "multibody/linearize.hpp"
#include "scene/run.hpp"
#include "stiff_cases.hpp"

namespace mb = fmbd::multibody;
namespace sc = stiffcases;

namespace {

constexpr double kSolveFactor = 10;  // forward error <= kSolveFactor cond(M) eps (Higham, Cholesky: ~ n eps cond)
constexpr double kEnergyFactor = 10;  // drift <= kEnergyFactor (drift at ratio 1 + scaled cond eps)
const std::vector<double> kRatios = {1e-3, 1e-2, 1e-1, 1, 1e1, 1e2, 1e3, 1e4};

mb::State moving_state(const mb::System& sys) {
  mb::State x = mb::initial_state(sys);
  for (int k = 0; k < sys.nv(); ++k) x.u(k) += 0.01 * (k + 1);  // every DOF moving: velocity terms in f
  return x;
}

}  // namespace

TEST(StiffMassRatio, AccuracyIsBoundedByTheConditioning) {
  using LMat = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  using LVec = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
  for (double ratio : kRatios) {
    const mb::System sys = mb::build_system(sc::srms_like(ratio));
    const mb::State x = moving_state(sys);
    mb::Workspace ws(sys);
    Eigen::VectorXd a;
    mb::forward_dynamics(sys, ws, 0, x.q, x.u, a);
    mb::equations_of_motion(sys, ws, 0, x.q, x.u);  // M, f of the composite formulation at this state
    const LMat M = ws.M.cast<long double>();
    const LVec f = ws.f.cast<long double>();
    const LVec a_ref = M.partialPivLu().solve(f);
    const double err = static_cast<double>((a.cast<long double>() - a_ref).norm() / a_ref.norm());
    const double cond = mb::linearize(sys, x).mass_condition;
    const Eigen::VectorXd d = ws.M.diagonal().cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd S = d.asDiagonal() * ws.M * d.asDiagonal();
    const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S).eigenvalues();
    std::printf("ratio %7.0e: cond(M) = %.3e, scaled %.3e, |a - a_ref|/|a_ref| = %.2e, cond eps = %.2e\n", ratio, cond,
                ev(ev.size() - 1) / ev(0), err, cond * DBL_EPSILON);
    EXPECT_LT(err, kSolveFactor * cond * DBL_EPSILON) << "ratio " << ratio;
  }
}

TEST(StiffMassRatio, EnergyAndDiagnosticAcrossRatios) {
  mb::IntegratorOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  double drift_1 = 0;  // at ratio 1, the reference of "no loss"
  std::vector<std::pair<double, mb::RunReport>> runs;
  for (double ratio : kRatios) {
    const mb::Scene scene = sc::scene_of(sc::srms_like(ratio), 1.0, opt, 0.01, "srms-like");
    runs.emplace_back(ratio, mb::run_scene(mb::build_system(scene.spec), scene));
    if (ratio == 1) drift_1 = runs.back().second.energy.value;
  }
  for (const auto& [ratio, r] : runs) {
    ASSERT_TRUE(r.result.complete) << "ratio " << ratio << ": " << r.result.message;
    ASSERT_TRUE(r.energy.meaningful);
    const double cond = r.validity.max_scaled_condition;
    std::printf("ratio %7.0e: energy drift %.2e, max cond(M) %.3e, scaled %.3e (limit %.3g), steps %ld, "
                "conditioning warning %d\n", ratio, r.energy.value, r.validity.max_mass_condition, cond,
                r.validity.condition_limit, r.result.stats.steps, r.validity.has(mb::ValidityKind::Conditioning));
    EXPECT_LT(r.energy.value, kEnergyFactor * (drift_1 + cond * DBL_EPSILON)) << "ratio " << ratio;
    if (ratio >= 1e4) {
      EXPECT_TRUE(r.validity.has(mb::ValidityKind::Conditioning)) << "ratio " << ratio;
    }
    if (ratio == 1) {
      EXPECT_FALSE(r.validity.has(mb::ValidityKind::Conditioning));
    }
    // the warning states the figure, the limit and what it means
    if (const auto* w = r.validity.first(mb::ValidityKind::Conditioning)) {
      EXPECT_THAT(w->text, ::testing::HasSubstr("condition number"));
    }
  }
}
