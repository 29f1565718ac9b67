// AAI/ACLI against the paper's: the test of ours minus the paper's (the projection of the two
// contrasts' difference intervals), the point-in-CI rule, and the decomposition of a difference
// into the cells of the paper's contrast, with a Welch test of our contrast against the paper's, on
// hand-computed numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"
#include "report/metric_comparison.h"
#include "report/vocabulary.h"

namespace codelevel::report {
namespace {

// A cell summary of `scores` with the CI [lo, hi] (no cell behind it: the texts never need one).
CellSummary summary(std::vector<double> scores, double lo, double hi) {
  CellSummary s;
  s.scores = std::move(scores);
  double mean = 0.0;
  for (double v : s.scores) mean += v;
  mean /= static_cast<double>(s.scores.size());
  s.mean = mean;
  stats::MeanCi ci;
  ci.mean = mean;
  ci.lo = lo;
  ci.hi = hi;
  ci.n = s.scores.size();
  s.ci = ci;
  return s;
}

stats::StatCi stat(double value, double lo, double hi) {
  stats::StatCi c;
  c.value = value;
  c.lo = lo;
  c.hi = hi;
  return c;
}

// A paper table of the four cells on "E", printed without CIs unless `ppo_se` > 0 (then PPO's CI
// is 20 +- 1.959964 ppo_se at 95% from 80 agents).
stats::PaperTable paper(double trpo_plus, double ppo_se = 0.0) {
  stats::PaperTable t;
  t.confidence = 0.95;
  t.agents = ">= 80";
  const double z = 1.959963984540054;
  t.results["ppo"]["E"] = ppo_se > 0.0
                              ? stats::PaperCell{20.0, 20.0 - z * ppo_se, 20.0 + z * ppo_se}
                              : stats::PaperCell{20.0, std::nullopt, std::nullopt};
  t.results["ppo-m"]["E"] = {4.0, std::nullopt, std::nullopt};
  t.results["trpo"]["E"] = {5.0, std::nullopt, std::nullopt};
  t.results["trpo-plus"]["E"] = {trpo_plus, std::nullopt, std::nullopt};
  return t;
}

MetricRow row(const std::string& metric, double ours, double lo, double hi, double printed) {
  MetricRow m;
  m.metric = metric;
  m.env = "E";
  m.ours = stat(ours, lo, hi);
  m.paper_printed = printed;
  m.diff = ours - printed;
  m.rel_diff = m.diff.value() / std::abs(printed);
  m.verdict = metric_verdict(*m.ours, printed);
  return m;
}

TEST(MetricComparison, ThePrintedValueAgainstOurCi) {
  EXPECT_EQ(metric_verdict(stat(9, 5, 12), 12.0), Verdict::overlap);  // an end is inside
  EXPECT_EQ(metric_verdict(stat(9, 5, 12), 16.0), Verdict::lower);
  EXPECT_EQ(metric_verdict(stat(9, 5, 12), 4.0), Verdict::higher);
  EXPECT_EQ(metric_verdict(stat(9, NAN, 12), 4.0), Verdict::not_resolved);
  EXPECT_EQ(metric_comparison_text(row("acli", 9, 5, 12, 16)), "ours lower, -7 (-43.8%)");
  EXPECT_EQ(metric_comparison_text(row("acli", 9, 5, 12, 10)),
            "consistent with the paper's, -1 (-10.0%)");
  MetricRow none;
  EXPECT_EQ(metric_comparison_text(none), "-");
  std::vector<MetricRow> rows = {row("aai", 9, 5, 12, 10), row("acli", 9, 5, 12, 16), none};
  EXPECT_EQ(metrics_compared(rows), 2);
  EXPECT_THROW(metric_contrasts("iqm"), InputError);
}

// An arm with a known standard error (df infinity, so Welch's critical value is z).
stats::ArmSummary arm(double mean, double se2) {
  return {mean, se2, std::numeric_limits<double>::infinity(), 0};
}

TEST(MetricComparison, OursMinusThePapersProjectsTheContrastDifferences) {
  // AAI's contrasts PPO - TRPO+ and PPO-M - TRPO. At confidence 0.9025 each interval is at
  // sqrt(0.9025) = 0.95, so its half-width is z = 1.959964 times its se.
  const double z = 1.959963984540054;
  const MetricArms ours{arm(100, 9), arm(30, 3), arm(40, 6), arm(60, 7)};
  const MetricArms paper{arm(90, 5), arm(20, 4), arm(45, 3), arm(70, 4)};
  const MetricVsPaper t = metric_vs_paper("aai", ours, paper, 0.9025);
  // First: ours 40, the paper's 20, diff 20, se sqrt(9 + 7 + 5 + 4) = 5.
  EXPECT_DOUBLE_EQ(t.contrasts[0].ours, 40.0);
  EXPECT_DOUBLE_EQ(t.contrasts[0].paper, 20.0);
  EXPECT_EQ(t.contrasts[0].orientation, 1);
  EXPECT_DOUBLE_EQ(t.contrasts[0].diff, 20.0);
  EXPECT_DOUBLE_EQ(t.contrasts[0].se, 5.0);
  EXPECT_NEAR(t.contrasts[0].lo, 20.0 - 5.0 * z, 1e-9);
  EXPECT_NEAR(t.contrasts[0].hi, 20.0 + 5.0 * z, 1e-9);
  EXPECT_TRUE(std::isinf(t.contrasts[0].df));
  // Second: ours -10, the paper's -25, oriented by the paper's sign: |ours| - |paper's| = -15,
  // se sqrt(3 + 6 + 4 + 3) = 4, interval [-15 - 4z, -15 + 4z] = [-22.84, -7.16].
  EXPECT_EQ(t.contrasts[1].orientation, -1);
  EXPECT_DOUBLE_EQ(t.contrasts[1].diff, -15.0);
  EXPECT_NEAR(t.contrasts[1].lo, -15.0 - 4.0 * z, 1e-9);
  EXPECT_NEAR(t.contrasts[1].hi, -15.0 + 4.0 * z, 1e-9);
  // AAI: ours max{40, 10} = 40, the paper's max{20, 25} = 25; 15 lies in [-22.84, 29.80].
  EXPECT_NEAR(t.lo, -22.839855938, 1e-8);
  EXPECT_NEAR(t.hi, 29.799819923, 1e-8);
  EXPECT_DOUBLE_EQ(t.confidence, 0.9025);
  EXPECT_EQ(metric_vs_paper_verdict(t), Verdict::overlap);
  // Our PPO-M at 10 and the paper's at 40: second ours -30, the paper's -5, so |-30| - |-5| = 25
  // with interval [25 - 4z, 25 + 4z] = [17.16, 32.84].
  const MetricArms ours_high{arm(100, 9), arm(10, 3), arm(40, 6), arm(60, 7)};
  const MetricArms paper_low{arm(90, 5), arm(40, 4), arm(45, 3), arm(70, 4)};
  const MetricVsPaper h = metric_vs_paper("aai", ours_high, paper_low, 0.9025);
  EXPECT_DOUBLE_EQ(h.contrasts[1].diff, 25.0);
  EXPECT_NEAR(h.contrasts[1].lo, 25.0 - 4.0 * z, 1e-9);
  EXPECT_NEAR(h.lo, 20.0 - 5.0 * z, 1e-9);  // both contrasts' differences above 0
  EXPECT_EQ(metric_vs_paper_verdict(h), Verdict::higher);
  // The same data with the sides swapped: ours 20 vs 40 and |-5| vs |-30|, both below 0.
  const MetricVsPaper l = metric_vs_paper("aai", paper_low, ours_high, 0.9025);
  EXPECT_EQ(l.contrasts[1].orientation, -1);
  EXPECT_DOUBLE_EQ(l.contrasts[1].diff, -25.0);
  EXPECT_NEAR(l.hi, -20.0 + 5.0 * z, 1e-9);
  EXPECT_EQ(metric_vs_paper_verdict(l), Verdict::lower);
  // ACLI takes PPO - PPO-M and TRPO+ - TRPO: ours 70 and 20, the paper's 70 and 25.
  const MetricVsPaper a = metric_vs_paper("acli", ours, paper, 0.9025);
  EXPECT_DOUBLE_EQ(a.contrasts[0].diff, 0.0);
  EXPECT_DOUBLE_EQ(a.contrasts[1].diff, -5.0);
  EXPECT_NEAR(a.contrasts[0].se, std::sqrt(9.0 + 3.0 + 5.0 + 4.0), 1e-12);
  MetricVsPaper nan = t;
  nan.hi = NAN;
  EXPECT_EQ(metric_vs_paper_verdict(nan), Verdict::not_resolved);
  EXPECT_THROW(metric_vs_paper("aai", ours, paper, 1.0), InputError);
  EXPECT_THROW(metric_vs_paper("iqm", ours, paper, 0.95), InputError);
}

TEST(MetricComparison, AValueOutsideOurCiIsItsCellsDifferences) {
  // Ours: PPO {10, 14} (mean 12, se^2 4, df 1), PPO-M {3, 3} (se^2 0), TRPO 6, TRPO+ 7.
  const CellSummary ppo = summary({10, 14}, 10, 14);
  const CellSummary ppo_m = summary({3, 3}, 3, 3);
  const CellSummary trpo = summary({5, 7}, 5, 7);
  const CellSummary trpo_plus = summary({6, 8}, 6, 8);
  const MetricCells cells{&ppo, &ppo_m, &trpo, &trpo_plus};
  // ACLI: ours max{|12 - 3|, |7 - 6|} = 9; the paper's max{|20 - 4|, |15 - 5|} = 16, outside.
  const stats::PaperTable t = paper(15.0);
  const std::optional<MetricDifference> d =
      metric_difference(row("acli", 9, 5, 12, 16), cells, t, 0.05);
  ASSERT_TRUE(d);
  EXPECT_DOUBLE_EQ(d->ours_contrasts[0], 9.0);
  EXPECT_DOUBLE_EQ(d->ours_contrasts[1], 1.0);
  EXPECT_DOUBLE_EQ(d->paper_contrasts[0], 16.0);
  EXPECT_DOUBLE_EQ(d->paper_contrasts[1], 10.0);
  EXPECT_EQ(d->paper_max, 0);
  EXPECT_EQ(d->ours_max, 0);
  EXPECT_EQ(d->parts[0].algo, "ppo");
  EXPECT_EQ(d->parts[0].sign, 1);
  EXPECT_EQ(d->parts[1].algo, "ppo-m");
  EXPECT_EQ(d->parts[1].sign, -1);
  EXPECT_EQ(d->parts[0].vs_paper.verdict, Verdict::lower);  // [10, 14] below the point 20
  EXPECT_EQ(d->parts[1].vs_paper.verdict, Verdict::lower);  // [3, 3] below 4
  EXPECT_DOUBLE_EQ(d->parts[0].vs_paper.diff, -8.0);
  EXPECT_DOUBLE_EQ(d->parts[1].vs_paper.diff, -1.0);
  // (12 - 3) - (20 - 4) = -7 with se 2 (only PPO's se^2 4 is nonzero) and df 1 (Cauchy):
  // p = 1 - 2 atan(3.5) / pi.
  EXPECT_DOUBLE_EQ(d->test.diff, -7.0);
  EXPECT_DOUBLE_EQ(d->test.se, 2.0);
  EXPECT_NEAR(d->test.df, 1.0, 1e-12);
  EXPECT_NEAR(d->test.p_value, 1.0 - 2.0 * std::atan(3.5) / std::numbers::pi, 1e-9);
  EXPECT_EQ(metric_contrasts_text(*d),
            "ACLI = max{|PPO - PPO-M|, |TRPO+ - TRPO|}: ours max{9, 1}, the paper's max{16, 10} "
            "(from its printed means)");
  EXPECT_EQ(contrast_part_text(d->parts[1], *d),
            "PPO-M: ours 3 [3, 3] (n=2), paper 4: ours lower, -1 (-25.0%); enters PPO - PPO-M "
            "with -");
  const doc::ListItem c = metric_difference_conclusion(*d, 6);
  EXPECT_EQ(c.text.plain(), "ACLI/E: comes from PPO (-8, ours lower) and PPO-M (-1, ours lower).");
  ASSERT_EQ(c.items.size(), 2u);  // neither "neither cell" nor "ours attains"
  EXPECT_EQ(c.items[0].text.plain(),
            "Our PPO - PPO-M differs from the paper's by PPO's difference minus PPO-M's: -8 - (-1) "
            "= -7.");
  EXPECT_EQ(c.items[1].text.plain(),
            "Counting the paper's own uncertainty, our PPO - PPO-M is consistent with the paper's "
            "(Welch t-test p = 0.177; Bonferroni over the 6 metrics compared: 1).");
}

TEST(MetricComparison, ThePapersSideCarriesItsCiAndTheContrastIsOriented) {
  const CellSummary ppo = summary({10, 14}, 10, 14);
  const CellSummary ppo_m = summary({3, 3}, 3, 3);
  const CellSummary trpo = summary({19, 21}, 19, 21);  // ours max{|12 - 7|, |3 - 20|}: the second
  const CellSummary trpo_plus = summary({6, 8}, 6, 8);
  const MetricCells cells{&ppo, &ppo_m, &trpo, &trpo_plus};
  // AAI: the paper's max{|20 - 30|, |4 - 5|} = 10 at PPO - TRPO+, which the paper has negative,
  // so the contrast is TRPO+ - PPO. PPO's CI gives its se 2 (df 79).
  const stats::PaperTable t = paper(30.0, 2.0);
  const std::optional<MetricDifference> d =
      metric_difference(row("aai", 17, 12, 19, 10), cells, t, 0.05);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->paper_max, 0);
  EXPECT_EQ(d->ours_max, 1);
  EXPECT_EQ(d->parts[0].algo, "trpo-plus");
  EXPECT_EQ(d->parts[1].algo, "ppo");
  // Ours 7 - 12 = -5, the paper's 30 - 20 = 10: -15, se^2 1 + 4 + 0 + 4 = 9; df 81 / (1 + 16 +
  // 16/79).
  EXPECT_DOUBLE_EQ(d->test.diff, -15.0);
  EXPECT_DOUBLE_EQ(d->test.se, 3.0);
  EXPECT_NEAR(d->test.df, 81.0 / (17.0 + 16.0 / 79.0), 1e-9);
  const doc::ListItem c = metric_difference_conclusion(*d, 1);
  ASSERT_EQ(c.items.size(), 3u);
  EXPECT_EQ(c.items[1].text.plain(),
            "Ours attains its value at |PPO-M - TRPO|, so the metric's difference is not this "
            "contrast's alone.");
  EXPECT_EQ(c.items[2].text.plain().find("Bonferroni"), std::string::npos)
      << c.items[2].text.plain();
  EXPECT_NE(
      contrast_test_text(*d, t).find("the paper's standard errors from its CIs and 80 agents"),
      std::string::npos);
}

TEST(MetricComparison, NoDecompositionInsideTheCiOrWithoutACell) {
  const CellSummary ppo = summary({10, 14}, 10, 14);
  const CellSummary ppo_m = summary({3, 3}, 3, 3);
  const CellSummary trpo = summary({5, 7}, 5, 7);
  const CellSummary one = summary({7}, 7, 7);
  const stats::PaperTable t = paper(15.0);
  EXPECT_FALSE(metric_difference(row("acli", 9, 5, 17, 16), {&ppo, &ppo_m, &trpo, &ppo}, t, 0.05));
  EXPECT_FALSE(
      metric_difference(row("acli", 9, 5, 12, 16), {&ppo, &ppo_m, &trpo, nullptr}, t, 0.05));
  CellSummary no_ci = one;
  no_ci.ci.reset();
  EXPECT_FALSE(
      metric_difference(row("acli", 9, 5, 12, 16), {&ppo, &ppo_m, &trpo, &no_ci}, t, 0.05));
  stats::PaperTable missing = t;
  missing.results.erase("trpo");
  EXPECT_FALSE(
      metric_difference(row("acli", 9, 5, 12, 16), {&ppo, &ppo_m, &trpo, &ppo}, missing, 0.05));
}

}  // namespace
}  // namespace codelevel::report
