// The rliable aggregates of a report against hand-computed values on the synthetic store (TRPO
// on Walker2d-v2 shifted by +200; agents at the cell target + offsets -60, -20, 20, 60):
// normalisation by the stored random-policy scores and the paper's PPO means, tasks weighted
// equally (also with unequal agents per task), the optimality gap, the resample counts, the
// probability of improvement, the performance profile, and the errors of the random-score file.
#include "report/study_aggregates.h"
#include "report/vocabulary.h"

#include <cmath>

#include <gtest/gtest.h>

#include <toml++/toml.h>

#include "common/data_path.h"
#include "common/error.h"
#include "fixtures.h"
#include "report/study_report.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

struct Built {
  std::string dir;
  StudyResults results;
  StudyReport report;
};

std::unique_ptr<Built> build() {
  auto b = std::make_unique<Built>();
  b->dir = testing::temp_dir("aggregates");
  testing::write_text(b->dir + "/synth.toml", testing::synth_study_toml());
  {
    testing::SyntheticStore st(b->dir + "/results.db");
    testing::fill_synth(st, [](const std::string& a, const std::string& e) {
      return testing::paper_mean(a, e) + (a == "trpo" && e == "Walker2d-v2" ? 200.0 : 0.0);
    });
  }
  b->results = load_study_results(b->dir + "/results.db", b->dir + "/synth.toml");
  b->report = build_report(b->results, ReportOptions{});
  return b;
}

const AlgoAggregate& algo(const StudyAggregates& a, const std::string& id) {
  for (const AlgoAggregate& g : a.algos) {
    if (g.algo == id) return g;
  }
  throw std::runtime_error("no aggregate for " + id);
}

// The committed random-policy score of `env`.
double committed_random(const std::string& env) {
  const toml::table t = toml::parse_file(data_path(kRandomPolicyScoresFile));
  return *t["env"][env]["mean_return"].value<double>();
}

// A random-policy scores file with round scores: Walker2d-v2 292 (3292 - 292 = 3000), Hopper-v2
// 13 (2513 - 13 = 2500).
std::string round_random_file(const std::string& dir) {
  const std::string path = dir + "/random.toml";
  testing::write_text(path,
                      "[env.\"Walker2d-v2\"]\nmean_return = 292.0\nepisodes = 10\nseed = 3\n"
                      "[env.\"Hopper-v2\"]\nmean_return = 13\nepisodes = 10\nseed = 3\n");
  return path;
}

TEST(StudyAggregates, NormalisedByTheStoredRandomScoreAndThePapersPpoMean) {
  auto b = build();
  const StudyAggregates& a = b->report.aggregates;
  ASSERT_EQ(a.one.size(), 2u);
  EXPECT_EQ(a.one[0], 3292.0);  // Walker2d-v2: the paper's PPO mean
  EXPECT_EQ(a.one[1], 2513.0);  // Hopper-v2
  const double rw = committed_random("Walker2d-v2"), rh = committed_random("Hopper-v2");
  ASSERT_EQ(a.random.size(), 2u);
  EXPECT_EQ(a.random[0], rw);
  EXPECT_EQ(a.random[1], rh);
  EXPECT_EQ(a.random_source[0].file, kRandomPolicyScoresFile);
  EXPECT_NE(random_source_text(a.random_source[0]).find("100 episodes"), std::string::npos)
      << random_source_text(a.random_source[0]);
  // PPO agents sit symmetrically around the paper's PPO means: normalised 1 + o / (one -
  // random), so IQM, mean and median are 1; the optimality gap averages the tasks' mean
  // shortfalls (60 + 20) / 4 / (one - random).
  const AlgoAggregate& ppo = algo(a, "ppo");
  EXPECT_NEAR(ppo.iqm->value, 1.0, 1e-12);
  EXPECT_NEAR(ppo.mean->value, 1.0, 1e-12);
  EXPECT_NEAR(ppo.median->value, 1.0, 1e-12);
  EXPECT_NEAR(ppo.optimality_gap->value, (20.0 / (3292 - rw) + 20.0 / (2513 - rh)) / 2, 1e-12);
  // TRPO: Walker2d-v2 (2991 + o - rw) / (3292 - rw), Hopper-v2 (2043 + o - rh) / (2513 - rh);
  // equal agents, so the IQM is the trim_mean of the 8 pooled values: the middle 4 are Hopper's
  // two highest and Walker's two lowest.
  const AlgoAggregate& trpo = algo(a, "trpo");
  EXPECT_EQ(trpo.agents, 8);
  EXPECT_EQ(trpo.task_agents, (std::vector<int>{4, 4}));
  const double w = 3292 - rw, h = 2513 - rh;
  EXPECT_NEAR(trpo.iqm->value,
              ((2063 - rh) / h + (2103 - rh) / h + (2931 - rw) / w + (2971 - rw) / w) / 4, 1e-12);
  const double mean = ((2991 - rw) / w + (2043 - rh) / h) / 2;
  EXPECT_NEAR(trpo.mean->value, mean, 1e-12);
  EXPECT_NEAR(trpo.median->value, mean, 1e-12);  // two tasks: the mean of the two task means
  EXPECT_NEAR(trpo.optimality_gap->value, 1.0 - mean, 1e-12);  // every agent is below 1
  for (const auto* ci : {&*trpo.iqm, &*trpo.mean, &*trpo.median, &*trpo.optimality_gap}) {
    EXPECT_LE(ci->lo, ci->value);
    EXPECT_GE(ci->hi, ci->value);
  }
}

