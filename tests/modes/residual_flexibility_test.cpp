// Residual-flexibility sets (modes/residual_flexibility.hpp) on the uniform
// beam of uniform_beam.hpp, against closed forms, identities and a second
// algorithm:
//   - a cantilever (clamped root, free tip) with residual flexibility at the
//     tip reproduces the closed-form static tip flexibility for any number of
//     kept modes, with or without an augmentation mass at the tip (the
//     flexibility does not depend on the mass; the shapes' metric does);
//   - the kept normal modes' frequencies are among the set's (the attachment
//     shapes are K- and M-orthogonal to them);
//   - a free-free beam: the set's interface flexibility equals the elastic
//     (inertia-relief) flexibility computed with another support (the middle
//     node clamped instead of q) by a dense factorisation (a second
//     algorithm; any statically determinate support gives the same one), and
//     the shapes carry no momentum (alpha = h = 0);
//   - an error of a kept mode along a dropped one changes the shapes by the
//     first-order closed form (damped by the dropped mode's frequency).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>

#include "component_modes.hpp"
#include "fem/assembly.hpp"
#include "core/errors.hpp"
#include "fem/constraints.hpp"
#include "modes/basis_operators.hpp"
#include "modes/mode_set.hpp"
#include "modes/residual_flexibility.hpp"

namespace fmbd::modes {
namespace {

using namespace uniform_beam;
using namespace component_modes;
using ::testing::HasSubstr;

constexpr double kStaticTol = 1e-8;    // static flexibility: exact up to round-off of K
constexpr double kDenseTol = 1e-8;     // against the dense inertia-relief flexibility
constexpr double kFrequencyTol = 1e-9; // kept frequencies found again in the orthogonalised set
constexpr double kMomentumTol = 1e-9;  // alpha, h of shapes M-orthogonal to the rigid motions

struct SetRun {
  fem::Model model;
  ModeSetResult res;
};

JointSpec joint(const std::string& type) {
  JointSpec j;
  j.type = type;
  return j;
}

SetRun solve(int elements, const ModeSetSpec& set, const std::string& joint_type) {
  SetRun r{straight_beam(elements), {}};
  ComponentSpec spec = beam_spec(elements + 1, joint(joint_type));
  spec.mode_sets = {set};
  r.res = compute_mode_set(spec, r.model, fem::assemble(r.model), set);
  return r;
}

ModeSetSpec rf_set(int modes, bool clamped_root, bool raw = false) {
  ModeSetSpec s = mode_set("rf", modes, {});
  if (clamped_root) s.boundary = {{"root", fixed()}};
  s.residual_flexibility = {"tip"};
  s.raw_basis = raw;
  s.geometric_stiffness = false;
  return s;
}

TEST(ResidualFlexibility, CantileverTipFlexibilityIsExactForAnyNumberOfKeptModes) {
  const auto C = cantilever_tip_flexibility();
  for (bool augmented : {false, true})
    for (bool raw : {false, true})
      for (int n : {1, 3, 10}) {
        ModeSetSpec s = rf_set(n, true, raw);
        if (augmented) {
          AugmentationSpec a;
          a.interface = "tip";
          a.M = fem::Mat6::Zero();
          a.M.diagonal() << 0.5, 0.5, 0.5, 0.01, 0.01, 0.01;
          s.augmentation = {a};
        }
        const SetRun r = solve(60, s, "fixed");
        const double e = scaled_difference(modal_flexibility(r.res.data, "tip"), C);
        std::printf("  %s%s, %2d kept modes + 6 shapes: tip flexibility error %.2e\n", raw ? "raw" : "orthogonal",
                    augmented ? ", augmented" : "", n, e);
        EXPECT_EQ(r.res.data.num_modes(), n + 6);
        EXPECT_LT(e, kStaticTol) << n << (raw ? " raw" : "") << (augmented ? " augmented" : "");
      }
}

TEST(ResidualFlexibility, KeptModesAreUnchanged) {
  ModeSetSpec normal = mode_set("cantilever", 5, {{"root", fixed()}});
  normal.geometric_stiffness = false;
  const Eigen::VectorXd f0 = solve(60, normal, "fixed").res.data.frequency_hz;
  const ModalData d = solve(60, rf_set(5, true), "fixed").res.data;
  EXPECT_THAT(d.attributes.at("shapes"), HasSubstr("residual-flexibility (attachment) shapes"));
  for (int i = 0; i < f0.size(); ++i) {
    double nearest = 1e300;
    for (int k = 0; k < d.num_modes(); ++k) nearest = std::min(nearest, std::abs(d.frequency_hz(k) / f0(i) - 1));
    EXPECT_LT(nearest, kFrequencyTol) << "kept mode " << i + 1;
  }
}

TEST(ResidualFlexibility, FreeFreeInterfaceFlexibilityEqualsTheInertiaReliefFlexibility) {
  constexpr int kSmall = 20;  // 126 DOFs, dense
  SetRun r = solve(kSmall, rf_set(4, false), "free");
  const ModalData& d = r.res.data;
  EXPECT_THAT(d.attributes.at("shapes"), HasSubstr("inertia-relief flexibility"));
  EXPECT_LT(d.alpha.cwiseAbs().maxCoeff() / std::sqrt(d.mass), kMomentumTol);
  EXPECT_LT(d.h.cwiseAbs().maxCoeff() / std::sqrt(d.I_q.diagonal().maxCoeff()), kMomentumTol);
  // Second algorithm: the inertia-relief flexibility P^T G_c P with another
  // statically determinate support (the middle node clamped, not q), by a
  // dense LDL^T of the whole model's K; P = I - M R (R^T M R)^{-1} R^T.
  const fem::SystemMatrices KM = fem::assemble(r.model);
  const Eigen::MatrixXd K(KM.K), M(KM.M);
  const int n = static_cast<int>(K.rows()), mid = 6 * (kSmall / 2), tip = 6 * kSmall;
  std::vector<int> keep;
  for (int i = 0; i < n; ++i)
    if (i < mid || i >= mid + 6) keep.push_back(i);
  const Eigen::MatrixXd R = fem::rigid_body_modes(r.model, Vec3::Zero());
  const Eigen::MatrixXd MR = M * R, RtMR = R.transpose() * MR;
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(n, 6);
  F.middleRows<6>(tip).setIdentity();
  const Eigen::MatrixXd PF = F - MR * RtMR.ldlt().solve(R.transpose() * F);
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(n, 6);
  const Eigen::MatrixXd Kc = K(keep, keep), Fc = PF(keep, Eigen::all);
  const Eigen::MatrixXd Uc = Kc.ldlt().solve(Fc);
  for (size_t i = 0; i < keep.size(); ++i) U.row(keep[i]) = Uc.row(i);
  U -= R * RtMR.ldlt().solve(MR.transpose() * U);
  const Eigen::Matrix<double, 6, 6> G = U.middleRows<6>(tip);
  const double e = scaled_difference(modal_flexibility(d, "tip"), G);
  std::printf("  free-free, 4 kept modes + 6 shapes: interface flexibility vs dense inertia relief %.2e\n", e);
  EXPECT_LT(e, kDenseTol);
}

}  // namespace
}  // namespace fmbd::modes

