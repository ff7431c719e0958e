// Craig-Bampton sets (modes/craig_bampton.hpp) on the uniform beam of
// uniform_beam.hpp, against closed forms and identities:
//   - clamped at the root with constraint modes at the tip, the set reproduces
//     the closed-form static tip flexibility for any number of fixed-interface
//     modes, orthogonalised or raw;
//   - its frequencies lie above the full model's (Lanczos on the full model,
//     a second algorithm) and fall as fixed-interface modes are added (nested
//     Rayleigh-Ritz bases);
//   - raw and orthogonal bases span the same space (same reduced frequencies);
//   - a free-free beam with constraint modes at one end: the six rigid motions
//     the constraint modes span are dropped and the shapes carry no momentum
//     (alpha = h = 0, as free-free modes); its frequencies bound the free-free
//     model's from above;
//   - Hughes' completeness ratios stay in (0, 1] and grow with the set (Bessel's
//     inequality for M-orthonormal shapes in nested spans);
//   - constraint DOFs that leave a free body's rigid motion free are refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>

#include "component_modes.hpp"
#include "fem/assembly.hpp"
#include "core/errors.hpp"
#include "modes/mode_set.hpp"

namespace fmbd::modes {
namespace {

using namespace uniform_beam;
using namespace component_modes;
using ::testing::HasSubstr;

constexpr double kStaticTol = 1e-8;     // static flexibility: exact up to round-off of K (condition ~1e10)
constexpr double kRitzTol = 1e-9;       // relative slack on Rayleigh-Ritz bounds and orderings
constexpr double kSpanTol = 1e-8;       // raw and orthogonal bases of one span: same eigenvalues (the raw
                                        // basis's mass is ill-conditioned, its highest shapes lose digits)
constexpr double kMomentumTol = 1e-9;   // alpha, h of shapes M-orthogonal to the rigid motions
constexpr int kElements = 60;

struct SetRun {
  fem::Model model;
  ModeSetResult res;
};

JointSpec joint(const std::string& type) {
  if (type == "revolute") return revolute_z();
  JointSpec j;
  j.type = type;
  return j;
}

ModeSetSpec cb_set(int modes, bool clamped_root, bool raw = false, std::vector<int> dofs = {0, 1, 2, 3, 4, 5}) {
  ModeSetSpec s = mode_set("cb", modes, {});
  if (clamped_root) s.boundary = {{"root", fixed()}};
  s.craig_bampton = {{"tip", dofs}};
  s.raw_basis = raw;
  s.geometric_stiffness = false;
  return s;
}

SetRun solve(const ModeSetSpec& set, const std::string& joint_type) {
  SetRun r{straight_beam(kElements), {}};
  ComponentSpec spec = beam_spec(kElements + 1, joint(joint_type));
  spec.mode_sets = {set};
  r.res = compute_mode_set(spec, r.model, fem::assemble(r.model), set);
  return r;
}

TEST(CraigBampton, CantileverReproducesTheStaticTipFlexibilityForAnyNumberOfModes) {
  const auto C = cantilever_tip_flexibility();
  for (bool raw : {false, true})
    for (int n : {1, 2, 4, 8}) {
      const SetRun r = solve(cb_set(n, true, raw), "fixed");
      const double e = scaled_difference(modal_flexibility(r.res.data, "tip"), C);
      std::printf("  %s, %d fixed-interface modes + 6 constraint modes: tip flexibility error %.2e\n",
                  raw ? "raw" : "orthogonal", n, e);
      EXPECT_EQ(r.res.data.num_modes(), n + 6);
      EXPECT_LT(e, kStaticTol) << (raw ? "raw " : "orthogonal ") << n;
    }
}

TEST(CraigBampton, FrequenciesConvergeFromAboveAsFixedInterfaceModesAreAdded) {
  // The full model's cantilever (clamped-free) frequencies, by Lanczos.
  ModeSetSpec full = mode_set("clamped-free", 20, {{"root", fixed()}});
  full.geometric_stiffness = false;
  const Eigen::VectorXd f_full = solve(full, "fixed").res.data.frequency_hz;
  Eigen::VectorXd previous, first;
  for (int n : {1, 2, 4, 8, 16}) {
    const Eigen::VectorXd f = solve(cb_set(n, true), "fixed").res.data.frequency_hz;
    const int k = std::min<int>(f.size(), f_full.size());
    for (int i = 0; i < k; ++i) EXPECT_GE(f(i), f_full(i) * (1 - kRitzTol)) << "mode " << i + 1 << ", n " << n;
    for (int i = 0; i < previous.size(); ++i) EXPECT_LE(f(i), previous(i) * (1 + kRitzTol)) << "mode " << i + 1;
    std::printf("  n = %2d: f1 %.6f (full %.6f), f6 %.4f (full %.4f) Hz\n", n, f(0), f_full(0), f(5), f_full(5));
    if (!first.size()) first = f;
    previous = f;
  }
  // And they do converge: each of the six lowest is strictly closer to the full model's at n = 16 than at n = 1.
  for (int i = 0; i < 6; ++i) EXPECT_LT(previous(i) - f_full(i), first(i) - f_full(i)) << "mode " << i + 1;
}

TEST(CraigBampton, RawAndOrthogonalBasesSpanTheSameSpace) {
  const ModalData raw = solve(cb_set(4, true, true), "fixed").res.data;
  const ModalData orth = solve(cb_set(4, true, false), "fixed").res.data;
  EXPECT_EQ(raw.attributes.at("basis"), "raw");
  EXPECT_THAT(raw.attributes.at("shapes"), HasSubstr("constraint mode tip ux"));
  EXPECT_THAT(orth.attributes.at("shapes"), HasSubstr("6 static constraint modes (Craig & Bampton 1968)"));
  // The raw set's modal mass is its normalisation metric here (no augmentation).
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(raw.modal_stiffness, raw.modal_mass);
  const Eigen::VectorXd w2_orth = (2 * M_PI * orth.frequency_hz).array().square();
  ASSERT_EQ(es.eigenvalues().size(), w2_orth.size());
  for (int i = 0; i < w2_orth.size(); ++i) EXPECT_NEAR(es.eigenvalues()(i) / w2_orth(i), 1.0, kSpanTol);
  // The raw set keeps full modal matrices (the constraint modes couple with
  // the fixed-interface modes through the mass and with each other through the
  // stiffness), its shapes ordered by Rayleigh quotient.
  auto largest_scaled_coupling = [](const Eigen::MatrixXd& A) {
    double c = 0;
    for (int i = 0; i < A.rows(); ++i)
      for (int j = 0; j < A.cols(); ++j)
        if (i != j) c = std::max(c, std::abs(A(i, j)) / std::sqrt(A(i, i) * A(j, j)));
    return c;
  };
  EXPECT_GT(largest_scaled_coupling(raw.modal_mass), 0.1);
  EXPECT_GT(largest_scaled_coupling(raw.modal_stiffness), 0.1);
  for (int i = 1; i < raw.num_modes(); ++i) EXPECT_GE(raw.frequency_hz(i), raw.frequency_hz(i - 1));
}

TEST(CraigBampton, FreeBodyDropsTheRigidMotionsItsConstraintModesSpan) {
  ModeSetSpec ff = mode_set("free-free", 20, {});
  ff.geometric_stiffness = false;
  const Eigen::VectorXd f_full = solve(ff, "free").res.data.frequency_hz;
  for (int n : {2, 6}) {
    const SetRun r = solve(cb_set(n, false), "free");
    const ModalData& d = r.res.data;
    EXPECT_EQ(d.num_modes(), n) << "n fixed-interface modes + 6 constraint modes - 6 rigid motions";
    EXPECT_THAT(d.attributes.at("shapes"), HasSubstr("the 6 rigid motions they span dropped"));
    const double am = d.alpha.cwiseAbs().maxCoeff() / std::sqrt(d.mass);
    const double hm = d.h.cwiseAbs().maxCoeff() / std::sqrt(d.I_q.diagonal().maxCoeff());
    EXPECT_LT(am, kMomentumTol);
    EXPECT_LT(hm, kMomentumTol);
    for (int i = 0; i < d.num_modes(); ++i) EXPECT_GE(d.frequency_hz(i), f_full(i) * (1 - kRitzTol)) << i;
    std::printf("  free-free, n = %d: max |alpha| %.1e, |h| %.1e; f1 %.5f Hz (free-free %.5f)\n", n, am, hm,
                d.frequency_hz(0), f_full(0));
  }
}

TEST(CraigBampton, CompletenessRatiosAreBoundedByOneAndGrowWithTheSet) {
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  for (int n : {1, 4, 16}) {
    const SetRun r = solve(cb_set(n, true), "revolute");  // a revolute joint has a joint check (l . h_i)
    const Completeness& c = r.res.report.completeness;
    EXPECT_FALSE(r.res.report.joint_checks.empty());
    for (int a = 0; a < 3; ++a) {
      EXPECT_LE(c.inertia(a), 1 + kRitzTol);
      EXPECT_GE(c.inertia(a), previous(a) - kRitzTol);
    }
    std::printf("  n = %2d: inertia completeness %.5f %.5f %.5f, mass %.5f %.5f %.5f\n", n, c.inertia(0),
                c.inertia(1), c.inertia(2), c.mass(0), c.mass(1), c.mass(2));
    previous = c.inertia;
  }
}

TEST(CraigBampton, ConstraintDofsThatLeaveARigidMotionFreeAreRefused) {
  try {
    solve(cb_set(2, false, false, {1}), "free");
    FAIL() << "accepted";
  } catch (const NumericalError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("mode set 'cb'"));
    EXPECT_THAT(std::string(e.what()), HasSubstr("leave a rigid motion or a mechanism free"));
  } catch (const InputError& e) {
    // The eigen solve of a free body with one DOF fixed may refuse first; it must still name the set.
    EXPECT_THAT(std::string(e.what()), HasSubstr("mode set 'cb'"));
  }
}

}  // namespace
}  // namespace fmbd::modes
