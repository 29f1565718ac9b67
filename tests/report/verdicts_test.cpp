// Claims and cell verdicts are three-valued (holds / reversed / not resolved, with the reason),
// and a cell with fewer than 2 agents has no CI and is never counted as consistent.
#include <gtest/gtest.h>

#include "fixtures.h"
#include "report/html_report.h"
#include "report/study_report.h"
#include "report/table_render.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

using testing::SyntheticStore;

using Target = std::function<double(const std::string&, const std::string&)>;
using Skip = std::function<bool(const std::string&, const std::string&)>;

struct Built {
  StudyResults results;
  StudyReport report;
};

// The synthetic study with cell targets `target`, without the cells `skip` names, plus `extra`.
std::unique_ptr<Built> build(const std::string& tag, const Target& target, const Skip& skip,
                             const std::function<void(SyntheticStore&)>& extra = nullptr) {
  const std::string dir = testing::temp_dir(tag);
  testing::write_text(dir + "/synth.toml", testing::synth_study_toml());
  {
    SyntheticStore st(dir + "/results.db");
    testing::fill_synth(st, target, skip);
    if (extra) extra(st);
  }
  auto b = std::make_unique<Built>();
  b->results = load_study_results(dir + "/results.db", dir + "/synth.toml");
  ReportOptions opt;
  opt.store_label = "results.db";
  opt.generator_version = "v";
  b->report = build_report(b->results, opt);
  return b;
}

// The Markdown line of the claim starting with `prefix`.
std::string claim_line(const std::string& md, const std::string& prefix) {
  const std::size_t at = md.find("- " + prefix);
  if (at == std::string::npos) return "";
  return md.substr(at, md.find('\n', at) - at);
}

TEST(Verdicts, AcliBelowAaiIsReversedNotUnresolved) {
  // Walker2d-v2: PPO = PPO-M = 3000 and TRPO = TRPO+ = 2000, so ACLI ~ 0 and AAI ~ 1000 with
  // disjoint CIs.
  auto b = build(
      "acli-below",
      [](const std::string& a, const std::string& e) {
        if (e != "Walker2d-v2") return testing::paper_mean(a, e);
        return a.rfind("ppo", 0) == 0 ? 3000.0 : 2000.0;
      },
      nullptr);
  const std::string line = claim_line(render_markdown(b->report), "ACLI > AAI on Walker2d-v2");
  EXPECT_NE(line.find("**reversed**"), std::string::npos) << line;
  EXPECT_EQ(line.find("not resolved"), std::string::npos) << line;
}

TEST(Verdicts, OverlappingCisAreNotResolvedRatherThanHolds) {
  // TRPO+ 3050 vs TRPO 3000 on Walker2d-v2 with agents +-60 apart: the CIs overlap.
  auto b = build(
      "overlap",
      [](const std::string& a, const std::string& e) {
        return a == "trpo" && e == "Walker2d-v2" ? 3000.0 : testing::paper_mean(a, e);
      },
      nullptr);
  const std::string md = render_markdown(b->report);
  const std::string line = claim_line(md, "TRPO+ > TRPO on Walker2d-v2");
  EXPECT_NE(line.find("**not resolved** (CIs overlap)"), std::string::npos) << line;
  EXPECT_EQ(line.find("**holds**"), std::string::npos) << line;
  // Resolved the other way: TRPO+ far below TRPO on Hopper-v2 is reversed, not "does not hold".
  auto r = build(
      "reversed",
      [](const std::string& a, const std::string& e) {
        return a == "trpo" && e == "Hopper-v2" ? 3000.0 : testing::paper_mean(a, e);
      },
      nullptr);
  EXPECT_NE(
      claim_line(render_markdown(r->report), "TRPO+ > TRPO on Hopper-v2").find("**reversed**"),
      std::string::npos);
}

