// The "Other implementations' published numbers" section of a report
// (report/published_comparison.h): its text, table columns and rows, and the sources' citations,
// shared by the Markdown and HTML renderers.
#pragma once

#include <string>
#include <vector>

#include "report/document.h"
#include "report/study_report.h"

namespace codelevel::report {

// The lines above the table: a lead, then one per rule.
std::vector<std::string> published_intro(const StudyReport& report);

// The table's column headers.
std::vector<std::string> published_columns();

// One row of texts per column for each published number beside our cell, in report order.
std::vector<std::vector<std::string>> published_rows_text(const StudyReport& report);

// The line under the table: how many published means lie in, above and below our CIs.
std::string published_counts(const StudyReport& report);

// One line per declared source: "id: implementation; citation".
std::vector<std::string> published_citations(const StudyReport& report);

// The section, or nothing if the study declares no published numbers.
std::vector<doc::Block> published_section(const StudyReport& report);

}  // namespace codelevel::report
