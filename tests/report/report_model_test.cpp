// The fields of the report model that the renderers only format, against values worked out by
// hand: each cell's provenance (distinct config hashes and numerics versions, seeds, mean wall
// time, the first agent of each configuration), the study's numerics versions, the agents per
// estimate, and the index of each cell's check against the paper.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fixtures.h"
#include "report/cell_provenance.h"
#include "report/section_vocabulary.h"
#include "report/study_report.h"
#include "report/table_render.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

using testing::SyntheticRun;
using testing::SyntheticStore;

// A finished agent of a hand-made cell.
AgentRun agent(int replicate, const std::string& hash, const std::string& version, double seconds) {
  AgentRun a;
  a.replicate = replicate;
  a.seed = 100 + replicate;
  a.config_hash = hash;
  a.numerics_version = version;
  a.seconds = seconds;
  return a;
}

TEST(ReportModel, CellProvenanceOfAHandMadeCell) {
  CellResults cell;
  cell.finished = {agent(0, "h2", "v1", 10.0), agent(1, "h1", "v2", 20.0),
                   agent(2, "h2", "v2", 45.0), agent(3, "h1", "v1", 5.0)};
  const CellProvenance p = cell_provenance(cell);
  EXPECT_EQ(p.config_hashes, (std::vector<std::string>{"h1", "h2"}));
  EXPECT_EQ(p.numerics_versions, (std::vector<std::string>{"v1", "v2"}));
  EXPECT_EQ(p.seeds, (std::vector<std::int64_t>{100, 101, 102, 103}));
  ASSERT_TRUE(p.mean_seconds);
  EXPECT_DOUBLE_EQ(*p.mean_seconds, 20.0);  // (10 + 20 + 45 + 5) / 4
  // The first agent of each configuration, in agent order: h2 (agent 0), then h1 (agent 1).
  ASSERT_EQ(p.configurations.size(), 2u);
  EXPECT_EQ(p.configurations[0], &cell.finished[0]);
  EXPECT_EQ(p.configurations[1], &cell.finished[1]);

  const CellProvenance empty = cell_provenance(CellResults{});
  EXPECT_TRUE(empty.config_hashes.empty());
  EXPECT_TRUE(empty.seeds.empty());
  EXPECT_FALSE(empty.mean_seconds);
  EXPECT_TRUE(empty.configurations.empty());

  CellProvenance other;
  other.numerics_versions = {"v0", "v2"};
  EXPECT_EQ(numerics_versions({p, empty, other}), (std::vector<std::string>{"v0", "v1", "v2"}));
}

TEST(ReportModel, CellProvenanceCpuTimeOverTheAgentsThatRecordedIt) {
  CellResults cell;
  cell.finished = {agent(0, "h", "v", 10.0), agent(1, "h", "v", 20.0), agent(2, "h", "v", 30.0)};
  EXPECT_FALSE(cell_provenance(cell).mean_cpu_seconds);  // trained before CPU time was recorded
  EXPECT_EQ(mean_cpu_time_text(std::nullopt, 0, 3), "-");
  cell.finished[1].cpu_seconds = 8.0;
  cell.finished[2].cpu_seconds = 13.0;
  const CellProvenance p = cell_provenance(cell);
  ASSERT_TRUE(p.mean_cpu_seconds);
  EXPECT_DOUBLE_EQ(*p.mean_cpu_seconds, 10.5);  // (8 + 13) / 2, agent 0 has none
  EXPECT_EQ(p.cpu_agents, 2u);
  EXPECT_EQ(mean_cpu_time_text(p.mean_cpu_seconds, p.cpu_agents, 3), "10.5 (2 of 3 agents)");
  EXPECT_EQ(mean_cpu_time_text(12.34, 3, 3), "12.3");
}

// The synthetic study (cells in the order ppo/Walker2d-v2, ppo/Hopper-v2, ppo-m/Walker2d-v2,
// ppo-m/Hopper-v2, trpo/..., trpo-plus/...; 4 agents of version test0001+float32, 12.5 s each)
// with ppo/Walker2d-v2 replaced by 3 agents of two configurations and two numerics versions,
// ppo/Hopper-v2 by 1 agent, and ppo-m/Hopper-v2 left out; `toml` is the study.
std::unique_ptr<testing::BuiltReport> build(const std::string& tag, const std::string& toml) {
  return testing::build_synthetic_report(tag, toml, [&](SyntheticStore& st) {
    testing::fill_synth(
        st, testing::paper_mean,
        [](const std::string& a, const std::string& e) {
          return a == "ppo" || (a == "ppo-m" && e == "Hopper-v2");
        },
        toml);
    const struct {
      const char* hash;
      const char* version;
      double seconds;
      std::optional<double> cpu_seconds;
    } walker[] = {{"cfg-a", "v2+float32", 10.0, 9.0},
                  {"cfg-b", "v1+float32", 20.0, std::nullopt},
                  {"cfg-a", "v2+float32", 45.0, 36.0}};
    for (int r = 0; r < 3; ++r) {
      SyntheticRun run;
      run.study = "synth";
      run.cell = "ppo/Walker2d-v2";
      run.algo = "ppo";
      run.env = "Walker2d-v2";
      run.replicate = r;
      run.mean_returns.assign(10, 3000.0 + 10.0 * r);
      run.config_hash = walker[r].hash;
      run.config_toml = std::string("hash = \"") + walker[r].hash + "\"\n";
      run.numerics_version = walker[r].version;
      run.seconds = walker[r].seconds;
      run.cpu_seconds = walker[r].cpu_seconds;
      st.add_run(run);
    }
    testing::add_agent(st, "ppo", "Hopper-v2", 0, std::vector<double>(10, 2500.0));
  });
}

