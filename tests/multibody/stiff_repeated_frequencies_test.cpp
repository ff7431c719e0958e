// A circular tube has repeated bending frequencies: any orthonormal basis of
// each (y, z) pair is an equally valid set of modes. The physical results must
// not depend on that choice (identity): turn each pair by an angle, run the
// same loads, and compare the physical signals (deformed tip position in W,
// joint angles, energy), with first- and second-order terms kept (Y, M, P all
// transform with the basis). The modal coordinates themselves must turn with
// the basis (eta' = Q^T eta), which also shows that the comparison is not vacuous.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "multibody/energy.hpp"
#include "multibody/integrate.hpp"
#include "multibody/kinematics.hpp"
#include "stiff_cases.hpp"

namespace mb = fmbd::multibody;
namespace sc = stiffcases;

namespace {

constexpr double kBasisTolerance = 1e-7;  // relative to each signal's range; two rtol 1e-12 runs
constexpr double kTEnd = 2.0;

struct History {
  std::vector<Eigen::VectorXd> phys, eta;  // per sample: (tip p_WN, joint q, total energy); eta
};

History run(const std::vector<double>& angles) {
  const mb::System sys = mb::build_system(sc::tube(angles));
  mb::IntegratorOptions opt;
  opt.rtol = 1e-12;
  opt.atol = 1e-14;
  std::vector<double> times;
  for (int k = 1; k < 40; ++k) times.push_back(kTEnd * k / 40);
  History h;
  mb::Workspace ws(sys);
  const int tip = sys.bodies[0].interface_index("tip");
  const auto res = mb::integrate(sys, mb::initial_state(sys), kTEnd, opt, times, [&](const mb::State& x) {
    mb::update_kinematics(sys, ws, x.t, x.q, x.u, false);
    const mb::NodeFrame n = mb::interface_frame(sys, ws, x.q, x.u, 0, tip);
    Eigen::VectorXd p(6);
    p << n.p_WN, mb::joint_q(sys, x.q, 0), mb::energy(sys, ws, x.t, x.q, x.u).total();
    h.phys.push_back(p);
    h.eta.push_back(mb::eta(sys, x.q, 0));
  });
  EXPECT_TRUE(res.complete) << res.message;
  return h;
}

}  // namespace

TEST(StiffRepeatedFrequencies, ResultsDoNotDependOnTheBasisOfARepeatedPair) {
  const std::vector<double> angles = {0.7, -1.1};
  const History a = run({0.0, 0.0}), b = run(angles);
  ASSERT_EQ(a.phys.size(), b.phys.size());
  double worst = 0, eta_change = 0;
  for (int c = 0; c < 6; ++c) {
    double lo = INFINITY, hi = -INFINITY, diff = 0;
    for (size_t k = 0; k < a.phys.size(); ++k) {
      lo = std::min(lo, a.phys[k](c));
      hi = std::max(hi, a.phys[k](c));
      diff = std::max(diff, std::abs(a.phys[k](c) - b.phys[k](c)));
    }
    const double range = std::max(hi - lo, 1e-12);
    worst = std::max(worst, diff / range);
    EXPECT_LT(diff, kBasisTolerance * range) << "signal " << c;
  }
  // eta' = Q^T eta: mode k of pair p turned by angle a_p (beam_modes.hpp)
  double eta_scale = 0, eta_err = 0;
  for (size_t k = 0; k < a.eta.size(); ++k) {
    Eigen::VectorXd e = a.eta[k], rot(4);
    for (int p = 0; p < 2; ++p) {
      const double c = std::cos(angles[p]), s = std::sin(angles[p]);
      rot(2 * p) = c * e(2 * p) + s * e(2 * p + 1);
      rot(2 * p + 1) = -s * e(2 * p) + c * e(2 * p + 1);
    }
    eta_scale = std::max(eta_scale, e.norm());
    eta_err = std::max(eta_err, (rot - b.eta[k]).norm());
    eta_change = std::max(eta_change, (e - b.eta[k]).norm());
  }
  std::printf("basis turned by (0.7, -1.1) rad: physical signals agree to %.2e of their range; "
              "eta differs by %.2e of max|eta| and equals Q^T eta to %.2e\n",
              worst, eta_change / eta_scale, eta_err / eta_scale);
  EXPECT_GT(eta_change, 0.1 * eta_scale);
  EXPECT_LT(eta_err, kBasisTolerance * eta_scale);
}
