// The "Trust regions (paper Figure 2)" section of a report (report/trust_region_claims.h): its
// text, table columns and rows and claim lines, shared by the Markdown and HTML renderers.
#pragma once

#include <string>
#include <vector>

#include "report/study_report.h"

namespace codelevel::report {

// The paragraph above the table (definitions, bounds, what the columns mean).
std::string trust_region_intro(const StudyReport& report);

// The table's column headers.
const std::vector<std::string>& trust_region_columns();

// One row of texts per trust_region_columns() for each cell and batch, in report order.
std::vector<std::vector<std::string>> trust_region_rows(const StudyReport& report);

// One line per claim: "<claim> on <env>: **<verdict>**: <detail>" (bold markers in Markdown only).
std::vector<std::string> trust_region_claim_lines(const StudyReport& report, bool markdown);

// The section in Markdown, or "" if the report has no trust-region summary.
std::string render_trust_region_markdown(const StudyReport& report);

}  // namespace codelevel::report
