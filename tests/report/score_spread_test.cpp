// The spread between agents against the lower bound of the paper's that its CIs and stated agent
// count imply (report/score_spread.h), on hand-computed values and in a rendered report.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "fixtures.h"
#include "report/html_report.h"
#include "report/score_spread.h"
#include "report/study_report.h"
#include "report/table_render.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

TEST(ScoreSpread, SampleSdDividesByNMinusOne) {
  // mean 2.5, squared deviations 2.25 + 0.25 + 0.25 + 2.25 = 5, / 3.
  EXPECT_DOUBLE_EQ(sample_sd({1.0, 2.0, 3.0, 4.0}), std::sqrt(5.0 / 3.0));
  EXPECT_TRUE(std::isnan(sample_sd({7.0})));
}

// One score definition over `cells`, each summary holding `scores[i]` of cells[i].
ScoreDefinition definition(const std::vector<results::CellResults>& cells,
                           const std::vector<std::vector<double>>& scores) {
  ScoreDefinition d;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    CellSummary s;
    s.cell = &cells[i];
    s.scores = scores[i];
    s.mean = 0.0;
    d.summaries.push_back(s);
  }
  return d;
}

TEST(ScoreSpread, AgainstThePapersBoundOnHandValues) {
  std::vector<results::CellResults> cells(4);
  cells[0].key = {"ppo", "Hopper-v2", {}};
  cells[1].key = {"ppo", "Walker2d-v2", {}};
  cells[2].key = {"trpo", "Hopper-v2", {}};
  cells[3].key = {"trpo", "Walker2d-v2", {}};
  // Cell 0: 20 agents alternating 0 and 1000, sd = 500 sqrt(20/19) = 512.99, far above the bound.
  // Cell 1: every agent 50, sd 0, below it. Cell 2: two agents (Bonett's CI needs 3: no sd).
  // Cell 3: no paper CI.
  std::vector<double> wide;
  for (int i = 0; i < 20; ++i) wide.push_back(i % 2 ? 1000.0 : 0.0);
  const std::vector<ScoreDefinition> defs = {
      definition(cells, {wide, std::vector<double>(10, 50.0), {3.0, 4.0}, {1.0, 2.0, 3.0}})};
  // The paper's CI 100 +- z * 10 at 95%: se 10, so its sd is at least 10 sqrt(80) = 89.44.
  const double z = 1.959963984540054;
  const stats::PaperCell with_ci{100.0, 100.0 - 10.0 * z, 100.0 + 10.0 * z};
  const std::vector<std::optional<stats::PaperCell>> paper = {
      with_ci, with_ci, with_ci, stats::PaperCell{100.0, std::nullopt, std::nullopt}};
  stats::BootstrapParams params;
  params.resamples = 1000;
  const auto spreads = score_spreads(defs, paper, 80, 0.95, stats::Score::final5, params);
  ASSERT_EQ(spreads.size(), 2u);  // cell 2 has no sd, cell 3 no paper CI
  EXPECT_EQ(spreads[0].summary, 0u);
  EXPECT_NEAR(spreads[0].paper_se, 10.0, 1e-9);
  EXPECT_NEAR(spreads[0].paper_sd_bound, 10.0 * std::sqrt(80.0), 1e-9);
  ASSERT_TRUE(spreads[0].ours[0]);
  EXPECT_NEAR(spreads[0].ours[0]->sd.value, 500.0 * std::sqrt(20.0 / 19.0), 1e-9);
  EXPECT_EQ(spreads[0].ours[0]->n, 20u);
  // Bonett: n = 20 cuts floor(20 / (2 sqrt(16))) = 2 agents from each end, m = 500, every
  // |y - m| = 500, so gamma4 = 20 * 20 * 500^4 / (20 * 500^2)^2 = 1; c = 20 / (20 - 1.959964) =
  // 1.108645, se = c sqrt((1 - 17/20) / 19) = 0.098506, z se = 0.193068; s sqrt(c) = 540.142, so
  // [540.142 exp(-0.096534), 540.142 exp(0.096534)] = [490.434, 594.879].
  EXPECT_NEAR(spreads[0].ours[0]->kurtosis, 1.0, 1e-12);
  EXPECT_NEAR(spreads[0].ours[0]->sd.lo, 490.434, 1e-3);
  EXPECT_NEAR(spreads[0].ours[0]->sd.hi, 594.879, 1e-3);
  EXPECT_EQ(spreads[0].ours[0]->sd.resamples, 0);
  EXPECT_EQ(spreads[0].ours[0]->sd.confidence, 0.95);
  EXPECT_EQ(spreads[0].ours[0]->verdict, Verdict::higher);
  // (512.99 / 10)^2 = 250000 * 20 / 19 / 100.
  ASSERT_TRUE(spreads[0].agents_at_our_sd);
  EXPECT_NEAR(*spreads[0].agents_at_our_sd, 2500.0 * 20.0 / 19.0, 1e-6);
  EXPECT_EQ(spreads[1].summary, 1u);
  EXPECT_DOUBLE_EQ(spreads[1].ours[0]->sd.value, 0.0);
  EXPECT_DOUBLE_EQ(spreads[1].ours[0]->sd.hi, 0.0);
  EXPECT_EQ(spreads[1].ours[0]->verdict, Verdict::lower);
  // Another report score: no agents column from this definition.
  const auto other = score_spreads(defs, paper, 80, 0.95, stats::Score::max, params);
  EXPECT_FALSE(other[0].agents_at_our_sd);
  // No stated agent count: no bound, no cells.
  EXPECT_TRUE(score_spreads(defs, paper, 0, 0.95, stats::Score::final5, params).empty());
}

