// Oracle checks of the section vocabulary (report/section_vocabulary.h): the words for typed
// inputs, written out by hand.
#include "report/section_vocabulary.h"

#include <gtest/gtest.h>

namespace codelevel::report {
namespace {

TEST(SectionVocabulary, HeadingsAreFixedTexts) {
  EXPECT_EQ(section_heading_text(SectionHeading::results), "Results");
  EXPECT_EQ(section_heading_text(SectionHeading::check_reference),
            "Regression check against the reference store");
  EXPECT_EQ(section_heading_text(SectionHeading::excluded),
            "Excluded cells (a run with a non-finite metric)");
}

TEST(SectionVocabulary, ForeignRankCountsNameTheReferenceAgents) {
  EXPECT_EQ(foreign_rank_counts_text(3, 1, 4, 8), "3 / 1 / 4 of 8");
  EXPECT_EQ(foreign_standing_columns(stats::Score::max)[2], "max");
}

TEST(SectionVocabulary, ProvenanceSeedsAndConfigurations) {
  EXPECT_EQ(seeds_summary_text(12, 0, 11), "12 seeds: 0 ... 11 (all in the store's runs)");
  EXPECT_EQ(configuration_summary_text("ppo/Hopper-v2", "ab12", "7"),
            "ppo/Hopper-v2: configuration ab12 (numerics version 7)");
}

TEST(SectionVocabulary, MissingReasonCountsFailedAndPendingRuns) {
  EXPECT_EQ(missing_reason_text(false, 0, 0), "no runs in the store");
  EXPECT_EQ(missing_reason_text(true, 0, 0), "no finished agent");
  EXPECT_EQ(missing_reason_text(true, 2, 1), "no finished agent, 2 failed, 1 pending or running");
  EXPECT_EQ(failure_reason_text(""), "no reason recorded");
  EXPECT_EQ(failed_runs_text("ppo/Hopper-v2", 2, "oom; nan"), "ppo/Hopper-v2: 2 failed (oom; nan)");
}

}  // namespace
}  // namespace codelevel::report
