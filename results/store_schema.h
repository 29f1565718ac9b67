// The result-store schema (results/schema.sql, compiled in at build time) and its format tag.
#pragma once

namespace codelevel::results {

// meta.format of every store this code writes.
inline constexpr const char* kStoreFormat = "codelevel-store-2";

// The text of results/schema.sql as of the build.
const char* store_schema_sql();

}  // namespace codelevel::results
