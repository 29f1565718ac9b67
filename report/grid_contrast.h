// Two levels of one grid axis compared cell by cell (issue 35's terminal-observation push study:
// push_terminal_observation = false beside the tables' cells with true). Per algorithm and task:
// the difference in mean, the ratio of the spreads (sd) and the difference in the upper tail
// (the 90th percentile, type 7), each with an interval and a two-sided p, and the smallest mean
// difference these agents detect with 80% power at alpha = 0.05. The rules, chosen by their
// coverage simulated from the shipped agents (bench/interval_coverage/push_coverage.h):
//   - mean: Welch's t interval; p from a permutation test of Welch's t (studentized: exact under
//     "the push changes nothing", and valid for the means when only the spreads differ, Janssen
//     1997), as Welch's own p was measured liberal at Holm's small levels with 16 agents;
//   - sd ratio: Bonett's log-scale interval (stats/sd_ratio_ci.h) and its inverted p; none below
//     kSdRatioMinSample agents in an arm;
//   - 90th percentile: the stratified percentile bootstrap interval (the two arms resampled
//     apart), and a permutation test of the difference (exact under "the push changes nothing").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/cell_summary.h"
#include "report/contrast_test_declaration.h"
#include "stats/bootstrap.h"

namespace codelevel::report {

// The fewest agents in the other arm, and in the baseline, at which the 90th percentile's
// bootstrap interval was measured to hold its level. Simulated from the 15 shipped table cells
// (bench/interval_coverage/push_coverage.h, 1000 data sets per cell, nominal 0.95, baselines of
// the shipped 32-80 agents, both arms from one cell and the other arm's spread doubled): 16 other
// agents cover 0.838-0.950, 32 cover 0.911-0.974, 80 cover 0.946-0.978. Below 32 baseline agents
// it was not measured.
inline constexpr int kTailIntervalMinAgents = 80;
inline constexpr int kTailBaselineMinAgents = 32;

// The lowest and highest coverage measured below kTailIntervalMinAgents (nominal 0.95).
inline constexpr double kTailCoverageLow = 0.84;
inline constexpr double kTailCoverageHigh = 0.97;

// One arm of a contrast: one cell's agents.
struct ContrastArm {
  std::string cell;             // cell string
  std::vector<double> scores;   // per agent, score units
  std::vector<int> replicates;  // the replicate of each score (empty: not known)
};

// One statistic of a contrast as its registered test judges it.
struct RegisteredTest {
  ContrastStatistic statistic = ContrastStatistic::mean;
  double estimate = 0.0;  // mean: other - baseline, score units; sd: sd(other) / sd(baseline)
  bool computed = false;  // the test ran on the tested agents (false: p = 1)
  double p = 1.0;         // two-sided, unadjusted; 1 if not computed
  double holm_p = 1.0;    // Holm-adjusted over the registered family
  bool differs = false;   // holm_p < alpha
};

// A contrast's registered test (report/contrast_test_declaration.h): its tested agents and
// verdicts.
struct RegisteredContrast {
  std::string registered;    // when and where the test was registered (free text)
  std::string other_label;   // how verdicts name the other level ("": by its grid value)
  double alpha = 0.05;       // the family's level
  int family = 0;            // tests in the family
  int permutations = 0;      // the mean test's permutations
  int other_from = 0;        // first tested replicate of the other arm
  int other_agents = 0;      // tested replicates of the other arm
  int other_found = 0;       // of them, those with a score
  int baseline_agents = 0;   // tested baseline replicates 0 .. baseline_agents - 1
  int baseline_found = 0;    // of them, those with a score
  bool tested = false;       // every tested agent of both arms has a score
  int other_outside = 0;     // other-arm agents outside the tested replicates (shown, not tested)
  int baseline_outside = 0;  // baseline agents outside the tested replicates (shown, not tested)
  double min_detectable = 0.0;        // mean difference detected with 80% power at alpha 0.05,
                                      // unadjusted, on the tested agents; score units
  std::vector<RegisteredTest> tests;  // in the declaration's statistics order
  // The test of `statistic`, or nullptr if it is not tested.
  const RegisteredTest* find(ContrastStatistic statistic) const;
};

// One algorithm and task, its two arms compared.
struct GridContrast {
  std::string algo;              // algorithm id
  std::string env;               // env id
  ContrastArm baseline;          // the declared baseline level (e.g. the released code's default)
  ContrastArm other;             // the other level
  bool compared = false;         // both arms have >= 2 agents
  stats::StatCi mean_diff;       // other - baseline, score units; Welch interval
  stats::StatCi sd_ratio;        // sd(other) / sd(baseline), dimensionless; Bonett interval
  bool sd_compared = false;      // both arms have >= stats::kSdRatioMinSample agents, not all
                                 // equal
  stats::StatCi p90_diff;        // 90th percentile, other - baseline, score units; bootstrap
  bool p90_below_level = false;  // other < kTailIntervalMinAgents or baseline <
                                 // kTailBaselineMinAgents agents
  double welch_p = 1.0;          // two-sided, means, Welch's t-test (t distribution)
  double mean_p = 1.0;           // two-sided, means, permutation test of Welch's t
  double sd_p = 1.0;             // two-sided, sd ratio = 1 (Bonett inverted); 1 if not compared
  double p90_p = 1.0;            // two-sided permutation p of the p90 difference
  double min_detectable = 0.0;   // mean difference detected with 80% power at alpha 0.05
  std::optional<RegisteredContrast> registered;  // the registered test, if declared
};

// The scores of `arm` whose replicate is in [from, to), in replicate order (an arm without
// replicates has none).
std::vector<double> tested_scores(const ContrastArm& arm, int from, int to);

// The two-sided Monte-Carlo permutation p of Welch's t of other - baseline, with the shuffles of
// tail_permutation_p (below).
double welch_permutation_p(const std::vector<double>& baseline, const std::vector<double>& other,
                           int resamples, std::uint64_t seed);

// The two-sided Monte-Carlo permutation p of the 90th-percentile difference other - baseline:
// one codelevel::Rng seeded with `seed` shuffles the pooled values (baseline then other, each
// permutation continuing from the last order) `resamples` times; the first baseline.size()
// values form the baseline arm. p = (1 + #{|T_k| >= |T|}) / (B + 1) (stats::monte_carlo_p).
double tail_permutation_p(const std::vector<double>& baseline, const std::vector<double>& other,
                          int resamples, std::uint64_t seed);

// The 90th percentile (type 7) of `scores`; NaN if empty.
double upper_tail(std::vector<double> scores);

// The tasks of `cells` in order of first appearance, each with its cells in their order.
std::vector<std::pair<std::string, std::vector<const GridContrast*>>> contrasts_by_task(
    const std::vector<const GridContrast*>& cells);

// Compares `other` with `baseline` on one algorithm and task; `params` gives the resamples,
// confidence and the seed, from which the bootstrap and the permutation test derive their own
// streams ("contrast/<algo>/<env>/p90", ".../p90-permutation", ".../mean-permutation").
GridContrast compare_arms(const std::string& algo, const std::string& env, ContrastArm baseline,
                          ContrastArm other, const stats::BootstrapParams& params);

// Every algorithm and task of `study` with its two cells that differ only in grid key `key`
// compared, the cell with `key` = `baseline` as the baseline; in the study's algorithm and env
// order. Cells without agents (not trained yet) give an arm with no scores.
std::vector<GridContrast> grid_contrasts(const std::vector<CellSummary>& summaries,
                                         const Study& study, const std::string& key,
                                         const std::string& baseline,
                                         const stats::BootstrapParams& params);

// Holm's adjustment (stats/multiple_testing.h) of the registered tests of `contrasts` (in
// contrast order, then statistic order) as one family of `family` tests, the tests `contrasts`
// lack entering with p = 1; sets each holm_p, and differs where it is below `alpha`. Throws
// InputError if `contrasts` hold more than `family` tests.
void adjust_contrast_family(std::vector<GridContrast>& contrasts, int family, double alpha);

// The registered test of `test` applied to every contrast: each selects its tested replicates
// (the other arm's from test.other_first, the baseline's 0 .. test.baseline_size - 1), computes
// the declared statistics' p on them (the mean's permutation stream as compare_arms names it,
// with test.permutations shuffles), enters p = 1 where a tested agent lacks a score, and Holm-
// adjusts the family of test.tests p (tests missing from `contrasts` count as p = 1). Throws
// InputError if `contrasts` hold more tests than the family.
void apply_contrast_test(std::vector<GridContrast>& contrasts, const ContrastTestDeclaration& test,
                         const stats::BootstrapParams& params);

}  // namespace codelevel::report
