// A registered family of contrasts of contrasts (report/contrast_family.h, the push study's
// Walker2d-v2 ACLI family; its declaration in report/contrast_test_declaration.h), on in-memory
// arms with hand-computed values.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

#include "common/error.h"
#include "contrast_arm.h"
#include "declaration_text.h"
#include "report/contrast_family.h"
#include "report/grid_contrast.h"
#include "report/grid_contrast_section.h"
#include "report/markdown_renderer.h"
#include "report/report_declaration.h"
#include "report/section_vocabulary.h"
#include "stats/power.h"

namespace codelevel::report {
namespace {

const stats::BootstrapParams kParams{50, 0.95, 7, stats::CiMethod::percentile};

// t_{0.975, 4}, the 95% two-sided critical value of Student's t with 4 df (printed tables).
constexpr double kT4 = 2.7764451051977987;

// An arm of replicates [0, n) whose score is `score(replicate)`.
ContrastArm arm(int n, const std::function<double(int)>& score) {
  return testing::contrast_arm("cell", n, score);
}

// Scores x - 1, x + 1 at replicates `from`, `from` + 1 and 1000 at every other replicate of
// [0, n): a tested pair of mean x and variance 2, and agents the test must not use.
std::function<double(int)> pair_at(int from, double x) {
  return [=](int r) { return r == from ? x - 1.0 : r == from + 1 ? x + 1.0 : 1000.0; };
}

// A declaration whose other arms are replicates 0-1 (TRPO Walker2d-v2: 8-9) and baselines 0-1,
// with the family (ppo, ppo-m), (trpo-plus, trpo) on Walker2d-v2 at alpha 0.05.
ContrastTestDeclaration declaration(int other_agents) {
  ContrastTestDeclaration d;
  d.registered = "2026-12-25, commit 06352c2";
  d.statistics = {ContrastStatistic::mean};
  d.tests = 4;
  d.other_agents = other_agents;
  d.other_from_cell = {{"trpo/Walker2d-v2", 8}};
  d.baseline_agents = {{"Walker2d-v2", 2}};
  d.families = {{"Walker2d-v2's ACLI", "Walker2d-v2", {{"ppo", "ppo-m"}, {"trpo-plus", "trpo"}}}};
  return d;
}

// The contrasts of the four algorithms on Walker2d-v2: each arm a pair_at of the given means.
std::vector<GridContrast> walker(double ppo_o, double ppom_o, double ppo_b, double ppom_b,
                                 double plus_o, double trpo_o, double plus_b, double trpo_b) {
  return {
      compare_arms("ppo", "Walker2d-v2", arm(4, pair_at(0, ppo_b)), arm(5, pair_at(0, ppo_o)),
                   kParams),
      compare_arms("ppo-m", "Walker2d-v2", arm(2, pair_at(0, ppom_b)), arm(3, pair_at(0, ppom_o)),
                   kParams),
      compare_arms("trpo-plus", "Walker2d-v2", arm(2, pair_at(0, plus_b)),
                   arm(2, pair_at(0, plus_o)), kParams),
      compare_arms("trpo", "Walker2d-v2", arm(3, pair_at(0, trpo_b)), arm(12, pair_at(8, trpo_o)),
                   kParams),
  };
}

TEST(GridContrastFamily, FourArmWelchWithUnequalArms) {
  // a_other {0, 2, 4}: mean 2, s^2 4, s^2/n 4/3. b_other {1, 3}: mean 2, s^2 2, s^2/n 1.
  // a_base {3, 5, 7, 9}: mean 6, s^2 20/3, s^2/n 5/3. b_base {0, 4}: mean 2, s^2 8, s^2/n 4.
  // D = (2 - 2) - (6 - 2) = -4; se^2 = 4/3 + 1 + 5/3 + 4 = 8;
  // df = 64 / ((4/3)^2 / 2 + 1 / 1 + (5/3)^2 / 3 + 16 / 1) = 64 / (508 / 27) = 432 / 127.
  const FourArmWelch w =
      four_arm_welch(std::vector<double>{0, 2, 4}, std::vector<double>{1, 3},
                     std::vector<double>{3, 5, 7, 9}, std::vector<double>{0, 4}, 0.95, 0.05);
  EXPECT_DOUBLE_EQ(w.estimate, -4.0);
  EXPECT_NEAR(w.se, std::sqrt(8.0), 1e-12);
  EXPECT_NEAR(w.df, 432.0 / 127.0, 1e-12);
  EXPECT_DOUBLE_EQ(w.confidence, 0.95);
  // The interval is symmetric about D and wider than the normal's (df < infinity).
  EXPECT_NEAR(w.lo + w.hi, -8.0, 1e-9);
  EXPECT_GT(w.hi - w.lo, 2 * 1.959964 * std::sqrt(8.0));
  EXPECT_THROW(four_arm_welch(std::vector<double>{1}, std::vector<double>{1, 3},
                              std::vector<double>{3, 5}, std::vector<double>{0, 4}, 0.95, 0.05),
               InputError);
}

TEST(GridContrastFamily, FourArmWelchWithFourDegreesOfFreedom) {
  // Four arms {x - 1, x + 1}: each s^2 2, s^2/n 1; se^2 = 4, se = 2; df = 16 / (4 x 1 / 1) = 4.
  // D = (10 - 4) - (6 - 4) = 4, t = 2. With 4 df, F(t) = 1/2 + (3/8) u (1 - t^2 / (12 (1 +
  // t^2/4))), u = t / sqrt(1 + t^2/4): F(2) = 1/2 + 5 sqrt(2) / 16, so p = 1 - 5 sqrt(2) / 8.
  // Interval 4 +- t_{0.975, 4} x 2 = 4 +- 5.55289.
  const FourArmWelch w =
      four_arm_welch(std::vector<double>{9, 11}, std::vector<double>{3, 5},
                     std::vector<double>{5, 7}, std::vector<double>{3, 5}, 0.95, 0.05);
  EXPECT_DOUBLE_EQ(w.estimate, 4.0);
  EXPECT_NEAR(w.se, 2.0, 1e-12);
  EXPECT_NEAR(w.df, 4.0, 1e-12);
  EXPECT_NEAR(w.p, 1.0 - 5.0 * std::sqrt(2.0) / 8.0, 1e-9);  // 0.1161165
  EXPECT_NEAR(w.lo, 4.0 - 2.0 * kT4, 1e-9);
  EXPECT_NEAR(w.hi, 4.0 + 2.0 * kT4, 1e-9);
  // The detectable difference is the one found with 80% power by the same test.
  EXPECT_GT(w.min_detectable, 2.0 * kT4);
  EXPECT_NEAR(stats::welch_power_at(w.min_detectable, 2.0, 4.0, 0.05), 0.8, 1e-6);
}

TEST(GridContrastFamily, TheFamilyTestsTheRegisteredReplicatesAndAdjustsByHolm) {
  // PPO - PPO-M: (10 - 4) - (6 - 4) = 4, t = 2, p = 1 - 5 sqrt(2) / 8 = 0.11612 (as above).
  // TRPO+ - TRPO on TRPO's replicates 8-9: (30 - 4) - (6 - 0) = 20, se 2, t = 10, 4 df:
  // F(10) = 1/2 + (3/8) (10 / sqrt(26)) (1 - 100 / 312), so p = 1 - (3/4) (10 / sqrt(26)) x
  // (212 / 312) = 0.000562. Holm over 2: 2 x 0.000562 = 0.001124 (differs, larger); then
  // max(0.001124, 0.11612) = 0.11612 (not shown). The 1000s outside the replicates are unused.
  const std::vector<GridContrast> c = walker(10, 4, 6, 4, 30, 4, 6, 0);
  const ContrastTestDeclaration d = declaration(2);
  const std::vector<ContrastFamily> f = contrast_families(c, d, 0.95);
  ASSERT_EQ(f.size(), 1u);
  ASSERT_EQ(f[0].tests.size(), 2u);
  const FamilyTest& ppo = f[0].tests[0];
  const FamilyTest& trpo = f[0].tests[1];
  const double p_ppo = 1.0 - 5.0 * std::sqrt(2.0) / 8.0;
  const double p_trpo = 1.0 - 0.75 * (10.0 / std::sqrt(26.0)) * (212.0 / 312.0);
  EXPECT_TRUE(ppo.tested);
  EXPECT_TRUE(trpo.tested);
  EXPECT_EQ(trpo.arms[1].from, 8);
  EXPECT_DOUBLE_EQ(ppo.welch.estimate, 4.0);
  EXPECT_DOUBLE_EQ(trpo.welch.estimate, 20.0);
  EXPECT_NEAR(ppo.p, p_ppo, 1e-9);
  EXPECT_NEAR(trpo.p, p_trpo, 1e-9);
  EXPECT_NEAR(trpo.holm_p, 2.0 * p_trpo, 1e-9);
  EXPECT_NEAR(ppo.holm_p, p_ppo, 1e-9);
  EXPECT_TRUE(trpo.differs);
  EXPECT_FALSE(ppo.differs);
  EXPECT_EQ(contrast_family_test_text(ppo, "without the push"),
            "PPO - PPO-M: +4 [-2, +10] without the push minus the baseline. p 0.116, "
            "Holm-adjusted p 0.116. Not shown. Detectable: " +
                std::to_string(static_cast<int>(std::lround(ppo.welch.min_detectable))) + ".");
  EXPECT_NE(contrast_family_test_text(trpo, "without the push")
                .find("TRPO+ - TRPO: +20 [+14, +26] without the push minus the baseline. p "
                      "0.000562, Holm-adjusted p 0.00112. Differs: the contrast is larger "
                      "without the push. Detectable: "),
            std::string::npos);
}

TEST(GridContrastFamily, AFamilyWithoutItsAgentsIsNotTested) {
  // 16 other agents registered, 5 (PPO), 3 (PPO-M), 2 (TRPO+) and 4 of 8-23 (TRPO) present:
  // both tests enter with p = 1, Holm 1, not shown.
  const std::vector<GridContrast> c = walker(10, 4, 6, 4, 30, 4, 6, 0);
  const ContrastFamily f = contrast_families(c, declaration(16), 0.95)[0];
  for (const FamilyTest& t : f.tests) {
    EXPECT_FALSE(t.tested);
    EXPECT_DOUBLE_EQ(t.p, 1.0);
    EXPECT_DOUBLE_EQ(t.holm_p, 1.0);
    EXPECT_FALSE(t.differs);
  }
  // Planned: the other arms 16 agents at the baselines' s^2 = 2: se^2 = 2/16 + 2/16 + 1 + 1 =
  // 2.25; df = 2.25^2 / (2 (1/8)^2 / 15 + 2 x 1^2 / 1) = 5.0625 / (1/480 + 2).
  const double df = 5.0625 / (1.0 / 480.0 + 2.0);
  EXPECT_NEAR(f.tests[0].planned_detectable, stats::min_detectable_at(1.5, df, 0.05, 0.8), 1e-6);
  EXPECT_EQ(contrast_family_test_text(f.tests[1], "without the push")
                .rfind("TRPO+ - TRPO: not tested (without the push: TRPO+ 2 of 16 agents, TRPO 4 "
                       "of 16); it enters the family with p = 1. Planned detectable: ",
                       0),
            0u);
  // A missing baseline agent is named too; the plan takes the baseline agents there are.
  ContrastTestDeclaration d = declaration(2);
  d.baseline_agents = {{"Walker2d-v2", 3}};
  const FamilyTest t = contrast_families(c, d, 0.95)[0].tests[0];
  EXPECT_FALSE(t.tested);
  EXPECT_EQ(contrast_family_test_text(t, "without the push"),
            "PPO - PPO-M: not tested (baseline: PPO-M 2 of 3 agents); it enters the family with p "
            "= 1. Planned detectable: " +
                std::to_string(static_cast<int>(std::lround(t.planned_detectable))) +
                " (the baselines' sds, 2 agents per arm without the push).");
  // Without contrasts no arm has an agent, and no plan is made (no baseline sd).
  const FamilyTest none =
      contrast_family({}, declaration(2), declaration(2).families[0], 0.95).tests[0];
  EXPECT_FALSE(none.tested);
  EXPECT_DOUBLE_EQ(none.planned_detectable, 0.0);
  EXPECT_EQ(contrast_family_test_text(none, "without the push"),
            "PPO - PPO-M: not tested (without the push: PPO 0 of 2 agents, PPO-M 0 of 2; "
            "baseline: PPO 0 of 2 agents, PPO-M 0 of 2); it enters the family with p = 1.");
}

TEST(GridContrastFamily, TheSectionListsTheFamilyAfterTheVerdicts) {
  std::vector<GridContrast> c = walker(10, 4, 6, 4, 30, 4, 6, 0);
  for (GridContrast& g : c) g.other.cell = g.algo + "/Walker2d-v2/push=false";
  const ContrastTestDeclaration d = declaration(16);
  apply_contrast_test(c, d, kParams);
  const std::vector<ContrastFamily> f = contrast_families(c, d, 0.95);
  const std::string md = render_markdown(grid_contrast_section("push", "true", c, 0.95, f));
  const std::size_t intro = md.find(
      "Registered family: Walker2d-v2's ACLI (Walker2d-v2): 2 tests, Holm-adjusted "
      "together at alpha 0.05. Each takes a contrast a - b of two algorithms, at push = false "
      "minus at the baseline.");
  ASSERT_NE(intro, std::string::npos) << md;
  EXPECT_LT(md.find("Registered verdicts"), intro);
  EXPECT_GT(md.find("- PPO - PPO-M: not tested (at push = false: PPO 5 of 16 agents"), intro) << md;
  EXPECT_NE(md.find("- TRPO+ - TRPO: not tested"), std::string::npos) << md;
  // The legend follows the family, with the family's test among its lines.
  const std::size_t legend = md.find("How the registered tests are computed:\n\n- Mean: ");
  ASSERT_NE(legend, std::string::npos) << md;
  EXPECT_GT(legend, md.find("- TRPO+ - TRPO: not tested")) << md;
  const std::size_t family = md.find(
      "\n- Family: Welch's 95% interval and t-test over the four arms (Welch-Satterthwaite df).\n");
  ASSERT_NE(family, std::string::npos) << md;
  EXPECT_GT(family, legend) << md;
  // Without the registered test the section has no family.
  const std::vector<GridContrast> bare = walker(10, 4, 6, 4, 30, 4, 6, 0);
  EXPECT_EQ(render_markdown(grid_contrast_section("push", "true", bare, 0.95, f))
                .find("Registered family"),
            std::string::npos);
}

const char* kStudy = R"(name = "p"
agents = 16
steps = 4096
envs = ["Hopper-v2", "Walker2d-v2"]
algos = ["ppo", "ppo-m", "trpo", "trpo-plus"]
[[grid]]
key = "push_terminal_observation"
values = [true, false]
[report]
contrast = { key = "push_terminal_observation", baseline = true }
[report.contrast_test]
registered = "2026-12-25, commit 06352c2"
registered_at = 2026-12-25T03:46:23Z
alpha = 0.05
statistics = ["mean", "sd"]
tests = 16
other_from = 0
other_agents = 16
baseline_agents = { Hopper-v2 = 80, Walker2d-v2 = 80 }
[[report.contrast_test.family]]
)";

const char* kFamily = R"(label = "Walker2d-v2's ACLI"
env = "Walker2d-v2"
pairs = [["ppo", "ppo-m"], ["trpo-plus", "trpo"]]
alpha = 0.05
)";

