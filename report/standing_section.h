// The "Standing still" section of a report (report/standing_agents.h), in Markdown.
#pragma once

#include <string>

#include "report/study_report.h"

namespace codelevel::report {

// The section, or "" if the report has no standing analysis.
std::string render_standing_markdown(const StudyReport& report);

}  // namespace codelevel::report
