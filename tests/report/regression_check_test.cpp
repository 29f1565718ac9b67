// The regression check's cells, built in process: the paper arm from the published CI, the
// tolerance in score units, and the reasons a cell is inconclusive (one agent, another
// configuration in the reference store) or a regression (a diverged run). The check against a
// reference store itself: tests/report/reference_check_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.h"
#include "fixtures.h"
#include "report/regression_check.h"
#include "report/study_report.h"
#include "report/table_render.h"
#include "report/vocabulary.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

using testing::SyntheticStore;

const CellCheck& cell(const RegressionCheck& c, const std::string& name) {
  for (const CellCheck& x : c.cells) {
    if (x.cell == name) return x;
  }
  throw std::runtime_error("no check of " + name);
}

// The synthetic study at the paper's budget, with `extra` runs and cells `skip` left out; agent r
// has seed seed_base + r.
StudyResults load(const std::string& tag,
                  const std::function<bool(const std::string&, const std::string&)>& skip,
                  const std::function<void(SyntheticStore&)>& extra, std::string* path = nullptr,
                  long long seed_base = 1000) {
  const std::string dir = testing::temp_dir(tag);
  testing::write_text(dir + "/synth.toml", testing::synth_paper_budget_toml());
  {
    SyntheticStore st(dir + "/results.db");
    testing::fill_synth(st, testing::paper_mean, skip, testing::synth_paper_budget_toml(),
                        seed_base);
    if (extra) extra(st);
  }
  if (path) *path = dir + "/results.db";
  return load_study_results(dir + "/results.db", dir + "/synth.toml");
}

TEST(RegressionCheck, PaperArmAndToleranceOfACell) {
  const StudyResults results = load("arm", nullptr, nullptr);
  const StudyReport r = build_report(results, ReportOptions{});
  ASSERT_TRUE(r.paper_check.has_value());
  EXPECT_TRUE(r.paper_check->protocol_differences.empty());
  const CellCheck& c = cell(*r.paper_check, "ppo/Walker2d-v2");
  ASSERT_TRUE(c.test.has_value());
  // Ours: scores 3292 + {-60, -20, 20, 60}, s^2 = 8000 / 3, se^2 = s^2 / 4; the paper's
  // 3292 [3157, 3426] gives se = 269 / (2 z_0.975).
  const double paper_se = 269.0 / (2.0 * 1.959963984540054);
  EXPECT_NEAR(c.test->se, std::sqrt(8000.0 / 3.0 / 4.0 + paper_se * paper_se), 1e-9);
  EXPECT_DOUBLE_EQ(c.test->diff, 0.0);
  EXPECT_DOUBLE_EQ(c.tolerance, 0.15 * 3292);
  EXPECT_LT(c.test->min_detectable, c.tolerance);
  EXPECT_GT(c.power_at_tolerance, 0.8);
  EXPECT_EQ(c.outcome, CheckOutcome::consistent);
  EXPECT_EQ(check_exit_status(r.checks()), 0);
}

