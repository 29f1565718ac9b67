// AAI/ACLI against the paper's: the test of ours minus the paper's (the projection of the four
// pairs' difference intervals, and the contrastwise rule before it), the point-in-CI rule, and
// the decomposition of a difference into the cells of the paper's contrast, with a Welch test of
// our contrast against the paper's, on hand-computed numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "common/error.h"
#include "common/rng.h"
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

// z at 0.975: the pair level of a test at confidence 0.90 (1 - 0.10 / 2 = 0.95, two-sided).
constexpr double kZ95 = 1.959963984540054;

TEST(MetricComparison, OursMinusThePapersProjectsTheFourPairDifferences) {
  // AAI's contrasts PPO - TRPO+ and PPO-M - TRPO. Ours: 100 - 60 = 40 (se^2 9 + 7 = 16) and
  // 30 - 40 = -10 (se^2 3 + 6 = 9); the paper's: 90 - 70 = 20 (se^2 5 + 4 = 9) and 20 - 45 = -25
  // (se^2 4 + 3 = 7). At confidence 0.90 each pair interval is at 0.95 (half-width z se).
  const MetricArms ours{arm(100, 9), arm(30, 3), arm(40, 6), arm(60, 7)};
  const MetricArms paper{arm(90, 5), arm(20, 4), arm(45, 3), arm(70, 4)};
  const MetricVsPaper t = metric_vs_paper("aai", ours, paper, 0.90);
  EXPECT_DOUBLE_EQ(t.confidence, 0.90);
  EXPECT_DOUBLE_EQ(t.pair_confidence, 0.95);
  EXPECT_DOUBLE_EQ(metric_pair_confidence(0.95), 0.975);
  // |c| = {40, 10}, |d| = {20, 25}: pairs 20 (se 5), 15 (se sqrt 23), -10 (se sqrt 18), -15 (se 4).
  EXPECT_DOUBLE_EQ(t.pairs[0][0].ours, 40.0);
  EXPECT_DOUBLE_EQ(t.pairs[0][0].paper, 20.0);
  EXPECT_DOUBLE_EQ(t.pairs[0][0].diff, 20.0);
  EXPECT_DOUBLE_EQ(t.pairs[0][0].se, 5.0);
  EXPECT_TRUE(std::isinf(t.pairs[0][0].df));
  EXPECT_NEAR(t.pairs[0][0].lo, 20.0 - 5.0 * kZ95, 1e-9);
  EXPECT_NEAR(t.pairs[0][0].hi, 20.0 + 5.0 * kZ95, 1e-9);
  EXPECT_DOUBLE_EQ(t.pairs[0][1].diff, 15.0);
  EXPECT_NEAR(t.pairs[0][1].se, std::sqrt(23.0), 1e-12);
  EXPECT_DOUBLE_EQ(t.pairs[1][0].ours, 10.0);
  EXPECT_DOUBLE_EQ(t.pairs[1][0].diff, -10.0);
  EXPECT_NEAR(t.pairs[1][0].se, std::sqrt(18.0), 1e-12);
  EXPECT_DOUBLE_EQ(t.pairs[1][1].paper, 25.0);
  EXPECT_DOUBLE_EQ(t.pairs[1][1].diff, -15.0);
  EXPECT_DOUBLE_EQ(t.pairs[1][1].se, 4.0);
  // AAI ours 40, the paper's 25: max(min(20, 15), min(-10, -15)) = 15.
  EXPECT_DOUBLE_EQ(t.diff, 15.0);
  // lo = max(min(20 - 5z, 15 - sqrt(23) z), min(-10 - sqrt(18) z, -15 - 4z)) = 15 - sqrt(23) z
  // = 5.6003; hi = max(min(20 + 5z, 15 + sqrt(23) z), ...) = 15 + sqrt(23) z = 24.3997.
  EXPECT_NEAR(t.lo, 5.600342938385207, 1e-9);
  EXPECT_NEAR(t.hi, 24.399657061614793, 1e-9);
  EXPECT_EQ(metric_vs_paper_verdict(t), Verdict::higher);
  // ACLI takes PPO - PPO-M and TRPO+ - TRPO: ours 70 and 20, the paper's 70 and 25.
  const MetricVsPaper a = metric_vs_paper("acli", ours, paper, 0.90);
  EXPECT_DOUBLE_EQ(a.pairs[0][0].diff, 0.0);
  EXPECT_DOUBLE_EQ(a.pairs[1][1].diff, -5.0);
  EXPECT_NEAR(a.pairs[0][0].se, std::sqrt(9.0 + 3.0 + 5.0 + 4.0), 1e-12);
  EXPECT_DOUBLE_EQ(a.diff, 0.0);
  EXPECT_EQ(metric_vs_paper_verdict(a), Verdict::overlap);
  // The same arms with the sides swapped: the paper's AAI 40 against ours 25, lower.
  const MetricVsPaper l = metric_vs_paper("aai", paper, ours, 0.90);
  EXPECT_DOUBLE_EQ(l.diff, -15.0);
  EXPECT_NEAR(l.hi, -5.600342938385207, 1e-9);
  EXPECT_EQ(metric_vs_paper_verdict(l), Verdict::lower);
  MetricVsPaper nan = t;
  nan.hi = NAN;
  EXPECT_EQ(metric_vs_paper_verdict(nan), Verdict::not_resolved);
  EXPECT_EQ(difference_verdict(-1.0, 2.0), Verdict::overlap);
  EXPECT_THROW(metric_vs_paper("aai", ours, paper, 1.0), InputError);
  EXPECT_THROW(metric_vs_paper("iqm", ours, paper, 0.95), InputError);
}

