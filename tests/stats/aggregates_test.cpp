#include "stats/aggregates.h"

#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"
#include "stats/hypothesis_tests.h"

namespace codelevel::stats {
namespace {

TEST(Aggregates, IqmHandComputed) {
  // n = 4: cut floor(0.25 * 4) = 1 each end -> mean(2, 3) = 2.5.
  EXPECT_DOUBLE_EQ(iqm(std::vector<double>{4, 1, 3, 2}), 2.5);
  // n = 6: cut 1 -> sorted -50 1 2 3 4 100 -> mean(1, 2, 3, 4) = 2.5 (scipy trim_mean: 2.5).
  EXPECT_DOUBLE_EQ(iqm(std::vector<double>{1, 2, 3, 4, 100, -50}), 2.5);
  // n = 7: cut floor(1.75) = 1 -> sorted 1 2 3 4 5 7 1000 -> mean(2, 3, 4, 5, 7) = 4.2
  // (scipy trim_mean: 4.2; no fractional weighting).
  EXPECT_DOUBLE_EQ(iqm(std::vector<double>{5, 1, 4, 2, 3, 1000, 7}), 4.2);
  // n = 8: cut 2 -> middle 4 of 1..8 = mean(3, 4, 5, 6) = 4.5.
  EXPECT_DOUBLE_EQ(iqm(std::vector<double>{8, 7, 6, 5, 4, 3, 2, 1}), 4.5);
  // n = 3: cut 0 -> plain mean.
  EXPECT_DOUBLE_EQ(iqm(std::vector<double>{1, 2, 30}), 11.0);
}

TEST(Aggregates, IqmPooledOverTasks) {
  // Pooled {1, 2, 3, 4} u {5, 6, 7, 8} = 1..8 -> 4.5.
  EXPECT_DOUBLE_EQ(iqm_pooled({{1, 3, 2, 4}, {8, 5, 6, 7}}), 4.5);
}

TEST(Aggregates, IqmCiStratified) {
  const Strata constant = {std::vector<double>(10, 0.5), std::vector<double>(6, 0.5)};
  const StatCi c = iqm_ci(constant, {200, 0.95, 1});
  EXPECT_EQ(c.lo, 0.5);
  EXPECT_EQ(c.hi, 0.5);

  const Strata s = {{0.1, 0.5, 0.9, 0.4, 0.7, 0.3, 0.8}, {1.2, 0.2, 0.6, 0.9, 1.1, 0.0}};
  const StatCi a = iqm_ci(s, {1000, 0.95, 7});
  const StatCi b = iqm_ci(s, {1000, 0.95, 7});
  const StatCi d = iqm_ci(s, {1000, 0.95, 8});
  EXPECT_DOUBLE_EQ(a.value, iqm_pooled(s));
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  EXPECT_TRUE(a.lo != d.lo || a.hi != d.hi);
  EXPECT_LT(a.lo, a.value);
  EXPECT_GT(a.hi, a.value);
  EXPECT_THROW(iqm_ci({{1.0}, {}}), InputError);
}

TEST(Aggregates, ProbabilityOfImprovementHandComputed) {
  // x = {1, 2, 3}, y = {2, 2, 4}: x=1 wins 0; x=2 ties twice (0.5 + 0.5) = 1; x=3 beats both
  // 2s = 2. Total 3 of 9 pairs -> 1/3.
  const std::vector<double> x = {1, 2, 3}, y = {2, 2, 4};
  EXPECT_DOUBLE_EQ(probability_of_improvement(x, y), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(probability_of_improvement(y, x), 2.0 / 3.0);
  // Equals Mann-Whitney U_x / (n_x n_y).
  EXPECT_DOUBLE_EQ(probability_of_improvement(x, y), mann_whitney_u(x, y).u / 9.0);
  // Averaged over tasks: task 2 has P = 1 -> (1/3 + 1) / 2 = 2/3.
  EXPECT_DOUBLE_EQ(probability_of_improvement(Strata{x, {5}}, Strata{y, {1}}), 2.0 / 3.0);
}

TEST(Aggregates, ProbabilityOfImprovementCi) {
  // X dominates Y on every task: every replicate gives 1.
  const StatCi all =
      probability_of_improvement_ci({{5, 6, 7}, {10, 11}}, {{1, 2}, {3, 4, 5}}, {300, 0.95, 2});
  EXPECT_EQ(all.value, 1.0);
  EXPECT_EQ(all.lo, 1.0);
  EXPECT_EQ(all.hi, 1.0);

  const Strata x = {{1, 4, 2, 8, 5, 7}, {0.3, 0.9, 0.4, 0.6}};
  const Strata y = {{3, 2, 6, 1, 4}, {0.5, 0.2, 0.7, 0.1, 0.35}};
  const StatCi c = probability_of_improvement_ci(x, y, {1000, 0.95, 3});
  EXPECT_DOUBLE_EQ(c.value, probability_of_improvement(x, y));
  EXPECT_LT(c.lo, c.value);
  EXPECT_GT(c.hi, c.value);
  EXPECT_GE(c.lo, 0.0);
  EXPECT_LE(c.hi, 1.0);
  EXPECT_THROW(probability_of_improvement(x, Strata{{1.0}}), InputError);
  EXPECT_THROW(probability_of_improvement_ci(Strata{}, Strata{}), InputError);
}

TEST(Aggregates, NormalizeScores) {
  const std::vector<double> n = normalize_scores(std::vector<double>{0, 50, 150}, 50, 150);
  EXPECT_DOUBLE_EQ(n[0], -0.5);
  EXPECT_DOUBLE_EQ(n[1], 0.0);
  EXPECT_DOUBLE_EQ(n[2], 1.0);
  EXPECT_THROW(normalize_scores(std::vector<double>{1}, 2, 2), InputError);
}

}  // namespace
}  // namespace codelevel::stats