TEST(ScoreSpread, BonettCiAtTheReportsConfidenceWhateverTheSeed) {
  std::vector<results::CellResults> cells(1);
  cells[0].key = {"ppo", "Hopper-v2", {}};
  const std::vector<ScoreDefinition> defs = {definition(cells, {{1.0, 5.0, 2.0, 9.0, 4.0}})};
  const std::vector<std::optional<stats::PaperCell>> paper = {stats::PaperCell{3.0, 2.0, 4.0}};
  stats::BootstrapParams params;
  const auto a = score_spreads(defs, paper, 80, 0.95, stats::Score::final5, params);
  // Mean 4.2, squared deviations sum 38.8, s^2 = 9.7; n = 5 centres on the median 4: (y - 4)^4
  // sum 723, gamma4 = 5 * 723 / 38.8^2 = 2.401291; c = 5 / (5 - 1.959964) = 1.644717, se = c
  // sqrt((2.401291 - 0.4) / 4) = 1.163366, z se = 2.280156, ln(c s^2) = 2.769694: sd CI
  // [exp((2.769694 - 2.280156) / 2), exp((2.769694 + 2.280156) / 2)] = [1.277327, 12.48996].
  ASSERT_TRUE(a[0].ours[0]);
  EXPECT_NEAR(a[0].ours[0]->sd.value, std::sqrt(9.7), 1e-12);
  EXPECT_NEAR(a[0].ours[0]->kurtosis, 2.401291, 1e-6);
  EXPECT_NEAR(a[0].ours[0]->sd.lo, 1.277327, 1e-6);
  EXPECT_NEAR(a[0].ours[0]->sd.hi, 12.48996, 1e-5);
  // No resampling: the report's seed, resamples and method leave it as it is.
  params.seed = 7;
  params.resamples = 10;
  params.method = stats::CiMethod::bca;
  const auto b = score_spreads(defs, paper, 80, 0.95, stats::Score::final5, params);
  EXPECT_EQ(a[0].ours[0]->sd.lo, b[0].ours[0]->sd.lo);
  EXPECT_EQ(a[0].ours[0]->sd.hi, b[0].ours[0]->sd.hi);
  // The report's --confidence sets its level: narrower at 90%.
  params.confidence = 0.90;
  const auto c = score_spreads(defs, paper, 80, 0.95, stats::Score::final5, params);
  EXPECT_GT(c[0].ours[0]->sd.lo, a[0].ours[0]->sd.lo);
  EXPECT_LT(c[0].ours[0]->sd.hi, a[0].ours[0]->sd.hi);
  EXPECT_EQ(c[0].ours[0]->sd.confidence, 0.90);
}

