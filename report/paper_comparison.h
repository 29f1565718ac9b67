// Comparing a cell with the paper's printed value: do the 95% CIs overlap, and if not, is ours
// higher or lower; or is the comparison not resolved (fewer than 2 agents, or a non-finite
// value), with the reason; and the difference. The powered --check verdict is in
// report/regression_check.h.
#pragma once

#include <optional>
#include <string>

#include "report/cell_summary.h"
#include "stats/bootstrap.h"
#include "stats/paper_reference.h"

namespace codelevel::report {

// How our CI relates to the paper's.
enum class Verdict {
  overlap,       // the CIs overlap (consistent)
  higher,        // ours entirely above the paper's CI
  lower,         // ours entirely below the paper's CI
  not_resolved,  // no CI to compare (reason in PaperComparison::reason)
};

// Why a comparison is not resolved.
enum class UnresolvedReason {
  none,        // resolved (or a verdict other than not_resolved)
  non_finite,  // a non-finite mean or CI end
  excluded,    // the cell is excluded (a diverged run)
  few_agents,  // fewer than 2 agents: a mean but no CI
};

// The verdict's id for CSV and HTML classes ("overlap", "higher", "lower", "unresolved").
std::string verdict_id(Verdict v);

// One cell against the paper.
struct PaperComparison {
  stats::PaperCell paper;  // the printed cell
  Verdict verdict = Verdict::not_resolved;
  UnresolvedReason reason = UnresolvedReason::none;  // why not resolved
  double diff = 0.0;      // ours - paper (mean), score units; NaN if we have no mean
  double rel_diff = 0.0;  // diff / |paper mean|
};

// Compares our mean CI with a printed cell. A printed cell without a CI counts as the point
// [mean, mean]. Any non-finite mean or CI end gives not_resolved (UnresolvedReason::non_finite).
PaperComparison compare_with_paper(double mean, double lo, double hi,
                                   const stats::PaperCell& paper);

// A cell with a mean but no CI (fewer than 2 agents): not_resolved with `reason`, and the
// difference of the means.
PaperComparison unresolved_comparison(double mean, const stats::PaperCell& paper,
                                      UnresolvedReason reason);

// A cell summary against the paper's cell: compare_with_paper on its CI, else not resolved
// (UnresolvedReason::excluded, few_agents); absent if the cell has neither a mean nor an
// exclusion.
std::optional<PaperComparison> compare_cell_with_paper(const CellSummary& cell,
                                                       const stats::PaperCell& paper);

}  // namespace codelevel::report
