// The paper does not state which per-agent score its tables use (stats/scores.h), so a study
// that declares the "scores" aggregate shows every cell under each of the suite's three
// definitions (final5, max, last100), computed from the same agents, with its CI and its verdict
// against the paper's value. A difference from the paper that is only a choice of score shows as
// a verdict that changes with the definition.
#pragma once

#include <optional>
#include <vector>

#include "report/cell_summary.h"
#include "report/paper_comparison.h"
#include "report/stored_results.h"
#include "stats/bootstrap.h"
#include "stats/paper_reference.h"
#include "stats/scores.h"

namespace codelevel::report {

// The cells under one score definition.
struct ScoreDefinition {
  stats::Score score = stats::Score::final5;
  std::vector<CellSummary> summaries;                       // per cell, as the report's summaries
  std::vector<std::optional<PaperComparison>> comparisons;  // per cell (absent: no paper cell)
  int compared = 0;                                         // cells with a comparison
  int consistent = 0;                                       // of those, CIs overlap
};

// The definitions in the order the report shows them.
const std::vector<stats::Score>& score_definition_order();

// Every cell of `results` under each definition of score_definition_order(), compared with
// `paper_cells` (per cell, as StudyReport::paper_cells). The CIs use `params` with each cell's
// seed (cell_seed), as the report's main table does.
std::vector<ScoreDefinition> score_definitions(
    const StudyResults& results, const std::vector<std::optional<stats::PaperCell>>& paper_cells,
    const stats::BootstrapParams& params);

}  // namespace codelevel::report
