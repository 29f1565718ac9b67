// The registered verdicts of a grid contrast (report/grid_contrast.h, apply_contrast_test and
// adjust_contrast_family; the declaration of report/contrast_test_declaration.h), on in-memory
// arms with hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "common/error.h"
#include "common/rng.h"
#include "contrast_arm.h"
#include "declaration_text.h"
#include "report/grid_contrast.h"
#include "report/grid_contrast_section.h"
#include "report/markdown_renderer.h"
#include "report/report_declaration.h"
#include "report/section_vocabulary.h"
#include "stats/sd_ratio_ci.h"

namespace codelevel::report {
namespace {

const stats::BootstrapParams kParams{200, 0.95, 7, stats::CiMethod::percentile};

using testing::contrast_arm;

// A declaration of one family: other replicates 0-15, baseline 0 .. n - 1 per task.
ContrastTestDeclaration declaration(int tests) {
  ContrastTestDeclaration d;
  d.registered = "2026-12-25, commit 06352c2";
  d.alpha = 0.05;
  d.statistics = {ContrastStatistic::mean, ContrastStatistic::sd};
  d.permutations = 1000;
  d.tests = tests;
  d.other_from = 0;
  d.other_agents = 16;
  d.other_from_cell = {{"trpo/Walker2d-v2", 8}};
  d.baseline_agents = {{"Walker2d-v2", 8}, {"Hopper-v2", 8}};
  return d;
}

// A contrast carrying stub registered p values (mean, sd) and estimates.
GridContrast stub(const std::string& algo, double mean_p, double sd_p, double mean_est,
                  double sd_est) {
  GridContrast c{algo, "Hopper-v2", {}, {}};
  RegisteredContrast r;
  r.other_agents = 16;
  r.baseline_agents = 8;
  r.other_found = 16;
  r.baseline_found = 8;
  r.tested = true;
  r.min_detectable = 321;
  r.tests = {{ContrastStatistic::mean, mean_est, true, mean_p, mean_p, false},
             {ContrastStatistic::sd, sd_est, true, sd_p, sd_p, false}};
  c.registered = r;
  return c;
}

TEST(GridContrastVerdict, HolmOverTheRegisteredFamilyWithTheMissingTestsAtPOne) {
  // Cells A (0.001, 0.002), B (0.01, 0.5), C untested (1, 1); family 8: two more tests at p 1.
  // Sorted 0.001, 0.002, 0.01, 0.5, 1 x 4: Holm 8 x 0.001 = 0.008; 7 x 0.002 = 0.014;
  // 6 x 0.01 = 0.06; 5 x 0.5 -> 1; the rest 1.
  std::vector<GridContrast> c = {stub("ppo", 0.001, 0.002, -300, 2.0),
                                 stub("ppo-m", 0.01, 0.5, 150, 0.8), stub("trpo", 1, 1, 0, 1)};
  c[2].registered->tested = false;
  c[2].registered->other_found = 10;
  adjust_contrast_family(c, 8, 0.05);
  EXPECT_NEAR(c[0].registered->tests[0].holm_p, 0.008, 1e-15);
  EXPECT_NEAR(c[0].registered->tests[1].holm_p, 0.014, 1e-15);
  EXPECT_NEAR(c[1].registered->tests[0].holm_p, 0.06, 1e-15);
  EXPECT_DOUBLE_EQ(c[1].registered->tests[1].holm_p, 1.0);
  EXPECT_DOUBLE_EQ(c[2].registered->tests[0].holm_p, 1.0);
  EXPECT_TRUE(c[0].registered->tests[0].differs);
  EXPECT_TRUE(c[0].registered->tests[1].differs);
  EXPECT_FALSE(c[1].registered->tests[0].differs);
  // With the family counted as the 6 tests present, B's mean would be 4 x 0.01 = 0.04: differs.
  std::vector<GridContrast> small = {stub("ppo", 0.001, 0.002, -300, 2.0),
                                     stub("ppo-m", 0.01, 0.5, 150, 0.8), stub("trpo", 1, 1, 0, 1)};
  adjust_contrast_family(small, 6, 0.05);
  EXPECT_NEAR(small[1].registered->tests[0].holm_p, 0.04, 1e-15);
  EXPECT_TRUE(small[1].registered->tests[0].differs);
  EXPECT_THROW(adjust_contrast_family(small, 5, 0.05), InputError);

  const std::string a =
      contrast_test_verdict_text("ppo", "Hopper-v2", *c[0].registered, "without the push");
  EXPECT_EQ(a,
            "PPO / Hopper-v2, replicates 0-15 against the baseline's 0-7. Mean: differs, lower "
            "without the push (-300, p 0.001, Holm-adjusted p 0.008). Spread: differs, wider "
            "without the push (sd ratio 2, p 0.002, Holm-adjusted p 0.014). The spread differs "
            "too, so the mean's "
            "verdict is not separable from the spread's.");
  const std::string b =
      contrast_test_verdict_text("ppo-m", "Hopper-v2", *c[1].registered, "without the push");
  EXPECT_EQ(b,
            "PPO-M / Hopper-v2, replicates 0-15 against the baseline's 0-7. Mean: not shown "
            "(+150, p 0.01, Holm-adjusted p 0.06; detectable 321). Spread: not shown (sd ratio "
            "0.8, p 0.5, Holm-adjusted p 1).");
  const std::string u = contrast_test_untested_text("Hopper-v2", {&c[2]}, "without the push");
  EXPECT_EQ(u,
            "Hopper-v2, not tested yet: TRPO 10 of the 16 registered agents without the push. "
            "Registered: replicates 0-15 against the baseline's 0-7. It enters the family with "
            "p = 1.");
}

TEST(GridContrastVerdict, UntestedCellsOfATaskAreOneLineNamingTheirExceptions) {
  // Three untested cells: PPO 6 of 16; TRPO tested from replicate 8, with 8 agents shown,
  // not tested; PPO-M's baseline is 0-31 and 30 of its 32 are there.
  std::vector<GridContrast> c = {stub("ppo", 1, 1, 0, 1), stub("trpo", 1, 1, 0, 1),
                                 stub("ppo-m", 1, 1, 0, 1)};
  for (GridContrast& g : c) {
    g.registered->tested = false;
    g.registered->baseline_agents = 37;
    g.registered->baseline_found = 37;
  }
  c[0].registered->other_found = 6;
  c[1].registered->other_found = 0;
  c[1].registered->other_from = 8;
  c[1].registered->other_outside = 8;
  c[2].registered->other_found = 2;
  c[2].registered->baseline_agents = 32;
  c[2].registered->baseline_found = 30;
  EXPECT_EQ(
      contrast_test_untested_text("Humanoid-v2", {&c[0], &c[1], &c[2]}, "without the push"),
      "Humanoid-v2, not tested yet: PPO 6, TRPO 0, PPO-M 2 (baseline 30 of 32) of the 16 "
      "registered agents without the push. Registered: replicates 0-15 against the baseline's "
      "0-36; TRPO's replicates 8-23; PPO-M's baseline 0-31. Shown, not tested: TRPO, 8 "
      "agents of the other level, 0 of the baseline. Each enters the family with p = 1.");
  // No agents of the other level in any cell: the counts are one phrase.
  c[0].registered->other_found = 0;
  c[2].registered->other_found = 0;
  EXPECT_EQ(contrast_test_untested_text("Humanoid-v2", {&c[0], &c[2]}, "without the push"),
            "Humanoid-v2, not tested yet: none of the 16 registered agents without the push for "
            "PPO, PPO-M (baseline 30 of 32). Registered: replicates 0-15 against the baseline's "
            "0-36; PPO-M's baseline 0-31. Each enters the family with p = 1.");
}

TEST(GridContrastVerdict, TestsOnlyTheRegisteredReplicates) {
  // trpo/Walker2d-v2 is tested on the other level's replicates 8-23 (score = replicate; mean
  // 15.5, sd sqrt(16 x 17 / 12)) against baseline 0-7 (mean 3.5, sd sqrt(8 x 9 / 12) = sqrt(6)).
  // Every other agent scores 1000: were it used, the estimates would differ.
  const auto other = [](int r) { return r >= 8 && r < 24 ? r : 1000.0; };
  const auto base = [](int r) { return r < 8 ? r : 1000.0; };
  std::vector<GridContrast> c = {compare_arms("trpo", "Walker2d-v2", contrast_arm("b", 10, base),
                                              contrast_arm("o", 28, other), kParams),
                                 compare_arms("ppo", "Walker2d-v2", contrast_arm("b", 10, base),
                                              contrast_arm("o", 20, other), kParams)};
  apply_contrast_test(c, declaration(4), kParams);
  const RegisteredContrast& t = *c[0].registered;
  EXPECT_TRUE(t.tested);
  EXPECT_EQ(t.other_from, 8);
  EXPECT_EQ(t.other_outside, 12);    // replicates 0-7 and 24-27
  EXPECT_EQ(t.baseline_outside, 2);  // replicates 8, 9
  EXPECT_DOUBLE_EQ(t.tests[0].estimate, 12.0);
  EXPECT_NEAR(t.tests[1].estimate, std::sqrt((16.0 * 17.0 / 12.0) / 6.0), 1e-12);
  std::vector<double> o, b;
  for (int r = 8; r < 24; ++r) o.push_back(r);
  for (int r = 0; r < 8; ++r) b.push_back(r);
  EXPECT_DOUBLE_EQ(
      t.tests[0].p,
      welch_permutation_p(b, o, 1000,
                          derive_seed(kParams.seed, "contrast/trpo/Walker2d-v2/mean-permutation")));
  EXPECT_DOUBLE_EQ(t.tests[1].p, stats::bonett_sd_ratio_p(o, b));
  // ppo/Walker2d-v2 is tested on replicates 0-15: 0-7 score 1000, 8-15 score 8-15.
  const RegisteredContrast& p = *c[1].registered;
  EXPECT_TRUE(p.tested);
  EXPECT_EQ(p.other_outside, 4);  // replicates 16-19
  EXPECT_DOUBLE_EQ(p.tests[0].estimate, (8 * 1000.0 + 8 * 11.5) / 16 - 3.5);
  EXPECT_NE(contrast_test_verdict_text("trpo", "Walker2d-v2", t, "without the push")
                .find(" Shown, not tested: 12 agents of the other level, 2 of the baseline."),
            std::string::npos);
  // The table above still shows every agent: all 28 other agents in its mean.
  EXPECT_EQ(c[0].other.scores.size(), 28u);
  // The section counts the tests whose agents are there: two cells, mean and sd each.
  const std::string md = render_markdown(grid_contrast_section("push", "true", c, 0.95));
  const int differ =
      t.tests[0].differs + t.tests[1].differs + p.tests[0].differs + p.tests[1].differs;
  EXPECT_NE(
      md.find("So far 4 of them have their agents, and " + std::to_string(differ) + " differ."),
      std::string::npos)
      << md;
}

TEST(GridContrastVerdict, ACellWithoutItsSixteenAgentsEntersWithPOne) {
  // Other arm: replicates 0-9 only (10 of 16); the family of 2 tests is all p = 1.
  std::vector<GridContrast> c = {
      compare_arms("ppo", "Hopper-v2", contrast_arm("b", 8, [](int r) { return r; }),
                   contrast_arm("o", 10, [](int r) { return 3.0 * r; }), kParams)};
  apply_contrast_test(c, declaration(2), kParams);
  ASSERT_TRUE(c[0].compared);  // the table compares the 10 agents it has
  const RegisteredContrast& r = *c[0].registered;
  EXPECT_FALSE(r.tested);
  EXPECT_EQ(r.other_found, 10);
  for (const RegisteredTest& t : r.tests) {
    EXPECT_FALSE(t.computed);
    EXPECT_DOUBLE_EQ(t.p, 1.0);
    EXPECT_DOUBLE_EQ(t.holm_p, 1.0);
    EXPECT_FALSE(t.differs);
  }
}

TEST(GridContrastVerdict, TheSectionListsEachCellsVerdictAfterTheTable) {
  std::vector<GridContrast> c = {compare_arms(
      "ppo", "Hopper-v2", contrast_arm("ppo/Hopper-v2/push=true", 8, [](int r) { return r; }),
      contrast_arm("ppo/Hopper-v2/push=false", 10, [](int r) { return 3.0 * r; }), kParams)};
  const std::string before = render_markdown(grid_contrast_section("push", "true", c, 0.95));
  EXPECT_EQ(before.find("Registered verdicts"), std::string::npos);
  apply_contrast_test(c, declaration(2), kParams);
  const std::string md = render_markdown(grid_contrast_section("push", "true", c, 0.95));
  EXPECT_NE(
      md.find("Registered verdicts (2026-12-25, commit 06352c2): 2 tests, Holm-adjusted "
              "together at alpha 0.05, each on its cell's registered replicates. So far 0 of them "
              "have their agents, and 0 differ."),
      std::string::npos)
      << md;
  // The legend comes after the verdicts; without a family it has no family line.
  const std::size_t legend = md.find(
      "How the registered tests are computed:\n\n- Mean: a "
      "permutation test of Welch's t (1000 permutations).\n");
  ASSERT_NE(legend, std::string::npos) << md;
  EXPECT_GT(legend, md.find("- Hopper-v2, not tested yet:")) << md;
  EXPECT_EQ(md.find("- Family: "), std::string::npos) << md;
  EXPECT_NE(
      md.find("- Hopper-v2, not tested yet: PPO 10 of the 16 registered agents at push = false. "
              "Registered: replicates 0-15 against the baseline's 0-7. It enters the family "
              "with p = 1."),
      std::string::npos)
      << md;
  EXPECT_LT(md.find("| PPO |"), md.find("Registered verdicts"));
}

const char* kStudy = R"(name = "p"
agents = 16
steps = 4096
envs = ["Hopper-v2", "Walker2d-v2"]
algos = ["ppo", "trpo"]
[[grid]]
key = "push_terminal_observation"
values = [true, false]
[report]
contrast = { key = "push_terminal_observation", baseline = true }
[report.contrast_test]
)";

const char* kTest = R"(registered = "2026-12-25, commit 06352c2"
registered_at = 2026-12-25T03:46:23Z
alpha = 0.05
statistics = ["mean", "sd"]
tests = 8
other_from = 0
other_agents = 16
other_from_cell = { trpo = { Walker2d-v2 = 8 } }
baseline_agents = { Hopper-v2 = 80, Walker2d-v2 = 80 }
baseline_agents_cell = { ppo = { Hopper-v2 = 37 } }
)";

