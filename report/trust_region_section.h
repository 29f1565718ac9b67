// The "Trust regions (paper Figure 2)" section of a report (report/trust_region_claims.h): its
// text, table columns and rows and claim lines, shared by the Markdown and HTML renderers.
#pragma once

#include <string>
#include <vector>

#include "report/document.h"
#include "report/study_report.h"

namespace codelevel::report {

// The lines above the table: a lead paragraph, then one line per measure or column.
std::vector<std::string> trust_region_intro(const StudyReport& report);

// The table's column headers.
const std::vector<std::string>& trust_region_columns();

// One row of texts per trust_region_columns() for each cell and batch, in report order.
std::vector<std::vector<std::string>> trust_region_rows(const StudyReport& report);

// The section, or nothing without a trust-region summary.
std::vector<doc::Block> trust_region_section(const StudyReport& report);

}  // namespace codelevel::report
