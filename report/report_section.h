// The [report] section of a study as a TOML document, parsed once for each of its readers
// (report/report_declaration.h and the declarations it delegates to).
#pragma once

#include <toml++/toml.h>

#include "report/stored_results.h"

namespace codelevel::report {

// The parsed study.report_toml (whose root holds the `report` table); an empty table if the study
// has no [report]. Throws InputError "study <source>: [report] malformed TOML: ..." if it does
// not parse.
toml::table parse_report_section(const Study& study);

}  // namespace codelevel::report
