// Two levels of one grid axis compared cell by cell (issue 35's terminal-observation push study:
// push_terminal_observation = false beside the tables' cells with true). Per algorithm and task:
// the difference in mean, the ratio of the spreads (sd) and the difference in the upper tail
// (the 90th percentile, type 7), each with a stratified percentile bootstrap interval (the two
// arms resampled apart), Welch's p for the means, and the smallest mean difference these agents
// detect with 80% power at alpha = 0.05.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/cell_summary.h"
#include "stats/bootstrap.h"

namespace codelevel::report {

// One arm of a contrast: one cell's agents.
struct ContrastArm {
  std::string cell;            // cell string
  std::vector<double> scores;  // per agent, score units
};

// One algorithm and task, its two arms compared.
struct GridContrast {
  std::string algo;             // algorithm id
  std::string env;              // env id
  ContrastArm baseline;         // the declared baseline level (e.g. the released code's default)
  ContrastArm other;            // the other level
  bool compared = false;        // both arms have >= 2 agents
  stats::StatCi mean_diff;      // other - baseline, score units
  stats::StatCi sd_ratio;       // sd(other) / sd(baseline)
  stats::StatCi p90_diff;       // 90th percentile, other - baseline, score units
  double welch_p = 1.0;         // two-sided, means
  double min_detectable = 0.0;  // mean difference detected with 80% power at alpha 0.05
};

// The 90th percentile (type 7) of `scores`; NaN if empty.
double upper_tail(std::vector<double> scores);

// Compares `other` with `baseline` on one algorithm and task; `params` gives the resamples,
// confidence and the seed, from which each statistic derives its own stream
// ("contrast/<algo>/<env>/<statistic>").
GridContrast compare_arms(const std::string& algo, const std::string& env, ContrastArm baseline,
                          ContrastArm other, const stats::BootstrapParams& params);

// Every algorithm and task of `study` with its two cells that differ only in grid key `key`
// compared, the cell with `key` = `baseline` as the baseline; in the study's algorithm and env
// order. Cells without agents (not trained yet) give an arm with no scores.
std::vector<GridContrast> grid_contrasts(const std::vector<CellSummary>& summaries,
                                         const Study& study, const std::string& key,
                                         const std::string& baseline,
                                         const stats::BootstrapParams& params);

}  // namespace codelevel::report