// The error the study with the declaration text `family` raises ("" if none).
std::string error_of(const std::string& family) {
  return testing::declaration_error(kStudy + family);
}

// `kFamily` without the line starting with `key`, plus `extra`.
std::string without(const std::string& key, const std::string& extra = "") {
  return testing::without_key(kFamily, key, extra);
}

TEST(GridContrastFamily, TheDeclarationCarriesTheFamily) {
  const ReportDeclaration d =
      report_declaration(results::parse_study(std::string(kStudy) + kFamily, "studies/p.toml"));
  ASSERT_TRUE(d.contrast_test.has_value());
  ASSERT_EQ(d.contrast_test->families.size(), 1u);
  const ContrastFamilyDeclaration& f = d.contrast_test->families[0];
  EXPECT_EQ(f.label, "Walker2d-v2's ACLI");
  EXPECT_EQ(f.env, "Walker2d-v2");
  ASSERT_EQ(f.pairs.size(), 2u);
  EXPECT_EQ(f.pairs[0], (std::pair<std::string, std::string>{"ppo", "ppo-m"}));
  EXPECT_EQ(f.pairs[1], (std::pair<std::string, std::string>{"trpo-plus", "trpo"}));
  EXPECT_DOUBLE_EQ(f.alpha, 0.05);
}