TEST(RegressionCheck, OneAgentIsInconclusiveAndADivergedRunIsARegression) {
  const StudyResults results = load(
      "one",
      [](const std::string& a, const std::string& e) {
        return (a == "ppo" || a == "trpo") && e == "Hopper-v2";
      },
      [](SyntheticStore& st) {
        testing::add_agent(st, "ppo", "Hopper-v2", 0, std::vector<double>(10, 2513.0));
        for (int r = 0; r < 3; ++r) {
          std::vector<double> curve(10, 2043.0 + 10 * r);
          if (r == 1) curve[9] = std::numeric_limits<double>::infinity();
          testing::add_agent(st, "trpo", "Hopper-v2", r, curve);
        }
      });
  const StudyReport r = build_report(results, ReportOptions{});
  const CellCheck& one = cell(*r.paper_check, "ppo/Hopper-v2");
  EXPECT_EQ(one.outcome, CheckOutcome::inconclusive);
  EXPECT_EQ(one.reason.kind, CheckReason::too_few_scores);
  EXPECT_EQ(one.reason.agents, 1);
  EXPECT_EQ(check_reason_text(*r.paper_check, one.reason), "fewer than 2 agents with a score (1)");
  const CellCheck& diverged = cell(*r.paper_check, "trpo/Hopper-v2");
  EXPECT_EQ(diverged.outcome, CheckOutcome::regression);
  EXPECT_EQ(diverged.reason.kind, CheckReason::diverged);
  const std::string diverged_text = check_reason_text(*r.paper_check, diverged.reason);
  EXPECT_EQ(diverged_text.rfind("diverged: ", 0), 0u) << diverged_text;
  EXPECT_NE(diverged_text.find("(replicate 1) has mean_return = +infinity at iteration 9"),
            std::string::npos)
      << diverged_text;
  EXPECT_EQ(check_exit_status(r.checks()), 1);
}

TEST(RegressionCheck, ReferenceCellWithAnotherConfigurationIsNotCompared) {
  std::string ours_path;
  const StudyResults ours = load("cfg-ours", nullptr, nullptr, &ours_path);
  const StudyResults reference = load(
      "cfg-ref",
      [](const std::string& a, const std::string& e) { return a == "ppo" && e == "Hopper-v2"; },
      [](SyntheticStore& st) {
        for (int r = 0; r < 4; ++r) {
          testing::SyntheticRun run;
          run.study = "synth";
          run.cell = "ppo/Hopper-v2";
          run.algo = "ppo";
          run.env = "Hopper-v2";
          run.replicate = r;
          run.config_hash = "cfg-other";
          run.mean_returns = std::vector<double>(10, 2513.0 + 40 * r);
          st.add_run(run);
        }
      },
      nullptr, 5000);
  ReportOptions opt;
  opt.reference = &reference;
  opt.reference_label = "ref.db";
  const StudyReport r = build_report(ours, opt);
  ASSERT_TRUE(r.reference_check.has_value());
  const CellCheck& c = cell(*r.reference_check, "ppo/Hopper-v2");
  EXPECT_EQ(c.outcome, CheckOutcome::inconclusive);
  EXPECT_EQ(c.reason.kind, CheckReason::configuration_differs);
  EXPECT_EQ(c.reason.ours_hashes, std::vector<std::string>{"cfg-ppo"});
  EXPECT_EQ(c.reason.reference_hashes, std::vector<std::string>{"cfg-other"});
  EXPECT_EQ(check_reason_text(*r.reference_check, c.reason),
            "not comparable: the configuration differs (config hash cfg-ppo here, cfg-other in "
            "the reference)");
  // The same 4 scores a side from other seeds: a difference of 0, which every permutation's
  // reaches, so p = (1 + B) / (B + 1) = 1; no reference agent shares a seed with ours.
  const CellCheck& w = cell(*r.reference_check, "ppo/Walker2d-v2");
  EXPECT_EQ(w.outcome, CheckOutcome::consistent);
  ASSERT_TRUE(w.permutation.has_value());
  EXPECT_EQ(w.permutation->test.n_b, 4);
  EXPECT_EQ(w.permutation->reference_left_out, 0);
  EXPECT_DOUBLE_EQ(w.permutation->test.p_value, 1.0);
  // A cell of another configuration is not compared, and the check says so by its status.
  EXPECT_TRUE(c.configuration_differs);
  EXPECT_FALSE(w.configuration_differs);
  EXPECT_EQ(check_exit_status(r.checks()), 5);
  EXPECT_NE(render_check(r).find("check: OTHER CONFIGURATION, 1 of"), std::string::npos)
      << render_check(r);
}

