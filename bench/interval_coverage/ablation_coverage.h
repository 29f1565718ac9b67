// Coverage of Figure 1's claim intervals and the error rates of its claims
// (report/ablation_claims.h), simulated from the shipped ablation study.
//
// The truth of a task whose every cell (combination x lr) has >= 2 agents:
//   - each cell's true mean is its shipped mean;
//   - an agent is its cell's true mean plus a residual drawn with replacement from a pool of
//     shipped residuals x - mean(cell), each rescaled by sqrt(n / (n - 1)) so that its variance
//     is unbiased. Two pools: "pooled" (every cell's residuals, one sd for all cells) and
//     "per combination" (the residuals of the combination's lr cells, so the spread follows the
//     combination);
//   - the true effect of a toggle: the mean over its on combinations of the best true cell mean
//     (ties: the lower lr) minus the same over its off combinations;
//   - the null of a toggle: each cell's true mean and that of the cell with the toggle flipped
//     (same other toggles, same lr) both replaced by their average, so the true effect is 0.
// Tasks of the study without such cells stay in the family as untestable claims (p = 1), as in
// the report. Every cell of a simulated data set has `agents` agents.
//
// Per toggle it measures, at 2, 3 and 5 agents per cell:
//   - coverage of the report's interval (report::ablation_claims) and of the candidates: the
//     stratified percentile bootstrap shipped before (best lr chosen again in each resample),
//     Welch on the best-lr agents at `confidence`, a fixed-effects t interval (pooled within-cell
//     sd, df = agents - cells), and a paired t over the 8 pairs of best-lr combination means;
//   - how often the report's interval and the bootstrap agree with the claim's verdict;
//   - the rate at which a claim holds: at the shipped means (power) and under the toggle's null
//     (false claims), for the registered Welch/Holm rule and for the candidates' tests under the
//     same Holm family;
//   - coverage of the report's factorial view (report::ablation_factorials; fixed-effects t,
//     unadjusted, at `confidence`): every main effect, simple effect and interaction at the
//     shipped means, its truth the same contrast of the true best-lr combination means; and under
//     each toggle's null, pooled per kind, the contrasts that null makes 0 (the toggle's main
//     effect, its simple effects within the other toggles, its interactions).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bench/interval_coverage/tally.h"

namespace codelevel::bench {

// What to simulate.
struct AblationCoverageOptions {
  std::string scores;      // export-scores scores.csv of the ablation study
  std::string study_file;  // the study's TOML (its grid, [[report.figure]] kind "ablation")
  std::string score = "max";
  std::vector<int> agents = {2, 3, 5};  // agents per cell of a simulated data set
  int datasets = 1000;                  // simulated data sets per (pool, agents, truth)
  int resamples = 1000;                 // replicates of the shipped bootstrap interval
  double confidence = 0.95;             // level of the candidate intervals
  std::uint64_t seed = 1;               // seed of the simulation streams
};

// Adds the rows described in the header comment. Throws codelevel::InputError for a missing or
// malformed file, a study without an ablation figure, or a row that matches no grid cell.
void simulate_ablation(const AblationCoverageOptions& o, Tallies& tallies);

}  // namespace codelevel::bench
