// The result-store schema (harness/schema.sql, compiled in at build time) and its format tag.
#pragma once

namespace codelevel::harness {

// meta.format of every store this code writes.
inline constexpr const char* kStoreFormat = "codelevel-store-2";

// The text of harness/schema.sql as of the build.
const char* store_schema_sql();

}  // namespace codelevel::harness
