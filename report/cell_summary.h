// Per-cell score summaries: each finished agent's score (final5, max or last100), their mean,
// and -- with at least 2 agents -- the bootstrap CI of the mean, drawn from the cell's own stream
// (cell_seed). A cell with a run holding a non-finite metric is excluded: it has no mean and no
// CI, and names the run.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "report/non_finite_metric.h"
#include "report/stored_results.h"
#include "stats/bootstrap.h"
#include "stats/scores.h"

namespace codelevel::report {

// The fewest agents a cell needs for a CI (and so for any comparison or claim).
inline constexpr std::size_t kMinAgentsForCi = 2;

// The scores of one cell's agents and their mean's CI.
struct CellSummary {
  const CellResults* cell = nullptr;  // the cell (owned by the StudyResults)
  std::vector<double> scores;         // per agent with a defined score, by replicate
  int no_score = 0;                   // finished agents whose score is undefined (no episode)
  // The run of each entry of `scores`.
  std::vector<const AgentRun*> score_runs;
  // Why the cell is left out: every run with a non-finite metric (report/non_finite_metric.h),
  // else absent.
  std::optional<CellExclusion> excluded;
  std::optional<double> mean;       // mean of `scores`; absent if none or excluded
  std::optional<stats::MeanCi> ci;  // mean and CI; only with >= kMinAgentsForCi scores
  std::uint64_t seed = 0;           // the cell's bootstrap seed (cell_seed)
};

// An agent's score from its stored curve.
double agent_score(const AgentRun& run, stats::Score score);

// The bootstrap seed of the statistic `name` (a cell string, or e.g. "aai-acli/Hopper-v2"):
// derive_seed(report_seed, name), so every cell and metric draws from its own stream.
std::uint64_t cell_seed(std::uint64_t report_seed, const std::string& name);

// Summaries of every cell of `results`, in cell order; each CI uses `params` with the seed
// replaced by cell_seed(params.seed, cell name).
std::vector<CellSummary> summarize_cells(const StudyResults& results, stats::Score score,
                                         const stats::BootstrapParams& params);

}  // namespace codelevel::report
