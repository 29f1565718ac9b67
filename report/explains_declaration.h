// Which paper-table cell a targeted study explains, as its [report] declares it
// (reference/studies/README.md, "Report"):
//   [report]
//   explains = { study = "table2", cell = "trpo/Walker2d-v2", candidate = "the terminal push" }
// The report of the explained study links it (report/explained_differences.h).
#pragma once

#include <optional>
#include <string>

#include "report/stored_results.h"

namespace codelevel::report {

// The cell a study explains and the candidate cause it tests.
struct ExplainsDeclaration {
  std::string study;      // the study with the paper table, e.g. "table2"
  std::string cell;       // its cell, "<algo>/<env>" (cell_string of a grid-free cell)
  std::string candidate;  // the candidate cause this study tests, as the report prints it
};

// The `explains` entry of `study`'s [report] (absent if it has none); throws InputError naming
// study.source and the key for a non-table, an unknown or missing key, a non-string or empty
// value, a cell that is not "<algo>/<env>", or a study that names itself.
std::optional<ExplainsDeclaration> explains_declaration(const Study& study);

}  // namespace codelevel::report
