// The section of a report that compares two levels of a grid axis cell by cell
// ([report] contrast, report/grid_contrast.h): its intro, table columns and rows, shared by the
// Markdown and HTML renderers.
#pragma once

#include <string>
#include <vector>

#include "report/contrast_family.h"
#include "report/document.h"
#include "report/grid_contrast.h"

namespace codelevel::report {

// The section's heading: "<key> = <other> against <baseline>".
std::string grid_contrast_heading(const std::string& key, const std::string& baseline,
                                  const std::vector<GridContrast>& contrasts);

// The lines above the table: what is compared, then one per statistic (its interval and test)
// and the power.
std::vector<std::string> grid_contrast_intro(const std::string& baseline, double confidence);

// The table's column headers.
std::vector<std::string> grid_contrast_columns(const std::string& baseline);

// One row of texts per compared contrast (both arms with 2 agents at least).
std::vector<std::vector<std::string>> grid_contrast_rows(
    const std::vector<GridContrast>& contrasts);

// The section, or nothing without contrasts: the table of compared cells, a line naming those
// not compared; with the registered verdicts (a paragraph and a list, one item per tested cell
// and one per task of untested cells) when the contrasts carry a registered test, then each of
// `families` (report/contrast_family.h) as a paragraph and a list, one item per test.
std::vector<doc::Block> grid_contrast_section(const std::string& key, const std::string& baseline,
                                              const std::vector<GridContrast>& contrasts,
                                              double confidence,
                                              const std::vector<ContrastFamily>& families = {});

}  // namespace codelevel::report
