// Issue-4 acceptance, mode sets of a uniform beam against the paper's
// closed forms (assumed-modes-paper.txt, Example 1 and 2, Eqs. 27-36):
//   cantilever modes: H_i = b3 . h_i = 2 sigma sqrt(rho sigma) / lambda_i^2 (31),
//     psi_i(sigma) = +-2 / sqrt(rho sigma), H H^T / I0 = 0.9986 (NM = 3) and
//     0.9994 (NM = 4) (Sec. III.A, text after Table 2);
//   pinned-free modes about b3: b3 . h_i = 0 (28);
//   free-free modes: alpha_i = h_i = 0 (27-28, the linearised Tisserand frame);
//   pinned modes augmented with an end mass Me (Example 2): (H_i)_coupled =
//     H_i + Me sigma psi_i(sigma) = 0 (34) and mu_ik + Me psi_i psi_k = delta_ik (36).
// The beam: rho A = 1, sigma = 1, E Iz = 1 in the x-y plane (b1 = x, b2 = y,
// b3 = z), E Iy = 4 in x-z so the planes do not share frequencies; Iz/A = 1e-8
// so the FE rotary inertia (absent from Euler-Bernoulli) moves mode 5 by ~2e-6.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <vector>

#include "fem/assembly.hpp"
#include "modes/mode_set.hpp"
#include "uniform_beam.hpp"

