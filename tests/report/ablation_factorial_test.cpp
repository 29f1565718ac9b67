// Paper Figure 1's factorial view (report/ablation_factorial.h) on a hand-computed grid: two
// toggles x two learning rates, 2 or 3 agents per cell; its main effects, simple effects,
// interaction, pooled sd and section.
#include "report/ablation_factorial.h"

#include <gtest/gtest.h>

#include <cmath>

#include "report/ablation_factorial_section.h"
#include "report/markdown_renderer.h"

namespace codelevel::report {
namespace {

const std::vector<AblationToggle> kToggles = {{"a", "true", "false"}, {"b", "x", "y"}};

// t_{10, 0.975}.
constexpr double kT10 = 2.2281388519649385;

AblationCell cell(const std::string& a, const std::string& b, std::size_t lr,
                  std::vector<double> scores) {
  return {{{"a", a}, {"b", b}}, lr, std::move(scores)};
}

// Best lr per combination (mean, agents): (true,x) lr1 (22, 3); (true,y) lr0 (32, 2); (false,x)
// a tie of means 2 and 2, the lower lr (2, 2); (false,y) lr1 (16, 3). Squared deviations from
// the cell means: 8 + 8 + 8 + 2 + 2 + 8 + 2 + 8 = 46 over 18 agents in 8 cells: df 10, s^2 4.6.
AblationTask grid() {
  return {"Walker2d-v2",
          {cell("true", "x", 0, {10, 14}), cell("true", "x", 1, {20, 22, 24}),
           cell("true", "y", 0, {30, 34}), cell("true", "y", 1, {5, 7}),
           cell("false", "x", 0, {1, 3}), cell("false", "x", 1, {0, 4}),
           cell("false", "y", 0, {8, 10}), cell("false", "y", 1, {14, 16, 18})},
          8};
}

void expect_estimate(const FactorialEstimate& e, double value, double se) {
  EXPECT_NEAR(e.value, value, 1e-12);
  EXPECT_NEAR(e.se, se, 1e-12);
  EXPECT_NEAR(e.ci.lo, value - kT10 * se, 1e-9);
  EXPECT_NEAR(e.ci.hi, value + kT10 * se, 1e-9);
}

TEST(AblationFactorial, PooledSdOverEveryCellWithDfAgentsMinusCells) {
  const auto f = ablation_factorials({grid()}, kToggles);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].env, "Walker2d-v2");
  EXPECT_EQ(f[0].cells, 8u);
  EXPECT_EQ(f[0].agents, 18u);
  EXPECT_DOUBLE_EQ(f[0].df, 10.0);
  EXPECT_NEAR(f[0].pooled_sd, std::sqrt(4.6), 1e-12);
  EXPECT_DOUBLE_EQ(f[0].confidence, 0.95);
}

TEST(AblationFactorial, MainEffectsWeighEachCombinationTheSame) {
  const auto f = ablation_factorials({grid()}, kToggles);
  ASSERT_EQ(f.size(), 1u);
  ASSERT_EQ(f[0].effects.size(), 2u);
  // a: (22 + 32) / 2 - (2 + 16) / 2 = 18; se^2 = 4.6 (1/4)(1/3 + 1/2 + 1/2 + 1/3) = 4.6 x 5/12.
  // (The claim's agent-weighted effect is 26 - 10.4 = 15.6.)
  expect_estimate(f[0].effects[0].main, 18.0, std::sqrt(4.6 * 5.0 / 12.0));
  // b: (22 + 2) / 2 - (32 + 16) / 2 = -12, the same se.
  expect_estimate(f[0].effects[1].main, -12.0, std::sqrt(4.6 * 5.0 / 12.0));
}

TEST(AblationFactorial, SimpleEffectsWithinEachLevelOfTheOtherToggle) {
  const auto f = ablation_factorials({grid()}, kToggles);
  ASSERT_EQ(f.size(), 1u);
  const ToggleEffects& a = f[0].effects[0];
  ASSERT_EQ(a.simple.size(), 1u);
  EXPECT_EQ(a.simple[0].within, 1u);
  // a at b = x: 22 - 2 = 20, se^2 = 4.6 (1/3 + 1/2); at b = y: 32 - 16 = 16, the same se.
  expect_estimate(a.simple[0].at_on, 20.0, std::sqrt(4.6 * 5.0 / 6.0));
  expect_estimate(a.simple[0].at_off, 16.0, std::sqrt(4.6 * 5.0 / 6.0));
  const ToggleEffects& b = f[0].effects[1];
  ASSERT_EQ(b.simple.size(), 1u);
  EXPECT_EQ(b.simple[0].within, 0u);
  // b at a on: 22 - 32 = -10; at a off: 2 - 16 = -14.
  expect_estimate(b.simple[0].at_on, -10.0, std::sqrt(4.6 * 5.0 / 6.0));
  expect_estimate(b.simple[0].at_off, -14.0, std::sqrt(4.6 * 5.0 / 6.0));
}

