// The engine with a raw Craig-Bampton basis (issue 15): shapes that are not
// eigenvectors, so /modes/modal_mass and /modes/modal_stiffness are full
// matrices (modal-file contract). Identity: the raw and the orthogonalised
// basis of one set span the same space, so the assembled model of a body
// clamped to the ground has the same frequencies with either file, and they
// are the orthogonalised set's own (its reduced eigenproblem). A damping
// ratio per shape has no meaning for the raw basis and is refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "fem/assembly.hpp"
#include "core/errors.hpp"
#include "modes/mode_set.hpp"
#include "multibody/linearize.hpp"
#include "multibody/system.hpp"
#include "../modes/uniform_beam.hpp"
#include "stiff_cases.hpp"

namespace mb = fmbd::multibody;
using ::testing::HasSubstr;

namespace {

constexpr double kSameSpanTol = 1e-8;  // relative, frequencies of one span from two bases (raw is ill-conditioned)
constexpr int kElements = 40;

std::shared_ptr<const fmbd::modes::ModalData> cb_set(bool raw) {
  using namespace uniform_beam;
  const fmbd::fem::Model model = straight_beam(kElements);
  fmbd::modes::JointSpec clamp;
  clamp.type = "fixed";
  fmbd::modes::ComponentSpec spec = beam_spec(kElements + 1, clamp);
  fmbd::modes::ModeSetSpec set = mode_set(raw ? "cb-raw" : "cb", 4, {{"root", fixed()}});
  set.craig_bampton = {{"tip", {0, 1, 2, 3, 4, 5}}};
  set.raw_basis = raw;
  spec.mode_sets = {set};
  auto res = fmbd::modes::compute_mode_set(spec, model, fmbd::fem::assemble(model), set);
  return std::make_shared<const fmbd::modes::ModalData>(std::move(res.data));
}

mb::System clamped(std::shared_ptr<const fmbd::modes::ModalData> d, std::optional<Eigen::VectorXd> zeta = {}) {
  mb::SystemSpec spec;
  mb::BodySpec b;
  b.name = "beam";
  b.data = std::move(d);
  b.damping_ratio = std::move(zeta);
  spec.bodies.push_back(b);
  spec.joints.push_back(stiffcases::locked_joint("clamp", "", "", "beam"));  // to the ground
  return mb::build_system(spec);
}

}  // namespace

TEST(FullModalMatrices, RawAndOrthogonalBasesGiveTheSameAssembledFrequencies) {
  const auto raw = cb_set(true), orth = cb_set(false);
  ASSERT_EQ(raw->attributes.at("basis"), "raw");
  const mb::System s_raw = clamped(raw), s_orth = clamped(orth);
  const mb::Linearization l_raw = mb::linearize(s_raw, mb::initial_state(s_raw));
  const mb::Linearization l_orth = mb::linearize(s_orth, mb::initial_state(s_orth));
  ASSERT_EQ(l_raw.frequencies_hz.size(), orth->num_modes());
  ASSERT_EQ(l_orth.frequencies_hz.size(), orth->num_modes());
  for (int i = 0; i < orth->num_modes(); ++i) {
    EXPECT_NEAR(l_raw.frequencies_hz(i) / orth->frequency_hz(i), 1.0, kSameSpanTol) << "mode " << i + 1;
    EXPECT_NEAR(l_orth.frequencies_hz(i) / orth->frequency_hz(i), 1.0, kSameSpanTol) << "mode " << i + 1;
  }
}

TEST(FullModalMatrices, ADampingRatioPerShapeIsRefusedForARawBasis) {
  const auto raw = cb_set(true);
  try {
    clamped(raw, Eigen::VectorXd::Constant(raw->num_modes(), 0.01));
    FAIL() << "accepted";
  } catch (const fmbd::InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("damping_ratio: expected a modal file whose /modes/modal_stiffness "
                                                 "is diagonal"));
    EXPECT_THAT(std::string(e.what()), HasSubstr("a raw basis"));
  }
}
