// build_report on results held in memory (no store, no file of results): the typed claim verdicts
// and notes it computes, with hand-computed numbers, and their English from report/vocabulary.h.
//
// The study: PPO, PPO-M, TRPO and TRPO+ on Walker2d-v2 and Hopper-v2 against the paper's Table 2,
// claims ACLI > AAI and TRPO+ > TRPO. Every agent's mean return is constant over its 10
// iterations, so its final5 score is that constant:
//   Walker2d-v2: PPO none; PPO-M 2700, 2740; TRPO 2000..2030 (step 10); TRPO+ 3000..3030.
//   Hopper-v2:   PPO 2500, 2520; PPO-M 2100, 2180 (two configurations); TRPO 2000, 2040 and an
//                agent without an episode; TRPO+ 2500 (one agent).
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "report/cell_status_section.h"
#include "report/study_report.h"
#include "report/vocabulary.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

constexpr const char* kStudy = R"(name = "in-memory"
description = "Typed analysis on in-memory results"
reduced = true
paper_table = "table2"
score = "final5"
agents = 4
steps = 20480
envs = ["Walker2d-v2", "Hopper-v2"]
algos = ["ppo", "ppo-m", "trpo", "trpo-plus"]
[report]
claims = ["acli-gt-aai", "trpo-plus-gt-trpo"]
aggregates = ["aai", "acli"]
)";

// One finished agent whose 10 iterations all have mean return `value` (-1: no episode).
AgentRun agent(const Cell& cell, int replicate, double value, const std::string& config) {
  AgentRun a;
  a.run_id = cell_string(cell) + "#" + std::to_string(replicate);
  a.replicate = replicate;
  a.seed = 1000 + replicate;
  a.config_hash = config;
  a.numerics_version = "test-numerics";
  a.algo = cell.algo;
  a.env = cell.env;
  for (int i = 0; i < 10; ++i) {
    a.env_steps.push_back(2048LL * (i + 1));
    a.mean_returns.push_back(value);
  }
  return a;
}

// The results above; the definition as run has 4 agents per cell, its file 80.
StudyResults in_memory_results() {
  StudyResults r;
  r.study = results::parse_study(kStudy, "in-memory");
  r.file_study = r.study;
  r.file_study.agents = 80;
  r.definition_from_store = true;
  r.extra_cells = {"ppo/Ant-v2"};
  for (const Cell& cell : results::study_cells(r.study)) {
    CellResults c;
    c.key = cell;
    const bool walker = cell.env == "Walker2d-v2";
    std::vector<double> scores;
    std::vector<std::string> configs;
    if (cell.algo == "ppo-m") {
      scores = walker ? std::vector<double>{2700, 2740} : std::vector<double>{2100, 2180};
      configs = walker ? std::vector<std::string>{"a", "a"} : std::vector<std::string>{"a", "b"};
    } else if (cell.algo == "ppo" && !walker) {
      scores = {2500, 2520};
    } else if (cell.algo == "trpo") {
      scores = walker ? std::vector<double>{2000, 2010, 2020, 2030}
                      : std::vector<double>{2000, 2040, -1};
    } else if (cell.algo == "trpo-plus") {
      scores = walker ? std::vector<double>{3000, 3010, 3020, 3030} : std::vector<double>{2500};
    }
    for (std::size_t i = 0; i < scores.size(); ++i) {
      const std::string config = configs.empty() ? "a" : configs[i];
      c.finished.push_back(agent(cell, static_cast<int>(i), scores[i], config));
    }
    r.cells.push_back(std::move(c));
  }
  return r;
}

ReportOptions options() {
  ReportOptions o;
  o.bootstrap.seed = 0;
  return o;
}

// The note of kind T in `notes`, or nullptr.
template <typename T>
const T* find_note(const std::vector<Note>& notes) {
  for (const Note& n : notes) {
    if (const T* t = std::get_if<T>(&n)) return t;
  }
  return nullptr;
}