TEST(AblationFactorial, InteractionIsTheDifferenceOfSimpleEffects) {
  const auto f = ablation_factorials({grid()}, kToggles);
  ASSERT_EQ(f.size(), 1u);
  ASSERT_EQ(f[0].interactions.size(), 1u);
  EXPECT_EQ(f[0].interactions[0].a, 0u);
  EXPECT_EQ(f[0].interactions[0].b, 1u);
  // 20 - 16 = -10 - (-14) = 4; weights +-1: se^2 = 4.6 (1/3 + 1/2 + 1/2 + 1/3).
  expect_estimate(f[0].interactions[0].estimate, 4.0, std::sqrt(4.6 * 5.0 / 3.0));
}

TEST(AblationFactorial, NoneWhenACellHasFewerThanTwoAgentsOrIsMissing) {
  AblationTask one = grid();
  one.env = "Humanoid-v2";
  one.cells[3].scores = {5};
  AblationTask missing = grid();
  missing.env = "Hopper-v2";
  missing.cells.pop_back();
  const auto f = ablation_factorials({one, grid(), missing}, kToggles);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].env, "Walker2d-v2");
  EXPECT_TRUE(ablation_factorials({one}, kToggles).empty());
  EXPECT_EQ(render_markdown(ablation_factorial_section(ablation_factorials({one}, kToggles))), "");
}

TEST(AblationFactorial, NoneWhenABestCellLacksAToggleValue) {
  AblationTask t = grid();
  t.cells[1].toggles["b"] = "z";  // (true, z) lr1 replaces (true, x) lr1
  EXPECT_TRUE(ablation_factorials({t}, kToggles).empty());
}

TEST(AblationFactorialSection, TableRowsAndNoInteractionExcludingZero) {
  const auto f = ablation_factorials({grid()}, kToggles);
  ASSERT_EQ(f.size(), 1u);
  // a: 18 +- 2.228 x 1.384 = [14.9, 21.1]; at x 20 +- 4.36 = [15.6, 24.4]; at y [11.6, 20.4].
  // b: -12 +- 3.08 = [-15.1, -8.9]; at a on -10 +- 4.36 = [-14.4, -5.6]; off [-18.4, -9.6].
  const std::vector<std::vector<std::string>> rows = ablation_factorial_rows(f[0]);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"a", "+18 [+15, +21]", "-",
                                               "+20 [+16, +24] / +16 [+12, +20]"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"b", "-12 [-15, -9]",
                                               "-10 [-14, -6] / -14 [-18, -10]", "-"}));
  // The interaction 4 +- 6.17 includes 0.
  EXPECT_TRUE(ablation_factorial_interaction_lines(f[0]).empty());
  const std::string md = render_markdown(ablation_factorial_section(f));
  EXPECT_NE(md.find("## Figure 1, factorial view (exploratory, not registered)"),
            std::string::npos);
  EXPECT_NE(md.find("Walker2d-v2: 8 cells, 18 agents; within-cell sd 2 (df 10)."),
            std::string::npos);
  // What the table shows: a lead, then one line per term, before the task's line.
  const std::size_t task = md.find("Walker2d-v2: 8 cells");
  for (const char* line : {"\n- Main effect: the mean with the optimization on minus",
                           "\n- Interaction: the first of these two minus the second.\n",
                           "\n- Intervals: fixed-effects t at 95%"}) {
    EXPECT_LT(md.find(line), task) << md;
  }
  EXPECT_NE(md.find("| optimization | main effect [95% CI] | at a = true / false | at b = x / y |"),
            std::string::npos);
  EXPECT_NE(md.find("No interaction's 95% interval excludes 0 (1 pair)."), std::string::npos);
}

TEST(AblationFactorialSection, ListsTheInteractionsWhoseIntervalExcludesZero) {
  // (false, x) lr0 at {41, 43}: best of its combination at mean 42, so a at x is 22 - 42 = -20,
  // at y 16, and the interaction -36; same se 2.769 (df 10, s^2 = 4.6): [-42.2, -29.8].
  AblationTask t = grid();
  t.cells[4].scores = {41, 43};
  const auto f = ablation_factorials({t}, kToggles);
  ASSERT_EQ(f.size(), 1u);
  expect_estimate(f[0].interactions[0].estimate, -36.0, std::sqrt(4.6 * 5.0 / 3.0));
  EXPECT_EQ(ablation_factorial_interaction_lines(f[0]),
            (std::vector<std::string>{"a x b: -36 [-42, -30]"}));
  const std::string md = render_markdown(ablation_factorial_section(f));
  EXPECT_NE(md.find("Interactions whose 95% interval excludes 0 (1 of 1 pair):"),
            std::string::npos);
  EXPECT_NE(md.find("- a x b: -36 [-42, -30]"), std::string::npos);
}

}  // namespace
}  // namespace codelevel::report
