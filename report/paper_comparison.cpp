#include "report/paper_comparison.h"

#include <cmath>

#include "report/text_format.h"

namespace codelevel::report {

std::string verdict_text(Verdict v) {
  switch (v) {
    case Verdict::overlap:
      return "CIs overlap";
    case Verdict::higher:
      return "ours higher";
    case Verdict::lower:
      return "ours lower";
    case Verdict::not_resolved:
      return "not resolved";
  }
  return "";
}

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
                                      const std::string& reason) {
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
    return unresolved_comparison(mean, paper, "a non-finite value");
  }
  PaperComparison c = unresolved_comparison(mean, paper, "");
  if (lo > phi) {
    c.verdict = Verdict::higher;
  } else if (hi < plo) {
    c.verdict = Verdict::lower;
  } else {
    c.verdict = Verdict::overlap;
  }
  return c;
}

std::string comparison_text(const PaperComparison& c) {
  std::string s = verdict_text(c.verdict) + (c.reason.empty() ? "" : " (" + c.reason + ")");
  if (std::isfinite(c.diff)) {
    s += ", " + fmt_signed_int(c.diff) + " (" + fmt_percent(c.rel_diff) + ")";
  }
  return s;
}

std::string paper_cell_text(const stats::PaperCell& paper) {
  if (paper.ci_lo && paper.ci_hi) return fmt_mean_ci(paper.mean, *paper.ci_lo, *paper.ci_hi);
  return fmt_int(paper.mean);
}

std::string paper_metric_text(std::optional<double> printed, bool misprinted,
                              std::optional<double> recomputed) {
  if (!printed) return "-";
  std::string s = fmt_int(*printed);
  if (misprinted && recomputed) s += " (recomputed " + fmt_int(*recomputed) + ")";
  return s;
}

std::optional<PaperComparison> compare_cell_with_paper(const CellSummary& cell,
                                                       const stats::PaperCell& paper) {
  if (cell.ci) return compare_with_paper(cell.ci->mean, cell.ci->lo, cell.ci->hi, paper);
  if (cell.excluded) return unresolved_comparison(NAN, paper, "excluded: a diverged run");
  if (cell.mean) return unresolved_comparison(*cell.mean, paper, "fewer than 2 agents");
  return std::nullopt;
}

}  // namespace codelevel::report
