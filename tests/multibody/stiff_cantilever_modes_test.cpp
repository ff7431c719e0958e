// Cantilever modes on the pinned beam (the paper's Example 1, Sec. III.A),
// NM = 1..20. References: HH^T = sum_i 4/lambda_i^4 against I0 = 1/3 (Eq. 31;
// the paper prints 0.9986 I0 at NM = 3 and 0.9994 I0 at NM = 4) and the closed
// form of cond(M) of Eq. 32 (stiff_cases.hpp); the angular momentum about the
// pin equals the torque impulse (conservation law) for every run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "multibody/energy.hpp"
#include "multibody/integrate.hpp"
#include "multibody/linearize.hpp"
#include "stiff_cases.hpp"

namespace mb = fmbd::multibody;
namespace sc = stiffcases;
using beamtest::Bc;

namespace {

constexpr double kPrintedTolerance = 5e-5;     // the paper's 4 decimals
constexpr double kQuadratureTolerance = 1e-8;  // h_i against 2/lambda_i^2 (Eq. 31), stable closed form to NM = 20
constexpr double kConditionTolerance = 1e-5;   // relative; the quadrature's error in 1/3 - |H|^2 at NM = 20
constexpr double kMomentumFactor = 100;      // |H_z - impulse| / impulse <= factor * rtol
constexpr double kTEnd = 1.0;
constexpr double kImpulse = 0.25;  // versine amplitude 1, duration 0.5: integral A d / 2

struct CaseRun {
  mb::RunResult res;
  double omega_max = 0, momentum_z = 0;
};

CaseRun run(int nm, mb::Method m, double rtol, int order = 0) {
  const mb::System sys = mb::build_system(sc::pinned_beam(Bc::Cantilever, nm));
  mb::IntegratorOptions opt;
  opt.method = m;
  opt.rtol = rtol;
  opt.atol = rtol / 100;
  opt.order = order;
  CaseRun r;
  r.res = mb::integrate(sys, mb::initial_state(sys), kTEnd, opt);
  mb::Workspace ws(sys);
  r.momentum_z = mb::momentum(sys, ws, kTEnd, r.res.final_state.q, r.res.final_state.u).angular_W.z();
  r.omega_max = std::pow(beamtest::beam_root(Bc::Cantilever, nm), 2);  // the highest modal frequency (EI = rho = L = 1)
  return r;
}

}  // namespace

TEST(StiffCantileverModes, HHTendsToI0AsThePaperPrints) {
  EXPECT_NEAR(sc::hh_over_i0(3), 0.9986, kPrintedTolerance);
  EXPECT_NEAR(sc::hh_over_i0(4), 0.9994, kPrintedTolerance);
  auto d = beamtest::beam_data(beamtest::planar_modes(Bc::Cantilever, 20), 1.0, 1.0, 1.0);
  for (int i = 0; i < 20; ++i) {
    const double lam = beamtest::beam_root(Bc::Cantilever, i + 1);
    EXPECT_NEAR(d->h(i, 2), 2 / (lam * lam), kQuadratureTolerance * 2 / (lam * lam)) << "mode " << i + 1;
    EXPECT_NEAR(d->modal_mass(i, i), 1.0, kQuadratureTolerance) << "mode " << i + 1;
  }
}

TEST(StiffCantileverModes, MassConditionGrowsAsPredicted) {
  double prev = 0;
  for (int nm = 1; nm <= 20; ++nm) {
    const mb::System sys = mb::build_system(sc::pinned_beam(Bc::Cantilever, nm));
    const mb::Linearization lin = mb::linearize(sys, mb::initial_state(sys), {"tau"});
    const double ref = sc::example1_condition(nm);
    EXPECT_NEAR(lin.mass_condition, ref, kConditionTolerance * ref) << "NM = " << nm;
    EXPECT_GT(lin.mass_condition, prev) << "NM = " << nm;
    prev = lin.mass_condition;
    if (nm % 5 == 0) std::printf("NM = %2d: HH^T/I0 = %.8f, cond(M) = %.4g (closed form %.4g)\n", nm, sc::hh_over_i0(nm),
                                 lin.mass_condition, ref);
  }
}

// The implicit integrator at an engineering tolerance: stable, and, when its
// order is kept at 2 (BDF2 is A-stable; BDF3-5 are not stable near the
// imaginary axis, where the undamped high modes sit, so CVODE must shorten
// the step as omega_max grows), its step count is set by the slow motion, not
// by the highest frequency, which grows 19-fold from NM = 5 to 20.
TEST(StiffCantileverModes, ImplicitCostDoesNotGrowWithTheHighestFrequency) {
  const double rtol = 1e-5;
  for (int order : {0, 2}) {
    const CaseRun r5 = run(5, mb::Method::CvodeBdf, rtol, order), r20 = run(20, mb::Method::CvodeBdf, rtol, order);
    for (const CaseRun* r : {&r5, &r20}) {
      ASSERT_TRUE(r->res.complete) << r->res.message;
      EXPECT_NEAR(r->momentum_z, kImpulse, kMomentumFactor * rtol * kImpulse);
    }
    std::printf("cvode-bdf rtol %.0e, max order %d: NM = 5: %ld steps (omega_max %.0f); NM = 20: %ld steps (omega_max %.0f)\n",
                rtol, order ? order : 5, r5.res.stats.steps, r5.omega_max, r20.res.stats.steps, r20.omega_max);
    if (order == 2) {
      EXPECT_LT(static_cast<double>(r20.res.stats.steps), 2.0 * r5.res.stats.steps);
    }
  }
}

// The explicit integrator: at a tight tolerance it resolves the excited high
// modes (accuracy sets the step, the momentum is right); at a loose one the
// stability limit sets it and it says that the problem is stiff.
TEST(StiffCantileverModes, ExplicitControlsItsStepOrSaysStiff) {
  const CaseRun tight = run(20, mb::Method::ArkodeErk, 1e-8);
  ASSERT_TRUE(tight.res.complete) << tight.res.message;
  EXPECT_NEAR(tight.momentum_z, kImpulse, kMomentumFactor * 1e-8 * kImpulse);
  const CaseRun loose1 = run(1, mb::Method::ArkodeErk, 1e-4), loose20 = run(20, mb::Method::ArkodeErk, 1e-4);
  for (const CaseRun* r : {&loose1, &loose20}) {
    ASSERT_TRUE(r->res.complete) << r->res.message;
    EXPECT_NEAR(r->momentum_z, kImpulse, kMomentumFactor * 1e-4 * kImpulse);
  }
  std::printf("arkode-erk NM = 20: rtol 1e-8: %ld steps, h omega_max %.2f, stiff %d; rtol 1e-4: %ld steps, stiff %d: %s\n"
              "arkode-erk NM = 1, rtol 1e-4: %ld steps, stiff %d\n",
              tight.res.stats.steps, tight.res.stats.mean_step * tight.omega_max, tight.res.stats.stiff,
              loose20.res.stats.steps, loose20.res.stats.stiff, loose20.res.stats.note.c_str(), loose1.res.stats.steps,
              loose1.res.stats.stiff);
  EXPECT_FALSE(loose1.res.stats.stiff);
  EXPECT_TRUE(loose20.res.stats.stiff);
  EXPECT_THAT(loose20.res.stats.note, ::testing::HasSubstr("stiff"));
}