TEST(AnalysisInMemory, ClaimVerdictsAreTypedWithTheirNumbers) {
  const StudyResults results = in_memory_results();
  const StudyReport r = build_report(results, options());
  ASSERT_EQ(r.claims.size(), 4u);  // two claims on two tasks, claim by claim

  // ACLI > AAI on Walker2d-v2: PPO has no agent.
  const ClaimCheck& acli_w = r.claims[0];
  EXPECT_EQ(acli_w.spec->id, "acli-gt-aai");
  EXPECT_EQ(acli_w.env, "Walker2d-v2");
  EXPECT_EQ(acli_w.status, Resolution::not_resolved);
  EXPECT_EQ(acli_w.reason, ClaimReason::missing_cells);
  ASSERT_EQ(acli_w.missing.size(), 1u);
  EXPECT_EQ(acli_w.missing[0].cell, "ppo/Walker2d-v2");
  EXPECT_FALSE(acli_w.missing[0].excluded);
  EXPECT_TRUE(acli_w.few.empty());
  EXPECT_EQ(claim_detail_text(acli_w),
            "needs PPO, PPO-M, TRPO and TRPO+ with >= 2 agents each on Walker2d-v2; "
            "ppo/Walker2d-v2");

  // ACLI > AAI on Hopper-v2: TRPO+ has one agent.
  const ClaimCheck& acli_h = r.claims[1];
  EXPECT_EQ(acli_h.reason, ClaimReason::too_few_agents);
  EXPECT_TRUE(acli_h.missing.empty());
  ASSERT_EQ(acli_h.few.size(), 1u);
  EXPECT_EQ(acli_h.few[0].cell, "trpo-plus/Hopper-v2");
  EXPECT_EQ(acli_h.few[0].agents, 1u);
  EXPECT_EQ(claim_reason_text(acli_h.reason), "too few agents");

  // TRPO+ > TRPO on Walker2d-v2: means 3015 and 2015; each percentile CI lies within its
  // sample's range ([3000, 3030] and [2000, 2030]), so they are disjoint the claimed way.
  const ClaimCheck& plus_w = r.claims[2];
  EXPECT_EQ(plus_w.spec->id, "trpo-plus-gt-trpo");
  EXPECT_EQ(plus_w.status, Resolution::holds);
  EXPECT_EQ(plus_w.reason, ClaimReason::cis_disjoint);
  EXPECT_DOUBLE_EQ(plus_w.higher.value, 3015.0);
  EXPECT_DOUBLE_EQ(plus_w.lower.value, 2015.0);
  EXPECT_GE(plus_w.higher.lo, 3000.0);
  EXPECT_LE(plus_w.higher.hi, 3030.0);
  EXPECT_GE(plus_w.lower.lo, 2000.0);
  EXPECT_LE(plus_w.lower.hi, 2030.0);
  // Welch: both sample variances (15^2+5^2+5^2+15^2)/3 = 500/3, se = sqrt(2 * 500/12) = 9.13,
  // t = 1000 / 9.13 = 109.5 on 6 degrees of freedom: p far below 1e-8.
  ASSERT_TRUE(plus_w.welch_p.has_value());
  EXPECT_GT(*plus_w.welch_p, 0.0);
  EXPECT_LT(*plus_w.welch_p, 1e-8);
  EXPECT_TRUE(plus_w.missing.empty() && plus_w.few.empty());
  EXPECT_EQ(claim_detail_text(plus_w).rfind("TRPO+ 3015 [", 0), 0u) << claim_detail_text(plus_w);
  EXPECT_NE(claim_detail_text(plus_w).find(", difference +1000; Welch t-test p = "),
            std::string::npos);

  // TRPO+ > TRPO on Hopper-v2: one TRPO+ agent (TRPO's two scored agents have a CI).
  const ClaimCheck& plus_h = r.claims[3];
  EXPECT_EQ(plus_h.reason, ClaimReason::too_few_agents);
  ASSERT_EQ(plus_h.few.size(), 1u);
  EXPECT_EQ(plus_h.few[0].cell, "trpo-plus/Hopper-v2");
  EXPECT_EQ(claim_detail_text(plus_h), "fewer than 2 agents: trpo-plus/Hopper-v2 (n=1)");
}

