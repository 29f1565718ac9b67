// Registered hypotheses (report/hypothesis_declaration.h, report/registered_hypotheses.h): the
// declaration's validation, the split of a cell's agents by replicate, the per-cell one-sided
// tests, the intersection-union test and Stouffer's combination, Holm over the family, against
// hand-computed values; the family rule (a declared family honoured only if registered before the
// held-out agents were started) and the registered level. The four hypotheses of table2 are in
// registered_hypotheses_table2_test.cpp.
#include "report/registered_hypotheses.h"
#include "report/vocabulary.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/error.h"
#include "report/hypothesis_declaration.h"
#include "report/registered_hypotheses_section.h"
#include "results/study.h"
#include "stats/combined_evidence.h"

namespace codelevel::report {
namespace {

// A list item's words and its nested items' and paragraphs', one line each, nested two spaces
// deeper.
std::string outline(const doc::ListItem& item, const std::string& indent = "") {
  std::string out = indent + item.text.plain() + "\n";
  for (const doc::ListItem& child : item.items) out += outline(child, indent + "  ");
  for (const doc::Paragraph& p : item.paragraphs) out += indent + "  " + p.text.plain() + "\n";
  return out;
}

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

const std::vector<RunStart> kNoStarts;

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
  EXPECT_EQ(h[0].registered_at, "");
  EXPECT_EQ(h[0].alpha, 0.05);
  EXPECT_EQ(h[0].combine, CellCombination::all);
  EXPECT_TRUE(declare(kStudy, "").empty());
  const std::vector<HypothesisDeclaration> full =
      declare(kStudy, replaced(kOne, "registered = \"today\"",
                               "registered = \"today\"\nregistered_at = 2026-12-22T12:34:00+01:30\n"
                               "alpha = 0.01\ncombine = \"stouffer\""));
  EXPECT_EQ(full[0].registered_at, "2026-12-22T11:04:00Z");
  EXPECT_EQ(full[0].alpha, 0.01);
  EXPECT_EQ(full[0].combine, CellCombination::stouffer);
  // An offset across midnight and the new year.
  EXPECT_EQ(
      declare(kStudy, replaced(kOne, "registered = \"today\"",
                               "registered = \"t\"\nregistered_at = 2026-01-01T00:30:00+01:00"))[0]
          .registered_at,
      "2025-12-31T23:30:00Z");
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
      {replaced(one, "registered = \"today\"",
                "registered = \"today\"\nregistered_at = 2026-12-22T12:34:00"),
       "'registered_at' must be a UTC date-time to the second"},
      {replaced(one, "registered = \"today\"",
                "registered = \"today\"\nregistered_at = 2026-12-22"),
       "'registered_at' must be"},
      {replaced(one, "registered = \"today\"",
                "registered = \"today\"\nregistered_at = \"2026-12-22T12:34:00Z\""),
       "'registered_at' must be"},
      {replaced(one, "registered = \"today\"",
                "registered = \"today\"\nregistered_at = 2026-12-22T12:34:00.5Z"),
       "'registered_at' must be"},
      {replaced(one, "registered = \"today\"", "registered = \"today\"\nalpha = 0.7"),
       "'alpha' must be a number in (0, 0.5]"},
      {replaced(one, "registered = \"today\"", "registered = \"today\"\nalpha = 0"),
       "'alpha' must be"},
      {replaced(one, "registered = \"today\"", "registered = \"today\"\nalpha = \"0.05\""),
       "'alpha' must be"},
      {replaced(one, "registered = \"today\"", "registered = \"today\"\ncombine = \"fisher\""),
       "'combine' must be \"all\" or \"stouffer\", got 'fisher'"},
      {replaced(one, "registered = \"today\"",
                "registered = \"today\"\ntest = \"contrast\"\ncombine = \"all\""),
       "'combine' is for a cells test"},
      {one + replaced(replaced(one, "[report]\n", ""), "id = \"trpo-above\"",
                      "id = \"other\"\nalpha = 0.01"),
       "'other': alpha 0.01 differs from 'trpo-above''s 0.05, of the same study family"},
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
// Hopper-v2 mean 195, se 5, t = -1, p = 3/4. "Above in both cells", the intersection-union test:
// p = max(0.1476, 0.75) = 0.75. ppo/Hopper-v2 held out 190, 200 below 200: p = 1/4. Holm over the
// two: 0.25 -> 0.5, 0.75 -> max(0.5, 0.75) = 0.75; neither is confirmed.
TEST(RegisteredHypotheses, TestsTheHeldOutAgentsOnlyAndAdjustsOverTheFamily) {
  const StudyResults data = results_of({190, 200});
  const std::vector<HypothesisDeclaration> declared = {declare(kStudy, kOne)[0], ppo_below()};
  const std::vector<HypothesisResult> r = test_hypotheses(data, declared, paper(), kNoStarts);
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
  EXPECT_EQ(h.combined->combine, CellCombination::all);
  EXPECT_EQ(h.combined->k, 2);
  EXPECT_DOUBLE_EQ(h.combined->p, *h.cells[1].p);
  EXPECT_NEAR(*r[1].cells[0].p, 0.25, 1e-12);
  EXPECT_NEAR(*h.adjusted_p, 0.75, 1e-9);
  EXPECT_NEAR(*r[1].adjusted_p, 0.5, 1e-9);
  EXPECT_EQ(h.status, HypothesisStatus::not_confirmed);
  EXPECT_EQ(r[1].status, HypothesisStatus::not_confirmed);
  EXPECT_EQ(h.family, 2);
  // Relative differences: the Hopper-v2 cell has no agent before replicate 2, so the suggesting
  // agents give none; held out: (120 / 100 - 1 + 195 / 200 - 1) / 2 = 0.0875.
  EXPECT_FALSE(h.suggested_relative);
  EXPECT_NEAR(*h.held_out_relative, 0.0875, 1e-12);
}

// Registered with combine = "stouffer": Z = (Phi^-1(0.8524164) + Phi^-1(0.25)) / sqrt(2) =
// 0.2633008, p = 0.3961594; Holm with ppo-below's 0.25: 0.5 and max(0.5, 0.396) = 0.5.
TEST(RegisteredHypotheses, AStoufferRegistrationIsTestedByStouffersCombination) {
  HypothesisDeclaration d = declare(kStudy, kOne)[0];
  d.combine = CellCombination::stouffer;
  const std::vector<HypothesisResult> r =
      test_hypotheses(results_of({190, 200}), {d, ppo_below()}, paper(), kNoStarts);
  ASSERT_TRUE(r[0].combined);
  EXPECT_EQ(r[0].combined->combine, CellCombination::stouffer);
  EXPECT_NEAR(r[0].combined->stouffer_z, 0.2633008033906932, 1e-9);
  EXPECT_NEAR(r[0].combined->p, 0.3961593702573173, 1e-9);
  EXPECT_NEAR(*r[0].adjusted_p, 0.5, 1e-9);
  EXPECT_NEAR(*r[1].adjusted_p, 0.5, 1e-9);
  const doc::ListItem verdict = hypothesis_verdict(r[0]);
  EXPECT_EQ(outline(verdict),
            "not confirmed: Holm-adjusted p = 0.5 (family of 2, >= 0.05).\n"
            "  Stouffer Z = 0.26 over 2 cells, combined one-sided p = 0.4 (as registered: the "
            "cells together, not each).\n"
            "  Mean relative difference to the paper: +8.7% among the held-out agents.\n");
  ASSERT_FALSE(verdict.text.spans.empty());
  EXPECT_EQ(verdict.text.spans[0].text, "not confirmed");
  EXPECT_EQ(verdict.text.spans[0].style, doc::Style::strong);
}

// "Below the paper in both Hopper-v2 cells": ppo/Hopper-v2 held out 100, 102 (mean 101, se 1,
// t = -99, df 1: p = 1/2 - atan(99)/pi = 0.0032151) and trpo/Hopper-v2 190, 200 (mean 195, se
// 5, t = -1: p = 1/4). One strong cell carries Stouffer: Z = (Phi^-1(0.9967849) + Phi^-1(0.75))
// / sqrt(2) = 2.4037973, p = 0.0081129 < 0.05; the intersection-union test asks each cell:
// p = max(0.0032, 0.25) = 0.25, not confirmed.
TEST(RegisteredHypotheses, BothCellsMustHoldUnderTheIntersectionUnionTest) {
  HypothesisDeclaration d = ppo_below();
  d.id = "both-below";
  d.cells = {"ppo/Hopper-v2", "trpo/Hopper-v2"};
  const StudyResults data = results_of({100, 102});
  std::vector<HypothesisResult> r = test_hypotheses(data, {d}, paper(), kNoStarts);
  EXPECT_NEAR(*r[0].cells[0].p, 0.0032151420311541945, 1e-12);
  EXPECT_NEAR(*r[0].cells[1].p, 0.25, 1e-12);
  EXPECT_NEAR(r[0].combined->p, 0.25, 1e-12);
  EXPECT_NEAR(*r[0].adjusted_p, 0.25, 1e-12);
  EXPECT_EQ(r[0].status, HypothesisStatus::not_confirmed);
  EXPECT_EQ(outline(hypothesis_verdict(r[0]))
                .rfind("not confirmed: Holm-adjusted p = 0.25 (>= 0.05).\n"
                       "  Every one of 2 cells, intersection-union p = 0.25 (the largest cell's "
                       "one-sided p).\n",
                       0),
            0u)
      << outline(hypothesis_verdict(r[0]));
  d.combine = CellCombination::stouffer;
  r = test_hypotheses(data, {d}, paper(), kNoStarts);
  EXPECT_NEAR(r[0].combined->stouffer_z, 2.4037973405346293, 1e-9);
  EXPECT_NEAR(r[0].combined->p, 0.00811288280485678, 1e-9);
  EXPECT_EQ(r[0].status, HypothesisStatus::confirmed);
  const std::vector<double> p = {0.0032, 0.25, 0.1};
  EXPECT_EQ(stats::intersection_union_p(p), 0.25);
  EXPECT_THROW(stats::intersection_union_p(std::vector<double>{}), InputError);
  EXPECT_THROW(stats::intersection_union_p(std::vector<double>{0.2, 1.5}), InputError);
  EXPECT_THROW(stats::intersection_union_p(std::vector<double>{std::nan("")}), InputError);
}

TEST(RegisteredHypotheses, AClearHeldOutDifferenceIsConfirmed) {
  // ppo/Hopper-v2 held out 100, 102 below 200: t = -99, p ~ 0.003 at df 1; Holm over two.
  const StudyResults data = results_of({100, 102});
  const std::vector<HypothesisDeclaration> declared = {declare(kStudy, kOne)[0], ppo_below()};
  const std::vector<HypothesisResult> r = test_hypotheses(data, declared, paper(), kNoStarts);
  EXPECT_EQ(r[1].status, HypothesisStatus::confirmed);
  EXPECT_LT(*r[1].adjusted_p, 0.05);
  EXPECT_EQ(r[0].status, HypothesisStatus::not_confirmed);
}

// The section's texts for the first test's data: each cell's groups and test, and the verdict.
TEST(RegisteredHypotheses, SectionPrintsTheGroupsTheTestAndTheVerdict) {
  const std::vector<HypothesisDeclaration> declared = {declare(kStudy, kOne)[0], ppo_below()};
  const std::vector<HypothesisResult> r =
      test_hypotheses(results_of({190, 200}), declared, paper(), kNoStarts);
  const std::vector<std::vector<std::string>> rows = hypothesis_rows(r[0]);
  ASSERT_EQ(rows.size(), 2u);
  // TRPO Walker2d-v2: paper 100; 160 (n=2) +60%; held out 120 (n=2) +20%, difference +20 with
  // CI 20 +- t_{0.975, 1} 10 = 20 +- 127.06; one-sided p 0.15; later 999 (n=1). The held-out
  // relative difference 0.0875 is stored just below 0.0875, so it prints as +8.7%.
  EXPECT_EQ(rows[0], (std::vector<std::string>{"TRPO Walker2d-v2", "100", "160 (n=2), +60.0%",
                                               "120 (n=2), +20.0%", "+20 [-107, +147]", "0.15",
                                               "999 (n=1), +899.0%"}));
  EXPECT_EQ(rows[1][2], "- (n=0)");
  EXPECT_EQ(outline(hypothesis_verdict(r[0])),
            "not confirmed: Holm-adjusted p = 0.75 (family of 2, >= 0.05).\n"
            "  Every one of 2 cells, intersection-union p = 0.75 (the largest cell's one-sided "
            "p).\n"
            "  Mean relative difference to the paper: +8.7% among the held-out agents.\n");
  EXPECT_NE(outline(hypothesis_heading(r[0])).find("on the held-out agents 2-3 of each cell."),
            std::string::npos)
      << outline(hypothesis_heading(r[0]));
}

TEST(RegisteredHypotheses, WaitsForEveryHeldOutAgentOfTheFamily) {
  // ppo/Hopper-v2 has 1 of its 2 held-out agents: that hypothesis is pending, and so is the other
  // (testable, but its family is not complete), with no adjusted p.
  const StudyResults data = results_of({190});
  const std::vector<HypothesisDeclaration> declared = {declare(kStudy, kOne)[0], ppo_below()};
  const std::vector<HypothesisResult> r = test_hypotheses(data, declared, paper(), kNoStarts);
  EXPECT_EQ(r[1].status, HypothesisStatus::pending);
  EXPECT_NE(hypothesis_reason_text(r[1]).find("ppo/Hopper-v2 has 1 of 2"), std::string::npos)
      << hypothesis_reason_text(r[1]);
  EXPECT_FALSE(r[1].adjusted_p);
  EXPECT_EQ(r[0].status, HypothesisStatus::pending);
  EXPECT_TRUE(r[0].combined);
  EXPECT_FALSE(r[0].adjusted_p);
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
      test_hypotheses(results_of({101, 101}), {d}, paper(), kNoStarts);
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
  EXPECT_EQ(outline(hypothesis_verdict(h)),
            "confirmed: Holm-adjusted p = 0.027 (< 0.05).\n"
            "  One-sided Welch t-test of TRPO Walker2d-v2 - PPO Hopper-v2 against the paper's, p = "
            "0.027.\n"
            "  The difference relative to the paper's: +119.0% among the held-out agents.\n");
  EXPECT_NE(outline(hypothesis_heading(h))
                .find("\n  Tested: our TRPO Walker2d-v2 - PPO Hopper-v2 above the paper's "
                      "difference, score final5"),
            std::string::npos)
      << outline(hypothesis_heading(h));
  // One cell short of its held-out agents: pending, no test.
  const std::vector<HypothesisResult> short_of =
      test_hypotheses(results_of({101}), {d}, paper(), kNoStarts);
  EXPECT_EQ(short_of[0].status, HypothesisStatus::pending);
  EXPECT_FALSE(short_of[0].contrast->test);
}

// ppo/Hopper-v2's held-out replicate 3 failed: its hypothesis is not testable for good, and the
// other hypothesis of the family is adjusted alone (its p 0.75, family of 1).
TEST(RegisteredHypotheses, ALostHeldOutAgentMakesItNotTestableAndLeavesTheFamily) {
  StudyResults data = results_of({190});
  data.cells[2].failed = 1;
  data.cells[2].failed_replicates = {3};
  const std::vector<HypothesisDeclaration> declared = {declare(kStudy, kOne)[0], ppo_below()};
  std::vector<HypothesisResult> r = test_hypotheses(data, declared, paper(), kNoStarts);
  EXPECT_EQ(r[1].status, HypothesisStatus::not_testable);
  ASSERT_EQ(r[1].reason.kind, HypothesisReason::agents_lost);
  ASSERT_EQ(r[1].reason.lost.size(), 1u);
  EXPECT_EQ(r[1].reason.lost[0].cell, "ppo/Hopper-v2");
  EXPECT_EQ(r[1].reason.lost[0].replicate, 3);
  EXPECT_TRUE(r[1].reason.lost[0].failed);
  EXPECT_NE(
      hypothesis_reason_text(r[1]).find("held-out agents lost: ppo/Hopper-v2 replicate 3 failed"),
      std::string::npos)
      << hypothesis_reason_text(r[1]);
  EXPECT_FALSE(r[1].adjusted_p);
  EXPECT_EQ(r[0].status, HypothesisStatus::not_confirmed);
  EXPECT_EQ(r[0].family, 1);
  EXPECT_NEAR(*r[0].adjusted_p, 0.75, 1e-9);
  EXPECT_EQ(outline(hypothesis_verdict(r[1])).rfind("not testable: held-out agents lost", 0), 0u);
  // A finished held-out agent without a finite score is lost too; a failed run outside the
  // held-out replicates is not.
  StudyResults nan = results_of({190});
  nan.cells[2].finished.push_back(agent(3, std::numeric_limits<double>::quiet_NaN()));
  r = test_hypotheses(nan, declared, paper(), kNoStarts);
  EXPECT_EQ(r[1].status, HypothesisStatus::not_testable);
  EXPECT_NE(hypothesis_reason_text(r[1]).find("ppo/Hopper-v2 replicate 3 has no finite score"),
            std::string::npos)
      << hypothesis_reason_text(r[1]);
  StudyResults early = results_of({190, 200});
  early.cells[2].failed = 1;
  early.cells[2].failed_replicates = {0};
  r = test_hypotheses(early, declared, paper(), kNoStarts);
  EXPECT_EQ(r[1].status, HypothesisStatus::not_confirmed);
}

// Every held-out agent of the two hypotheses as started at `trpo` (the trpo cells' replicates 2-3)
// and `ppo` (ppo/Hopper-v2's 2-3).
std::vector<RunStart> starts_at(const std::string& trpo, const std::string& ppo) {
  std::vector<RunStart> out;
  for (int rep : {2, 3}) {
    out.push_back({"trpo/Walker2d-v2", rep, trpo});
    out.push_back({"trpo/Hopper-v2", rep, trpo});
    out.push_back({"ppo/Hopper-v2", rep, ppo});
  }
  return out;
}

// trpo-above registered at 10:00, its agents started at 11:00; ppo-below's at 12:00. ppo-below
// declares family "later": honoured if registered at 10:30 (before any held-out agent started),
// not at 11:30 (after trpo-above's started), nor with the trpo starts not on record, nor without
// a registered_at. Honoured, each is adjusted alone (0.75 and 0.25); not honoured, they are one
// family: 0.75 and 0.5.
TEST(RegisteredHypotheses, ADeclaredFamilyIsHonouredOnlyIfRegisteredBeforeHeldOutTraining) {
  HypothesisDeclaration first = declare(kStudy, kOne)[0];
  first.registered_at = "2026-12-22T10:00:00Z";
  HypothesisDeclaration later = ppo_below();
  later.family = "later";
  later.registered_at = "2026-12-22T10:30:00Z";
  const StudyResults data = results_of({190, 200});
  const std::vector<RunStart> starts = starts_at("2026-12-22T11:00:00Z", "2026-12-22T12:00:00Z");
  std::vector<HypothesisResult> r = test_hypotheses(data, {first, later}, paper(), starts);
  EXPECT_EQ(r[1].family_name, "later");
  EXPECT_EQ(family_note_text(r[1].family_note), "");
  EXPECT_EQ(r[0].family, 1);
  EXPECT_EQ(r[1].family, 1);
  EXPECT_NEAR(*r[0].adjusted_p, 0.75, 1e-9);
  EXPECT_NEAR(*r[1].adjusted_p, 0.25, 1e-9);
  EXPECT_NE(outline(hypothesis_heading(r[1])).find("\n  Family later.\n"), std::string::npos);

  later.registered_at = "2026-12-22T11:30:00Z";
  r = test_hypotheses(data, {first, later}, paper(), starts);
  EXPECT_EQ(r[1].family_name, "");
  EXPECT_EQ(family_note_text(r[1].family_note),
            "Its family later is not honoured: registered at 2026-12-22T11:30:00Z, after held-out "
            "agent 2 of trpo/Walker2d-v2 started (2026-12-22T11:00:00Z); it is adjusted with the "
            "study's family.");
  EXPECT_EQ(r[0].family, 2);
  EXPECT_EQ(r[1].family, 2);
  EXPECT_NEAR(*r[0].adjusted_p, 0.75, 1e-9);
  EXPECT_NEAR(*r[1].adjusted_p, 0.5, 1e-9);
  EXPECT_NE(outline(hypothesis_heading(r[1])).find("\n  Declared family later, not honoured.\n"),
            std::string::npos);
  const doc::ListItem verdict = hypothesis_verdict(r[1]);
  ASSERT_FALSE(verdict.items.empty());
  EXPECT_EQ(verdict.items.back().text.plain(), family_note_text(r[1].family_note));

  // The trpo agents finished, but the store has no start for them.
  later.registered_at = "2026-12-22T10:30:00Z";
  r = test_hypotheses(data, {first, later}, paper(), starts_at("", "2026-12-22T12:00:00Z"));
  EXPECT_EQ(r[1].family_name, "");
  EXPECT_NE(family_note_text(r[1].family_note)
                .find("the store has no start time for 4 trained held-out agents of "
                      "it or of earlier hypotheses"),
            std::string::npos)
      << family_note_text(r[1].family_note);
  EXPECT_EQ(r[1].family, 2);
  // Finished agents absent from the starts count as started at an unknown time.
  r = test_hypotheses(data, {first, later}, paper(), kNoStarts);
  EXPECT_NE(family_note_text(r[1].family_note).find("no start time for 6 trained held-out agents"),
            std::string::npos)
      << family_note_text(r[1].family_note);

  later.registered_at.clear();
  r = test_hypotheses(data, {first, later}, paper(), starts);
  EXPECT_NE(family_note_text(r[1].family_note).find("as it has no registered_at"),
            std::string::npos)
      << family_note_text(r[1].family_note);
  EXPECT_EQ(r[1].family, 2);
}

// A family declared before any held-out agent exists is honoured (nothing was trained); a
// hypothesis registered after it does not count against it, though its own held-out agents
// (replicates 0-1 of trpo/Walker2d-v2, started the day before it was registered) make it not
// testable.
TEST(RegisteredHypotheses, OnlyHeldOutAgentsOfItAndOfEarlierHypothesesCount) {
  HypothesisDeclaration alone = ppo_below();
  alone.family = "own";
  alone.registered_at = "2026-12-22T10:30:00Z";
  std::vector<HypothesisResult> r = test_hypotheses(results_of({}), {alone}, paper(), kNoStarts);
  EXPECT_EQ(r[0].family_name, "own");
  EXPECT_EQ(r[0].status, HypothesisStatus::pending);

  HypothesisDeclaration after = declare(kStudy, kOne)[0];
  after.id = "after";
  after.cells = {"trpo/Walker2d-v2"};
  after.held_out_from = 0;
  after.registered_at = "2026-12-23T10:00:00Z";
  std::vector<RunStart> starts = starts_at("2026-12-22T11:00:00Z", "2026-12-22T12:00:00Z");
  starts.push_back({"trpo/Walker2d-v2", 0, "2026-12-22T09:00:00Z"});
  starts.push_back({"trpo/Walker2d-v2", 1, "2026-12-22T09:00:00Z"});
  r = test_hypotheses(results_of({190, 200}), {alone, after}, paper(), starts);
  EXPECT_EQ(r[0].family_name, "own");
  EXPECT_NEAR(*r[0].adjusted_p, 0.25, 1e-9);
  EXPECT_EQ(r[1].status, HypothesisStatus::not_testable);
  EXPECT_EQ(hypothesis_reason_text(r[1]),
            "held-out agent 0 of trpo/Walker2d-v2 started at 2026-12-22T09:00:00Z, before the "
            "registration (2026-12-23T10:00:00Z), so the test is not on agents trained after it");
}

// The level is the registration's: the contrast's p 0.027 is confirmed at the default 0.05 and
// not at a registered 0.01 (test_hypotheses takes no level: the report's --confidence is not one).
TEST(RegisteredHypotheses, TheLevelIsTheRegistrationsNotTheReports) {
  HypothesisDeclaration d = declare(kStudy, kOne)[0];
  d.cells = {"trpo/Walker2d-v2", "ppo/Hopper-v2"};
  d.contrast = true;
  const StudyResults data = results_of({101, 101});
  std::vector<HypothesisResult> r = test_hypotheses(data, {d}, paper(), kNoStarts);
  EXPECT_EQ(r[0].status, HypothesisStatus::confirmed);
  EXPECT_EQ(r[0].alpha, 0.05);
  d.alpha = 0.01;
  r = test_hypotheses(data, {d}, paper(), kNoStarts);
  EXPECT_EQ(r[0].status, HypothesisStatus::not_confirmed);
  EXPECT_EQ(r[0].alpha, 0.01);
  EXPECT_EQ(hypothesis_columns(r[0])[4], "difference [99% CI]");
  EXPECT_EQ(hypothesis_verdict(r[0]).text.plain(),
            "not confirmed: Holm-adjusted p = 0.027 (>= 0.01).");
  // A declared family that joins the study's takes the smallest level of the two.
  HypothesisDeclaration other = ppo_below();
  other.family = "separate";
  r = test_hypotheses(data, {d, other}, paper(), kNoStarts);
  EXPECT_EQ(r[1].family_name, "");
  EXPECT_EQ(r[0].alpha, 0.01);
  EXPECT_EQ(r[1].alpha, 0.01);
}

TEST(RegisteredHypotheses, AnotherBudgetIsNotComparable) {
  StudyResults data = results_of({190, 200});
  data.study.steps = 20480;
  const std::vector<HypothesisResult> r =
      test_hypotheses(data, {declare(kStudy, kOne)[0]}, paper(), kNoStarts);
  EXPECT_EQ(r[0].status, HypothesisStatus::not_comparable);
  EXPECT_EQ(r[0].reason.kind, HypothesisReason::budget_differs);
  EXPECT_EQ(r[0].reason.study_steps, 20480);
  EXPECT_NE(hypothesis_reason_text(r[0]).find("20480"), std::string::npos);
}

TEST(RegisteredHypotheses, ACellWithoutAPaperValueIsAnError) {
  stats::PaperTable t = paper();
  t.results["trpo"].erase("Hopper-v2");
  EXPECT_THROW(test_hypotheses(results_of({190, 200}), {declare(kStudy, kOne)[0]}, t, kNoStarts),
               InputError);
}

}  // namespace
}  // namespace codelevel::report
