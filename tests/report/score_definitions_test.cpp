// The "scores" aggregate: every cell under final5, max and last100 from the same agents, each
// compared with the paper, against values worked out by hand from the synthetic store.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "fixtures.h"
#include "report/html_report.h"
#include "report/study_report.h"
#include "report/table_render.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

using testing::SyntheticStore;

// The synthetic study (every cell at the paper's mean: final5 = mean, max = mean + 6, last100 =
// mean + 9.5 for every agent) with ppo-m/Hopper-v2 replaced by two agents that peaked early:
// one iteration at 2142 or 2150, then nine at 1000, and 20 episodes 1000..1019.
std::unique_ptr<testing::BuiltReport> build(const std::string& tag, const std::string& toml) {
  return testing::build_synthetic_report(tag, toml, [&](SyntheticStore& st) {
    testing::fill_synth(
        st, testing::paper_mean,
        [](const std::string& a, const std::string& e) { return a == "ppo-m" && e == "Hopper-v2"; },
        toml);
    for (int r = 0; r < 2; ++r) {
      std::vector<double> curve(10, 1000.0);
      curve[0] = r == 0 ? 2142.0 : 2150.0;
      testing::add_agent(st, "ppo-m", "Hopper-v2", r, curve);
    }
  });
}

TEST(ScoreDefinitions, EveryCellUnderEachDefinitionAgainstThePaper) {
  const auto b = build("scores", testing::with_scores_aggregate(testing::synth_study_toml()));
  const StudyReport& r = b->report;
  ASSERT_EQ(r.score_definitions.size(), 3u);
  EXPECT_EQ(r.score_definitions[0].score, stats::Score::final5);
  EXPECT_EQ(r.score_definitions[1].score, stats::Score::max);
  EXPECT_EQ(r.score_definitions[2].score, stats::Score::last100);
  ASSERT_EQ(cell_string(r.summaries[0].cell->key), "ppo/Walker2d-v2");
  ASSERT_EQ(cell_string(r.summaries[3].cell->key), "ppo-m/Hopper-v2");
  const double paper = testing::paper_mean("ppo", "Walker2d-v2");
  EXPECT_DOUBLE_EQ(*r.score_definitions[0].summaries[0].mean, paper);
  EXPECT_DOUBLE_EQ(*r.score_definitions[1].summaries[0].mean, paper + 6.0);
  EXPECT_DOUBLE_EQ(*r.score_definitions[2].summaries[0].mean, paper + 9.5);
  // The early peak: final5 1000 and last100 1009.5 are below the paper's CI, max 2146 inside it.
  EXPECT_DOUBLE_EQ(*r.score_definitions[0].summaries[3].mean, 1000.0);
  EXPECT_DOUBLE_EQ(*r.score_definitions[1].summaries[3].mean, 2146.0);
  EXPECT_DOUBLE_EQ(*r.score_definitions[2].summaries[3].mean, 1009.5);
  EXPECT_EQ(r.score_definitions[0].comparisons[3]->verdict, Verdict::lower);
  EXPECT_EQ(r.score_definitions[1].comparisons[3]->verdict, Verdict::overlap);
  EXPECT_EQ(r.score_definitions[2].comparisons[3]->verdict, Verdict::lower);
  // The report's own score (final5) gives its main table's summaries.
  EXPECT_EQ(r.score_definitions[0].summaries[3].mean, r.summaries[3].mean);
  EXPECT_EQ(r.score_definitions[0].summaries[0].ci->lo, r.summaries[0].ci->lo);
  for (const ScoreDefinition& d : r.score_definitions) EXPECT_EQ(d.compared, 8);
  EXPECT_EQ(r.score_definitions[0].consistent, 7);
  EXPECT_EQ(r.score_definitions[1].consistent, 8);
  EXPECT_EQ(r.score_definitions[2].consistent, 7);

  const std::string md = render_markdown(r);
  EXPECT_NE(md.find("\n## Score definitions\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| PPO-M | Hopper-v2 | 1000 [1000, 1000] (n=2), ours lower | "
                    "2146 [2142, 2150] (n=2), CIs overlap | 1010 [1010, 1010] (n=2), ours lower |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("CIs overlapping the paper's: final5 7/8; max 8/8; last100 7/8."),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Cells whose CI overlaps the paper's, by score definition (same agents): "
                    "final5 7/8, max 8/8, last100 7/8; the definitions disagree"),
            std::string::npos)
      << md;
  // The HTML report shows the same rows.
  const std::string html = render_html(r, nullptr);
  EXPECT_NE(html.find("<table id=\"score-definitions\">"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>PPO-M</td><td>Hopper-v2</td><td>1000 [1000, 1000] (n=2), ours "
                      "lower</td><td>2146 [2142, 2150] (n=2), CIs overlap</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<p>CIs overlapping the paper&#39;s: final5 7/8; max 8/8; last100 7/8.</p>"),
            std::string::npos);
}

TEST(ScoreDefinitions, OnlyWhenDeclared) {
  const auto b = build("scores-off", testing::synth_study_toml());
  EXPECT_TRUE(b->report.score_definitions.empty());
  EXPECT_EQ(render_markdown(b->report).find("## Score definitions"), std::string::npos);
}

}  // namespace
}  // namespace codelevel::report
