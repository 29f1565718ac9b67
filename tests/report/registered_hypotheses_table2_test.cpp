// The four registered hypotheses of reference/studies/table2.toml on a small synthetic set of
// agents (report/registered_hypotheses.h): as registered, with the store's start times of their
// held-out agents, they are one family of four unless their family declarations preceded every
// held-out agent's start.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "report/hypothesis_declaration.h"
#include "report/registered_hypotheses.h"
#include "report/vocabulary.h"
#include "results/study.h"
#include "stats/paper_reference.h"

namespace codelevel::report {
namespace {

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

// The Hopper-v2 and Walker2d-v2 cells of table2, 80 agents each, every agent of a cell at the
// paper's mean plus the cell's offset: PPO Walker2d-v2 -85, PPO-M and TRPO Walker2d-v2 +85, the
// others 0. With no spread among our agents, each cell's test is the paper's standard error alone
// (df 79): PPO-M Walker2d-v2 t = 85 / 66.3, p about 0.10; TRPO Walker2d-v2 t = 85 / 41.2, p about
// 0.02; PPO Walker2d-v2 (below) p about 0.11; the others p = 1/2; the contrast PPO - PPO-M
// Walker2d-v2 is 387 against the paper's 557, t = -170 / 94.7, p about 0.04, the smallest.
StudyResults table2_agents(const stats::PaperTable& paper) {
  StudyResults r;
  r.file_study.source = "table2.toml";
  r.study.steps = 999424;
  for (const char* algo : {"ppo", "ppo-m", "trpo", "trpo-plus"}) {
    for (const char* env : {"Walker2d-v2", "Hopper-v2"}) {
      const std::string a = algo, e = env;
      const double offset = e != "Walker2d-v2" ? 0.0
                            : a == "ppo"       ? -85.0
                            : a == "trpo-plus" ? 0.0
                                               : 85.0;
      CellResults c;
      c.key = {a, e, {}};
      for (int rep = 0; rep < 80; ++rep) {
        c.finished.push_back(agent(rep, paper.cell(a, e).mean + offset));
      }
      r.cells.push_back(std::move(c));
    }
  }
  return r;
}

// Every Hopper-v2/Walker2d-v2 agent as started: replicates 32-47 at `first`, 48-79 at `second`.
std::vector<RunStart> starts(const std::string& first, const std::string& second) {
  std::vector<RunStart> out;
  for (const char* algo : {"ppo", "ppo-m", "trpo", "trpo-plus"}) {
    for (const char* env : {"Walker2d-v2", "Hopper-v2"}) {
      for (int rep = 32; rep < 80; ++rep) {
        out.push_back({std::string(algo) + "/" + env, rep, rep < 48 ? first : second});
      }
    }
  }
  return out;
}

TEST(Table2Hypotheses, RegisteredAfterTheHeldOutAgentsOfOthersTheyAreOneFamilyOfFour) {
  const std::vector<HypothesisDeclaration> declared =
      hypothesis_declarations(results::load_study("table2"));
  ASSERT_EQ(declared.size(), 4u);
  EXPECT_EQ(declared[0].registered_at, "2026-12-22T10:34:43Z");
  EXPECT_EQ(declared[1].combine, CellCombination::stouffer);
  EXPECT_EQ(declared[2].combine, CellCombination::all);
  EXPECT_EQ(declared[2].registered_at, "2026-12-22T12:33:59Z");
  EXPECT_EQ(declared[3].registered_at, "2026-12-22T14:05:43Z");
  for (const HypothesisDeclaration& d : declared) EXPECT_EQ(d.alpha, 0.05);
  const stats::PaperTable paper = stats::load_paper_table2();
  const StudyResults data = table2_agents(paper);

  // As trained: agents 32-47 at 11:00 (after the first registration, before the other two), 48-79
  // at 15:00 (after all four).
  std::vector<HypothesisResult> r = test_hypotheses(
      data, declared, paper, starts("2026-12-22T11:00:00Z", "2026-12-22T15:00:00Z"));
  ASSERT_EQ(r.size(), 4u);
  for (const HypothesisResult& h : r) {
    ASSERT_TRUE(h.combined) << h.declaration.id << ": " << hypothesis_reason_text(h);
    EXPECT_EQ(h.family, 4);
    EXPECT_EQ(h.family_name, "");
    EXPECT_EQ(h.status, HypothesisStatus::not_confirmed) << h.declaration.id;
  }
  EXPECT_EQ(family_note_text(r[0].family_note), "");
  EXPECT_EQ(family_note_text(r[2].family_note),
            "Its family walker-after-32-47 is not honoured: registered at 2026-12-22T12:33:59Z, "
            "after held-out agent 32 of ppo-m/Walker2d-v2 started (2026-12-22T11:00:00Z); it is "
            "adjusted with the study's family.");
  EXPECT_NE(family_note_text(r[3].family_note)
                .find("Its family walker-gain-after-48 is not honoured: registered at "
                      "2026-12-22T14:05:43Z, after held-out agent 32"),
            std::string::npos)
      << family_note_text(r[3].family_note);
  // minimal-above-paper-walker: both Walker2d-v2 cells must be above, so its p is the larger.
  EXPECT_DOUBLE_EQ(r[2].combined->p, std::max(*r[2].cells[0].p, *r[2].cells[1].p));
  EXPECT_GT(*r[2].cells[0].p, 0.09);
  EXPECT_LT(*r[2].cells[1].p, 0.03);
  // The contrast's p is the smallest of the four and below 0.05 alone; Holm over four multiplies
  // it by 4, past 0.05.
  const double p4 = r[3].combined->p;
  EXPECT_LT(p4, 0.05);
  EXPECT_GT(p4 * 4, 0.05);
  for (int i = 0; i < 3; ++i) EXPECT_GT(r[i].combined->p, p4);
  EXPECT_NEAR(*r[3].adjusted_p, 4 * p4, 1e-12);

  // Without start times (the shipped export has none for table2's runs) the store cannot show the
  // order: the same single family.
  r = test_hypotheses(data, declared, paper, std::vector<RunStart>{});
  for (const HypothesisResult& h : r) EXPECT_EQ(h.family, 4);
  EXPECT_NE(family_note_text(r[2].family_note).find("the store has no start time for"),
            std::string::npos);
  EXPECT_NEAR(*r[3].adjusted_p, 4 * p4, 1e-12);

  // Had every held-out agent been started after the last registration, the declared families
  // would stand: the two of 298e508 together, the other two each alone, the contrast confirmed.
  r = test_hypotheses(data, declared, paper,
                      starts("2026-12-23T00:00:00Z", "2026-12-23T00:00:00Z"));
  EXPECT_EQ(r[0].family, 2);
  EXPECT_EQ(r[2].family_name, "walker-after-32-47");
  EXPECT_EQ(r[2].family, 1);
  EXPECT_EQ(r[3].family_name, "walker-gain-after-48");
  EXPECT_NEAR(*r[3].adjusted_p, p4, 1e-12);
  EXPECT_EQ(r[3].status, HypothesisStatus::confirmed);
}

}  // namespace
}  // namespace codelevel::report
