// Registered hypotheses (report/hypothesis_declaration.h, report/registered_hypotheses.h): the
// declaration's validation, the split of a cell's agents by replicate, the per-cell one-sided
// tests, Stouffer's combination and Holm over the family, against hand-computed values.
#include "report/registered_hypotheses.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"
#include "report/hypothesis_declaration.h"
#include "report/registered_hypotheses_section.h"
#include "results/study.h"

namespace codelevel::report {
namespace {

const char* kStudy = R"(name = "h"
paper_table = "table2"
agents = 8
steps = 999424
envs = ["Walker2d-v2", "Hopper-v2"]
algos = ["ppo", "trpo"]
)";

const char* kOne = R"([report]
[[report.hypothesis]]
id = "trpo-above"
statement = "TRPO scores above the paper"
cells = ["trpo/Walker2d-v2", "trpo/Hopper-v2"]
direction = "above"
score = "final5"
held_out_from = 2
held_out_agents = 2
registered = "today"
)";

std::vector<HypothesisDeclaration> declare(const std::string& study, const std::string& report) {
  return hypothesis_declarations(results::parse_study(study + report, "h.toml"));
}

std::string error_of(const std::string& report, const std::string& study = kStudy) {
  try {
    declare(study, report);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST(HypothesisDeclaration, ReadsEveryKey) {
  const std::vector<HypothesisDeclaration> h = declare(kStudy, kOne);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].id, "trpo-above");
  EXPECT_EQ(h[0].cells, (std::vector<std::string>{"trpo/Walker2d-v2", "trpo/Hopper-v2"}));
  EXPECT_TRUE(h[0].above);
  EXPECT_EQ(h[0].score, stats::Score::final5);
  EXPECT_EQ(h[0].held_out_from, 2);
  EXPECT_EQ(h[0].held_out_agents, 2);
  EXPECT_EQ(h[0].registered, "today");
  EXPECT_TRUE(declare(kStudy, "").empty());
}

TEST(HypothesisDeclaration, EveryBadEntryIsAnErrorNamingTheFile) {
  const std::string one = kOne;
  const std::vector<std::pair<std::string, std::string>> bad = {
      {replaced(one, "direction = \"above\"", "direction = \"up\""), "'direction' must be"},
      {replaced(one, "trpo/Hopper-v2", "ppo-m/Hopper-v2"), "cell 'ppo-m/Hopper-v2' is not"},
      {replaced(one, "trpo/Hopper-v2", "trpo/Walker2d-v2"), "named twice"},
      {replaced(one, "held_out_agents = 2", "held_out_agents = 1"), "'held_out_agents' must be"},
      {replaced(one, "held_out_from = 2", "held_out_from = -1"), "'held_out_from' must be"},
      {replaced(one, "score = \"final5\"", "score = \"best\""), "best"},
      {replaced(one, "score = \"final5\"\n", ""), "missing 'score'"},
      {replaced(one, "registered = \"today\"", "registered = \"\""), "'registered' must be"},
      {replaced(one, "registered = \"today\"", "registered = \"today\"\nfamily = 2"),
       "'family' must be"},
      {replaced(one, "id = \"trpo-above\"", "id = \"x\"\nseed = 3"), "unknown key 'seed'"},
      {one + replaced(one, "[report]\n", ""), "id 'trpo-above' used twice"},
      {replaced(one, "registered = \"today\"", "registered = \"today\"\ntest = \"pairs\""),
       "'test' must be \"cells\" or \"contrast\", got 'pairs'"},
      {replaced(
           replaced(one, "registered = \"today\"", "registered = \"today\"\ntest = \"contrast\""),
           "\"trpo/Hopper-v2\"]", "\"trpo/Hopper-v2\", \"ppo/Hopper-v2\"]"),
       "a contrast test needs exactly two cells (cells[0] - cells[1]), got 3"},
  };
  for (const auto& [report, message] : bad) {
    const std::string e = error_of(report);
    EXPECT_NE(e.find("study h.toml: [report] hypothesis"), std::string::npos) << e;
    EXPECT_NE(e.find(message), std::string::npos) << e << "\nexpected: " << message;
  }
  const std::string no_paper = error_of(kOne, replaced(kStudy, "paper_table = \"table2\"\n", ""));
  EXPECT_NE(no_paper.find("needs the study's paper_table"), std::string::npos) << no_paper;
}