namespace fmbd::modes {
namespace {

using namespace uniform_beam;
using ::testing::HasSubstr;

constexpr double kClosedFormTol = 1e-4;   // relative, FE (200 elements) vs Euler-Bernoulli, issue 4
constexpr double kPaperDigitsTol = 5e-5;  // the paper prints H H^T / I0 to four digits
constexpr double kOrthogonalTol = 1e-8;   // momentum coefficients that vanish by Eqs. 27-28, 34, 36, issue 4
constexpr int kElements = 200;
constexpr int kModes = 12;  // holds the first six x-y and five x-z bending modes

struct BeamRun {
  fem::Model model;
  ModeSetResult res;
};

BeamRun solve_set(const ModeSetSpec& set, const JointSpec& joint, std::vector<AugmentationSpec> aug = {}) {
  BeamRun r{straight_beam(kElements), {}};
  ComponentSpec spec = beam_spec(kElements + 1, joint);
  ModeSetSpec s = set;
  s.augmentation = std::move(aug);
  spec.mode_sets = {s};
  const fem::SystemMatrices KM = fem::assemble(r.model);
  r.res = compute_mode_set(spec, r.model, KM, s);
  return r;
}

// Indices of the x-y bending modes, in ascending frequency.
std::vector<int> xy_modes(const ModalData& d) {
  std::vector<int> out;
  for (int i = 0; i < d.num_modes(); ++i)
    if (tip_kind(d, i) == Kind::BendXY) out.push_back(i);
  return out;
}

TEST(ModeSetCantilever, MomentumCoefficientsTipValuesAndHughesSumsMatchTheClosedForm) {
  const BeamRun r = solve_set(mode_set("cantilever", kModes, {{"root", fixed()}}), revolute_z());
  const ModalData& d = r.res.data;
  ASSERT_EQ(d.num_modes(), kModes);
  const std::vector<int> xy = xy_modes(d);
  ASSERT_GE(xy.size(), 5u);
  const Interface& tip = d.interface("tip");
  double worst_h = 0, worst_tip = 0;
  for (int n = 1; n <= 5; ++n) {
    const int i = xy[n - 1];
    const double lambda = cantilever_lambda(n);
    const double H_ref = 2.0 / (lambda * lambda);                            // Eq. 31
    const double H_quad = integrate([n](double x) { return x * cantilever_psi(n, x); });  // int x psi dm
    // Eq. 31 against a quadrature of Eq. 29 (cosh - sinh cancels to ~1e-10 at lambda_5).
    EXPECT_NEAR(std::abs(H_quad) / H_ref, 1.0, 1e-9) << "closed form of Eq. 31 itself, mode " << n;
    const double eh = std::abs(std::abs(d.h(i, 2)) - H_ref) / H_ref;
    EXPECT_LT(eh, kClosedFormTol) << "mode " << n << ": |b3 . h| = " << std::abs(d.h(i, 2)) << ", 2/lambda^2 = " << H_ref;
    // psi_i(sigma) = +-2 for the mass-normalised cantilever (and so for Eq. 29 itself).
    EXPECT_NEAR(std::abs(cantilever_psi(n, 1.0)), 2.0, 1e-9);
    const double et = std::abs(std::abs(tip.phi(i, 1)) - 2.0) / 2.0;
    EXPECT_LT(et, kClosedFormTol) << "mode " << n << ": tip displacement " << tip.phi(i, 1);
    worst_h = std::max(worst_h, eh);
    worst_tip = std::max(worst_tip, et);
  }
  std::printf("  cantilever: |H_i| vs 2/lambda^2 worst rel. error %.2e; |psi_i(L)| vs 2 worst %.2e\n", worst_h,
              worst_tip);

  // Hughes' sums H H^T / I0 for NM = 3 and 4 (I0 = rho sigma^3 / 3; the FE I_q adds rho Iz L = 1e-8).
  const double I0 = d.I_q(2, 2);
  EXPECT_NEAR(I0, 1.0 / 3.0, 1e-7);
  const double paper[2] = {0.9986, 0.9994};
  for (int nm = 3; nm <= 4; ++nm) {
    double fe = 0, continuum = 0;
    for (int n = 1; n <= nm; ++n) {
      fe += d.h(xy[n - 1], 2) * d.h(xy[n - 1], 2) / I0;
      continuum += 12.0 / std::pow(cantilever_lambda(n), 4);  // (2/lambda^2)^2 / (1/3)
    }
    EXPECT_NEAR(continuum, paper[nm - 3], kPaperDigitsTol) << "NM = " << nm;
    EXPECT_NEAR(fe, paper[nm - 3], kPaperDigitsTol) << "NM = " << nm;
    EXPECT_LT(std::abs(fe / continuum - 1), kClosedFormTol) << "NM = " << nm;
    std::printf("  H H^T / I0, NM = %d: FE %.6f, continuum %.6f, paper %.4f\n", nm, fe, continuum, paper[nm - 3]);
  }

  // The report: the completeness ratio about z sums every mode of the set (the
  // x-z modes have b3 . h = 0), and the revolute joint check is max |H_i| / sqrt(I0).
  double sum_z = 0;
  for (int i : xy) sum_z += d.h(i, 2) * d.h(i, 2) / I0;
  EXPECT_NEAR(r.res.report.completeness.inertia(2), sum_z, 1e-10);
  ASSERT_EQ(r.res.report.joint_checks.size(), 1u);
  const double H1 = 2.0 / std::pow(cantilever_lambda(1), 2);
  EXPECT_LT(std::abs(r.res.report.joint_checks[0].body / (H1 / std::sqrt(1.0 / 3.0)) - 1), kClosedFormTol);
  // Cantilever modes on a revolute joint: the paper's Sec. III.A warning.
  bool warned = false;
  for (const auto& w : r.res.report.warnings) warned = warned || w.find("not pinned about that axis") != std::string::npos;
  EXPECT_TRUE(warned) << "no boundary-condition mismatch warning for cantilever modes on a revolute joint";
}

TEST(ModeSetPinned, AngularMomentumAboutThePinVanishes) {
  const BeamRun cant = solve_set(mode_set("cantilever", kModes, {{"root", fixed()}}), revolute_z());
  const BeamRun pin = solve_set(mode_set("pinned", kModes, {{"root", pinned_z()}}), revolute_z());
  const ModalData& c = cant.res.data;
  const ModalData& p = pin.res.data;
  EXPECT_EQ(pin.res.report.rigid_frequency_hz.size(), 1);
  const std::vector<int> xc = xy_modes(c), xp = xy_modes(p);
  ASSERT_GE(xc.size(), 5u);
  ASSERT_GE(xp.size(), 5u);
  double worst = 0;
  for (int n = 0; n < 5; ++n) {
    const double ratio = std::abs(p.h(xp[n], 2)) / std::abs(c.h(xc[n], 2));
    EXPECT_LT(ratio, kOrthogonalTol) << "x-y mode " << n + 1 << ": b3 . h = " << p.h(xp[n], 2);
    worst = std::max(worst, ratio);
  }
  for (int i = 0; i < p.num_modes(); ++i)
    EXPECT_LT(std::abs(p.h(i, 2)), kOrthogonalTol * std::abs(c.h(xc[0], 2))) << "mode " << i;
  std::printf("  pinned-free: max |b3 . h_i| / |H_i (cantilever)| = %.2e\n", worst);
  ASSERT_EQ(pin.res.report.joint_checks.size(), 1u);
  EXPECT_LT(pin.res.report.joint_checks[0].body, kOrthogonalTol);
  for (const auto& w : pin.res.report.warnings) EXPECT_THAT(w, ::testing::Not(HasSubstr("not pinned")));
}

TEST(ModeSetFreeFree, ModesCarryNoLinearOrAngularMomentum) {
  JointSpec free_joint;
  free_joint.type = "free";
  const BeamRun r = solve_set(mode_set("free-free", 10, {}), free_joint);
  const ModalData& d = r.res.data;
  EXPECT_EQ(r.res.report.rigid_frequency_hz.size(), 6);
  ASSERT_EQ(d.num_modes(), 10);
  double worst_alpha = 0, worst_h = 0;
  for (int i = 0; i < d.num_modes(); ++i)
    for (int a = 0; a < 3; ++a) {
      worst_alpha = std::max(worst_alpha, std::abs(d.alpha(i, a)) / std::sqrt(d.mass));
      worst_h = std::max(worst_h, std::abs(d.h(i, a)) / std::sqrt(d.I_q(a, a)));
    }
  EXPECT_LT(worst_alpha, kOrthogonalTol);
  EXPECT_LT(worst_h, kOrthogonalTol);
  std::printf("  free-free: max |alpha_i.e_a| / sqrt(m) = %.2e, max |h_i.e_a| / sqrt(I_q,aa) = %.2e\n", worst_alpha,
              worst_h);
  ASSERT_EQ(r.res.report.joint_checks.size(), 6u);
  for (const auto& c : r.res.report.joint_checks) EXPECT_LT(c.body, kOrthogonalTol) << c.dof;
}

TEST(ModeSetAugmented, PinnedModesWithEndMassDecoupleRigidAndElasticMotion) {
  // Paper Example 2: Me = 0.5 m at the tip, pinned about b3 at the root.
  constexpr double kMe = 0.5;
  AugmentationSpec a;
  a.interface = "tip";
  a.M = fem::point_mass_matrix(kMe, Mat3::Zero(), Vec3::Zero());
  const BeamRun r = solve_set(mode_set("pinned-augmented", kModes, {{"root", pinned_z()}}), revolute_z(), {a});
  const ModalData& d = r.res.data;
  const int nm = d.num_modes();
  ASSERT_EQ(nm, kModes);
  EXPECT_NEAR(d.mass, 1.0, 1e-12) << "the augmentation is not the body's mass";
  const Interface& tip = d.interface("tip");
  ASSERT_NEAR(tip.position.x(), 1.0, 1e-14);
  const double scale = std::sqrt(d.I_q(2, 2) + kMe);  // |h_coupled| <= sqrt(I0 + Me sigma^2)
  double worst_h = 0, body_h = 0;
  for (int i = 0; i < nm; ++i) {
    // Eq. 34 in 3D: h_i + Me p_tip x phi_i(tip), about b3.
    const Vec3 coupled = Vec3(d.h.row(i)) + kMe * tip.position.cross(Vec3(tip.phi.row(i)));
    worst_h = std::max(worst_h, std::abs(coupled.z()) / scale);
    body_h = std::max(body_h, std::abs(d.h(i, 2)) / scale);
  }
  EXPECT_LT(worst_h, kOrthogonalTol);
  EXPECT_GT(body_h, 1e-2) << "the body-alone H_i should not vanish (the end mass matters)";
  // Eq. 36: mu_ik + Me psi_i(sigma) psi_k(sigma) = delta_ik (all three tip components).
  const Eigen::MatrixXd mu = d.modal_mass + kMe * tip.phi * tip.phi.transpose();
  const double worst_mu = (mu - Eigen::MatrixXd::Identity(nm, nm)).cwiseAbs().maxCoeff();
  EXPECT_LT(worst_mu, kOrthogonalTol);
  const double body_mu = (d.modal_mass - Eigen::MatrixXd::Identity(nm, nm)).cwiseAbs().maxCoeff();
  EXPECT_GT(body_mu, 1e-2) << "modal_mass is over the body alone, so not the identity (modal-file.md)";
  std::printf("  augmented pinned: max |(H_i)_coupled| / sqrt(I0 + Me) = %.2e (body alone %.2e); "
              "max |mu + Me psi psi^T - I| = %.2e\n",
              worst_h, body_h, worst_mu);
  ASSERT_EQ(r.res.report.joint_checks.size(), 1u);
  EXPECT_LT(r.res.report.joint_checks[0].coupled, kOrthogonalTol);
  EXPECT_GT(r.res.report.joint_checks[0].body, 1e-2);
  ASSERT_EQ(d.boundary.size(), 2u);
  bool recorded = false;
  for (const auto& b : d.boundary)
    if (b.interface == "tip") recorded = b.augmented && std::abs(b.augmentation(0, 0) - kMe) < 1e-15;
  EXPECT_TRUE(recorded) << "the tip's boundary record does not hold the augmentation";
}

}  // namespace
}  // namespace fmbd::modes