TEST(ReportModel, ProvenanceVersionsAndAgentsPerEstimateOfASyntheticStore) {
  const auto b = build("model", testing::synth_study_toml());
  const StudyReport& r = b->report;
  ASSERT_EQ(r.summaries.size(), 8u);
  ASSERT_EQ(r.provenance.size(), 8u);
  ASSERT_EQ(cell_string(r.summaries[0].cell->key), "ppo/Walker2d-v2");
  const CellProvenance& w = r.provenance[0];
  EXPECT_EQ(w.config_hashes, (std::vector<std::string>{"cfg-a", "cfg-b"}));
  EXPECT_EQ(w.numerics_versions, (std::vector<std::string>{"v1+float32", "v2+float32"}));
  EXPECT_EQ(w.seeds, (std::vector<std::int64_t>{1000, 1001, 1002}));
  ASSERT_TRUE(w.mean_seconds);
  EXPECT_DOUBLE_EQ(*w.mean_seconds, 25.0);  // (10 + 20 + 45) / 3
  ASSERT_EQ(w.configurations.size(), 2u);
  EXPECT_EQ(w.configurations[0]->replicate, 0);
  EXPECT_EQ(w.configurations[0]->config_toml, "hash = \"cfg-a\"\n");
  EXPECT_EQ(w.configurations[1]->replicate, 1);
  EXPECT_EQ(w.configurations[1]->numerics_version, "v1+float32");

  const CellProvenance& h = r.provenance[1];  // ppo/Hopper-v2: one agent of fill's defaults
  EXPECT_EQ(h.config_hashes, std::vector<std::string>{"cfg-ppo"});
  EXPECT_EQ(h.seeds, std::vector<std::int64_t>{1000});
  EXPECT_DOUBLE_EQ(*h.mean_seconds, 12.5);

  ASSERT_EQ(cell_string(r.summaries[3].cell->key), "ppo-m/Hopper-v2");
  EXPECT_TRUE(r.provenance[3].seeds.empty());  // no runs
  EXPECT_FALSE(r.provenance[3].mean_seconds);

  EXPECT_EQ(r.numerics_versions,
            (std::vector<std::string>{"test0001+float32", "v1+float32", "v2+float32"}));
  // CIs: ppo/Walker2d-v2 (3 agents) and the six full cells (4); ppo/Hopper-v2 (1) has none.
  EXPECT_EQ(r.agents_per_estimate, (std::vector<std::size_t>{3, 4}));

  // Compute: 24 finished agents (five full cells of 4, ppo/Walker2d-v2's 3, ppo/Hopper-v2's 1);
  // wall 20 x 12.5 + 10 + 20 + 45 + 12.5 = 337.5 s; CPU 9 + 36 = 45 s over 2 agents, and the
  // other 22 agents' wall time 337.5 - 10 - 45 = 282.5 s.
  EXPECT_EQ(r.compute.runs, 24);
  EXPECT_EQ(r.compute.runs_with_cpu, 2);
  EXPECT_DOUBLE_EQ(r.compute.cpu_hours, 45.0 / 3600.0);
  EXPECT_DOUBLE_EQ(r.compute.wall_hours, 337.5 / 3600.0);
  EXPECT_DOUBLE_EQ(r.compute.unmeasured_wall_hours, 282.5 / 3600.0);
  EXPECT_NE(render_markdown(r).find("- Compute: 24 finished agents; training CPU time 0.01 "
                                    "core-hours over the 2 with a recorded CPU time (22 trained "
                                    "before it was recorded: 0.08 h of wall time); wall time "
                                    "0.09 h summed over the agents.\n"),
            std::string::npos);

  // The renderers print these fields as they are.
  EXPECT_NE(render_markdown(r).find(
                "runs of numerics version(s) test0001+float32, v1+float32, v2+float32;"),
            std::string::npos);
  EXPECT_NE(render_latex(r).find("; agents per estimate in parentheses.}"), std::string::npos);
}

TEST(ReportModel, EachCellsCheckAgainstThePaper) {
  const auto b = build("model-check", testing::synth_study_toml());
  const StudyReport& r = b->report;
  ASSERT_TRUE(r.paper_check);
  // One check per cell, in cell order.
  EXPECT_EQ(r.paper_check_cells, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
  for (std::size_t i = 0; i < r.summaries.size(); ++i) {
    ASSERT_NE(r.paper_check_of(i), nullptr) << i;
    EXPECT_EQ(r.paper_check_of(i)->cell, cell_string(r.summaries[i].cell->key));
  }
  EXPECT_EQ(r.paper_check_of(1)->reason.kind, CheckReason::too_few_scores);
  EXPECT_EQ(r.paper_check_of(1)->reason.agents, 1);
  EXPECT_EQ(r.paper_check_of(3)->reason.kind, CheckReason::no_runs);
  EXPECT_EQ(r.paper_check_of(8), nullptr);

  // Without a tolerance there is no check, and no cell has one.
  std::string toml = testing::synth_study_toml();
  toml.erase(toml.find("[tolerance]\nrelative = 0.15\n"), 28);
  const auto plain = build("model-nocheck", toml);
  EXPECT_FALSE(plain->report.paper_check);
  EXPECT_TRUE(plain->report.paper_check_cells.empty());
  EXPECT_EQ(plain->report.paper_check_of(0), nullptr);
}

}  // namespace
}  // namespace codelevel::report
