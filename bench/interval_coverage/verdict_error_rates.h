// Error rates of the verdicts the table reports print, measured by simulation from the shipped
// agents (each shipped cell taken as the truth, redrawn with replacement).
//
// Against the paper, under "the paper's agents come from our distribution":
//   - a cell's "ours higher / ours lower" (report/paper_comparison.cpp: our CI and the paper's CI
//     disjoint): a simulated paper side of `paper_agents` agents drawn from our cell, its CI a
//     1000-sample percentile bootstrap of the mean (the paper: "95% confidence intervals computed
//     via a 1000-sample bootstrap"); our side either redrawn at our n (unconditional) or our
//     shipped agents (conditional on them);
//   - AAI/ACLI "ours higher / lower" by two rules side by side: the report's
//     (report::metric_vs_paper, the projection of the four pair intervals |c_i| - |d_j|) and
//     the contrastwise rule before it (report::metric_vs_paper_contrastwise); the paper's cells
//     are simulated as above, printed rounded, and read through their CIs and 80 agents. Also
//     under the null with every cell at the four cells' grand mean (AAI and ACLI 0 on both
//     sides, where the absolute values matter most).
// Power of the two AAI/ACLI rules, at true differences of 100, 200 and 432 (Table 2's observed
// ACLI Walker2d-v2 gap): "ours lower by g" moves the paper's truth, "ours higher by g" ours, by
// shifting the first cell of the truth's larger contrast away from the second by g.
// The claims, under a null on which the claim is false with equality:
//   - "TRPO+ > TRPO" holds when the two cells' percentile CIs are disjoint, TRPO+ above: TRPO+'s
//     agents shifted to TRPO's mean;
//   - "ACLI > AAI" holds when ACLI's projection CI at sqrt(confidence) lies above AAI's: one cell
//     shifted (the cell and shift of smallest |shift| that make the true ACLI equal the true AAI).
// Each rate is the share of data sets with that verdict (nominal: at most 1 - confidence).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "bench/interval_coverage/tally.h"

namespace codelevel::bench {

// Per-agent scores: algorithm -> task -> scores (score units).
using ScoresByCell = std::map<std::string, std::map<std::string, std::vector<double>>>;

// What to simulate.
struct VerdictOptions {
  int datasets = 1000;       // simulated data sets per verdict
  int resamples = 1000;      // bootstrap replicates of each percentile CI (ours and the paper's)
  double confidence = 0.95;  // the report's --confidence
  int paper_agents = 80;     // agents behind each simulated paper cell (the paper: >= 80)
  std::uint64_t seed = 1;    // seed of the simulation streams
};

// Adds one row per verdict and target to `tallies`; a row's "coverage" is its verdict's rate.
// Cells already in `done` (algo/task) are skipped and then added.
void simulate_verdicts(const VerdictOptions& o, const std::string& study, const ScoresByCell& truth,
                       std::vector<std::string>& done, Tallies& tallies);

}  // namespace codelevel::bench