TEST(ScoreSpread, RenderedInMarkdownAndHtml) {
  // The synthetic study: 4 agents per cell at the paper's mean -60, -20, +20, +60 (every
  // definition shifts them alike), so sd = sqrt(8000 / 3) = 51.6 in every cell: below the
  // paper's bound everywhere (the smallest, TRPO Humanoid-v2's, is 46; the synthetic study has
  // only Hopper-v2 and Walker2d-v2, whose smallest is TRPO+ Walker2d-v2's 342).
  const std::string toml = testing::with_scores_aggregate(testing::synth_study_toml());
  const auto b = testing::build_synthetic_report("spread", toml, [&](testing::SyntheticStore& st) {
    testing::fill_synth(st, testing::paper_mean, nullptr, toml);
  });
  const StudyReport& r = b->report;
  ASSERT_EQ(r.spreads.size(), 8u);
  const std::string md = render_markdown(r);
  EXPECT_NE(md.find("\n## Spread between agents\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| Step | Task | paper's sd, at least | final5 sd | max sd | last100 sd | "
                    "paper's agents at our final5 sd |"),
            std::string::npos)
      << md;
  EXPECT_NEAR(r.spreads[0].ours[0]->sd.value, std::sqrt(8000.0 / 3.0), 1e-9);
  // Bonett at n = 4 (centre the median 0): gamma4 = 4 * 2 (60^4 + 20^4) / 8000^2 = 1.64, c = 4 /
  // (4 - 1.959964) = 1.960750, se = c sqrt((1.64 - 1/4) / 3) = 1.334655, z se = 2.615875: sd CI
  // 51.640 sqrt(c) exp(-+ 1.307938) = [19.55, 267.44], below every bound.
  EXPECT_NEAR(r.spreads[0].ours[0]->sd.lo, 19.5508, 1e-4);
  EXPECT_NEAR(r.spreads[0].ours[0]->sd.hi, 267.439, 1e-3);
  EXPECT_NE(md.find("| PPO | Walker2d-v2 | 614 | 52 [20, 267] (n=4), below |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("sd (n - 1) [95% Bonett CI] (n)"), std::string::npos) << md;
  // One line per verdict the table prints, in its words, above the table.
  for (const char* line : {"\n- above: the paper's cell came from more agents than 80",
                           "\n- below: our agents spread less",
                           "\n- bound in our CI: ", "\n- Bonett's (2006) CI widens"}) {
    EXPECT_LT(md.find(line), md.find("| Step | Task | paper's sd")) << line;
  }
  EXPECT_NE(md.find("Our per-agent sd against the lower bound of the paper's: final5 above in 0/8 "
                    "cells, below in 8; max above in 0/8 cells, below in 8; last100 above in 0/8 "
                    "cells, below in 8. At our final5 sd the paper's CIs would come from "),
            std::string::npos)
      << md;
  EXPECT_NE(md.find(" against its stated >= 80."), std::string::npos) << md;
  const std::string html = render_html(r, nullptr);
  EXPECT_NE(html.find(">Spread between agents</h2>"), std::string::npos);
  EXPECT_NE(html.find("<table id=\"score-spread\">"), std::string::npos);
  // Not declared: no section.
  const auto off =
      testing::build_synthetic_report("spread-off", testing::synth_study_toml(),
                                      [](testing::SyntheticStore& st) { testing::fill_synth(st); });
  EXPECT_TRUE(off->report.spreads.empty());
  EXPECT_EQ(render_markdown(off->report).find("## Spread between agents"), std::string::npos);
}

TEST(ScoreSpread, HeavyTailedCellsAreMarkedBelowTheirLevel) {
  // The synthetic cells have kurtosis 1.64 (above): nothing is marked. A cell whose estimate is
  // at stats::kBonettHeavyTailKurtosis or more is marked beside its sd, and a note says why.
  const std::string toml = testing::with_scores_aggregate(testing::synth_study_toml());
  auto b = testing::build_synthetic_report("spread-heavy", toml, [&](testing::SyntheticStore& st) {
    testing::fill_synth(st, testing::paper_mean, nullptr, toml);
  });
  const std::string plain = render_markdown(b->report);
  EXPECT_EQ(plain.find("CI below its level"), std::string::npos) << plain;
  ASSERT_TRUE(b->report.spreads[0].ours[0]);
  b->report.spreads[0].ours[0]->kurtosis = 9.4;
  const std::string md = render_markdown(b->report);
  EXPECT_NE(md.find("| PPO | Walker2d-v2 | 614 | 52 [20, 267] (n=4), below; kurtosis 9.4: CI below "
                    "its level |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("A cell marked \"CI below its level\" has a kurtosis estimate of at least 5. "
                    "On the shipped cells with such kurtosis Bonett's CI covered 0.61-0.94 at "
                    "nominal 0.95"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace codelevel::report
