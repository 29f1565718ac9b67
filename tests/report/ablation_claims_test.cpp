// Paper Figure 1's registered claims (report/ablation_claims.h) on a hand-computed grid: two
// toggles x two learning rates, two agents per cell; its Welch intervals at their Holm steps.
#include "report/ablation_claims.h"
#include "report/markdown_renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/rng.h"
#include "report/ablation_claims_section.h"
#include "stats/hypothesis_tests.h"

namespace codelevel::report {
namespace {

const std::vector<AblationToggle> kToggles = {{"a", "true", "false"}, {"b", "x", "y"}};

AblationCell cell(const std::string& a, const std::string& b, std::size_t lr,
                  std::vector<double> scores) {
  return {{{"a", a}, {"b", b}}, lr, std::move(scores)};
}

// Best lr per combination: (true,x) lr1 {20,22}; (true,y) lr0 {30,32}; (false,x) a tie of means
// 2 and 2, the lower lr {1,3}; (false,y) lr1 {14,16}.
AblationTask walker() {
  return {"Walker2d-v2",
          {cell("true", "x", 0, {10, 12}), cell("true", "x", 1, {20, 22}),
           cell("true", "y", 0, {30, 32}), cell("true", "y", 1, {5, 7}),
           cell("false", "x", 0, {1, 3}), cell("false", "x", 1, {0, 4}),
           cell("false", "y", 0, {8, 10}), cell("false", "y", 1, {14, 16})},
          8};
}

TEST(AblationClaims, BestLrPerCombinationWithTiesToTheLowerLr) {
  const AblationTask t = walker();
  std::vector<std::size_t> best = best_lr_cells(t.cells, kToggles);
  std::sort(best.begin(), best.end());
  EXPECT_EQ(best, (std::vector<std::size_t>{1, 2, 4, 7}));
}

TEST(AblationClaims, EffectsWelchAndHolmOverTheWholeRegisteredFamily) {
  AblationTask humanoid = walker();
  humanoid.env = "Humanoid-v2";
  humanoid.cells[3].scores = {5};  // one cell with a single agent: the task cannot be tested
  const auto claims = ablation_claims({walker(), humanoid}, kToggles);
  ASSERT_EQ(claims.size(), 4u);
  // a: on {20,22,30,32} (mean 26) - off {1,3,14,16} (mean 8.5) = 17.5.
  EXPECT_DOUBLE_EQ(claims[0].effect, 17.5);
  // b: on {20,22,1,3} (11.5) - off {30,32,14,16} (23) = -11.5.
  EXPECT_DOUBLE_EQ(claims[1].effect, -11.5);
  EXPECT_EQ(claims[0].n_on, 4u);
  EXPECT_EQ(claims[0].n_off, 4u);
  const std::vector<double> on = {20, 22, 30, 32}, off = {1, 3, 14, 16};
  const double pa = stats::welch_t_test(on, off).p_value;
  const double pb =
      stats::welch_t_test(std::vector<double>{20, 22, 1, 3}, std::vector<double>{30, 32, 14, 16})
          .p_value;
  EXPECT_DOUBLE_EQ(claims[0].p, pa);
  EXPECT_DOUBLE_EQ(claims[1].p, pb);
  // Holm over 4 tests, the untestable two at p = 1: the smaller p times 4, the next times 3.
  ASSERT_LT(pa, pb);
  EXPECT_DOUBLE_EQ(claims[0].holm_p, std::min(1.0, 4 * pa));
  EXPECT_DOUBLE_EQ(claims[1].holm_p, std::min(1.0, std::max(4 * pa, 3 * pb)));
  EXPECT_EQ(claims[0].outcome, 4 * pa < 0.05 ? AblationOutcome::holds : AblationOutcome::not_shown);
  // The best combination, (true, y) at mean 31, has a on and b off.
  EXPECT_TRUE(claims[0].best_has_on);
  EXPECT_FALSE(claims[1].best_has_on);
  // Humanoid-v2: not tested, 7 of 8 cells ready, kept in the family at p = 1.
  EXPECT_EQ(claims[2].outcome, AblationOutcome::not_tested);
  EXPECT_EQ(claims[2].cells_ready, 7u);
  EXPECT_TRUE(std::isnan(claims[2].effect));
  EXPECT_DOUBLE_EQ(claims[2].holm_p, 1.0);
}

// The walker grid with (false, y) lr1 at {11, 13}: each toggle's on and off best-lr agents have
// equal variances, so Welch's df is 2 (4 - 1) = 6 and its t quantiles are in the tables.
AblationTask balanced() {
  AblationTask t = walker();
  t.cells[7].scores = {11, 13};
  return t;
}

TEST(AblationClaims, IntervalIsWelchAtTheLevelOfItsHolmStep) {
  // a: on {20,22,30,32} (mean 26, s^2 104/3), off {1,3,11,13} (mean 7, s^2 104/3): effect 19,
  // se = sqrt(2 (104/3) / 4) = 4.163332, df 6, t = 4.5636, p = 0.0038.
  // b: on {20,22,1,3} (11.5, s^2 365/3), off {30,32,11,13} (21.5, s^2 365/3): effect -10,
  // se = sqrt(2 (365/3) / 4) = 7.799573, df 6, t = -1.282, p = 0.247.
  // Holm at alpha 0.1 over m = 2: a holds (2 p = 0.0076), b does not (0.247); r = 1.
  // a is at step 1: 1 - 0.1/2 = 95%, t_{6, 0.975} = 2.446912: 19 -+ 10.187306.
  // b is where Holm stops: 1 - 0.1/(2 - 1) = 90%, t_{6, 0.95} = 1.943180: -10 -+ 15.155976.
  const auto claims = ablation_claims({balanced()}, kToggles, 0.1);
  ASSERT_EQ(claims.size(), 2u);
  EXPECT_DOUBLE_EQ(claims[0].effect, 19.0);
  EXPECT_DOUBLE_EQ(claims[1].effect, -10.0);
  EXPECT_EQ(claims[0].outcome, AblationOutcome::holds);
  EXPECT_EQ(claims[1].outcome, AblationOutcome::not_shown);
  EXPECT_DOUBLE_EQ(claims[0].ci_confidence, 0.95);
  EXPECT_DOUBLE_EQ(claims[1].ci_confidence, 0.90);
  EXPECT_NEAR(claims[0].ci.lo, 19.0 - 10.187306, 1e-5);
  EXPECT_NEAR(claims[0].ci.hi, 19.0 + 10.187306, 1e-5);
  EXPECT_NEAR(claims[1].ci.lo, -10.0 - 15.155976, 1e-5);
  EXPECT_NEAR(claims[1].ci.hi, -10.0 + 15.155976, 1e-5);
  // At alpha 0.005 neither holds (2 p_a = 0.0076): both at the first step, 1 - 0.005/2.
  const auto strict = ablation_claims({balanced()}, kToggles, 0.005);
  EXPECT_EQ(strict[0].outcome, AblationOutcome::not_shown);
  EXPECT_DOUBLE_EQ(strict[0].ci_confidence, 0.9975);
  EXPECT_DOUBLE_EQ(strict[1].ci_confidence, 0.9975);
  EXPECT_LT(strict[0].ci.lo, 0.0);
}

TEST(AblationClaims, IntervalExcludesZeroExactlyWhenTheClaimHolds) {
  // 400 random grids (two tasks, every combination x lr with 3 agents, effects of random size),
  // at two alphas: the interval never disagrees with the Holm verdict.
  Rng rng(11);
  int holds = 0, not_shown = 0;
  for (int g = 0; g < 400; ++g) {
    std::vector<AblationTask> tasks;
    for (const std::string env : {"Walker2d-v2", "Hopper-v2"}) {
      AblationTask t = walker();
      t.env = env;
      const double ea = rng.uniform(-8.0, 8.0), eb = rng.uniform(-8.0, 8.0);
      for (AblationCell& c : t.cells) {
        const double m = (c.toggles["a"] == "true" ? ea : 0.0) +
                         (c.toggles["b"] == "x" ? eb : 0.0) + (c.lr_index == 1 ? 1.0 : 0.0);
        c.scores = {m + rng.normal(), m + rng.normal(), m + rng.normal()};
      }
      tasks.push_back(std::move(t));
    }
    for (double alpha : {0.05, 0.2}) {
      for (const AblationClaim& c : ablation_claims(tasks, kToggles, alpha)) {
        const bool excludes = c.ci.lo > 0.0 || c.ci.hi < 0.0;
        EXPECT_EQ(excludes, c.outcome == AblationOutcome::holds)
            << "grid " << g << " alpha " << alpha << " p " << c.p << " holm " << c.holm_p;
        (c.outcome == AblationOutcome::holds ? holds : not_shown) += 1;
      }
    }
  }
  // Both verdicts occur, so the check is not vacuous.
  EXPECT_GT(holds, 100);
  EXPECT_GT(not_shown, 100);
}

TEST(AblationClaims, UntestedClaimsHaveNoInterval) {
  AblationTask humanoid = walker();
  humanoid.env = "Humanoid-v2";
  humanoid.cells[0].scores = {};
  const auto claims = ablation_claims({humanoid}, kToggles);
  EXPECT_TRUE(std::isnan(claims[0].ci.lo));
  EXPECT_DOUBLE_EQ(claims[0].ci_confidence, 0.0);
}

TEST(AblationClaims, SectionSaysEachVerdictWithItsNumbers) {
  AblationTask humanoid = walker();
  humanoid.env = "Humanoid-v2";
  humanoid.cells.pop_back();  // a cell not trained at all
  const auto claims = ablation_claims({walker(), humanoid}, kToggles);
  const std::string md = render_markdown(ablation_claims_section(claims));
  EXPECT_NE(md.find("## Figure 1's registered claims"), std::string::npos) << md;
  EXPECT_NE(md.find("Holm over all 4 claims at 0.05"), std::string::npos) << md;
  EXPECT_NE(md.find("- a on Walker2d-v2: **"), std::string::npos) << md;
  EXPECT_NE(md.find("On minus off: +18 ["), std::string::npos) << md;
  // Rank 0 of m = 4 claims: 1 - 0.05/4 = 98.75%, whether it holds or not (r = 0 or 1).
  EXPECT_NE(md.find("] at 98.8% (4 vs 4 agents)"), std::string::npos) << md;
  EXPECT_NE(md.find("excludes 0 exactly when the claim holds"), std::string::npos) << md;
  EXPECT_NE(md.find("(4 vs 4 agents)"), std::string::npos) << md;
  EXPECT_NE(md.find("The best combination has b = y."), std::string::npos) << md;
  // The task's untested claims are one line.
  EXPECT_NE(md.find("- a, b on Humanoid-v2: **not tested**. 7 of 8 cells have 2 agents.\n"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("- b on Humanoid-v2"), std::string::npos) << md;
  EXPECT_EQ(render_markdown(ablation_claims_section({})), "");
}

}  // namespace
}  // namespace codelevel::report