// The synthetic study with trpo/Walker2d-v2 shifted by `shift` from the paper's mean.
StudyResults shifted(const std::string& tag, double shift) {
  const std::string dir = testing::temp_dir(tag);
  testing::write_text(dir + "/synth.toml", testing::synth_paper_budget_toml());
  {
    SyntheticStore st(dir + "/results.db");
    testing::fill_synth(
        st,
        [shift](const std::string& a, const std::string& e) {
          return testing::paper_mean(a, e) + (a == "trpo" && e == "Walker2d-v2" ? shift : 0.0);
        },
        nullptr, testing::synth_paper_budget_toml());
  }
  return load_study_results(dir + "/results.db", dir + "/synth.toml");
}

TEST(RegressionCheck, HolmKeepsOneSmallPValueAmongEightCellsFromARegression) {
  // +130 with se 49.2 (31 df): p ~ 0.013 alone; the other 7 cells sit on the paper's means
  // (p = 1), so the Holm-adjusted p is 8 p ~ 0.10. A 2% tolerance (56) makes the per-cell rule
  // call it a regression (CI ~ [+30, +230]).
  const StudyResults results = shifted("holm-small", 130.0);
  ReportOptions opt;
  opt.tolerance = 0.02;
  opt.family_wise = FamilyWise::none;
  const StudyReport alone = build_report(results, opt);
  const CellCheck& a = cell(*alone.paper_check, "trpo/Walker2d-v2");
  ASSERT_TRUE(a.test.has_value());
  EXPECT_LT(a.test->p_value, 0.05);
  EXPECT_EQ(a.outcome, CheckOutcome::regression);
  EXPECT_DOUBLE_EQ(a.adjusted_p, a.test->p_value);
  EXPECT_DOUBLE_EQ(a.min_detectable, a.test->min_detectable);
  EXPECT_EQ(check_exit_status(alone.checks()), 1);

  opt.family_wise = FamilyWise::holm;
  const StudyReport family = build_report(results, opt);
  EXPECT_EQ(family.paper_check->family, 8);
  EXPECT_NEAR(family.paper_check->power_alpha, 0.05 / 8, 1e-15);  // alpha = 1 - 0.95
  const CellCheck& h = cell(*family.paper_check, "trpo/Walker2d-v2");
  EXPECT_NEAR(h.adjusted_p, 8.0 * h.test->p_value, 1e-12);
  EXPECT_GT(h.adjusted_p, 0.05);
  EXPECT_EQ(h.outcome, CheckOutcome::inconclusive);
  // The power it needs is at level 0.05/8: more than the cell alone needs.
  EXPECT_GT(h.min_detectable, h.test->min_detectable);
  EXPECT_NEAR(h.min_detectable, stats::min_detectable_at(h.test->se, h.test->df, 0.05 / 8, 0.8),
              1e-9);
  EXPECT_EQ(check_exit_status(family.checks()), 4);
  // No number of our agents detects 56 at level 0.05/8: the paper arm's own se (164 / 3.92 =
  // 41.8) alone gives a smallest detectable difference of about 3.6 x 41.8 = 150.
  EXPECT_EQ(h.agents_needed, 0);
  EXPECT_EQ(a.agents_needed, -1);  // a regression needs no more agents
}

