// The typed reasons of the report's analysis (issue 33) and their words: each analysis piece
// returns an enum or a struct of numbers on an in-memory case, and report/vocabulary.h turns it
// into the English the committed reports print.
#include <gtest/gtest.h>

#include <cmath>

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
  excluded.excluded.emplace();
  EXPECT_EQ(compare_cell_with_paper(excluded, kPaper)->reason, UnresolvedReason::excluded);
  EXPECT_FALSE(compare_cell_with_paper(summary_of({}), kPaper));

  EXPECT_EQ(unresolved_reason_text(UnresolvedReason::none), "");
  EXPECT_EQ(unresolved_reason_text(UnresolvedReason::non_finite), "a non-finite value");
  EXPECT_EQ(unresolved_reason_text(UnresolvedReason::excluded), "excluded: a diverged run");
  EXPECT_EQ(unresolved_reason_text(UnresolvedReason::few_agents), "fewer than 2 agents");
  // 1100 against 1000: +100 (+10.0%).
  EXPECT_EQ(comparison_text(*one), "not resolved (fewer than 2 agents), +100 (+10.0%)");
}

}  // namespace
}  // namespace codelevel::report
