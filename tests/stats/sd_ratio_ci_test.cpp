// Bonett's interval of a ratio of standard deviations (stats/sd_ratio_ci.h), on samples whose
// values were computed by hand from the header's formulas (a Python transcription, and R's
// statpsych::ci.ratio.sd2 for its documented example).
#include "stats/sd_ratio_ci.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/error.h"

namespace codelevel::stats {
namespace {

TEST(SdRatioCi, StatpsychsDocumentedExample) {
  // statpsych::ci.ratio.sd2(.05, y1, y2): SD1/SD2 0.8854257, LL 0.486279, UL 1.728396.
  // By hand: n = 10 each, trim 1 / (2 sqrt 6) = 0.204 cuts 2 values from each end, so the
  // centres are (29 + 32 + 34 + 35 + 37 + 39) / 6 = 34.333 and 42.333; v1 = 32.622, v2 = 41.611;
  // c0 = 1 (equal n).
  const std::vector<double> y1 = {32, 39, 26, 35, 43, 27, 40, 37, 34, 29};
  const std::vector<double> y2 = {36, 44, 47, 42, 49, 39, 46, 31, 33, 48};
  const SdRatioCi c = bonett_sd_ratio_ci(y1, y2, 0.95);
  EXPECT_NEAR(c.ratio, std::sqrt(32.6222222222222 / 41.6111111111111), 1e-12);
  EXPECT_NEAR(c.ratio, 0.8854257, 1e-7);
  EXPECT_NEAR(c.lo, 0.486279, 1e-6);
  EXPECT_NEAR(c.hi, 1.728396, 1e-6);
  EXPECT_DOUBLE_EQ(c.confidence, 0.95);
  // The interval holds 1 up to alpha = 0.654 (bisection of the same formulas).
  EXPECT_NEAR(bonett_sd_ratio_p(y1, y2), 0.6540333, 1e-6);
}

TEST(SdRatioCi, UnequalSizesAndASpreadTwiceAndAHalf) {
  // a = 2, 4, ..., 18 (n 9, v 30, trimmed centre 10), b = 1..8 (n 8, v 6, centre 4.5): ratio
  // sqrt(5); c0 = (9 / (9 - 1.96)) ((8 - 1.96) / 8) = 0.96520; interval [1.13115, 4.26916].
  const std::vector<double> a = {2, 4, 6, 8, 10, 12, 14, 16, 18};
  const std::vector<double> b = {1, 2, 3, 4, 5, 6, 7, 8};
  const SdRatioCi c = bonett_sd_ratio_ci(a, b, 0.95);
  EXPECT_NEAR(c.ratio, std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(c.lo, 1.1311464, 1e-6);
  EXPECT_NEAR(c.hi, 4.2691595, 1e-6);
  const double p = bonett_sd_ratio_p(a, b);
  EXPECT_NEAR(p, 0.0263644, 1e-6);
  // At the level 1 - p the interval's lower end is 1.
  EXPECT_NEAR(bonett_sd_ratio_ci(a, b, 1.0 - p).lo, 1.0, 1e-6);
}

TEST(SdRatioCi, SwappingTheArmsInvertsTheRatioNotTheP) {
  const std::vector<double> a = {2, 4, 6, 8, 10, 12, 14, 16, 18};
  const std::vector<double> b = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_NEAR(bonett_sd_ratio_ci(b, a, 0.95).ratio, 1.0 / std::sqrt(5.0), 1e-12);
  // c0 is not symmetric in the arms, so the swapped p differs slightly, but stays below 0.05.
  EXPECT_LT(bonett_sd_ratio_p(b, a), 0.05);
}

TEST(SdRatioCi, FiveValuesPerArmGiveAPAgreeingWithTheInterval) {
  // At n = 5 the interval exists only while z < 5, i.e. alpha > 2 (1 - Phi(5)) = 5.733e-7; the
  // p's search starts there (it returned 0 for any sample of 5 before). Equal spreads: the 95%
  // interval holds 1 and so p > 0.05.
  const std::vector<double> a = {1, 2, 3, 4, 5};
  const std::vector<double> b = {11, 13, 12, 15, 14};
  const SdRatioCi c = bonett_sd_ratio_ci(a, b, 0.95);
  EXPECT_DOUBLE_EQ(c.ratio, 1.0);
  EXPECT_LT(c.lo, 1.0);
  EXPECT_GT(c.hi, 1.0);
  EXPECT_GT(bonett_sd_ratio_p(a, b), 0.05);
  // A spread ten times as wide: p small, yet never below the floor, and the interval at 1 - p
  // has an end at 1 when p is above the floor.
  const std::vector<double> wide = {10, 20, 30, 40, 50};
  const double p = bonett_sd_ratio_p(wide, a);
  EXPECT_GE(p, 5.733e-7);
  EXPECT_LT(p, 0.05);
  if (p > 1e-6) {
    EXPECT_NEAR(bonett_sd_ratio_ci(wide, a, 1.0 - p).lo, 1.0, 1e-6);
  }
}

TEST(SdRatioCi, FiveAgainstThirtySevenIsNotFooledByTheFloor) {
  // Arms of 5 and 37 (the push study's first Humanoid-v2 exports): near the floor alpha, z -> 5
  // and c0 = 5 / (5 - z) (37 - z) / 37 grows without bound, so the interval excludes 1 there
  // although the 95% one holds it. The p agrees with the 95% interval and, above the floor,
  // the interval at level 1 - p has an end at 1.
  const std::vector<double> five = {1, 2, 3, 4, 5};
  std::vector<double> many;
  for (int i = 0; i < 37; ++i) many.push_back(static_cast<double>((i * 7) % 37) / 7.0);
  const SdRatioCi c = bonett_sd_ratio_ci(five, many, 0.95);
  ASSERT_LT(c.lo, 1.0);
  ASSERT_GT(c.hi, 1.0);
  const double p = bonett_sd_ratio_p(five, many);
  EXPECT_GT(p, 0.05);
  const SdRatioCi at_p = bonett_sd_ratio_ci(five, many, 1.0 - p);
  EXPECT_NEAR(std::min(std::abs(at_p.lo - 1.0), std::abs(at_p.hi - 1.0)), 0.0, 1e-6);
}

TEST(SdRatioCi, RefusesWhatItCannotForm) {
  const std::vector<double> four = {1, 2, 3, 4};
  const std::vector<double> five = {1, 2, 3, 4, 5};
  const std::vector<double> flat = {3, 3, 3, 3, 3};
  EXPECT_THROW(bonett_sd_ratio_ci(four, five, 0.95), InputError);
  EXPECT_THROW(bonett_sd_ratio_ci(five, flat, 0.95), InputError);
  EXPECT_THROW(bonett_sd_ratio_ci(five, five, 1.0), InputError);
  EXPECT_NO_THROW(bonett_sd_ratio_ci(five, five, 0.95));
}

}  // namespace
}  // namespace codelevel::stats
