// The "Spread between agents" section of a report (report/score_spread.h): its text, table
// columns and rows, shared by the Markdown and HTML renderers.
#pragma once

#include <string>
#include <vector>

#include "report/document.h"
#include "report/study_report.h"

namespace codelevel::report {

// The lines above the table: the paper's bound, then what each verdict means.
std::vector<std::string> score_spread_intro(const StudyReport& report);

// The table's column headers.
std::vector<std::string> score_spread_columns(const StudyReport& report);

// One row of texts per score_spread_columns() entry for each cell with a spread, in cell order.
std::vector<std::vector<std::string>> score_spread_rows(const StudyReport& report);

// The line under the table: per definition, the cells whose sd lies above / below the paper's
// bound, and the range of agents the paper's CIs would need at our sd ("" without cells).
std::string score_spread_counts(const StudyReport& report);

// The section, or nothing without spreads.
std::vector<doc::Block> score_spread_section(const StudyReport& report);

}  // namespace codelevel::report
