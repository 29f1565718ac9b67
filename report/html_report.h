// The self-contained HTML report: labels, tables with the paper comparison, the paper's claims,
// missing cells, notes, the figures inlined as SVG, and the configuration and code version of
// every cell. No external resources.
#pragma once

#include <string>

#include "report/figures.h"
#include "report/study_report.h"

namespace codelevel::report {

// The report as one HTML page; `figures` may be null (no figures section).
std::string render_html(const StudyReport& report, const FigureSet* figures);

}  // namespace codelevel::report