TEST(StudyAggregates, ResampleCountsAreTheAggregatesOwn) {
  auto b = build();
  const StudyAggregates& a = b->report.aggregates;
  EXPECT_EQ(a.resamples, 50000);
  EXPECT_EQ(a.profile_resamples, 2000);
  EXPECT_EQ(a.gamma, 1.0);
  const AlgoAggregate& trpo = algo(a, "trpo");
  EXPECT_EQ(trpo.iqm->resamples, 50000);
  EXPECT_EQ(trpo.optimality_gap->resamples, 50000);
  EXPECT_EQ(a.pairs[0].poi->resamples, 50000);
  EXPECT_EQ(b->report.summaries[0].ci->resamples, 1000);  // the cell CIs keep the report's count
  EXPECT_EQ(trpo.iqm->seed, cell_seed(0, "iqm/trpo"));
  EXPECT_EQ(trpo.optimality_gap->seed, cell_seed(0, "optimality-gap/trpo"));

  AggregateOptions o;
  o.resamples = 300;
  o.profile_resamples = 200;
  const StudyAggregates c = build_aggregates(b->report.summaries, b->results.study, b->report.paper,
                                             stats::BootstrapParams{}, o);
  EXPECT_EQ(c.resamples, 300);
  EXPECT_EQ(algo(c, "trpo").median->resamples, 300);
  EXPECT_EQ(algo(c, "trpo").iqm->value, trpo.iqm->value);
  // Same seed and count: the same bits.
  const StudyAggregates d = build_aggregates(b->report.summaries, b->results.study, b->report.paper,
                                             stats::BootstrapParams{}, o);
  EXPECT_EQ(algo(c, "trpo").iqm->lo, algo(d, "trpo").iqm->lo);
  EXPECT_EQ(algo(c, "trpo").iqm->hi, algo(d, "trpo").iqm->hi);
  EXPECT_EQ(algo(c, "trpo").profile_lo, algo(d, "trpo").profile_lo);
}