TEST(RegressionCheck, AnUnderpoweredCellSaysHowManyAgentsWouldDo) {
  // The same +130 cell with a 6% tolerance (167.5): still not detected under Holm, and 4 agents
  // cannot detect 167.5 at level 0.05/8 (about 187), but more agents at the same sd would.
  const StudyResults results = shifted("holm-agents", 130.0);
  ReportOptions opt;
  opt.tolerance = 0.06;
  const StudyReport r = build_report(results, opt);
  const CellCheck& h = cell(*r.paper_check, "trpo/Walker2d-v2");
  EXPECT_EQ(h.outcome, CheckOutcome::inconclusive);
  EXPECT_NEAR(h.ours_sd, std::sqrt(8000.0 / 3.0), 1e-9);  // offsets -60, -20, 20, 60
  ASSERT_GT(h.agents_needed, 4);
  // The fewest n whose comparison with the paper's arm detects the tolerance at level 0.05/8.
  const auto detectable = [&](int n) {
    const stats::ArmSummary a{0.0, h.ours_sd * h.ours_sd / n, n - 1.0, n};
    return stats::welch_power(a, h.reference_arm, r.paper_check->power_alpha, 0.8).min_detectable;
  };
  EXPECT_LE(detectable(h.agents_needed), h.tolerance);
  EXPECT_GT(detectable(h.agents_needed - 1), h.tolerance);
  EXPECT_NE(check_cell_line(*r.paper_check, h)
                .find("; about " + std::to_string(h.agents_needed) +
                      " agents of ours at this "
                      "spread (sd 52) would detect it"),
            std::string::npos)
      << check_cell_line(*r.paper_check, h);
}

TEST(RegressionCheck, TheReportNestsACellsNumbersUnderItsVerdict) {
  // The underpowered cell of the test above: in the report a short verdict with the difference,
  // the p values, the detectable size and the agents needed nested under it; on the --check
  // output the same facts on one line.
  const StudyResults results = shifted("holm-nested", 130.0);
  ReportOptions opt;
  opt.tolerance = 0.06;
  const StudyReport r = build_report(results, opt);
  const CellCheck& h = cell(*r.paper_check, "trpo/Walker2d-v2");
  const std::string md = render_markdown(r);
  const std::string item =
      "- trpo/Walker2d-v2: **INCONCLUSIVE**: underpowered: these agents cannot detect the "
      "tolerance with 80% power\n  - ours ";
  const std::size_t at = md.find(item);
  ASSERT_NE(at, std::string::npos) << md;
  const std::string rest = md.substr(at, md.find("\n- ", at + 1) - at);
  EXPECT_NE(rest.find(" (95% CI)\n  - p = "), std::string::npos) << rest;
  EXPECT_NE(rest.find(", Holm-adjusted p = "), std::string::npos) << rest;
  EXPECT_NE(rest.find("\n  - smallest detectable difference "), std::string::npos) << rest;
  EXPECT_NE(rest.find("\n  - about " + std::to_string(h.agents_needed) +
                      " agents of ours at this spread (sd 52) would detect it"),
            std::string::npos)
      << rest;
  const std::string line = check_cell_line(*r.paper_check, h);
  EXPECT_EQ(line.find('\n'), std::string::npos) << line;
  EXPECT_NE(line.find("(95% CI); p = "), std::string::npos) << line;
  // The family-wise rule is a statement with its two consequences under it.
  EXPECT_NE(md.find("- family-wise: the 8 cells compared are one family (Holm's step-down)\n  - a "
                    "cell differs when its Holm-adjusted p < 0.05"),
            std::string::npos)
      << md;
}

TEST(RegressionCheck, HolmStillFlagsALargeDifference) {
  // +400 with se 49.2: p ~ 1e-9, far below 0.05 / 8.
  const StudyResults results = shifted("holm-large", 400.0);
  const StudyReport r = build_report(results, ReportOptions{});
  const CellCheck& c = cell(*r.paper_check, "trpo/Walker2d-v2");
  EXPECT_LT(c.adjusted_p, 0.05);
  EXPECT_EQ(c.outcome, CheckOutcome::regression);
  EXPECT_EQ(check_exit_status(r.checks()), 1);
}

TEST(RegressionCheck, UnknownFamilyWiseModeIsRejectedByName) {
  EXPECT_EQ(parse_family_wise("holm"), FamilyWise::holm);
  EXPECT_EQ(parse_family_wise("none"), FamilyWise::none);
  try {
    parse_family_wise("bonferroni");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'bonferroni'"), std::string::npos);
  }
}

}  // namespace
}  // namespace codelevel::report