TEST(AnalysisInMemory, NotesAreTypedInTheirOrder) {
  const StudyResults results = in_memory_results();
  const StudyReport r = build_report(results, options());
  std::vector<std::size_t> kinds;
  for (const Note& n : r.notes) kinds.push_back(n.index());
  const std::vector<std::size_t> expected = {
      Note(MisprintedMetricNote{}).index(), Note(ReducedOverridesNote{}).index(),
      Note(ReducedStudyNote{}).index(),     Note(ScoreUnstatedNote{}).index(),
      Note(FewerAgentsNote{}).index(),      Note(SingleAgentCellsNote{}).index(),
      Note(MixedConfigsNote{}).index(),     Note(UnscoredAgentsNote{}).index(),
      Note(ExtraCellsNote{}).index()};
  EXPECT_EQ(kinds, expected);

  // The paper's Hopper-v2 ACLI: printed 421; its means give TRPO+ - TRPO = 2466 - 2043 = 423.
  const auto* misprinted = find_note<MisprintedMetricNote>(r.notes);
  ASSERT_NE(misprinted, nullptr);
  EXPECT_EQ(misprinted->env, "Hopper-v2");
  EXPECT_EQ(misprinted->metric, "acli");
  EXPECT_DOUBLE_EQ(misprinted->printed, 421.0);
  EXPECT_DOUBLE_EQ(misprinted->recomputed, 423.0);
  EXPECT_NE(note_text(*misprinted).find("from unrounded means lies in (422, 424)"),
            std::string::npos);

  const auto* reduced = find_note<ReducedOverridesNote>(r.notes);
  ASSERT_NE(reduced, nullptr);
  EXPECT_EQ(reduced->agents, 4);
  EXPECT_EQ(reduced->file_agents, 80);
  EXPECT_EQ(reduced->steps, 0);  // the same budget as the file
  EXPECT_FALSE(reduced->fewer_envs || reduced->fewer_algos);
  EXPECT_TRUE(r.reduced);

  EXPECT_EQ(find_note<ScoreUnstatedNote>(r.notes)->score, stats::Score::final5);
  // Cells with a CI have 2 or 4 agents; the smallest is below the paper's ">= 80".
  EXPECT_EQ(find_note<FewerAgentsNote>(r.notes)->agents, 2u);
  EXPECT_EQ(find_note<FewerAgentsNote>(r.notes)->paper_agents, ">= 80");
  EXPECT_EQ(find_note<SingleAgentCellsNote>(r.notes)->cells,
            std::vector<std::string>{"trpo-plus/Hopper-v2"});
  EXPECT_EQ(find_note<MixedConfigsNote>(r.notes)->cell, "ppo-m/Hopper-v2");
  EXPECT_EQ(find_note<MixedConfigsNote>(r.notes)->configs, 2u);
  EXPECT_EQ(find_note<UnscoredAgentsNote>(r.notes)->cell, "trpo/Hopper-v2");
  EXPECT_EQ(find_note<UnscoredAgentsNote>(r.notes)->agents, 1);
  EXPECT_EQ(find_note<ExtraCellsNote>(r.notes)->cells, std::vector<std::string>{"ppo/Ant-v2"});
  EXPECT_EQ(note_text(r.notes.back()),
            "The store has runs of this study in cells the definition does not list (ignored): "
            "ppo/Ant-v2.");
}

TEST(AnalysisInMemory, SingleAgentCellsAreNamedUpToThreeThenCounted) {
  SingleAgentCellsNote n{{"a/X", "b/X", "c/X"}};
  EXPECT_EQ(note_text(n),
            "Cells with 1 agent have a mean but no CI. They are neither compared nor counted as "
            "consistent: a/X, b/X, c/X.");
  n.cells.push_back("d/X");
  EXPECT_EQ(note_text(n).rfind("4 cells have 1 agent: a mean but no CI.", 0), 0u);
}

