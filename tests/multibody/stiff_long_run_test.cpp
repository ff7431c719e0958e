// Long runs: energy drift over many periods of the lowest mode of a free
// flexible body (stiff_cases.hpp: a tumbling free-free beam, one bending pair,
// first-order terms on, no loads), for each integrator. Reference: energy is
// conserved exactly by the model (flexible_conservation_test.cpp), so the drift
// is the integrator's alone. None of the methods is symplectic: the drift
// grows with the run; the settings below are chosen per method so that the
// drift stays within kDriftLimit, and the figures are printed. CI runs 100
// periods (about 3 s); the 10^4-period run (minutes) is
// `stiff_report --long-periods 10000`, or build with -DFMBD_LONG_PERIODS=10000.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "multibody/energy.hpp"
#include "multibody/integrate.hpp"
#include "stiff_cases.hpp"

namespace mb = fmbd::multibody;
namespace sc = stiffcases;

#ifndef FMBD_LONG_PERIODS
#define FMBD_LONG_PERIODS 100
#endif

namespace {

constexpr double kPeriods = FMBD_LONG_PERIODS;
constexpr double kDriftLimit = 1e-4;  // relative energy change over kPeriods periods

struct Case {
  mb::Method method;
  double rtol, step;  // adaptive: rtol (atol = rtol / 100); fixed: step in periods
  int order;
};

}  // namespace

TEST(StiffLongRun, EnergyDriftOverManyPeriods) {
  const mb::System sys = mb::build_system(sc::free_beam());
  const double T = sc::free_beam_period();
  const mb::State x0 = mb::initial_state(sys);
  mb::Workspace ws(sys);
  const double E0 = mb::energy(sys, ws, 0, x0.q, x0.u).total();
  const std::vector<Case> cases = {{mb::Method::CvodeBdf, 1e-9, 0, 0},
                                   {mb::Method::ArkodeErk, 1e-8, 0, 0},
                                   {mb::Method::FixedErk, 0, 1.0 / 80, 4},
                                   {mb::Method::FixedDirk, 0, 1.0 / 20, 4}};
  for (const Case& c : cases) {
    mb::IntegratorOptions opt;
    opt.method = c.method;
    opt.order = c.order;
    if (c.rtol > 0) { opt.rtol = c.rtol; opt.atol = c.rtol / 100; }
    opt.step = c.step * T;
    opt.land_on_outputs = false;
    std::vector<double> times;
    for (int k = 1; k < 100; ++k) times.push_back(kPeriods * T * k / 100);
    double drift = 0;
    const auto res = mb::integrate(sys, x0, kPeriods * T, opt, times, [&](const mb::State& x) {
      drift = std::max(drift, std::abs(mb::energy(sys, ws, x.t, x.q, x.u).total() - E0) / std::abs(E0));
    });
    ASSERT_TRUE(res.complete) << mb::method_name(c.method) << ": " << res.message;
    std::printf("%-10s: energy drift %.2e over %.0f periods, %ld steps, %ld RHS evaluations\n", mb::method_name(c.method),
                drift, kPeriods, res.stats.steps, res.stats.rhs_evaluations);
    EXPECT_LT(drift, kDriftLimit) << mb::method_name(c.method);
  }
}