// A finished agent whose final5 score is `score` (5 iterations at that mean return).
AgentRun agent(int replicate, double score) {
  AgentRun a;
  a.replicate = replicate;
  for (int i = 0; i < 5; ++i) {
    a.env_steps.push_back(2048LL * (i + 1));
    a.mean_returns.push_back(score);
  }
  return a;
}

// trpo/Walker2d-v2 (paper 100, no CI): replicates 0-1 score 150, 170; held-out 2-3 score 110,
// 130; replicate 4 scores 999. trpo/Hopper-v2 (paper 200): held-out 190, 200 (no others).
// ppo/Hopper-v2 (paper 200): `ppo_held_out` as its replicates 2, 3, ...
StudyResults results_of(const std::vector<double>& ppo_held_out) {
  StudyResults r;
  r.file_study.source = "h.toml";
  r.study.steps = 999424;
  CellResults w, h, p;
  w.key = {"trpo", "Walker2d-v2", {}};
  for (const auto& [rep, s] :
       std::vector<std::pair<int, double>>{{0, 150}, {1, 170}, {2, 110}, {3, 130}, {4, 999}}) {
    w.finished.push_back(agent(rep, s));
  }
  h.key = {"trpo", "Hopper-v2", {}};
  h.finished = {agent(2, 190), agent(3, 200)};
  p.key = {"ppo", "Hopper-v2", {}};
  for (std::size_t i = 0; i < ppo_held_out.size(); ++i) {
    p.finished.push_back(agent(2 + static_cast<int>(i), ppo_held_out[i]));
  }
  r.cells = {w, h, p};
  return r;
}

stats::PaperTable paper() {
  stats::PaperTable t;
  t.confidence = 0.95;
  t.agents = ">= 80";
  t.steps = 999424;
  t.results["trpo"]["Walker2d-v2"] = {100.0, std::nullopt, std::nullopt};
  t.results["trpo"]["Hopper-v2"] = {200.0, std::nullopt, std::nullopt};
  t.results["ppo"]["Hopper-v2"] = {200.0, std::nullopt, std::nullopt};
  return t;
}

// ppo/Hopper-v2 held out, below the paper.
HypothesisDeclaration ppo_below() {
  HypothesisDeclaration d;
  d.id = "ppo-below";
  d.statement = "PPO scores below the paper";
  d.cells = {"ppo/Hopper-v2"};
  d.above = false;
  d.held_out_from = 2;
  d.held_out_agents = 2;
  d.registered = "today";
  return d;
}

// The paper's means have no CI (se 0), so each cell is a one-sample t-test with df 1:
// Walker2d-v2 mean 120, se sqrt(200 / 2) = 10, t = 2, p = 1/2 - atan(2)/pi = 0.1475836;
// Hopper-v2 mean 195, se 5, t = -1, p = 3/4. Stouffer: Z = (Phi^-1(0.8524164) + Phi^-1(0.25)) /
// sqrt(2) = 0.2633008, p = 0.3961594. ppo/Hopper-v2 held out 190, 200 below 200: p = 1/4.
// Holm over the two: 0.25 -> 0.5, 0.396 -> max(0.5, 0.396) = 0.5; neither is confirmed.
TEST(RegisteredHypotheses, TestsTheHeldOutAgentsOnlyAndAdjustsOverTheFamily) {
  const StudyResults data = results_of({190, 200});
  const std::vector<HypothesisDeclaration> declared = {declare(kStudy, kOne)[0], ppo_below()};
  const std::vector<HypothesisResult> r = test_hypotheses(data, declared, paper(), 0.05);
  ASSERT_EQ(r.size(), 2u);
  const HypothesisResult& h = r[0];
  ASSERT_EQ(h.cells.size(), 2u);
  EXPECT_EQ(h.cells[0].suggested.n, 2);
  EXPECT_DOUBLE_EQ(*h.cells[0].suggested.mean, 160.0);
  EXPECT_EQ(h.cells[0].held_out.n, 2);
  EXPECT_DOUBLE_EQ(*h.cells[0].held_out.mean, 120.0);
  EXPECT_EQ(h.cells[0].later.n, 1);
  EXPECT_DOUBLE_EQ(*h.cells[0].later.mean, 999.0);
  EXPECT_EQ(h.cells[1].suggested.n, 0);
  EXPECT_NEAR(h.cells[0].test->diff, 20.0, 1e-12);
  EXPECT_NEAR(h.cells[0].test->se, 10.0, 1e-12);
  EXPECT_NEAR(*h.cells[0].p, 0.14758361765043326, 1e-12);
  EXPECT_NEAR(*h.cells[1].p, 0.75, 1e-12);
  ASSERT_TRUE(h.combined);
  EXPECT_NEAR(h.combined->z, 0.2633008033906932, 1e-9);
  EXPECT_NEAR(h.combined->p, 0.3961593702573173, 1e-9);
  EXPECT_NEAR(*r[1].cells[0].p, 0.25, 1e-12);
  EXPECT_NEAR(*h.adjusted_p, 0.5, 1e-9);
  EXPECT_NEAR(*r[1].adjusted_p, 0.5, 1e-9);
  EXPECT_EQ(h.status, HypothesisStatus::not_confirmed);
  EXPECT_EQ(r[1].status, HypothesisStatus::not_confirmed);
  EXPECT_EQ(h.family, 2);
  // Relative differences: the Hopper-v2 cell has no agent before replicate 2, so the suggesting
  // agents give none; held out: (120 / 100 - 1 + 195 / 200 - 1) / 2 = 0.0875.
  EXPECT_FALSE(h.suggested_relative);
  EXPECT_NEAR(*h.held_out_relative, 0.0875, 1e-12);
}

