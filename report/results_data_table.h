// The report's results as one data table (report/document.h) for CSV: one row per cell, per
// AAI/ACLI value and per aggregate across tasks, every number a typed cell that the CSV
// renderer (report/csv_renderer.h) writes unrounded. `codelevel report --format csv` prints it.
#pragma once

#include "report/document.h"
#include "report/study_report.h"

namespace codelevel::report {

// The results table: columns kind, study, reduced, cell, algo, env, grid, score, agents,
// failed, unfinished, no_score, mean, ci_lo, ci_hi, ci_method, confidence, resamples, seed,
// paper_mean, paper_ci_lo, paper_ci_hi, paper_recomputed, verdict, verdict_reason, diff,
// rel_diff, tolerance, check, check_reason, min_detectable_diff, power_at_tolerance, check_p,
// check_adjusted_p. Scores, differences and detectable differences are in score units; rel_diff
// and tolerance are fractions of the paper's (reference's) mean; confidence a fraction.
doc::Table results_data_table(const StudyReport& report);

}  // namespace codelevel::report
