// The rliable aggregates of a report against hand-computed values on the synthetic store (TRPO
// on Walker2d-v2 shifted by +200): normalisation by the paper's PPO means, the pooled IQM, the
// probability of improvement, and the performance profile.
#include <gtest/gtest.h>

#include "fixtures.h"
#include "report/study_report.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

struct Built {
  StudyResults results;
  StudyReport report;
};

std::unique_ptr<Built> build() {
  const std::string dir = testing::temp_dir("aggregates");
  testing::write_text(dir + "/synth.toml", testing::synth_study_toml());
  {
    testing::SyntheticStore st(dir + "/results.db");
    testing::fill_synth(st, [](const std::string& a, const std::string& e) {
      return testing::paper_mean(a, e) + (a == "trpo" && e == "Walker2d-v2" ? 200.0 : 0.0);
    });
  }
  auto b = std::make_unique<Built>();
  b->results = load_study_results(dir + "/results.db", dir + "/synth.toml");
  b->report = build_report(b->results, ReportOptions{});
  return b;
}

const AlgoAggregate& algo(const StudyAggregates& a, const std::string& id) {
  for (const AlgoAggregate& g : a.algos) {
    if (g.algo == id) return g;
  }
  throw std::runtime_error("no aggregate for " + id);
}

TEST(StudyAggregates, NormalisedIqmAndMeanOverTasks) {
  auto b = build();
  const StudyAggregates& a = b->report.aggregates;
  ASSERT_EQ(a.one.size(), 2u);
  EXPECT_EQ(a.one[0], 3292.0);  // Walker2d-v2: the paper's PPO mean
  EXPECT_EQ(a.one[1], 2513.0);  // Hopper-v2
  // PPO agents sit symmetrically around the paper's PPO means: IQM and mean are 1.
  EXPECT_NEAR(algo(a, "ppo").iqm->value, 1.0, 1e-12);
  EXPECT_NEAR(algo(a, "ppo").mean->value, 1.0, 1e-12);
  // TRPO: Walker2d-v2 (2991 + o) / 3292, Hopper-v2 (2043 + o) / 2513, o = -60, -20, 20, 60; the
  // IQM of the 8 pooled values averages the middle 4: Hopper's two highest, Walker's two lowest.
  const AlgoAggregate& trpo = algo(a, "trpo");
  EXPECT_EQ(trpo.agents, 8);
  EXPECT_NEAR(trpo.iqm->value, (2063.0 / 2513 + 2103.0 / 2513 + 2931.0 / 3292 + 2971.0 / 3292) / 4,
              1e-12);
  EXPECT_NEAR(trpo.mean->value, (2991.0 / 3292 + 2043.0 / 2513) / 2, 1e-12);
  EXPECT_LE(trpo.iqm->lo, trpo.iqm->value);
  EXPECT_GE(trpo.iqm->hi, trpo.iqm->value);
}

TEST(StudyAggregates, ProbabilityOfImprovementForThePapersPairs) {
  auto b = build();
  const StudyAggregates& a = b->report.aggregates;
  ASSERT_EQ(a.pairs.size(), 2u);  // TRPO+ vs TRPO and PPO vs PPO-M (no PPO-NoClip here)
  EXPECT_EQ(a.pairs[0].x, "trpo-plus");
  EXPECT_EQ(a.pairs[1].x, "ppo");
  // Walker2d-v2: TRPO+ {2990, 3030, 3070, 3110} vs TRPO {2931, 2971, 3011, 3051}: 13 of 16
  // pairs; Hopper-v2: 16 of 16. Average (13/16 + 1) / 2.
  ASSERT_TRUE(a.pairs[0].poi.has_value());
  EXPECT_DOUBLE_EQ(a.pairs[0].poi->value, (13.0 / 16 + 1.0) / 2);
  EXPECT_DOUBLE_EQ(a.pairs[1].poi->value, 1.0);
}

TEST(StudyAggregates, PerformanceProfileIsTheFractionAboveEachThreshold) {
  auto b = build();
  const StudyAggregates& a = b->report.aggregates;
  // The largest normalised score is PPO's 3352 / 3292 = 1.018, so thresholds run 0 .. 1.1.
  ASSERT_EQ(a.thresholds.size(), 51u);
  EXPECT_DOUBLE_EQ(a.thresholds.back(), 1.1);
  const AlgoAggregate& trpo = algo(a, "trpo");
  EXPECT_EQ(trpo.profile.front(), 1.0);
  EXPECT_EQ(trpo.profile.back(), 0.0);
  // tau = 0.88 (threshold 40): only the 4 Walker2d-v2 agents (>= 0.890) are above it.
  EXPECT_NEAR(a.thresholds[40], 0.88, 1e-12);
  EXPECT_EQ(trpo.profile[40], 0.5);
  EXPECT_LE(trpo.profile_lo[40], 0.5);
  EXPECT_GE(trpo.profile_hi[40], 0.5);
}

}  // namespace
}  // namespace codelevel::report