TEST(AnalysisInMemory, TheAgreementCountsAndSummaryLine) {
  const StudyResults results = in_memory_results();
  const StudyReport r = build_report(results, options());
  // 7 cells have data and a paper value (PPO on Walker2d-v2 has none); TRPO+ on Hopper-v2 has
  // one agent, so it is not resolved.
  EXPECT_EQ(r.compared, 7);
  EXPECT_EQ(r.unresolved, 1);
  EXPECT_EQ(r.consistent + r.higher + r.lower + r.unresolved, r.compared);
  const std::string line = summary_line(r);
  EXPECT_EQ(line.rfind(std::to_string(r.consistent) + "/7 cells consistent with the paper (95% "
                                                      "CIs overlap)",
                       0),
            0u)
      << line;
  EXPECT_NE(line.find("; 1 not resolved (fewer than 2 agents, or a diverged run); 1 of 8 cells "
                      "missing."),
            std::string::npos)
      << line;
}

}  // namespace
}  // namespace codelevel::report

namespace codelevel::report {
namespace {

// The "Missing cells" lines of a policy_lr grid of `algos` on Walker2d-v2 and Hopper-v2 (2 agents
// per cell requested) whose cells `trained` holds get 2 agents each; the others have no runs.
std::vector<std::string> missing_lines(const std::string& algos,
                                       const std::function<bool(const Cell&)>& trained) {
  StudyResults r;
  r.study = results::parse_study(R"(name = "grid"
description = "A grid with untrained cells"
reduced = true
score = "final5"
agents = 2
steps = 20480
envs = ["Walker2d-v2", "Hopper-v2"]
algos = )" + algos + R"(
[[grid]]
key = "policy_lr"
values = [1e-4, 3e-4]
)",
                                 "grid");
  r.file_study = r.study;
  for (const Cell& cell : results::study_cells(r.study)) {
    CellResults c;
    c.key = cell;
    if (trained(cell)) {
      for (int i = 0; i < 2; ++i) c.finished.push_back(agent(cell, i, 1000.0 + i, "a"));
    }
    r.cells.push_back(std::move(c));
  }
  const std::vector<doc::Block> blocks = cell_status_sections(build_report(r, options()));
  std::vector<std::string> lines;
  if (blocks.empty()) return lines;
  const auto& missing = std::get<doc::Section>(blocks.front());
  for (const doc::ListItem& item : std::get<doc::List>(missing.blocks.front()).items) {
    lines.push_back(item.text.plain());
  }
  return lines;
}

// A grid task with no runs at all is one "Missing cells" line; a task with one untrained cell
// keeps its line per cell.
TEST(AnalysisInMemory, AnUntrainedGridTaskIsOneMissingLine) {
  EXPECT_EQ(missing_lines(R"(["ppo"])",
                          [](const Cell& c) {
                            return c.env == "Walker2d-v2" && c.grid.front().second == "0.0001";
                          }),
            (std::vector<std::string>{"ppo/Walker2d-v2/policy_lr=0.0003: no runs in the store",
                                      "ppo/Hopper-v2: all 2 cells, no runs in the store"}));
}

// Untrained cells of several algorithms at one env and grid point share a line; a point with one
// untrained algorithm keeps the cell's own line, and trained cells have none.
TEST(AnalysisInMemory, UntrainedCellsOfOnePointShareAMissingLine) {
  EXPECT_EQ(
      missing_lines(R"(["ppo", "trpo"])",
                    [](const Cell& c) {
                      return c.grid.front().second == "0.0001" ||
                             (c.env == "Hopper-v2" && c.algo == "ppo");
                    }),
      (std::vector<std::string>{"Walker2d-v2/policy_lr=0.0003, no runs in the store: ppo, trpo",
                                "trpo/Hopper-v2/policy_lr=0.0003: no runs in the store"}));
}

}  // namespace
}  // namespace codelevel::report
