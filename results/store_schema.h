// The result-store schema (results/schema.sql, compiled in at build time) and its format tag.
#pragma once

#include "results/store_format.h"

namespace codelevel::results {

// The text of results/schema.sql as of the build.
const char* store_schema_sql();

}  // namespace codelevel::results
