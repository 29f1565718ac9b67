// Comparing a cell with the paper's printed value: do the 95% CIs overlap, and if not, is ours
// higher or lower; the difference; and whether the cell is within the study's --check tolerance
// (it fails when |ours - paper| > relative * |paper| AND the CIs do not overlap).
#pragma once

#include <optional>
#include <string>

#include "stats/bootstrap.h"
#include "stats/paper_reference.h"

namespace codelevel::report {

// How our CI relates to the paper's.
enum class Verdict {
  overlap,  // the CIs overlap (consistent)
  higher,   // ours entirely above the paper's CI
  lower,    // ours entirely below the paper's CI
};

// The verdict's text ("CIs overlap", "ours higher", "ours lower").
std::string verdict_text(Verdict v);

// The verdict's id for CSV ("overlap", "higher", "lower").
std::string verdict_id(Verdict v);

// One cell against the paper.
struct PaperComparison {
  stats::PaperCell paper;  // the printed cell
  Verdict verdict = Verdict::overlap;
  double diff = 0.0;                     // ours - paper (mean), score units
  double rel_diff = 0.0;                 // diff / |paper mean|
  std::optional<bool> within_tolerance;  // absent if the study sets no tolerance
};

// Compares our mean CI with a printed cell. A printed cell without a CI counts as the point
// [mean, mean].
PaperComparison compare_with_paper(double mean, double lo, double hi, const stats::PaperCell& paper,
                                   std::optional<double> relative_tolerance);

}  // namespace codelevel::report
