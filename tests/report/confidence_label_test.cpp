// The confidence printed beside intervals follows --confidence (ReportOptions::bootstrap): the
// summary line against the paper names both levels when they differ, and the score-definition,
// published-numbers, standing and registered-hypotheses sections name ours; at the default 0.95
// the text is as the committed reports have it.
#include <gtest/gtest.h>

#include <string>

#include "fixtures.h"
#include "report/published_section.h"
#include "report/registered_hypotheses_section.h"
#include "report/score_definitions_section.h"
#include "report/standing_section.h"
#include "report/study_report.h"
#include "report/vocabulary.h"

namespace codelevel::report {
namespace {

// The synthetic study (paper table2, scores aggregate) reported at `confidence`.
std::unique_ptr<testing::BuiltReport> report_at(const std::string& tag, double confidence) {
  const std::string toml = testing::with_scores_aggregate(testing::synth_study_toml());
  auto b = testing::build_synthetic_report(tag, toml, [&](testing::SyntheticStore& st) {
    testing::fill_synth(st, testing::paper_mean, nullptr, toml);
  });
  ReportOptions opt;
  opt.bootstrap.confidence = confidence;
  b->report = build_report(b->results, opt);
  return b;
}

TEST(ConfidenceLabel, NinetyPercentIsPrintedAsNinetyAndThePapersStaysNinetyFive) {
  const auto b = report_at("confidence-90", 0.90);
  const std::string summary = summary_line(b->report);
  EXPECT_NE(summary.find("(our 90% CIs and the paper's 95% CIs overlap)"), std::string::npos)
      << summary;
  EXPECT_NE(score_definitions_intro(b->report).find("mean [90% CI] (n)"), std::string::npos)
      << score_definitions_intro(b->report);
  const std::vector<std::string> published = published_intro(b->report);
  ASSERT_GE(published.size(), 2u);
  EXPECT_NE(published[1].find("mean [90% CI] (n)"), std::string::npos) << published[1];
}

TEST(ConfidenceLabel, TheDefaultKeepsTheCommittedText) {
  const auto b = report_at("confidence-95", 0.95);
  EXPECT_NE(summary_line(b->report).find("cells consistent with the paper (95% CIs overlap)"),
            std::string::npos)
      << summary_line(b->report);
  EXPECT_NE(score_definitions_intro(b->report).find("mean [95% CI] (n)"), std::string::npos);
}

TEST(ConfidenceLabel, StandingAndHypothesisColumnsNameTheirLevel) {
  StudyReport r;
  r.options.bootstrap.confidence = 0.9;
  EXPECT_EQ(standing_columns(r)[3], "standing at the end: fraction [90% CI]");
  r.options.bootstrap.confidence = 0.95;
  EXPECT_EQ(standing_columns(r)[3], "standing at the end: fraction [95% CI]");
  HypothesisResult h;
  h.alpha = 1.0 - 0.9;
  EXPECT_EQ(hypothesis_columns(h)[4], "difference [90% CI]");
  h.alpha = 1.0 - 0.95;
  EXPECT_EQ(hypothesis_columns(h)[4], "difference [95% CI]");
}

}  // namespace
}  // namespace codelevel::report
