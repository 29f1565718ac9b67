// Welch power analysis against hand-computed values and the seed counts of Colas et al. (2018):
// 80% power at alpha = 0.05 two-sided for an effect of 1, 2 and 0.5 standard deviations.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "common/error.h"
#include "stats/power.h"

namespace codelevel::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Power, ArmFromASample) {
  const std::vector<double> x = {1.0, 2.0, 3.0, 4.0};
  const ArmSummary a = arm_from_sample(x);
  EXPECT_DOUBLE_EQ(a.mean, 2.5);
  EXPECT_NEAR(a.se2, (5.0 / 3.0) / 4.0, 1e-15);  // s^2 = 5/3
  EXPECT_DOUBLE_EQ(a.df, 3.0);
  EXPECT_EQ(a.n, 4);
  const std::vector<double> one = {3300.0};
  EXPECT_THROW(arm_from_sample(one), InputError);
  const std::vector<double> bad = {1.0, kInf};
  EXPECT_THROW(arm_from_sample(bad), InputError);
}

TEST(Power, ArmFromAPublishedCi) {
  // Paper Table 2, PPO on Walker2d-v2: 3292 [3157, 3426], >= 80 agents.
  const ArmSummary p = arm_from_published_ci(3292, 3157, 3426, 0.95, 80);
  const double se = 269.0 / (2.0 * 1.959963984540054);
  EXPECT_NEAR(std::sqrt(p.se2), se, 1e-9);
  EXPECT_DOUBLE_EQ(p.df, 79.0);
  EXPECT_TRUE(std::isinf(arm_from_published_ci(1, 0, 2, 0.95, 0).df));
  EXPECT_THROW(arm_from_published_ci(1, 2, 0, 0.95, 80), InputError);
}

TEST(Power, ContrastArmIsTheDifferenceWithWelchSatterthwaiteDf) {
  const ArmSummary a{10.0, 4.0, 3.0, 4};
  const ArmSummary b{4.0, 1.0, 9.0, 10};
  const ArmSummary c = contrast_arm(a, b);
  EXPECT_DOUBLE_EQ(c.mean, 6.0);
  EXPECT_DOUBLE_EQ(c.se2, 5.0);
  EXPECT_NEAR(c.df, 225.0 / 49.0, 1e-12);  // 25 / (16/3 + 1/9)
  EXPECT_EQ(c.n, 0);
  // Two contrasts compared give the four-arm Welch-Satterthwaite df: (sum v)^2 / sum v^2 / df.
  const ArmSummary d = contrast_arm({7.0, 2.0, 4.0, 5}, {5.0, 3.0, kInf, 0});
  EXPECT_NEAR(d.df, 25.0 / 1.0, 1e-12);  // the known variance adds nothing: 25 / (4/4)
  const WelchPower w = welch_power(c, d, 0.05);
  EXPECT_DOUBLE_EQ(w.diff, 4.0);
  EXPECT_DOUBLE_EQ(w.se, std::sqrt(10.0));
  EXPECT_NEAR(w.df, 100.0 / (16.0 / 3.0 + 1.0 / 9.0 + 4.0 / 4.0), 1e-12);
  EXPECT_TRUE(std::isinf(contrast_arm({1.0, 0.0, kInf, 0}, {0.0, 0.0, kInf, 0}).df));
  EXPECT_THROW(contrast_arm({1.0, -1.0, 3.0, 4}, b), InputError);
  EXPECT_THROW(contrast_arm(a, {kInf, 1.0, 3.0, 4}), InputError);
}

TEST(Power, KnownVariancesUseTheNormal) {
  const ArmSummary a{10.0, 4.0, kInf, 0}, b{0.0, 0.0, kInf, 0};
  const WelchPower w = welch_power(a, b, 0.05);
  EXPECT_DOUBLE_EQ(w.diff, 10.0);
  EXPECT_DOUBLE_EQ(w.se, 2.0);
  EXPECT_TRUE(std::isinf(w.df));
  EXPECT_NEAR(w.critical, 1.959963984540054, 1e-12);
  EXPECT_NEAR(w.ci_lo, 10.0 - 2.0 * 1.959963984540054, 1e-9);
  EXPECT_NEAR(w.p_value, 5.733031437583878e-07, 1e-18);  // 2 (1 - Phi(5))
  // The smallest detectable difference has power exactly 0.8, both tails counted: a little below
  // (c + z_0.8) se, whose power is 0.8 plus the far tail Phi(-2c - z_0.8) = 9.6056e-07.
  EXPECT_NEAR(welch_power_at(w.min_detectable, 2.0, kInf, 0.05), 0.8, 1e-10);
  EXPECT_NEAR(welch_power_at((1.959963984540054 + 0.8416212335729143) * 2.0, 2.0, kInf, 0.05),
              0.8 + 9.6056e-07, 1e-10);
  EXPECT_LT(w.min_detectable, (1.959963984540054 + 0.8416212335729143) * 2.0);
  EXPECT_GT(w.min_detectable, (1.959963984540054 + 0.8416212335729143) * 2.0 - 1e-5);
}