TEST(MetricComparison, TheContrastwiseRuleDoesNotResolveWhatThePairsDo) {
  // The arms of the test above under the rule before 2026-12-25: each contrast's difference
  // oriented by the paper's sign at sqrt(0.90) = 0.94868 (z 1.948822). First 40 - 20 = 20 with
  // se 5; second -(-10 - (-25)) = -15 with se 4: [min lo, max hi] = [-15 - 4z, 20 + 5z].
  const double z = 1.9488218625070581;
  const MetricArms ours{arm(100, 9), arm(30, 3), arm(40, 6), arm(60, 7)};
  const MetricArms paper{arm(90, 5), arm(20, 4), arm(45, 3), arm(70, 4)};
  const stats::Interval old = metric_vs_paper_contrastwise("aai", ours, paper, 0.90);
  EXPECT_NEAR(old.lo, -15.0 - 4.0 * z, 1e-9);
  EXPECT_NEAR(old.hi, 20.0 + 5.0 * z, 1e-9);
  EXPECT_EQ(difference_verdict(old.lo, old.hi), Verdict::overlap);
  EXPECT_EQ(metric_vs_paper_verdict(metric_vs_paper("aai", ours, paper, 0.90)), Verdict::higher);
  EXPECT_THROW(metric_vs_paper_contrastwise("aai", ours, paper, 0.0), InputError);
}