// The error the study with the declaration text `test` raises ("" if none).
std::string error_of(const std::string& test) { return testing::declaration_error(kStudy + test); }

// `kTest` without the line starting with `key`, plus `extra`.
std::string without(const std::string& key, const std::string& extra = "") {
  return testing::without_key(kTest, key, extra);
}

TEST(GridContrastVerdict, TheDeclarationCarriesTheRegisteredRule) {
  const ReportDeclaration d = report_declaration(results::parse_study(
      std::string(kStudy) + kTest + "other_label = \"without the push\"\n", "studies/p.toml"));
  ASSERT_TRUE(d.contrast_test.has_value());
  const ContrastTestDeclaration& t = *d.contrast_test;
  EXPECT_EQ(t.registered_at, "2026-12-25T03:46:23Z");
  EXPECT_EQ(t.tests, 8);
  EXPECT_EQ(t.other_first("trpo", "Walker2d-v2"), 8);
  EXPECT_EQ(t.other_first("trpo", "Hopper-v2"), 0);
  EXPECT_EQ(t.baseline_size("ppo", "Hopper-v2"), 37);
  EXPECT_EQ(t.baseline_size("trpo", "Hopper-v2"), 80);
  EXPECT_EQ(t.other_label, "without the push");
  EXPECT_EQ(t.permutations, 1000);
}

