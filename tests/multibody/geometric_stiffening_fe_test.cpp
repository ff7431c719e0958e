// The whole pipeline for a rotating beam (issue 11 items 1, 2, 5): FE beam
// model -> clamped mode set with its geometric stiffness load cases
// (modes/geometric_stiffness_cases.hpp, from static solves) -> engine, spun
// about z with the prescribed hub rate held -> linearised frequencies, against
// the independent rotating-beam reference (rotating_beam_reference.hpp: a fine
// Hermite model with the exact centrifugal tension). The straight beam of
// tests/modes/uniform_beam.hpp has rho A = 1, L = 1, EI = 1 in the plane of
// rotation (x-y, lead-lag) and EI = 4 out of it (x-z, flapwise).
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "multibody/linearize.hpp"
#include "multibody/system.hpp"
#include "rotating_beam_reference.hpp"
#include "stiff_cases.hpp"
#include "tests/modes/uniform_beam.hpp"

namespace mb = fmbd::multibody;
using mb::Vec3;

namespace {

constexpr double kFrequencyTolerance = 1e-3;  // issue 11: 0.1%
constexpr int kElements = 100, kModes = 20;   // about ten bending modes per plane

std::shared_ptr<fmbd::modes::ModalData> fe_cantilever() {
  const fmbd::fem::Model model = uniform_beam::straight_beam(kElements);
  fmbd::modes::JointSpec locked;
  locked.type = "fixed";
  const fmbd::modes::ComponentSpec spec = uniform_beam::beam_spec(kElements + 1, locked);
  const auto set = uniform_beam::mode_set("fixed", kModes, {{"root", uniform_beam::fixed()}});
  auto d = std::make_shared<fmbd::modes::ModalData>(
      fmbd::modes::compute_mode_set(spec, model, fmbd::fem::assemble(model), set).data);
  return d;
}

// The system of stiffcases::rotor_spec with the FE body in place of the closed-form one.
mb::System fe_rotor(const std::shared_ptr<fmbd::modes::ModalData>& data, double W, double hub) {
  stiffcases::Rotor r;
  r.hub = hub;
  r.modes = 1;
  r.spin = stiffcases::constant_spin(W);
  mb::SystemSpec spec = stiffcases::rotor_spec(r);
  spec.bodies[1].data = data;
  spec.bodies[1].geometric_stiffness = mb::TermChoice::On;
  spec.joints[1].parent_interface = "rim";
  return mb::build_system(spec);
}

double nearest(const Eigen::VectorXd& v, double x) {
  double best = v(0);
  for (int i = 0; i < v.size(); ++i)
    if (std::abs(v(i) - x) < std::abs(best - x)) best = v(i);
  return best;
}

}  // namespace

TEST(GeometricStiffeningFe, RotatingFeCantileverMatchesTheReference) {
  const auto data = fe_cantilever();
  ASSERT_FALSE(data->geometric_stiffness.empty());
  double worst = 0;
  for (double hub : {0.0, 1.0})
    for (double W : {0.0, 3.0, 6.0, 12.0}) {
      const mb::System sys = fe_rotor(data, W, hub);
      ASSERT_TRUE(sys.bodies[1].geometric_stiffness);
      const Eigen::VectorXd got = mb::linearize(sys, mb::initial_state(sys)).omega2.cwiseMax(0.0).cwiseSqrt();
      rotbeam::RotatingBeam lag;
      lag.R = hub;
      rotbeam::RotatingBeam flap = lag;
      flap.EI = 4;
      const Eigen::VectorXd want_lag = rotbeam::frequencies(lag, W, rotbeam::Plane::LeadLag, 200);
      const Eigen::VectorXd want_flap = rotbeam::frequencies(flap, W, rotbeam::Plane::Flap, 200);
      for (int k = 0; k < 2; ++k) {
        worst = std::max({worst, std::abs(nearest(got, want_lag(k)) / want_lag(k) - 1),
                          std::abs(nearest(got, want_flap(k)) / want_flap(k) - 1)});
        EXPECT_NEAR(nearest(got, want_lag(k)) / want_lag(k), 1.0, kFrequencyTolerance)
            << "lead-lag mode " << k + 1 << ", Omega = " << W << ", hub " << hub;
        EXPECT_NEAR(nearest(got, want_flap(k)) / want_flap(k), 1.0, kFrequencyTolerance)
            << "flapwise mode " << k + 1 << ", Omega = " << W << ", hub " << hub;
      }
    }
  std::cout << "largest relative frequency error " << worst << "\n";
}
