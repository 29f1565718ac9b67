// The report's tables as text: Markdown (the full report text), LaTeX in the paper's booktabs
// style, and CSV with every number at full precision; plus the --check verdict.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/document.h"
#include "report/figures.h"
#include "report/study_report.h"
#include "report/vocabulary.h"

namespace codelevel::report {

// The Markdown report: labels, the results table with the paper's value and a verdict beside
// each cell, AAI/ACLI rows, the agreement summary, the paper's claims, the aggregates across
// tasks, the regression checks, missing and excluded cells, notes, and -- if `figures` is given
// -- the figures as images linked from figures/<id>.svg.
std::string render_markdown(const StudyReport& report, const FigureSet* figures = nullptr);

// LaTeX: the results table laid out as the paper's (booktabs), then the comparison with the
// paper. Needs \usepackage{booktabs}.
std::string render_latex(const StudyReport& report);

// CSV, one row per cell, per AAI/ACLI value and per aggregate, every number unrounded: the
// results data table (report/results_data_table.h) by the CSV renderer (report/csv_renderer.h).
std::string render_csv(const StudyReport& report);

// The --check outcome as text: per reference its tolerance, protocol differences and one line
// per cell (outcome, reason, difference with its CI, smallest detectable difference, power),
// then "check: OK|REGRESSION|INCONCLUSIVE, ..." (exit status 0, 1, 4 or 5; check_exit_status).
std::string render_check(const StudyReport& report);

// A check item as one line: the statement, then each fact after "; ".
std::string check_item_line(const CheckItem& item);

// The header lines of a check (check_header_items, one line each).
std::vector<std::string> check_header_lines(const RegressionCheck& c);

// One cell of a check as one line.
std::string check_cell_line(const RegressionCheck& check, const CellCheck& c);

// The check's line for all its cells together (its omnibus), or "" if it has none.
std::string check_omnibus_line(const RegressionCheck& c);

}  // namespace codelevel::report