TEST(GridContrastVerdict, AMissingOrBadKeyIsOneLineNamingTheFileAndTheKey) {
  for (const char* key : {"registered", "registered_at", "alpha", "statistics", "tests",
                          "other_from", "other_agents", "baseline_agents"}) {
    const std::string e = error_of(without(key));
    EXPECT_EQ(e,
              std::string("study studies/p.toml: [report.contrast_test] missing key '") + key + "'")
        << key;
  }
  const std::pair<std::string, std::string> cases[] = {
      {without("tests", "tests = 30\n"),
       "'tests' is 30, but the study has 4 contrasts x 2 statistics = 8"},
      {without("baseline_agents", "baseline_agents = { Hopper-v2 = 80 }\n"),
       "'baseline_agents' has no size for task 'Walker2d-v2'"},
      {without("other_from_cell", "other_from_cell = { ppo-m = { Hopper-v2 = 8 } }\n"),
       "'other_from_cell': 'ppo-m' is not an algorithm of the study"},
      {without("statistics", "statistics = [\"mean\", \"p90\"]\n"),
       "'statistics': known are \"mean\" and \"sd\""},
      {without("alpha", "alpha = 0.7\n"), "'alpha' must be a number in (0, 0.5]"},
      {std::string(kTest) + "holm = true\n", "unknown key 'holm'"},
  };
  for (const auto& [test, want] : cases) {
    const std::string e = error_of(test);
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    EXPECT_NE(e.find("study studies/p.toml: [report.contrast_test] "), std::string::npos) << e;
    EXPECT_NE(e.find(want), std::string::npos) << e;
  }
}

}  // namespace
}  // namespace codelevel::report