TEST(Verdicts, OneAgentCellHasNoCiAndIsNotCountedConsistent) {
  auto b = build(
      "one-agent", testing::paper_mean,
      [](const std::string& a, const std::string& e) { return a == "ppo" && e == "Walker2d-v2"; },
      [](SyntheticStore& st) {
        testing::add_agent(st, "ppo", "Walker2d-v2", 0, std::vector<double>(10, 3300.0));
      });
  const std::string md = render_markdown(b->report);
  EXPECT_EQ(md.find("3300 [3300, 3300]"), std::string::npos) << md;
  EXPECT_NE(md.find("| 3300 (n=1, no CI) |"), std::string::npos) << md;
  EXPECT_NE(md.find("not resolved (fewer than 2 agents)"), std::string::npos) << md;
  EXPECT_NE(md.find("7/8 cells consistent with the paper"), std::string::npos) << md;
  // AAI/ACLI on Walker2d-v2 need the PPO cell's spread, so they are not computed.
  for (const MetricRow& m : b->report.metrics) {
    if (m.env == "Walker2d-v2") {
      EXPECT_FALSE(m.ours.has_value()) << m.metric;
    }
  }
  EXPECT_EQ(md.find("Some cells have 1 agents"), std::string::npos) << md;
}

TEST(Verdicts, AnAcliOutsideOurCiIsDecomposedIntoItsCells) {
  // Walker2d-v2: PPO 150 below the paper and PPO-M 150 above, each inside the paper's CI, and
  // TRPO+ 200 below. ACLI's contrasts: |PPO - PPO-M| 257 against the paper's 557, |TRPO+ - TRPO|
  // 59 against 259. Both differences exclude 0 with the paper's errors, so ours is lower.
  auto b = build(
      "acli-outside",
      [](const std::string& a, const std::string& e) {
        const double shift = e != "Walker2d-v2" ? 0.0
                             : a == "ppo"       ? -150.0
                             : a == "ppo-m"     ? 150.0
                             : a == "trpo-plus" ? -200.0
                                                : 0.0;
        return testing::paper_mean(a, e) + shift;
      },
      nullptr);
  const MetricRow* acli = b->report.metric("acli", "Walker2d-v2");
  ASSERT_NE(acli, nullptr);
  EXPECT_EQ(acli->verdict, Verdict::lower);
  // AAI moves too (|PPO - TRPO+| 292 against 242, |PPO-M - TRPO| 94 against 56), but its second
  // contrast's difference (-150 oriented) and its first (+50) straddle 0: only ACLI is decomposed.
  const MetricRow* aai = b->report.metric("aai", "Walker2d-v2");
  ASSERT_NE(aai, nullptr);
  EXPECT_EQ(aai->verdict, Verdict::overlap);
  ASSERT_EQ(b->report.metric_differences.size(), 1u);
  const MetricDifference& d = b->report.metric_differences[0];
  EXPECT_EQ(d.row.metric, "acli");
  EXPECT_EQ(d.parts[0].vs_paper.verdict, Verdict::overlap);
  EXPECT_EQ(d.parts[1].vs_paper.verdict, Verdict::overlap);
  EXPECT_NEAR(d.test.diff, -300.0, 1e-9);
  ASSERT_TRUE(acli->vs_paper);
  EXPECT_NEAR(acli->vs_paper->pairs[0][0].diff, -300.0, 1e-9);
  EXPECT_NEAR(acli->vs_paper->pairs[1][1].diff, -200.0, 1e-9);
  EXPECT_LT(acli->vs_paper->hi, 0.0);
  const std::string md = render_markdown(b->report);
  EXPECT_NE(md.find("| ours lower, -300 (-53.9%) |"), std::string::npos) << md;
  EXPECT_NE(md.find("consistent with the paper's at 95%"), std::string::npos) << md;
  EXPECT_NE(md.find("- ACLI/Walker2d-v2: ours 257 ["), std::string::npos) << md;
  EXPECT_NE(md.find("  - **ACLI/Walker2d-v2: comes from PPO (-150, CIs overlap) and PPO-M (+150, "
                    "CIs overlap).**\n"
                    "    - Our PPO - PPO-M differs from the paper's by PPO's difference minus "
                    "PPO-M's: -150 - (+150) = -300.\n"
                    "    - Neither cell's CI excludes the paper's.\n"),
            std::string::npos)
      << md;
  const std::string html = render_html(b->report, nullptr);
  EXPECT_NE(html.find("<ul id=\"metric-differences\">"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"lower\">ours lower, -300 (-53.9%)</td>"), std::string::npos);
}

}  // namespace
}  // namespace codelevel::report