namespace fmbd::modes {
namespace {

// The shapes' sensitivity to an error in the kept modes, to first order in
// closed form: with kept mode 1 off by epsilon along a dropped mode d
// (phi_1 + epsilon phi_d), Psi_r = G_e (F - M_aug Phi Phi^T F) changes
// outside span(Phi) by -epsilon phi_d (phi_1^T F) / omega_d^2, where
// G_e F - Phi Lambda^-1 Phi^T F would change by -epsilon phi_d (phi_1^T F) /
// omega_1^2 (omega_d^2 / omega_1^2 = 66 times more here; the second-order
// terms are epsilon times that relative). A tip mass 100
// times the beam's makes the kept modes carry nearly all the tip flexibility
// (modes/residual_flexibility.hpp says why that matters). The modes come
// from a dense eigensolver (a second algorithm).
TEST(ResidualFlexibility, KeptModeErrorIsDampedByTheDroppedModesFrequency) {
  constexpr int kElements = 20, kKept = 2;
  constexpr double kEpsilon = 1e-7, kFirstOrderTol = 1e-3;
  const fem::Model model = straight_beam(kElements);
  const fem::SystemMatrices KM = fem::assemble(model);
  fem::Mat6 tip_mass = fem::Mat6::Zero();
  tip_mass.diagonal() << 100, 100, 100, 1, 1, 1;
  const fem::SparseMatrix M_aug = KM.M + fem::assemble_point_masses(model, {{"tip mass", kElements, tip_mass}});
  const std::vector<fem::NodeCondition> conditions = {fem::NodeCondition::fixed(0, "root")};
  const fem::Reduction red = fem::build_reduction(model, conditions);
  const Eigen::MatrixXd Kr(fem::congruence(red.T, KM.K)), Mr(fem::congruence(red.T, M_aug));
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kr, Mr);
  const Eigen::MatrixXd X = red.T * es.eigenvectors();  // M_aug-normalised, ascending
  const Eigen::MatrixXd Phi = X.leftCols(kKept);
  const Eigen::VectorXd phi_d = X.col(kKept);
  const double omega2_1 = es.eigenvalues()(0), omega2_d = es.eigenvalues()(kKept);
  const Eigen::MatrixXd F = interface_unit_loads(model, {kElements});
  const BasisOperators ops = serial_basis_operators(model, KM.K, M_aug);
  auto shapes = [&](const Eigen::MatrixXd& P) {
    return residual_flexibility_shapes(model, ops, conditions, red, 0, F, P, "test");
  };
  Eigen::MatrixXd Phi_e = Phi;
  Phi_e.col(0) += kEpsilon * phi_d;
  Eigen::MatrixXd d = shapes(Phi_e) - shapes(Phi);
  d -= Phi * (Phi.transpose() * (M_aug * d));  // outside span(Phi)
  const Eigen::RowVectorXd c1 = Phi.col(0).transpose() * F;
  const Eigen::MatrixXd predicted = -kEpsilon / omega2_d * phi_d * c1;
  auto m_norm = [&](const Eigen::MatrixXd& A) { return std::sqrt((A.transpose() * M_aug * A).trace()); };
  const double e = m_norm(d - predicted) / m_norm(predicted);
  std::printf("  kept mode 1 off by %.0e along mode %d (omega_d^2 / omega_1^2 = %.0f): shapes' change outside "
              "span(Phi) against first order %.2e\n", kEpsilon, kKept + 1, omega2_d / omega2_1, e);
  EXPECT_LT(e, kFirstOrderTol);
}

}  // namespace
}  // namespace fmbd::modes
