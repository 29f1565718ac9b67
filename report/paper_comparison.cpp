#include "report/paper_comparison.h"

#include <cmath>

namespace codelevel::report {

std::string verdict_id(Verdict v) {
  switch (v) {
    case Verdict::overlap:
      return "overlap";
    case Verdict::higher:
      return "higher";
    case Verdict::lower:
      return "lower";
    case Verdict::not_resolved:
      return "unresolved";
  }
  return "";
}

PaperComparison unresolved_comparison(double mean, const stats::PaperCell& paper,
                                      UnresolvedReason reason) {
  PaperComparison c;
  c.paper = paper;
  c.verdict = Verdict::not_resolved;
  c.reason = reason;
  c.diff = mean - paper.mean;
  c.rel_diff = paper.mean != 0.0 ? c.diff / std::abs(paper.mean) : NAN;
  return c;
}

PaperComparison compare_with_paper(double mean, double lo, double hi,
                                   const stats::PaperCell& paper) {
  const double plo = paper.ci_lo.value_or(paper.mean);
  const double phi = paper.ci_hi.value_or(paper.mean);
  if (!std::isfinite(mean) || !std::isfinite(lo) || !std::isfinite(hi) || !std::isfinite(plo) ||
      !std::isfinite(phi)) {
    return unresolved_comparison(mean, paper, UnresolvedReason::non_finite);
  }
  PaperComparison c = unresolved_comparison(mean, paper, UnresolvedReason::none);
  if (lo > phi) {
    c.verdict = Verdict::higher;
  } else if (hi < plo) {
    c.verdict = Verdict::lower;
  } else {
    c.verdict = Verdict::overlap;
  }
  return c;
}

std::optional<PaperComparison> compare_cell_with_paper(const CellSummary& cell,
                                                       const stats::PaperCell& paper) {
  if (cell.ci) return compare_with_paper(cell.ci->mean, cell.ci->lo, cell.ci->hi, paper);
  if (cell.excluded) return unresolved_comparison(NAN, paper, UnresolvedReason::excluded);
  if (cell.mean) return unresolved_comparison(*cell.mean, paper, UnresolvedReason::few_agents);
  return std::nullopt;
}

}  // namespace codelevel::report