TEST(RegisteredHypotheses, AClearHeldOutDifferenceIsConfirmed) {
  // ppo/Hopper-v2 held out 100, 102 below 200: t = -98, p ~ 0.003 at df 1; Holm over two.
  const StudyResults data = results_of({100, 102});
  const std::vector<HypothesisDeclaration> declared = {declare(kStudy, kOne)[0], ppo_below()};
  const std::vector<HypothesisResult> r = test_hypotheses(data, declared, paper(), 0.05);
  EXPECT_EQ(r[1].status, HypothesisStatus::confirmed);
  EXPECT_LT(*r[1].adjusted_p, 0.05);
  EXPECT_EQ(r[0].status, HypothesisStatus::not_confirmed);
}

// The section's texts for the first test's data: each cell's groups and test, and the verdict.
TEST(RegisteredHypotheses, SectionPrintsTheGroupsTheTestAndTheVerdict) {
  const std::vector<HypothesisDeclaration> declared = {declare(kStudy, kOne)[0], ppo_below()};
  const std::vector<HypothesisResult> r =
      test_hypotheses(results_of({190, 200}), declared, paper(), 0.05);
  const std::vector<std::vector<std::string>> rows = hypothesis_rows(r[0]);
  ASSERT_EQ(rows.size(), 2u);
  // TRPO Walker2d-v2: paper 100; 160 (n=2) +60%; held out 120 (n=2) +20%, difference +20 with
  // CI 20 +- t_{0.975, 1} 10 = 20 +- 127.06; one-sided p 0.15; later 999 (n=1). The held-out
  // relative difference 0.0875 is stored just below 0.0875, so it prints as +8.7%.
  EXPECT_EQ(rows[0], (std::vector<std::string>{"TRPO Walker2d-v2", "100", "160 (n=2), +60.0%",
                                               "120 (n=2), +20.0%", "+20 [-107, +147]", "0.15",
                                               "999 (n=1), +899.0%"}));
  EXPECT_EQ(rows[1][2], "- (n=0)");
  EXPECT_EQ(hypothesis_verdict(r[0], true),
            "**not confirmed**: Stouffer Z = 0.26 over 2 cells, combined one-sided p = 0.4, "
            "Holm-adjusted p = 0.5 (family of 2, >= 0.05); mean relative difference to the paper "
            "+8.7% among "
            "the held-out agents.");
  EXPECT_NE(hypothesis_heading(r[0]).find("on the held-out agents 2-3 of each cell"),
            std::string::npos);
}