TEST(GridContrastFamily, AMissingOrBadFamilyKeyIsOneLineNamingTheKey) {
  const std::string at = "study studies/p.toml: [report.contrast_test] family 1: ";
  for (const char* key : {"label", "env", "pairs", "alpha"}) {
    EXPECT_EQ(error_of(without(key)), at + "missing key '" + key + "'") << key;
  }
  const std::pair<std::string, std::string> cases[] = {
      {kFamily + std::string("holm = true\n"),
       "unknown key 'holm' (known: label, env, pairs, alpha)"},
      {without("env", "env = \"Humanoid-v2\"\n"),
       "'env': 'Humanoid-v2' is not a task of the study"},
      {without("pairs", "pairs = [[\"ppo\", \"ppo-noclip\"]]\n"),
       "'pairs': 'ppo-noclip' is not an algorithm of the study"},
      {without("pairs", "pairs = [[\"ppo\", \"ppo\"]]\n"), "'pairs': [ppo, ppo] is no contrast"},
      {without("pairs", "pairs = [[\"ppo\", \"ppo-m\"], [\"ppo-m\", \"ppo\"]]\n"),
       "'pairs': ppo-m and ppo named twice"},
      {without("pairs", "pairs = [\"ppo\", \"ppo-m\"]\n"),
       "'pairs' must be an array of [a, b] algorithm pairs"},
      {without("pairs", "pairs = []\n"),
       "'pairs' must be a non-empty array of [a, b] algorithm pairs"},
      {without("alpha", "alpha = 0\n"), "'alpha' must be a number in (0, 0.5]"},
      {without("label", "label = \"\"\n"), "'label' must be a non-empty string"},
  };
  for (const auto& [family, want] : cases) {
    const std::string e = error_of(family);
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    EXPECT_EQ(e, at + want) << e;
  }
  const std::string twice =
      error_of(kFamily + std::string("[[report.contrast_test.family]]\n") + kFamily);
  EXPECT_EQ(twice,
            "study studies/p.toml: [report.contrast_test] family 2: 'label' 'Walker2d-v2's ACLI' "
            "is family 1's");
  const std::string table = [] {
    try {
      std::string s = kStudy;
      s.replace(s.find("[[report.contrast_test.family]]\n"), 32, "family = 3\n");
      report_declaration(results::parse_study(s, "studies/p.toml"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_EQ(table,
            "study studies/p.toml: [report.contrast_test] 'family' must be an array of tables "
            "([[report.contrast_test.family]])");
}

}  // namespace
}  // namespace codelevel::report
