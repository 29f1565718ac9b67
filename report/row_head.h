// The first columns of a table with one row per results-table row (report/study_report.h
// TableRow): the row's label, or, for a study with a grid, its algorithm and one column per grid
// key, so that a grid point reads as values rather than "key=value" labels.
#pragma once

#include <string>
#include <vector>

#include "report/study_report.h"

namespace codelevel::report {

// The grid keys of `r`'s rows, in order of first appearance; none for a study without a grid or
// with a design (whose rows name their design point in the label).
std::vector<std::string> row_grid_keys(const StudyReport& r);

// The headers of the first columns: row_header_label's, or "Step" and each of `keys`.
std::vector<std::string> row_head_columns(const StudyReport& r,
                                          const std::vector<std::string>& keys);

// A row's first cells: its label, or its algorithm and its value of each of `keys` ("-" where
// the row has none).
std::vector<std::string> row_head_texts(const TableRow& row, const std::vector<std::string>& keys);

}  // namespace codelevel::report
