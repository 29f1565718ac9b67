// Other implementations' published numbers beside our agents (a study's [report] published,
// stats/published_numbers.h): for every cell a declared source reports, its mean and sd over its
// seeds and our cell under the score definition nearest to its metric, computed from the same
// agents as the report's table. Their protocols differ from ours and the paper's (task versions,
// seeds, evaluation, code), so a row is context: it says where their mean falls against our CI
// and draws no verdict.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "report/cell_summary.h"
#include "report/stored_results.h"
#include "stats/bootstrap.h"
#include "stats/published_numbers.h"

namespace codelevel::report {

// Where a published mean lies against our CI.
enum class PublishedPlace { inside, above, below, no_ci };

// One published number beside our cell.
struct PublishedRow {
  std::size_t source = 0;                        // index into the declaration's published sources
  std::string algo;                              // our preset
  std::string env;                               // our env id
  stats::PublishedValue theirs;                  // their mean and sd over seeds (episode return)
  CellSummary ours;                              // our cell under the source's score definition
  PublishedPlace place = PublishedPlace::no_ci;  // their mean against our CI
};

// The rows of `sources` (declared order, then the source's presets and envs in the study's
// order) for the cells of `results` without grid values; a cell without agents is left out.
// CIs use `params` with each cell's seed (cell_seed), as the report's table does.
std::vector<PublishedRow> published_rows(const StudyResults& results,
                                         const std::vector<stats::PublishedSource>& sources,
                                         const stats::BootstrapParams& params);

}  // namespace codelevel::report