TEST(StudyAggregates, UnequalAgentsWeighTasksEqually) {
  auto b = build();
  AggregateOptions o;
  o.resamples = 200;
  o.profile_resamples = 100;
  o.random_scores_file = round_random_file(b->dir);
  // TRPO keeps 2 of its 4 Walker2d-v2 agents (offsets -60, -20: raw 2931, 2971).
  std::vector<CellSummary> s = b->report.summaries;
  for (CellSummary& c : s) {
    if (c.cell->key.algo == "trpo" && c.cell->key.env == "Walker2d-v2") {
      c.scores.resize(2);
      c.score_runs.resize(2);
    }
  }
  const StudyAggregates a =
      build_aggregates(s, b->results.study, b->report.paper, stats::BootstrapParams{}, o);
  ASSERT_TRUE(a.reason.empty()) << aggregate_reason_text(a.reason);
  EXPECT_EQ(a.random, (std::vector<double>{292.0, 13.0}));
  EXPECT_EQ(random_source_text(a.random_source[1]),
            "a uniform-random policy's mean episode return over 10 episodes (seed 3, " +
                o.random_scores_file + ")");
  const AlgoAggregate& trpo = algo(a, "trpo");
  EXPECT_EQ(trpo.task_agents, (std::vector<int>{2, 4}));
  // Normalised: Walker2d-v2 (s - 292) / 3000 = {2639, 2679} / 3000 = {0.8797, 0.8930}; Hopper-v2
  // (s - 13) / 2500 = {1970, 2010, 2050, 2090} / 2500 = {0.788, 0.804, 0.820, 0.836}.
  // Equal task weight: L = lcm(2, 4) = 4, Walker's values count twice, M = 8, cut 2 per end:
  // 0.788 0.804 | 0.820 0.836 0.8797 0.8797 | 0.8930 0.8930 -> (2050/2500 + 2090/2500 +
  // 2 * 2639/3000) / 4 = 0.8538. Pooling the 6 agents would give (2010 + 2050 + 2090) / 2500 +
  // 2639 / 3000, / 4 = 0.8349.
  const double iqm = (2050.0 / 2500 + 2090.0 / 2500 + 2 * 2639.0 / 3000) / 4;
  EXPECT_NEAR(trpo.iqm->value, iqm, 1e-12);
  EXPECT_GT(std::abs(iqm - ((2010.0 + 2050 + 2090) / 2500 + 2639.0 / 3000) / 4), 5e-3);
  // Mean of the task means: (2659/3000 + 2030/2500) / 2 = 0.8492 (pooled: 0.8368).
  const double mean = (2659.0 / 3000 + 2030.0 / 2500) / 2;
  EXPECT_NEAR(trpo.mean->value, mean, 1e-12);
  EXPECT_NEAR(trpo.median->value, mean, 1e-12);
  EXPECT_NEAR(trpo.optimality_gap->value, 1.0 - mean, 1e-12);
  // Threshold 39 = 1.1 * 39 / 50 = 0.858: Walker2d-v2 2 of 2 agents above, Hopper-v2 0 of 4:
  // (1 + 0) / 2 = 0.5 (pooling: 2 of 6).
  EXPECT_NEAR(a.thresholds[39], 0.858, 1e-12);
  EXPECT_EQ(trpo.profile[39], 0.5);
}

TEST(StudyAggregates, AnAlgorithmWithoutEnoughAgentsHasATypedReason) {
  auto b = build();
  AggregateOptions o;
  o.resamples = 10;
  o.profile_resamples = 10;
  o.random_scores_file = round_random_file(b->dir);
  // TRPO keeps 1 of its 4 Hopper-v2 agents: no aggregates for it, and no P(TRPO+ > TRPO).
  std::vector<CellSummary> s = b->report.summaries;
  for (CellSummary& c : s) {
    if (c.cell->key.algo == "trpo" && c.cell->key.env == "Hopper-v2") {
      c.scores.resize(1);
      c.score_runs.resize(1);
    }
  }
  const StudyAggregates a =
      build_aggregates(s, b->results.study, b->report.paper, stats::BootstrapParams{}, o);
  const AlgoAggregate& trpo = algo(a, "trpo");
  EXPECT_FALSE(trpo.iqm);
  EXPECT_EQ(trpo.reason.kind, AggregateReason::few_agents);
  EXPECT_EQ(trpo.reason.agents, 1u);
  EXPECT_EQ(aggregate_reason_text(trpo.reason), "trpo/Hopper-v2 has fewer than 2 agents (1)");
  EXPECT_TRUE(algo(a, "ppo").reason.empty());
  for (const ImprovementPair& p : a.pairs) {
    if (p.y == "trpo") {
      EXPECT_EQ(p.reason.kind, AggregateReason::few_agents);
    }
  }
  // The anchors: the paper's PPO mean (this study has the paper's table).
  ASSERT_FALSE(a.one_source.empty());
  EXPECT_TRUE(a.one_source[0].paper);
  EXPECT_EQ(one_source_text(a.one_source[0]), "the paper's PPO mean");
  EXPECT_EQ(one_source_text({false, "trpo-plus"}), "the best algorithm mean of this study (TRPO+)");
  EXPECT_EQ(aggregate_reason_text({AggregateReason::no_cell, "ppo", "Ant-v2", 0, ""}),
            "no ppo/Ant-v2 cell");
  EXPECT_EQ(aggregate_reason_text({AggregateReason::excluded, "ppo", "Ant-v2", 0, ""}),
            "ppo/Ant-v2 is excluded (a diverged run)");
  EXPECT_EQ(aggregate_reason_text({AggregateReason::no_score, "ppo", "Ant-v2", 0, ""}),
            "ppo/Ant-v2 has no agent with a score");
}

