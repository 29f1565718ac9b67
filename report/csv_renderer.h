// Formats a table of a document (report/document.h) as CSV (RFC 4180 quoting, "\n" line ends):
// the header row, then one line per row. A cell with a typed number is written unrounded (the
// shortest text that reads back to the same double; empty for NaN), any other cell as its words
// without styles. Fields holding a comma, quote or newline are quoted.
#pragma once

#include <string>

#include "report/document.h"

namespace codelevel::report {

// The table as CSV.
std::string render_csv(const doc::Table& table);

// One cell as a CSV field: its number unrounded if it has one, else its plain words, quoted if
// needed.
std::string csv_cell(const doc::Cell& cell);

}  // namespace codelevel::report