TEST(RegisteredHypotheses, WaitsForEveryHeldOutAgentOfTheFamily) {
  // ppo/Hopper-v2 has 1 of its 2 held-out agents: that hypothesis is pending, and so is the other
  // (testable, but its family is not complete), with no adjusted p.
  const StudyResults data = results_of({190});
  const std::vector<HypothesisDeclaration> declared = {declare(kStudy, kOne)[0], ppo_below()};
  const std::vector<HypothesisResult> r = test_hypotheses(data, declared, paper(), 0.05);
  EXPECT_EQ(r[1].status, HypothesisStatus::pending);
  EXPECT_NE(r[1].reason.find("ppo/Hopper-v2 has 1 of 2"), std::string::npos) << r[1].reason;
  EXPECT_FALSE(r[1].adjusted_p);
  EXPECT_EQ(r[0].status, HypothesisStatus::pending);
  EXPECT_TRUE(r[0].combined);
  EXPECT_FALSE(r[0].adjusted_p);
}

// A hypothesis declared in a family of its own is adjusted alone: the first test's two keep their
// Holm-adjusted 0.5, and ppo/Hopper-v2 below the paper again (p 1/4) keeps its own p.
TEST(RegisteredHypotheses, AFamilyOfItsOwnLeavesTheOthersAdjustedP) {
  HypothesisDeclaration later = ppo_below();
  later.id = "ppo-below-again";
  later.family = "later";
  const std::vector<HypothesisDeclaration> declared = {declare(kStudy, kOne)[0], ppo_below(),
                                                       later};
  const std::vector<HypothesisResult> r =
      test_hypotheses(results_of({190, 200}), declared, paper(), 0.05);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(*r[0].adjusted_p, 0.5, 1e-9);
  EXPECT_NEAR(*r[1].adjusted_p, 0.5, 1e-9);
  EXPECT_NEAR(*r[2].adjusted_p, 0.25, 1e-9);
  EXPECT_EQ(r[0].family, 2);
  EXPECT_EQ(r[2].family, 1);
  EXPECT_NE(hypothesis_heading(r[2]).find("; family later)."), std::string::npos);
}

// A contrast: TRPO Walker2d-v2 - PPO Hopper-v2, above the paper's 100 - 200 = -100. Held out:
// 120 (se^2 100, df 1) - 101 (agents 101, 101: se^2 0) = +19; the paper's means have no CI, so
// the difference +119 has se 10 and df 1: t = 11.9, one-sided p = 1/2 - atan(11.9)/pi.
TEST(RegisteredHypotheses, AContrastIsTestedOnTheDifferenceOfItsTwoCells) {
  HypothesisDeclaration d = declare(kStudy, kOne)[0];
  d.id = "walker-over-hopper";
  d.cells = {"trpo/Walker2d-v2", "ppo/Hopper-v2"};
  d.contrast = true;
  const std::vector<HypothesisResult> r =
      test_hypotheses(results_of({101, 101}), {d}, paper(), 0.05);
  ASSERT_EQ(r.size(), 1u);
  const HypothesisResult& h = r[0];
  ASSERT_TRUE(h.contrast);
  EXPECT_EQ(h.contrast->label, "TRPO Walker2d-v2 - PPO Hopper-v2");
  EXPECT_DOUBLE_EQ(h.contrast->paper, -100.0);
  EXPECT_FALSE(h.contrast->suggested);  // PPO Hopper-v2 has no agent before replicate 2
  EXPECT_DOUBLE_EQ(*h.contrast->held_out, 19.0);
  ASSERT_TRUE(h.contrast->test);
  EXPECT_DOUBLE_EQ(h.contrast->test->diff, 119.0);
  EXPECT_DOUBLE_EQ(h.contrast->test->se, 10.0);
  EXPECT_NEAR(h.contrast->test->df, 1.0, 1e-12);
  const double p = 0.5 - std::atan(11.9) / std::acos(-1.0);
  EXPECT_NEAR(*h.contrast->p, p, 1e-12);
  ASSERT_TRUE(h.combined);
  EXPECT_EQ(h.combined->k, 1);
  EXPECT_NEAR(h.combined->p, p, 1e-9);  // the contrast's p, not the cells' combination
  // Each cell's p in the direction it moves the difference: TRPO Walker2d-v2 above its 100 (t =
  // 2, df 1), PPO Hopper-v2 below its 200 (101 with se 0: p 0).
  EXPECT_NEAR(*h.cells[0].p, 0.14758361765043326, 1e-12);
  EXPECT_DOUBLE_EQ(*h.cells[1].p, 0.0);
  EXPECT_NEAR(*h.adjusted_p, p, 1e-9);
  EXPECT_EQ(h.status, HypothesisStatus::confirmed);
  EXPECT_NEAR(*h.held_out_relative, 1.19, 1e-12);  // (19 - (-100)) / 100
  const std::vector<std::vector<std::string>> rows = hypothesis_rows(h);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2], (std::vector<std::string>{"TRPO Walker2d-v2 - PPO Hopper-v2 (the test)",
                                               "-100", "-", "+19 (n=2 and 2), +119.0%",
                                               "+119 [-8, +246]", "0.027", "-"}));
  EXPECT_EQ(hypothesis_verdict(h, true),
            "**confirmed**: one-sided Welch t-test of TRPO Walker2d-v2 - PPO Hopper-v2 against the "
            "paper's, p = 0.027, Holm-adjusted p = 0.027 (< 0.05); the difference relative to the "
            "paper's +119.0% among the held-out agents.");
  EXPECT_NE(hypothesis_heading(h).find("tested: our TRPO Walker2d-v2 - PPO Hopper-v2 above the "
                                       "paper's difference, score final5"),
            std::string::npos)
      << hypothesis_heading(h);
  // One cell short of its held-out agents: pending, no test.
  const std::vector<HypothesisResult> short_of =
      test_hypotheses(results_of({101}), {d}, paper(), 0.05);
  EXPECT_EQ(short_of[0].status, HypothesisStatus::pending);
  EXPECT_FALSE(short_of[0].contrast->test);
}