TEST(Power, SmallestDetectableDifferenceAtABonferroniLevel) {
  // 12 cells tested together at family-wise 0.05: level 0.05 / 12, z_{1 - 0.05/24} = 2.86526.
  EXPECT_NEAR(min_detectable_at(2.0, kInf, 0.05 / 12.0, 0.8),
              (2.8652602385321333 + 0.8416212335729144) * 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(min_detectable_at(2.0, kInf, 0.05, 0.8),
                   welch_power({10.0, 4.0, kInf, 0}, {0.0, 0.0, kInf, 0}, 0.05).min_detectable);
  EXPECT_THROW(min_detectable_at(2.0, kInf, 0.0, 0.8), InputError);
  EXPECT_THROW(min_detectable_at(2.0, kInf, 0.05, 1.0), InputError);
}

TEST(Power, WelchSatterthwaiteDegreesOfFreedomAndTQuantiles) {
  // se2 2 (df 4) and 1 (df 9): nu = 3^2 / (2^2/4 + 1^2/9) = 8.1.
  const WelchPower w = welch_power({5.0, 2.0, 4.0, 5}, {0.0, 1.0, 9.0, 10}, 0.05);
  EXPECT_NEAR(w.df, 8.1, 1e-12);
  // One arm with df 10 and a known point: nu = 10, c = t_{0.975,10} = 2.228139, t_{0.8,10} =
  // 0.879058.
  const WelchPower v = welch_power({1.0, 1.0, 10.0, 11}, {0.0, 0.0, kInf, 0}, 0.05);
  EXPECT_NEAR(v.df, 10.0, 1e-12);
  EXPECT_NEAR(v.critical, 2.228139, 1e-6);
  // The noncentral t's delta with power 0.8 (mpmath, see NoncentralTPower...): 3.1099681, above
  // the shifted-t 2.228139 + 0.879058 = 3.107197, whose power is only 0.7993.
  EXPECT_NEAR(v.min_detectable, 3.1099681015776226, 1e-8);
}

// Oracle values computed independently with mpmath 1.3.0 at 30 digits (Python, no scipy here):
// P(T' <= t) = integral over x in (0, inf) of Phi(t sqrt(x / nu) - delta) f_chi2(x; nu) dx
// (mp.quad split at nu/4, nu, 4 nu), the central t quantile as the root of the same CDF at
// delta = 0, power = 1 - P(T' <= c) + P(T' <= -c). The n = 17, d = 1 case is R's
// power.t.test(n = 17, delta = 1) = 0.8070367 (Colas et al.'s seed count).
TEST(Power, NoncentralTPowerMatchesNumericalIntegration) {
  EXPECT_NEAR(welch_power_at(3.0, 1.0, 10.0, 0.05), 0.77140143535128861, 1e-9);
  EXPECT_NEAR(welch_power_at(4.0, 1.0, 4.0, 0.05), 0.8432964389085798, 1e-9);
  EXPECT_NEAR(welch_power_at(1.0, std::sqrt(2.0 / 17.0), 32.0, 0.05), 0.80703671514721985, 1e-9);
  EXPECT_NEAR(min_detectable_at(1.0, 4.0, 0.05, 0.8), 3.7610595538250203, 1e-8);
  EXPECT_NEAR(min_detectable_at(2.0, 10.0, 0.05, 0.8), 2.0 * 3.1099681015776226, 2e-8);
}

TEST(Power, PowerAtTheSmallestDetectableDifferenceIsThePromisedPower) {
  // The shifted-t rule (c + t_{0.8}) se gave 0.7913 at 4 df and 0.7993 at 10 df (mpmath).
  for (const double df : {2.0, 4.0, 10.0, 40.0, 1000.0}) {
    for (const double alpha : {0.05, 0.05 / 8.0}) {
      const double d = min_detectable_at(3.0, df, alpha, 0.8);
      EXPECT_NEAR(welch_power_at(d, 3.0, df, alpha), 0.8, 1e-9) << df << " " << alpha;
    }
  }
  EXPECT_EQ(min_detectable_at(0.0, 10.0, 0.05, 0.8), 0.0);
}

// Power of two equal arms of n agents with unit sd against an effect of `effect` sd.
double equal_arms_power(int n, double effect) {
  const ArmSummary arm{0.0, 1.0 / n, n - 1.0, n};
  const WelchPower w = welch_power(arm, arm, 0.05);
  return welch_power_at(effect, w.se, w.df, 0.05);
}

TEST(Power, SeedCountsOfColasEtAl) {
  EXPECT_GE(equal_arms_power(17, 1.0), 0.8);
  EXPECT_LT(equal_arms_power(16, 1.0), 0.8);
  EXPECT_GE(equal_arms_power(6, 2.0), 0.8);
  EXPECT_LT(equal_arms_power(5, 2.0), 0.8);
  EXPECT_GE(equal_arms_power(64, 0.5), 0.8);
  EXPECT_LT(equal_arms_power(63, 0.5), 0.8);
}

TEST(Power, ZeroStandardErrorIsExact) {
  const WelchPower w = welch_power({3.0, 0.0, 3.0, 4}, {3.0, 0.0, 3.0, 4}, 0.05);
  EXPECT_EQ(w.min_detectable, 0.0);
  EXPECT_EQ(w.p_value, 1.0);
  EXPECT_THROW(welch_power({3.0, 0.0, 3.0, 4}, {3.0, 0.0, 3.0, 4}, 1.5), InputError);
}

TEST(Power, AgentsToDetectAgainstAKnownMean) {
  // b known exactly: the one-sample t-test of n agents (sd 1, effect 1, noncentrality sqrt(n)).
  // R's power.t.test(type = "one.sample", delta = 1): n = 10 0.8031, n = 9 0.7592.
  const ArmSummary known{0.0, 0.0, kInf, 0};
  EXPECT_EQ(agents_to_detect(1.0, 1.0, known, 0.05, 0.8), 10);
  EXPECT_EQ(agents_to_detect(-1.0, 1.0, known, 0.05, 0.8), 10);  // the sign does not matter
  EXPECT_EQ(agents_to_detect(100.0, 1.0, known, 0.05, 0.8), 2);
}

TEST(Power, AgentsToDetectIsTheFewestThatDetect) {
  const ArmSummary b{3149.0, 600.0 * 600.0 / 32.0, 31.0, 32};
  const int n = agents_to_detect(358.0, 600.0, b, 0.05, 0.8);
  ASSERT_GT(n, 2);
  const auto detectable = [&](int m) {
    return welch_power({3149.0, 600.0 * 600.0 / m, m - 1.0, m}, b, 0.05).min_detectable;
  };
  EXPECT_LE(detectable(n), 358.0);
  EXPECT_GT(detectable(n - 1), 358.0);
}

TEST(Power, AgentsToDetectSaysWhenNoArmIsEnough) {
  // b's own se is 1: even an exact new arm detects only (1.96 + 0.84) * 1 = 2.80 > 2.
  EXPECT_EQ(agents_to_detect(2.0, 1.0, {0.0, 1.0, kInf, 0}, 0.05, 0.8), 0);
  EXPECT_THROW(agents_to_detect(NAN, 1.0, {0.0, 0.0, kInf, 0}, 0.05, 0.8), InputError);
  EXPECT_THROW(agents_to_detect(1.0, -1.0, {0.0, 0.0, kInf, 0}, 0.05, 0.8), InputError);
}

TEST(Power, EqualArmsToDetectGivesTheSeedCountsOfColasEtAl) {
  EXPECT_EQ(equal_arms_to_detect(1.0, 1.0, 0.05, 0.8), 17);
  EXPECT_EQ(equal_arms_to_detect(2.0, 1.0, 0.05, 0.8), 6);
  EXPECT_EQ(equal_arms_to_detect(0.5, 1.0, 0.05, 0.8), 64);
  EXPECT_EQ(equal_arms_to_detect(0.001, 1.0, 0.05, 0.8, 1000), 0);
}

}  // namespace
}  // namespace codelevel::stats
