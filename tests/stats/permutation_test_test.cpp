// The permutation test of a difference in means, its shift-model critical value, power and
// smallest detectable difference, and the combined test of several, on hand-enumerated cases.
#include "stats/permutation_test.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <vector>

#include "common/error.h"
#include "common/rng.h"
#include "stats/combined_permutation_test.h"
#include "stats/permutation_shift.h"

namespace codelevel::stats {
namespace {

TEST(PermutationTest, TwoAgainstTwoMatchesTheSixSplits) {
  // {1, 2} vs {3, 4}: the 6 splits of {1, 2, 3, 4} give mean(a) - mean(b) = -2, -1, 0, 0, 1, 2,
  // so P(|T| >= 2) = 2/6.
  const std::vector<double> a{1, 2}, b{3, 4};
  const PermutationTest t = permutation_test(a, b, 60000, 7);
  EXPECT_DOUBLE_EQ(t.diff, -2.0);
  EXPECT_EQ(t.n_a, 2);
  EXPECT_EQ(t.n_b, 2);
  EXPECT_NEAR(t.pooled_sd, std::sqrt(5.0 / 3.0), 1e-15);
  std::set<double> support(t.null_diffs.begin(), t.null_diffs.end());
  EXPECT_EQ(support, (std::set<double>{-2, -1, 0, 1, 2}));
  // Binomial sd of the share at 60000 draws: sqrt(2/9 / 60000) = 0.0019.
  EXPECT_NEAR(t.p_value, 1.0 / 3.0, 0.01);
  int zeros = 0;
  for (double x : t.null_diffs) zeros += x == 0.0;
  EXPECT_NEAR(zeros / 60000.0, 2.0 / 6.0, 0.01);
}

TEST(PermutationTest, TheSeedFixesTheDrawsAndAnotherSeedChangesThem) {
  const std::vector<double> a{3, 9, 4}, b{1, 5, 9, 2, 6, 5};
  const PermutationTest x = permutation_test(a, b, 200, 11);
  const PermutationTest y = permutation_test(a, b, 200, 11);
  const PermutationTest z = permutation_test(a, b, 200, 12);
  EXPECT_EQ(x.null_diffs, y.null_diffs);
  EXPECT_NE(x.null_diffs, z.null_diffs);
}

TEST(PermutationTest, MonteCarloPCountsTiesDespiteRounding) {
  const std::vector<double> null{1, -3, 0.5, 2};
  // |-3| and |2| reach 2: (1 + 2) / (4 + 1).
  EXPECT_DOUBLE_EQ(monte_carlo_p(null, 2.0), 0.6);
  EXPECT_DOUBLE_EQ(monte_carlo_p(null, -2.0 - 1e-12), 0.6);
  EXPECT_DOUBLE_EQ(monte_carlo_p(null, 3.5), 0.2);
}

TEST(PermutationTest, HoldsItsLevelOnSkewedScoresWithThreeAgents) {
  // 3 agents against 20, both exponential (skewed): under H0 the rejection rate at 0.05 is at
  // most 0.05 whatever the distribution; 600 checks give a binomial sd of 0.009.
  Rng rng(2024);
  int rejected = 0;
  for (int k = 0; k < 600; ++k) {
    std::vector<double> a, b;
    for (int i = 0; i < 3; ++i) a.push_back(-std::log(1.0 - rng.uniform()));
    for (int i = 0; i < 20; ++i) b.push_back(-std::log(1.0 - rng.uniform()));
    rejected += permutation_test(a, b, 999, 100 + k).p_value < 0.05;
  }
  EXPECT_LE(rejected / 600.0, 0.05 + 3 * 0.009);
  EXPECT_GT(rejected, 0);
}

TEST(PermutationTest, EmptyArmOrNonFiniteValueIsAnInputError) {
  const std::vector<double> a{1, 2}, none;
  EXPECT_THROW(permutation_test(a, none, 10, 0), InputError);
  const std::vector<double> bad{1, std::numeric_limits<double>::infinity()};
  EXPECT_THROW(permutation_test(a, bad, 10, 0), InputError);
  EXPECT_THROW(permutation_test(a, a, 0, 0), InputError);
}

TEST(PermutationShift, CriticalValueAgreesWithTheMonteCarloP) {
  // B = 10, alpha 0.5: at most J = ceil(0.5 x 11 - 1) - 1 = 4 draws may exceed; |T| descending
  // 4, 4, 3, 3, 2, 2, 1, 1, 0, 0, so c = 2.
  const std::vector<double> null{-3, -2, -1, 0, 1, 2, 3, 4, -4, 0};
  EXPECT_DOUBLE_EQ(shift_critical(null, 0.5), 2.0);
  EXPECT_LT(monte_carlo_p(null, 2.5), 0.5);             // beyond c: (1 + 4) / 11
  EXPECT_GE(monte_carlo_p(null, 2.0), 0.5);             // at c: (1 + 6) / 11
  EXPECT_TRUE(std::isinf(shift_critical(null, 0.05)));  // J = -1: 10 draws cannot reach 0.05
  // |T + 1| > 2 for T = 2, 3, 4, -4: power 4/10.
  EXPECT_DOUBLE_EQ(shift_power(null, 1.0, 0.5), 0.4);
}

TEST(PermutationShift, SmallestDetectableDifferenceTakesTheWorseDirection) {
  // |T| descending 5, 4, 3, 1, 1, 1, 1, 0, 0, 0: c(0.5) = 1. Power 0.8 needs 8 of 10 draws past
  // c: upward c - T_(2) = 1 - (-1) = 2, downward c + T_(7) = 1 + 3 = 4.
  const std::vector<double> null{-1, -1, -1, -1, 0, 0, 0, 3, 4, 5};
  EXPECT_DOUBLE_EQ(shift_critical(null, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(shift_min_detectable(null, 0.5, 0.8), 4.0);
  EXPECT_GE(shift_power(null, -4.0 - 1e-9, 0.5), 0.8);
  EXPECT_GE(shift_power(null, 4.0 + 1e-9, 0.5), 0.8);
  // Just short of it the near tail holds 7 draws (T <= 0); the neglected far tail (T = 5 reaches
  // 1 + 1e-9 > c) brings the power to 0.8: why the power there is at least p.
  EXPECT_DOUBLE_EQ(shift_power(null, -4.0 + 1e-9, 0.5), 0.8);
  EXPECT_THROW(shift_critical({}, 0.5), InputError);
  EXPECT_THROW(shift_min_detectable(null, 0.5, 1.0), InputError);
}

TEST(CombinedPermutationTest, SumsStandardisedDifferencesDrawByDraw) {
  PermutationTest t1, t2, flat;
  // w1 = 1 / (1 x sqrt(1/2 + 1/2)) = 1; w2 = 1 / (0.5 x sqrt(1/8 + 1/8)) = 4.
  t1.diff = 1.0;
  t1.n_a = t1.n_b = 2;
  t1.pooled_sd = 1.0;
  t1.null_diffs = {1.0, -1.0, 0.0};
  t2.diff = 2.0;
  t2.n_a = t2.n_b = 8;
  t2.pooled_sd = 0.5;
  t2.null_diffs = {0.5, 0.0, -0.25};
  flat.n_a = flat.n_b = 3;
  flat.null_diffs = {0.0, 0.0, 0.0};
  const CombinedPermutationTest c = combine_permutation_tests({&t1, &t2, &flat});
  EXPECT_DOUBLE_EQ(c.weights[0], 1.0);
  EXPECT_DOUBLE_EQ(c.weights[1], 4.0);
  EXPECT_DOUBLE_EQ(c.weights[2], 0.0);
  EXPECT_EQ(c.tests, 2);
  EXPECT_DOUBLE_EQ(c.statistic, 9.0);  // 1 x 1 + 4 x 2
  EXPECT_EQ(c.null, (std::vector<double>{3.0, -1.0, -1.0}));
  EXPECT_DOUBLE_EQ(c.p_value, 0.25);  // no draw reaches 9: 1 / (3 + 1)
  PermutationTest other = t1;
  other.null_diffs = {1.0};
  EXPECT_THROW(combine_permutation_tests({&t1, &other}), InputError);
  EXPECT_THROW(combine_permutation_tests({}), InputError);
}

}  // namespace
}  // namespace codelevel::stats
