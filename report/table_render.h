// The report's tables as text: Markdown (the full report text), LaTeX in the paper's booktabs
// style, and CSV with every number at full precision; plus the --check verdict.
#pragma once

#include <string>

#include "report/study_report.h"

namespace codelevel::report {

// The Markdown report: labels, the results table with the paper's value and a verdict beside
// each cell, AAI/ACLI rows, the agreement summary, the paper's claims, notes, missing cells.
std::string render_markdown(const StudyReport& report);

// LaTeX: the results table laid out as the paper's (booktabs), then the comparison with the
// paper. Needs \usepackage{booktabs}.
std::string render_latex(const StudyReport& report);

// CSV, one row per cell and per AAI/ACLI value, every number unrounded.
std::string render_csv(const StudyReport& report);

// The --check outcome as lines of text ("check: OK ..." or one line per failing cell).
std::string render_check(const StudyReport& report);

// The missing cells as "cell: reason" lines (empty if none).
std::string render_missing(const StudyReport& report);

}  // namespace codelevel::report
