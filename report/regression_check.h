// `report --check` as a powered regression check of every cell against a reference: the paper's
// published mean and CI, or the same cell of a reference store (per-agent scores on both sides).
//
// Per cell, Welch's comparison of our mean with the reference's (stats/power.h) at level
// alpha = 1 - confidence, with the tolerance delta = relative tolerance x |reference mean| as the
// minimum effect to detect:
//   - REGRESSION   the (1 - alpha) CI of the difference excludes 0 and does not lie inside
//                  (-delta, delta): a difference is detected and not shown to be within the
//                  tolerance. Also: a cell of ours with a diverged run (non-finite metric), or
//                  whose runs all failed.
//   - consistent   not a regression, and the smallest difference these agents detect with 80%
//                  power is <= delta. Then a true difference of delta is flagged with
//                  probability >= 80%: the rule flags |diff| > max(c se, delta - c se), which a
//                  difference of delta exceeds with probability >= min(power(delta), 1 - alpha/2).
//   - INCONCLUSIVE not a regression, but underpowered (smallest detectable difference > delta),
//                  or not comparable: fewer than 2 agents, no reference cell, no finished agent,
//                  a different configuration, or a protocol difference (budget).
// The cells of one check are one family of tests (default, FamilyWise::holm): "a difference is
// detected" means the Holm-adjusted p of the cell (over the m cells with both arms) is < alpha,
// so that the chance of any false REGRESSION in the check stays <= alpha however many cells it
// has; the power a cell needs to be consistent is then required at the Bonferroni level alpha/m
// (a lower bound on its power under Holm), and the tolerance is still judged by the cell's own
// (1 - alpha) CI. FamilyWise::none tests every cell alone at alpha (the per-cell rule above).
// The paper arm: se = CI width / (2 z_{0.975}), df = the stated agent count - 1 (">= 80": 79).
// Exit status of the check: 1 if any cell is a regression, else 4 if any is inconclusive, else 0.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/cell_summary.h"
#include "report/stored_results.h"
#include "stats/paper_reference.h"
#include "stats/power.h"

namespace codelevel::report {

// How the cells of one check are tested together.
enum class FamilyWise {
  none,  // every cell alone at level alpha
  holm,  // Holm's step-down over the cells with both arms, family-wise level alpha
};

// The mode's id ("none", "holm").
std::string family_wise_id(FamilyWise f);

// The mode named `id`; throws codelevel::InputError naming it if unknown.
FamilyWise parse_family_wise(const std::string& id);

// Outcome of checking one cell against one reference.
enum class CheckOutcome { consistent, regression, inconclusive };

// The outcome's text ("consistent", "REGRESSION", "INCONCLUSIVE").
std::string check_outcome_text(CheckOutcome o);

// The outcome's id for CSV ("consistent", "regression", "inconclusive").
std::string check_outcome_id(CheckOutcome o);

// One cell checked against one reference.
struct CellCheck {
  std::string cell;  // cell string
  CheckOutcome outcome = CheckOutcome::inconclusive;
  std::string reason;                     // why, one phrase ("fewer than 2 agents", ...)
  std::optional<stats::WelchPower> test;  // the comparison, when both arms exist
  double ours_mean = 0.0;                 // our mean, score units (NaN if none)
  double reference_mean = 0.0;            // the reference's mean, score units (NaN if none)
  double tolerance = 0.0;                 // delta, score units (NaN if no reference mean)
  double power_at_tolerance = 0.0;        // power at delta, at the decision's power level
                                          // (alpha, or alpha/m under Holm; NaN if no test)
  double adjusted_p = 0.0;          // Holm-adjusted p over the check's family (the test's own p
                                    // without family-wise control; NaN if no test)
  double min_detectable = 0.0;      // smallest difference detected with 80% power at the decision's
                                    // power level, score units (NaN if no test)
  double ours_sd = 0.0;             // sd of our agents' scores, score units (NaN if no test)
  stats::ArmSummary reference_arm;  // the reference's arm (when there is a test)
  // Inconclusive for want of power: how many agents of ours, at our spread, would detect the
  // tolerance at the decision's power level against this reference arm (0: no number would, the
  // reference's own standard error is too large; -1: not computed).
  int agents_needed = -1;
};

// Every cell of a study checked against one reference.
struct RegressionCheck {
  std::string reference;                      // "the paper (<source>)" or "reference store <path>"
  std::string reference_short;                // "paper" or "reference", in per-cell lines
  double relative_tolerance = 0.0;            // the study's [tolerance] relative
  double alpha = 0.05;                        // test level, 1 - confidence
  double power = 0.8;                         // required power at the tolerance
  FamilyWise family_wise = FamilyWise::holm;  // how the cells are tested together
  int family = 0;                             // m: cells with both arms, tested together
  double power_alpha = 0.05;  // level the required power holds at: alpha, or alpha/m
  std::vector<std::string> protocol_differences;  // make every cell not comparable
  std::vector<std::string> protocol_notes;        // named differences that do not block
  std::vector<CellCheck> cells;                   // one per cell of ours, in cell order

  // Cells with outcome `o`.
  int count(CheckOutcome o) const;
};

// The outcome of a cell with both arms tested alone: regression, consistent or inconclusive
// (underpowered).
CheckOutcome classify(const stats::WelchPower& test, double tolerance);

// The outcome of a cell with both arms in a family: a regression if `detected` and the test's CI
// is not inside (-tolerance, tolerance); else consistent if `min_detectable` <= tolerance, else
// inconclusive.
CheckOutcome classify(const stats::WelchPower& test, double tolerance, bool detected,
                      double min_detectable);

// Checks every cell of `ours` (the summaries of `study`) against the paper table; paper_cells[i]
// is the paper's value of ours[i] (absent: not in the paper, StudyReport::paper_cells).
RegressionCheck check_against_paper(const std::vector<CellSummary>& ours,
                                    const std::vector<std::optional<stats::PaperCell>>& paper_cells,
                                    const Study& study, const stats::PaperTable& paper,
                                    double relative_tolerance, double alpha,
                                    FamilyWise family_wise = FamilyWise::holm);

// Checks every cell of `ours` against the same cell (same algo, env and grid values) of a reference
// store's summaries `reference` of `reference_study`; `label` names the store.
RegressionCheck check_against_reference(const std::vector<CellSummary>& ours, const Study& study,
                                        const std::vector<CellSummary>& reference,
                                        const Study& reference_study, const std::string& label,
                                        double relative_tolerance, double alpha,
                                        FamilyWise family_wise = FamilyWise::holm);

// Exit status of a set of checks: 1 if any regression, else 4 if anything inconclusive, else 0.
int check_exit_status(const std::vector<const RegressionCheck*>& checks);

}  // namespace codelevel::report
