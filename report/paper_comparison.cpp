#include "report/paper_comparison.h"

#include <cmath>

namespace codelevel::report {

std::string verdict_text(Verdict v) {
  switch (v) {
    case Verdict::overlap:
      return "CIs overlap";
    case Verdict::higher:
      return "ours higher";
    case Verdict::lower:
      return "ours lower";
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
  }
  return "";
}

PaperComparison compare_with_paper(double mean, double lo, double hi, const stats::PaperCell& paper,
                                   std::optional<double> relative_tolerance) {
  PaperComparison c;
  c.paper = paper;
  const double plo = paper.ci_lo.value_or(paper.mean);
  const double phi = paper.ci_hi.value_or(paper.mean);
  if (lo > phi) {
    c.verdict = Verdict::higher;
  } else if (hi < plo) {
    c.verdict = Verdict::lower;
  } else {
    c.verdict = Verdict::overlap;
  }
  c.diff = mean - paper.mean;
  c.rel_diff = paper.mean != 0.0 ? c.diff / std::abs(paper.mean) : NAN;
  if (relative_tolerance) {
    const bool too_far = std::abs(c.diff) > *relative_tolerance * std::abs(paper.mean);
    c.within_tolerance = !(too_far && c.verdict != Verdict::overlap);
  }
  return c;
}

}  // namespace codelevel::report
