// The typed reasons of the report's analysis (issue 33) and their words: each analysis piece
// returns an enum or a struct of numbers on an in-memory case, and report/vocabulary.h turns it
// into the English the committed reports print.
#include <gtest/gtest.h>

#include <cmath>

#include "report/non_finite_metric.h"
#include "report/paper_comparison.h"
#include "report/vocabulary.h"
#include "stats/scores.h"

namespace codelevel::report {
namespace {

const stats::PaperCell kPaper{1000.0, 950.0, 1050.0};

// A cell summary of `scores` (mean and CI only as far as the tests read them).
CellSummary summary_of(const std::vector<double>& scores) {
  CellSummary s;
  s.scores = scores;
  if (!scores.empty()) s.mean = stats::mean_of(scores);
  return s;
}

TEST(ReportWords, ComparisonReasons) {
  EXPECT_EQ(compare_with_paper(1000, 990, 1010, kPaper).reason, UnresolvedReason::none);
  EXPECT_EQ(compare_with_paper(NAN, 990, 1010, kPaper).reason, UnresolvedReason::non_finite);
  // One agent: a mean, no CI.
  const auto one = compare_cell_with_paper(summary_of({1100.0}), kPaper);
  ASSERT_TRUE(one);
  EXPECT_EQ(one->reason, UnresolvedReason::few_agents);
  EXPECT_DOUBLE_EQ(one->diff, 100.0);
  CellSummary excluded = summary_of({});
  excluded.excluded = CellExclusion{};
  EXPECT_EQ(compare_cell_with_paper(excluded, kPaper)->reason, UnresolvedReason::excluded);
  EXPECT_FALSE(compare_cell_with_paper(summary_of({}), kPaper));

  EXPECT_EQ(unresolved_reason_text(UnresolvedReason::none), "");
  EXPECT_EQ(unresolved_reason_text(UnresolvedReason::non_finite), "a non-finite value");
  EXPECT_EQ(unresolved_reason_text(UnresolvedReason::excluded), "excluded: a diverged run");
  EXPECT_EQ(unresolved_reason_text(UnresolvedReason::few_agents), "fewer than 2 agents");
  // 1100 against 1000: +100 (+10.0%).
  EXPECT_EQ(comparison_text(*one), "not resolved (fewer than 2 agents), +100 (+10.0%)");
}

// A finished run with 4 iterations of mean return 100, its episodes and diagnostics finite.
AgentRun finite_run(const std::string& id, int replicate) {
  AgentRun r;
  r.run_id = id;
  r.replicate = replicate;
  r.mean_returns = {100.0, 100.0, 100.0, 100.0};
  r.train_diagnostics = {{0, 0.01, 0.02, 1.1}, {2, 0.01, 0.02, 1.1}};
  r.heldout_diagnostics = r.train_diagnostics;
  return r;
}

TEST(ReportWords, NonFiniteMetricIsTyped) {
  AgentRun r = finite_run("a", 0);
  EXPECT_FALSE(non_finite_metric(r));
  r.heldout_diagnostics[1].max_ratio = -INFINITY;
  auto m = non_finite_metric(r);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->series, NonFiniteSeries::heldout_diagnostic);
  EXPECT_EQ(m->metric, "max_ratio");
  EXPECT_EQ(m->position, 2);
  EXPECT_EQ(non_finite_metric_text(*m), "heldout max_ratio = -infinity at iteration 2");
  // The mean returns are read first: iteration 3 of 4.
  r.mean_returns[3] = INFINITY;
  m = non_finite_metric(r);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->series, NonFiniteSeries::mean_return);
  EXPECT_EQ(m->position, 3);
  EXPECT_EQ(non_finite_metric_text(*m), "mean_return = +infinity at iteration 3");
  EXPECT_EQ(non_finite_value_text(NAN), "NaN");
  EXPECT_EQ(non_finite_metric_text({NonFiniteSeries::episode_return, "", NAN, 2}),
            "episode return = NaN in the 2th-last episode");
  EXPECT_EQ(non_finite_metric_text({NonFiniteSeries::train_diagnostic, "mean_kl", NAN, 4}),
            "train mean_kl = NaN at iteration 4");
}

TEST(ReportWords, CellExclusionNamesEveryRun) {
  std::vector<AgentRun> runs = {finite_run("a", 0), finite_run("b", 1), finite_run("c", 2)};
  EXPECT_FALSE(cell_exclusion(runs));
  runs[0].mean_returns[1] = NAN;
  runs[2].train_diagnostics[0].mean_kl = INFINITY;
  const auto e = cell_exclusion(runs);
  ASSERT_TRUE(e);
  ASSERT_EQ(e->runs.size(), 2u);
  EXPECT_EQ(e->runs[0].run_id, "a");
  EXPECT_EQ(e->runs[1].replicate, 2);
  EXPECT_EQ(e->runs[1].metric.series, NonFiniteSeries::train_diagnostic);
  EXPECT_EQ(cell_exclusion_text(*e),
            "run a (replicate 0) has mean_return = NaN at iteration 1; run c (replicate 2) has "
            "train mean_kl = +infinity at iteration 0");
}

}  // namespace
}  // namespace codelevel::report
