// Coverage of the push study's intervals and the error rates of its verdicts
// (report/grid_contrast.h, reference/studies/push-terminal.toml), simulated from the shipped
// Table 2 and Table 3 agents before any push = false agent of the study is trained.
//
// The truth of a cell (algorithm, task): its shipped agents' final5 scores, a discrete
// population. A simulated data set draws, with replacement, a baseline arm of the shipped cell's
// size (the tables' push = true cell as the report will see it) and an "other" arm of
// `other_agents` (16, 32, 80: the push = false cell as the campaign grows it). Two worlds:
//   - null: both arms from the population (true mean difference 0, sd ratio 1, p90 difference
//     0);
//   - spread: the other arm's draws mapped to mu + k (x - mu), mu the population mean (true mean
//     difference 0, sd ratio k, p90 difference (k - 1) (q90 - mu), q90 the population's type-7
//     90th percentile).
// A shift of the other arm by d moves every interval and statistic by d (they are all
// location-equivariant with the same draws), so the null's coverage is the coverage under any
// shift; the power at a shift d is counted from the null data sets with d added to the other arm.
//
// Per cell and other-arm size it measures:
//   - coverage of the report's intervals (report::compare_arms) and of candidates computed here:
//     the stratified percentile bootstrap of each statistic (the rule shipped before), and for the
//     90th percentile a normal interval with the bootstrap's se and the basic bootstrap, for the
//     mean the bootstrap-t (stats/contrast_ci.h);
//   - the unadjusted rate of "differs" verdicts at alpha (the report's p < alpha; for the mean the
//     permutation of Welch's t, beside Welch's own t-distribution p) under the null
//     (false positives) and at the alternatives (power): mean shifts of `shifts` population sds,
//     spread factor k;
//   - over all 15 cells at once, per other-arm size: the family-wise rate of at least one Holm-
//     adjusted rejection among the 45 (15 cells x 3 statistics) under the complete null, and the
//     Holm power of one cell's mean shift, spread or tail with the other 14 cells null; the same
//     in the family of the 30 means and sds alone (the registered family). A cell's p90 p under
//     a mean shift is left at its null value (the permutation is not rerun), which can only
//     lower the family's rejections;
//   - the registered ACLI family on `acli_env` (report/contrast_family.h): per pair (a, b), the
//     four-arm Welch test of (a - b other) - (a - b baseline) on the arms the main family draws
//     (the null world's), Holm over the pairs at alpha. Its rows: the interval's coverage and
//     the unadjusted rate of p < alpha under the null, the mean detectable difference; the
//     family-wise error under the complete null; each test's Holm power with its contrast
//     shifted by `acli_shift` (a's other arm moved), alone (the other test null) and with every
//     contrast so shifted.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bench/interval_coverage/tally.h"

namespace codelevel::bench {

// What to simulate.
struct PushCoverageOptions {
  std::vector<std::string> scores;          // export-scores scores.csv files (table2, table3)
  std::string score = "final5";             // the score definition the push study reports
  std::vector<int> other_agents = {16};     // sizes of the simulated push = false arm
  int datasets = 1000;                      // simulated data sets per (size, world)
  int resamples = 1000;                     // bootstrap replicates and permutations (the report's)
  double confidence = 0.95;                 // level of every interval
  double alpha = 0.05;                      // level of every verdict and of the Holm family
  double spread = 2.0;                      // the spread world's factor k
  std::vector<double> shifts = {0.5, 1.0};  // mean shifts, in population sds
  std::uint64_t seed = 1;                   // seed of the simulation streams
  std::string acli_env = "Walker2d-v2";     // the ACLI family's task
  std::vector<std::pair<std::string, std::string>> acli_pairs = {
      {"ppo", "ppo-m"}, {"trpo-plus", "trpo"}};  // its contrasts a - b (algorithm ids)
  double acli_shift = 432.0;  // the shifted contrast's change, score units (the gap to the paper)
};

// Adds the rows described in the header comment; `holm` receives the family rows (one line of
// text each). Throws codelevel::InputError for a missing or malformed scores file.
void simulate_push(const PushCoverageOptions& o, Tallies& tallies, std::vector<std::string>& holm);

}  // namespace codelevel::bench