TEST(MetricComparison, OursAndThePapersMaximaAreDifferentContrasts) {
  // ACLI. Ours: PPO - PPO-M = 300 - 100 = 200 (se^2 16 + 9 = 25), TRPO+ - TRPO = 90 - 50 = 40
  // (se^2 5 + 4 = 9). The paper's: 250 - 220 = 30 (se^2 4 + 5 = 9), 210 - 40 = 170 (se^2 13 + 3 =
  // 16). Ours is the first contrast, the paper's the second: 200 - 170 = 30.
  const MetricArms ours{arm(300, 16), arm(100, 9), arm(50, 4), arm(90, 5)};
  const MetricArms paper{arm(250, 4), arm(220, 5), arm(40, 3), arm(210, 13)};
  const MetricVsPaper t = metric_vs_paper("acli", ours, paper, 0.90);
  // Pairs: 200 - 30 = 170 (se sqrt 34), 200 - 170 = 30 (se sqrt 41), 40 - 30 = 10 (se sqrt 18),
  // 40 - 170 = -130 (se 5).
  EXPECT_DOUBLE_EQ(t.pairs[0][0].diff, 170.0);
  EXPECT_DOUBLE_EQ(t.pairs[0][1].diff, 30.0);
  EXPECT_DOUBLE_EQ(t.pairs[1][0].diff, 10.0);
  EXPECT_DOUBLE_EQ(t.pairs[1][1].diff, -130.0);
  EXPECT_DOUBLE_EQ(t.diff, 30.0);
  // The projection is the cross pair's interval 30 +- sqrt(41) z = [17.45, 42.55]: row 0's
  // minimum is its pair with the paper's second contrast (170 - sqrt(34) z = 158.6 > 17.45), and
  // row 1's ends (min(10 +- sqrt(18) z, -130 +- 5z)) lie below it.
  EXPECT_NEAR(t.lo, 30.0 - std::sqrt(41.0) * kZ95, 1e-9);
  EXPECT_NEAR(t.hi, 30.0 + std::sqrt(41.0) * kZ95, 1e-9);
  EXPECT_EQ(metric_vs_paper_verdict(t), Verdict::higher);
  // The contrastwise rule pairs each contrast with itself: its second, 40 - 170 = -130, pulls
  // the lower end far below 0.
  const stats::Interval old = metric_vs_paper_contrastwise("acli", ours, paper, 0.90);
  EXPECT_LT(old.lo, -130.0);
  EXPECT_EQ(difference_verdict(old.lo, old.hi), Verdict::overlap);
}

TEST(MetricComparison, AContrastOfTheOtherSignIsComparedBySize) {
  // AAI. Ours: PPO - TRPO+ = 100 - 200 = -100, PPO-M - TRPO = 50 - 55 = -5; the paper's:
  // 190 - 100 = 90 and 54 - 50 = 4; every arm se^2 1, so every pair's se is 2. Ours 100 against
  // the paper's 90: ours higher by 10.
  const MetricArms ours{arm(100, 1), arm(50, 1), arm(55, 1), arm(200, 1)};
  const MetricArms paper{arm(190, 1), arm(54, 1), arm(50, 1), arm(100, 1)};
  const MetricVsPaper t = metric_vs_paper("aai", ours, paper, 0.90);
  EXPECT_DOUBLE_EQ(t.pairs[0][0].ours, 100.0);
  EXPECT_DOUBLE_EQ(t.pairs[0][0].diff, 10.0);
  EXPECT_DOUBLE_EQ(t.pairs[0][0].se, 2.0);
  EXPECT_DOUBLE_EQ(t.pairs[1][1].diff, 1.0);
  EXPECT_DOUBLE_EQ(t.diff, 10.0);
  // lo = max(min(10 - 2z, 96 - 2z), min(-85 - 2z, 1 - 2z)) = 10 - 2z.
  EXPECT_NEAR(t.lo, 10.0 - 2.0 * kZ95, 1e-9);
  EXPECT_EQ(metric_vs_paper_verdict(t), Verdict::higher);
  // Oriented by the paper's signs, the contrastwise rule sees -100 - 90 = -190 and -5 - 4 = -9
  // (both with se 2): it calls ours lower.
  const stats::Interval old = metric_vs_paper_contrastwise("aai", ours, paper, 0.90);
  EXPECT_NEAR(old.hi, -9.0 + 2.0 * 1.9488218625070581, 1e-9);
  EXPECT_EQ(difference_verdict(old.lo, old.hi), Verdict::lower);
}

