// The "Standing still" section of a report (report/standing_agents.h): its text, table columns and
// rows, shared by the Markdown and HTML renderers.
#pragma once

#include <string>
#include <vector>

#include "report/document.h"
#include "report/study_report.h"

namespace codelevel::report {

// The lines above the table: a lead paragraph, then one line per measure or column.
std::vector<std::string> standing_intro(const StudyReport& report);

// The table's column headers (the fraction's CI at the report's confidence).
std::vector<std::string> standing_columns(const StudyReport& report);

// One row of texts per standing_columns() for each analysed cell, in report order.
std::vector<std::vector<std::string>> standing_rows(const StudyReport& report);

// The section, or nothing if the study declares no standing.
std::vector<doc::Block> standing_section(const StudyReport& report);

}  // namespace codelevel::report
