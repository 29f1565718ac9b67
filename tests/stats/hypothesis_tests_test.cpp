#include "stats/hypothesis_tests.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"

namespace codelevel::stats {
namespace {

// x = {0, 2}, y = {3, 5}: means 1 and 4, both variances 2, se^2 = 2/2 + 2/2 = 2,
// t = -3 / sqrt(2) = -2.1213203; df = 2^2 / (1^2/1 + 1^2/1) = 2. The t distribution with 2 df has
// the closed-form two-sided tail p = 1 - |t| / sqrt(2 + t^2) = 1 - sqrt(4.5 / 6.5) = 1 - 3/sqrt(13)
// = 0.1679497 (scipy.stats.ttest_ind(equal_var=False): -2.1213203435596424, 0.1679497056621563).
TEST(HypothesisTests, WelchClosedFormTwoDf) {
  const WelchResult r = welch_t_test(std::vector<double>{0, 2}, std::vector<double>{3, 5});
  EXPECT_NEAR(r.t, -3.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(r.df, 2.0, 1e-12);
  EXPECT_NEAR(r.p_value, 1.0 - 3.0 / std::sqrt(13.0), 1e-10);
}

// x = {1..5}, y = {2, 4, 6, 8, 10}: means 3, 6; variances 2.5, 10; se^2 = 0.5 + 2 = 2.5,
// t = -3 / sqrt(2.5) = -1.8973666; df = 2.5^2 / (0.5^2/4 + 2^2/4) = 6.25 / 1.0625 = 5.8823529.
// scipy.stats.ttest_ind(equal_var=False) gives p = 0.10753119493062718.
TEST(HypothesisTests, WelchUnequalVariances) {
  const WelchResult r =
      welch_t_test(std::vector<double>{1, 2, 3, 4, 5}, std::vector<double>{2, 4, 6, 8, 10});
  EXPECT_NEAR(r.t, -1.8973665961010275, 1e-12);
  EXPECT_NEAR(r.df, 6.25 / 1.0625, 1e-12);
  EXPECT_NEAR(r.p_value, 0.10753119493062718, 1e-9);
  // Symmetric in the order of the samples, up to the sign of t.
  const WelchResult s =
      welch_t_test(std::vector<double>{2, 4, 6, 8, 10}, std::vector<double>{1, 2, 3, 4, 5});
  EXPECT_NEAR(s.t, -r.t, 1e-12);
  EXPECT_NEAR(s.p_value, r.p_value, 1e-14);
}

TEST(HypothesisTests, WelchBadInput) {
  EXPECT_THROW(welch_t_test(std::vector<double>{1}, std::vector<double>{1, 2}), InputError);
  EXPECT_THROW(welch_t_test(std::vector<double>{1, std::nan("")}, std::vector<double>{1, 2}),
               InputError);
  EXPECT_TRUE(
      std::isnan(welch_t_test(std::vector<double>{1, 1}, std::vector<double>{2, 2}).p_value));
}

// x = {1, 2, 3}, y = {4, 5, 6}: no x beats a y, U_x = 0; mean 9/2 = 4.5; no ties, variance
// 3*3/12 * 7 = 5.25; with continuity z = (4.5 - 0.5) / sqrt(5.25) = 1.7457431,
// p = 2 (1 - Phi(1.7457431)) = 0.0808556 (scipy mannwhitneyu(method="asymptotic"):
// 0.08085559837005224).
TEST(HypothesisTests, MannWhitneyNoTies) {
  const MannWhitneyResult r =
      mann_whitney_u(std::vector<double>{1, 2, 3}, std::vector<double>{4, 5, 6});
  EXPECT_DOUBLE_EQ(r.u, 0.0);
  EXPECT_NEAR(r.z, -4.0 / std::sqrt(5.25), 1e-12);
  EXPECT_NEAR(r.p_value, 0.08085559837005224, 1e-10);
}

// x = {1, 2, 2, 3}, y = {2, 3, 4, 4}. Pooled sorted: 1x 2x 2x 2y 3x 3y 4y 4y; average ranks 1,
// 3 (2s at ranks 2-4), 5.5 (3s), 7.5 (4s). R_x = 1 + 3 + 3 + 5.5 = 12.5, U_x = 12.5 - 4*5/2 =
// 2.5. Mean 8; tie groups of 3, 2, 2: sum(t^3 - t) = 24 + 6 + 6 = 36; variance
// 16/12 * (9 - 36/56) = 11.142857, sd 3.3380918. Without continuity z = -5.5 / sd = -1.6476484,
// p = 0.0994249; with continuity z = -5 / sd, p = 0.1341692 (scipy asymptotic, with and without
// use_continuity: 0.13416918012812584, 0.09942494579333938).
TEST(HypothesisTests, MannWhitneyWithTies) {
  const std::vector<double> x = {1, 2, 2, 3}, y = {2, 3, 4, 4};
  const MannWhitneyResult c = mann_whitney_u(x, y);
  EXPECT_DOUBLE_EQ(c.u, 2.5);
  EXPECT_NEAR(c.z, -5.0 / std::sqrt(16.0 / 12.0 * (9.0 - 36.0 / 56.0)), 1e-12);
  EXPECT_NEAR(c.p_value, 0.13416918012812584, 1e-10);
  const MannWhitneyResult n = mann_whitney_u(x, y, false);
  EXPECT_NEAR(n.p_value, 0.09942494579333938, 1e-10);
  // Swapping the samples: U_y = n_x n_y - U_x, same p.
  const MannWhitneyResult s = mann_whitney_u(y, x);
  EXPECT_DOUBLE_EQ(s.u, 16.0 - 2.5);
  EXPECT_NEAR(s.p_value, c.p_value, 1e-14);
}

TEST(HypothesisTests, MannWhitneyEdgeCases) {
  // |U - mean| < 0.5 after continuity: p clipped to 1.
  EXPECT_DOUBLE_EQ(mann_whitney_u(std::vector<double>{1, 4}, std::vector<double>{2, 3}).p_value,
                   1.0);
  EXPECT_TRUE(
      std::isnan(mann_whitney_u(std::vector<double>{2, 2}, std::vector<double>{2, 2}).p_value));
  EXPECT_THROW(mann_whitney_u(std::vector<double>{}, std::vector<double>{1}), InputError);
}

}  // namespace
}  // namespace codelevel::stats