// ppo/Hopper-v2's held-out replicate 3 failed: its hypothesis is not testable for good, and the
// other hypothesis of the family is adjusted alone (its combined p 0.396, family of 1).
TEST(RegisteredHypotheses, ALostHeldOutAgentMakesItNotTestableAndLeavesTheFamily) {
  StudyResults data = results_of({190});
  data.cells[2].failed = 1;
  data.cells[2].failed_replicates = {3};
  const std::vector<HypothesisDeclaration> declared = {declare(kStudy, kOne)[0], ppo_below()};
  std::vector<HypothesisResult> r = test_hypotheses(data, declared, paper(), 0.05);
  EXPECT_EQ(r[1].status, HypothesisStatus::not_testable);
  EXPECT_NE(r[1].reason.find("held-out agents lost: ppo/Hopper-v2 replicate 3 failed"),
            std::string::npos)
      << r[1].reason;
  EXPECT_FALSE(r[1].adjusted_p);
  EXPECT_EQ(r[0].status, HypothesisStatus::not_confirmed);
  EXPECT_EQ(r[0].family, 1);
  EXPECT_NEAR(*r[0].adjusted_p, 0.3961593702573173, 1e-9);
  EXPECT_EQ(hypothesis_verdict(r[1], true).rfind("**not testable**: held-out agents lost", 0), 0u);
  // A finished held-out agent without a finite score is lost too; a failed run outside the
  // held-out replicates is not.
  StudyResults nan = results_of({190});
  nan.cells[2].finished.push_back(agent(3, std::numeric_limits<double>::quiet_NaN()));
  r = test_hypotheses(nan, declared, paper(), 0.05);
  EXPECT_EQ(r[1].status, HypothesisStatus::not_testable);
  EXPECT_NE(r[1].reason.find("ppo/Hopper-v2 replicate 3 has no finite score"), std::string::npos)
      << r[1].reason;
  StudyResults early = results_of({190, 200});
  early.cells[2].failed = 1;
  early.cells[2].failed_replicates = {0};
  r = test_hypotheses(early, declared, paper(), 0.05);
  EXPECT_EQ(r[1].status, HypothesisStatus::not_confirmed);
}

TEST(RegisteredHypotheses, AnotherBudgetIsNotComparable) {
  StudyResults data = results_of({190, 200});
  data.study.steps = 20480;
  const std::vector<HypothesisResult> r =
      test_hypotheses(data, {declare(kStudy, kOne)[0]}, paper(), 0.05);
  EXPECT_EQ(r[0].status, HypothesisStatus::not_comparable);
  EXPECT_NE(r[0].reason.find("20480"), std::string::npos);
}

TEST(RegisteredHypotheses, ACellWithoutAPaperValueIsAnError) {
  stats::PaperTable t = paper();
  t.results["trpo"].erase("Hopper-v2");
  EXPECT_THROW(test_hypotheses(results_of({190, 200}), {declare(kStudy, kOne)[0]}, t, 0.05),
               InputError);
}

}  // namespace
}  // namespace codelevel::report
