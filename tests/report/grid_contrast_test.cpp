// Two levels of a grid axis compared (report/grid_contrast.h), on hand-computed samples.
#include "report/grid_contrast.h"
#include "report/markdown_renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/rng.h"
#include "report/grid_contrast_section.h"
#include "report/section_vocabulary.h"
#include "stats/hypothesis_tests.h"

namespace codelevel::report {
namespace {

const stats::BootstrapParams kParams{2000, 0.95, 3, stats::CiMethod::percentile};

TEST(GridContrast, UpperTailIsTheType7NinetiethPercentile) {
  // Sorted 1..10: h = 0.9 * 9 = 8.1, so 9 + 0.1 * (10 - 9) = 9.1.
  EXPECT_DOUBLE_EQ(upper_tail({10, 1, 9, 2, 8, 3, 7, 4, 6, 5}), 9.1);
  EXPECT_TRUE(std::isnan(upper_tail({})));
}

TEST(GridContrast, MeanSpreadAndTailOfTheOtherLevelAgainstTheBaseline) {
  // Baseline {1, 2, 3, 4}: mean 2.5, sd sqrt(5/3). Other {0, 2, 4, 6, 8}: mean 4, sd sqrt(10).
  const GridContrast c = compare_arms("ppo-m", "Humanoid-v2", {"a/true", {1, 2, 3, 4}},
                                      {"a/false", {0, 2, 4, 6, 8}}, kParams);
  ASSERT_TRUE(c.compared);
  EXPECT_DOUBLE_EQ(c.mean_diff.value, 1.5);
  // Welch: se^2 = 10/5 + (5/3)/4 = 2.41667, df = 2.41667^2 / (2^2/4 + 0.41667^2/3) = 5.5208,
  // t(0.975, 5.5208) = 2.49933, so 1.5 -+ 2.49933 * 1.55456 = [-2.38537, 5.38537].
  EXPECT_NEAR(c.mean_diff.lo, -2.38537, 1e-4);
  EXPECT_NEAR(c.mean_diff.hi, 5.38537, 1e-4);
  // Four baseline agents are fewer than Bonett's interval needs: no sd ratio, p 1.
  EXPECT_FALSE(c.sd_compared);
  EXPECT_DOUBLE_EQ(c.sd_p, 1.0);
  // 90th percentiles: baseline h = 2.7 -> 3 + 0.7 = 3.7; other h = 3.6 -> 6 + 0.6 * 2 = 7.2.
  EXPECT_NEAR(c.p90_diff.value, 7.2 - 3.7, 1e-12);
  EXPECT_DOUBLE_EQ(c.welch_p, stats::welch_t_test(std::vector<double>{0, 2, 4, 6, 8},
                                                  std::vector<double>{1, 2, 3, 4})
                                  .p_value);
  EXPECT_GT(c.min_detectable, std::abs(c.mean_diff.value));
  const GridContrast again = compare_arms("ppo-m", "Humanoid-v2", {"a/true", {1, 2, 3, 4}},
                                          {"a/false", {0, 2, 4, 6, 8}}, kParams);
  EXPECT_EQ(again.p90_diff.hi, c.p90_diff.hi);
  EXPECT_EQ(again.p90_p, c.p90_p);
}

TEST(GridContrast, TheSdRatioIsBonettsFromFiveAgentsPerArm) {
  // The example of tests/stats/sd_ratio_ci_test.cpp with the other arm first: sd ratio sqrt(5)
  // [1.13115, 4.26916], p 0.02636.
  const GridContrast c = compare_arms("ppo", "Hopper-v2", {"a/true", {1, 2, 3, 4, 5, 6, 7, 8}},
                                      {"a/false", {2, 4, 6, 8, 10, 12, 14, 16, 18}}, kParams);
  ASSERT_TRUE(c.sd_compared);
  EXPECT_NEAR(c.sd_ratio.value, std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(c.sd_ratio.lo, 1.1311464, 1e-6);
  EXPECT_NEAR(c.sd_ratio.hi, 4.2691595, 1e-6);
  EXPECT_NEAR(c.sd_p, 0.0263644, 1e-6);
}

TEST(GridContrast, AnArmOfEqualScoresHasNoSdRatio) {
  // Bonett's interval needs a variance in each arm; five equal scores have none.
  const GridContrast c = compare_arms("ppo", "Hopper-v2", {"a/true", {1, 2, 3, 4, 5}},
                                      {"a/false", {7, 7, 7, 7, 7}}, kParams);
  ASSERT_TRUE(c.compared);
  EXPECT_FALSE(c.sd_compared);
  EXPECT_DOUBLE_EQ(c.sd_p, 1.0);
  EXPECT_DOUBLE_EQ(c.mean_diff.value, 4.0);
}

TEST(GridContrast, TheMeanPermutationTestCountsTheSplitsAsExtremeAsTheObservedOne) {
  // Equal arms: Welch's t is 0 and every permutation has |t_k| >= 0, so p = 1.
  EXPECT_DOUBLE_EQ(welch_permutation_p({1, 2, 3, 4, 5}, {1, 2, 3, 4, 5}, 200, 7), 1.0);
  // {1..5} against {101..105}: t = 100 / sqrt(2.5/5 + 2.5/5) = 100. Only the observed split and
  // its mirror (2 of C(10, 5) = 252) reach |t_k| >= 100: p about (1 + 2000 * 2/252) / 2001.
  const double p = welch_permutation_p({1, 2, 3, 4, 5}, {101, 102, 103, 104, 105}, 2000, 7);
  EXPECT_GT(p, 1.0 / 2001.0);
  EXPECT_LT(p, 0.02);
  // The report's mean p is this test with the contrast's own stream.
  const GridContrast c = compare_arms("ppo", "Hopper-v2", {"a/true", {1, 2, 3, 4, 5}},
                                      {"a/false", {101, 102, 103, 104, 105}}, kParams);
  EXPECT_DOUBLE_EQ(
      c.mean_p, welch_permutation_p({1, 2, 3, 4, 5}, {101, 102, 103, 104, 105}, kParams.resamples,
                                    derive_seed(kParams.seed,
                                                "contrast/ppo/Hopper-v2/"
                                                "mean-permutation")));
}

TEST(GridContrast, TheTailPermutationTestCountsTheSplitsAsExtremeAsTheObservedOne) {
  // Equal arms: T = 0 and every permutation has |T_k| >= 0, so p = 1.
  EXPECT_DOUBLE_EQ(tail_permutation_p({1, 2, 3, 4, 5}, {1, 2, 3, 4, 5}, 200, 7), 1.0);
  // Arms {1..5} and {101..105}: T = 104.6 - 4.6 = 100. Only the observed split and its mirror
  // (2 of C(10, 5) = 252) reach |T_k| >= 100, so p = (1 + ~2000 * 2/252) / 2001, about 0.008.
  const double p = tail_permutation_p({1, 2, 3, 4, 5}, {101, 102, 103, 104, 105}, 2000, 7);
  EXPECT_GT(p, 1.0 / 2001.0);
  EXPECT_LT(p, 0.02);
}

TEST(GridContrast, AnArmWithFewerThanTwoAgentsIsNotCompared) {
  const GridContrast c =
      compare_arms("ppo", "Hopper-v2", {"a/true", {1, 2, 3}}, {"a/false", {5}}, kParams);
  EXPECT_FALSE(c.compared);
}

TEST(GridContrast, SectionRowsSayTheNumbersAndWhatIsNotTrained) {
  const std::vector<GridContrast> c = {
      compare_arms("ppo-m", "Humanoid-v2", {"ppo-m/Humanoid-v2/push=true", {1, 2, 3, 4}},
                   {"ppo-m/Humanoid-v2/push=false", {0, 2, 4, 6, 8}}, kParams),
      compare_arms("trpo", "Walker2d-v2", {"trpo/Walker2d-v2/push=true", {1, 2, 3}},
                   {"trpo/Walker2d-v2/push=false", {}}, kParams)};
  const std::string md = render_markdown(grid_contrast_section("push", "true", c, 0.95));
  EXPECT_NE(md.find("## push = false against true"), std::string::npos) << md;
  // A lead sentence, then one line per statistic above the table.
  const std::size_t legend = md.find("\n\n- Mean: Welch's t interval; p from a permutation test");
  EXPECT_NE(legend, std::string::npos) << md;
  EXPECT_LT(md.find("not corrected for the number of tests."), legend) << md;
  for (const char* line : {"\n- Spread: ", "\n- Upper tail: ", "\n- Detectable: "}) {
    EXPECT_LT(md.find(line), md.find("| Step |")) << line;
  }
  EXPECT_NE(md.find("| PPO-M | Humanoid-v2 | 4 / 5 | +2 ["), std::string::npos) << md;
  // Four baseline agents: no sd ratio; the tail interval from so few agents is marked.
  EXPECT_NE(md.find(" | - | - | +4 ["), std::string::npos) << md;
  EXPECT_NE(md.find("], below its level | "), std::string::npos) << md;
  // The pair too small to compare has no row; one line under the table names it.
  EXPECT_EQ(md.find("| TRPO |"), std::string::npos) << md;
  EXPECT_NE(md.find("Not compared (fewer than 2 agents on a side; agents true / other):\n\n"
                    "- Walker2d-v2: TRPO (3 / 0).\n"),
            std::string::npos)
      << md;
  EXPECT_EQ(render_markdown(grid_contrast_section("push", "true", {}, 0.95)), "");
}

TEST(GridContrast, PairsNotComparedAreOneLinePerTask) {
  std::vector<GridContrast> c;
  for (const char* algo : {"ppo", "trpo"}) {
    for (const char* env : {"Walker2d-v2", "Hopper-v2"}) {
      c.push_back(compare_arms(algo, env, {"b", {1, 2, 3}}, {"o", {}}, kParams));
    }
  }
  c[3] = compare_arms("trpo", "Hopper-v2", {"b", {1, 2, 3}}, {"o", {4}}, kParams);
  EXPECT_EQ(grid_contrast_not_compared_text("true", {&c[0], &c[1], &c[2], &c[3]}),
            (std::vector<std::string>{
                "Not compared (fewer than 2 agents on a side; agents true / other):",
                "Walker2d-v2: PPO, TRPO (3 / 0 each).", "Hopper-v2: PPO (3 / 0), TRPO (3 / 1)."}));
  EXPECT_TRUE(grid_contrast_not_compared_text("true", {}).empty());
}

}  // namespace
}  // namespace codelevel::report
