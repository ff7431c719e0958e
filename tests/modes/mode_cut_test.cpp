// modes/mode_cut.hpp: a count or cutoff never splits a degenerate multiplet.
// References: hand-made frequency lists with pairs and triplets at the
// boundary (roundoff-split, 1e-10 relative, as FE pairs of symmetric sections)
// and real splittings (1e-4, the smallest of the SRMS sets) that must not merge.
#include "modes/mode_cut.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/errors.hpp"

namespace fmbd::modes {
namespace {

using ::testing::HasSubstr;

constexpr double kRoundoffSplit = 1e-10;  // relative: an FE pair of a symmetric section
constexpr double kRealSplit = 1e-4;       // relative: the closest distinct SRMS modes

Eigen::VectorXd freqs(std::initializer_list<double> f) {
  Eigen::VectorXd v(f.size());
  int i = 0;
  for (double x : f) v(i++) = x;
  return v;
}

// 1, 2 (pair), 3, 4 4 4 (triplet), 5
const Eigen::VectorXd kSet = freqs(
    {1.0, 2.0, 2.0 * (1 + kRoundoffSplit), 3.0, 4.0, 4.0 * (1 + kRoundoffSplit), 4.0 * (1 + 2 * kRoundoffSplit), 5.0});

TEST(ModeCut, CountThatSplitsAPairTakesBoth) {
  const ModeCut c = cut_modes(kSet, CutRequest::modes(2));
  EXPECT_EQ(c.kept, 3);
  EXPECT_THAT(c.note, HasSubstr("modes: 2 would split the degenerate pair at 2 Hz (modes 2-3"));
  EXPECT_THAT(c.note, HasSubstr("kept 3 modes instead of 2"));
}

TEST(ModeCut, CountThatSplitsATripletTakesAllThree) {
  for (int k : {5, 6}) {
    const ModeCut c = cut_modes(kSet, CutRequest::modes(k));
    EXPECT_EQ(c.kept, 7) << "count " << k;
    EXPECT_THAT(c.note, HasSubstr("degenerate triplet at 4 Hz (modes 5-7"));
  }
}

TEST(ModeCut, CutoffThatSplitsAPairOrTripletTakesTheWhole) {
  // A cutoff at the lower member keeps it and, through the extension, its partners.
  ModeCut c = cut_modes(kSet, CutRequest::cutoff(2.0));
  EXPECT_EQ(c.kept, 3);
  EXPECT_THAT(c.note, HasSubstr("cutoff_hz: 2 would split the degenerate pair"));
  c = cut_modes(kSet, CutRequest::cutoff(4.0 * (1 + 1.5 * kRoundoffSplit)));
  EXPECT_EQ(c.kept, 7);
  EXPECT_THAT(c.note, HasSubstr("triplet"));
}

TEST(ModeCut, NothingIsExtendedBetweenMultiplets) {
  for (int k : {0, 1, 3, 4, 7, 8}) {
    const ModeCut c = cut_modes(kSet, CutRequest::modes(k));
    EXPECT_EQ(c.kept, k);
    EXPECT_TRUE(c.note.empty()) << c.note;
  }
  for (double fc : {0.5, 1.5, 2.5, 3.5, 4.5, 6.0}) EXPECT_TRUE(cut_modes(kSet, CutRequest::cutoff(fc)).note.empty());
}

TEST(ModeCut, DistinctModesCloserThanTheSrmsOnesStaySeparate) {
  const Eigen::VectorXd f = freqs({1.0, 1.0 * (1 + kRealSplit), 1.0 * (1 + 2 * kRealSplit)});
  for (int k = 0; k <= 3; ++k) {
    const ModeCut c = cut_modes(f, CutRequest::modes(k));
    EXPECT_EQ(c.kept, k);
    EXPECT_TRUE(c.note.empty());
  }
  EXPECT_TRUE(same_frequency(2.0, 2.0 * (1 + kRoundoffSplit)));
  EXPECT_FALSE(same_frequency(2.0, 2.0 * (1 + kRealSplit)));
}

TEST(ModeCut, AnExtensionToTheLastModeSaysMoreCannotBeAdded) {
  const Eigen::VectorXd f = freqs({1.0, 3.0, 3.0 * (1 + kRoundoffSplit)});
  const ModeCut c = cut_modes(f, CutRequest::modes(2));
  EXPECT_EQ(c.kept, 3);
  EXPECT_THAT(c.note, HasSubstr("ends at the last of the 3 modes available"));
  EXPECT_THAT(c.note, HasSubstr("cannot be added"));
  EXPECT_THAT(cut_modes(kSet, CutRequest::modes(2)).note, ::testing::Not(HasSubstr("cannot be added")));
}

TEST(ModeCut, BadRequestsAreRefused) {
  try {
    cut_modes(kSet, CutRequest::modes(9));
    FAIL() << "a count beyond the modes was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("expected a count in [0, 8], got 9"));
  }
  try {
    cut_modes(kSet, CutRequest::cutoff(-1));
    FAIL() << "a negative cutoff was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("expected a cutoff >= 0 Hz, got -1"));
  }
}

}  // namespace
}  // namespace fmbd::modes