TEST(StudyAggregates, RandomScoreFileErrors) {
  auto b = build();
  const auto with_file = [&](const std::string& text) {
    const std::string path = b->dir + "/bad-random.toml";
    testing::write_text(path, text);
    AggregateOptions o;
    o.resamples = 10;
    o.profile_resamples = 10;
    o.random_scores_file = path;
    return build_aggregates(b->report.summaries, b->results.study, b->report.paper,
                            stats::BootstrapParams{}, o);
  };
  // A task the file has no score for: no aggregates, and the reason says which.
  const StudyAggregates a =
      with_file("[env.\"Walker2d-v2\"]\nmean_return = 1.0\nepisodes = 10\nseed = 0\n");
  EXPECT_TRUE(a.algos.empty());
  EXPECT_EQ(a.reason.kind, AggregateReason::no_random_score);
  EXPECT_EQ(a.reason.env, "Hopper-v2");
  EXPECT_EQ(aggregate_reason_text(a.reason),
            "no random-policy score for Hopper-v2 in " + b->dir + "/bad-random.toml");
  // A random score at or above the reference: no aggregates.
  const StudyAggregates high = with_file(
      "[env.\"Walker2d-v2\"]\nmean_return = 3292\nepisodes = 1\nseed = 0\n"
      "[env.\"Hopper-v2\"]\nmean_return = 1\nepisodes = 1\nseed = 0\n");
  EXPECT_TRUE(high.algos.empty());
  EXPECT_EQ(high.reason.kind, AggregateReason::no_score_above_random);
  EXPECT_EQ(aggregate_reason_text(high.reason),
            "no score above the random policy's to normalise Walker2d-v2 by");
  // Malformed entries and files are input errors naming the file and key.
  try {
    with_file("[env.\"Walker2d-v2\"]\nmean_return = \"x\"\nepisodes = 10\nseed = 0\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("env.Walker2d-v2.mean_return"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("bad-random.toml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(with_file("env = 3\n"), InputError);
  EXPECT_THROW(with_file("[env\n"), InputError);
  AggregateOptions missing;
  missing.random_scores_file = b->dir + "/none.toml";
  EXPECT_THROW(build_aggregates(b->report.summaries, b->results.study, b->report.paper,
                                stats::BootstrapParams{}, missing),
               InputError);
  AggregateOptions zero;
  zero.resamples = 0;
  EXPECT_THROW(build_aggregates(b->report.summaries, b->results.study, b->report.paper,
                                stats::BootstrapParams{}, zero),
               InputError);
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
  // The largest normalised score is PPO's (3352 - r) / (3292 - r) = 1.018 (Walker2d-v2), so
  // thresholds run 0 .. 1.1.
  ASSERT_EQ(a.thresholds.size(), 51u);
  EXPECT_DOUBLE_EQ(a.thresholds.back(), 1.1);
  const AlgoAggregate& trpo = algo(a, "trpo");
  EXPECT_EQ(trpo.profile.front(), 1.0);
  EXPECT_EQ(trpo.profile.back(), 0.0);
  // tau = 0.88 (threshold 40): only Walker2d-v2's 4 agents (>= 0.890) are above it, so 1 on that
  // task and 0 on Hopper-v2 (<= 0.836): 0.5.
  EXPECT_NEAR(a.thresholds[40], 0.88, 1e-12);
  EXPECT_EQ(trpo.profile[40], 0.5);
  EXPECT_LE(trpo.profile_lo[40], 0.5);
  EXPECT_GE(trpo.profile_hi[40], 0.5);
}

}  // namespace
}  // namespace codelevel::report
