// Per-cell score summaries: each finished agent's score (final5, max or last100) and the
// bootstrap CI of their mean.
#pragma once

#include <optional>
#include <vector>

#include "report/study_results.h"
#include "stats/bootstrap.h"
#include "stats/scores.h"

namespace codelevel::report {

// The scores of one cell's agents and their mean's CI.
struct CellSummary {
  const CellResults* cell = nullptr;  // the cell (owned by the StudyResults)
  std::vector<double> scores;         // per agent with a defined score, by replicate
  int no_score = 0;                   // finished agents whose score is undefined (no episode)
  std::optional<stats::MeanCi> ci;    // mean and CI over `scores`; absent if there are none
};

// An agent's score from its stored curve.
double agent_score(const AgentRun& run, stats::Score score);

// Summaries of every cell of `results`, in cell order; each CI uses `params` as given (the same
// seed for every cell).
std::vector<CellSummary> summarize_cells(const StudyResults& results, stats::Score score,
                                         const stats::BootstrapParams& params);

}  // namespace codelevel::report