// The share of `reps` data sets in which the rule calls AAI different (higher or lower, or only
// `want` if not overlap), each cell mean drawn normal around `ours` / `paper` with the arms' se
// (known: df infinity, so every pair interval is exact). `pairs`: the report's rule, else the
// contrastwise rule.
double differs_rate(const MetricArms& ours, const MetricArms& paper, bool pairs, int reps,
                    Verdict want = Verdict::overlap) {
  Rng rng(derive_seed(7, "metric-rate"));
  const auto draw = [&](const MetricArms& m) {
    const auto one = [&](const stats::ArmSummary& a) {
      return arm(a.mean + std::sqrt(a.se2) * rng.normal(), a.se2);
    };
    return MetricArms{one(m.ppo), one(m.ppo_m), one(m.trpo), one(m.trpo_plus)};
  };
  int hits = 0;
  for (int r = 0; r < reps; ++r) {
    const MetricArms o = draw(ours);
    const MetricArms p = draw(paper);
    Verdict v = Verdict::overlap;
    if (pairs) {
      v = metric_vs_paper_verdict(metric_vs_paper("aai", o, p, 0.95));
    } else {
      const stats::Interval i = metric_vs_paper_contrastwise("aai", o, p, 0.95);
      v = difference_verdict(i.lo, i.hi);
    }
    hits += want == Verdict::overlap ? v != Verdict::overlap : v == want;
  }
  return static_cast<double>(hits) / reps;
}

TEST(MetricComparison, ThePairRuleHoldsItsLevelAtTheHardNulls) {
  // 10000 data sets: a rate's binomial se at 0.05 is 0.0022, so 0.05 + 0.0065 is 3 se above.
  constexpr int kReps = 10000;
  const double bound = 0.05 + 3.0 * std::sqrt(0.05 * 0.95 / kReps);
  // AAI's contrasts PPO - TRPO+ and PPO-M - TRPO, every cell se 10 on both sides.
  // Separated contrasts (100 and 10, the same on both sides): one pair decides, about 0.025.
  const MetricArms sep{arm(200, 100), arm(110, 100), arm(100, 100), arm(100, 100)};
  const double separated = differs_rate(sep, sep, true, kReps);
  EXPECT_LT(separated, bound);
  EXPECT_GT(separated, 0.015);  // not a test that never fires
  // Tied contrasts (50 and 50 on both sides): two pairs decide each end.
  const MetricArms tie{arm(150, 100), arm(150, 100), arm(100, 100), arm(100, 100)};
  EXPECT_LT(differs_rate(tie, tie, true, kReps), bound);
  // Every contrast 0 against a paper known exactly (se 0): the folded worst case, where each
  // |c_i| > z_{0.9875} se fires: 1 - (1 - 0.025)^2 = 0.0494.
  const MetricArms zero{arm(100, 100), arm(100, 100), arm(100, 100), arm(100, 100)};
  const MetricArms exact{arm(100, 0), arm(100, 0), arm(100, 0), arm(100, 0)};
  const double folded = differs_rate(zero, exact, true, kReps);
  EXPECT_LT(folded, bound);
  EXPECT_NEAR(folded, 1.0 - 0.975 * 0.975, 3.0 * std::sqrt(0.05 * 0.95 / kReps));
  // Power at a true difference of 60 (the paper's larger contrast 160, ours 100): the pairs
  // detect it far more often than the contrastwise rule.
  const MetricArms wider{arm(260, 100), arm(110, 100), arm(100, 100), arm(100, 100)};
  const double pair_power = differs_rate(sep, wider, true, 2000, Verdict::lower);
  const double old_power = differs_rate(sep, wider, false, 2000, Verdict::lower);
  EXPECT_GT(pair_power, 0.6);
  EXPECT_LT(old_power, 0.1);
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
            "(Welch t-test p = 0.177; each of the 6 metrics is tested at its own level, as each "
            "cell is).");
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
  EXPECT_EQ(c.items[2].text.plain().find("metrics is tested"), std::string::npos)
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
