// The store's format tag and the older format it still reads. Format 3 added runs.cpu_seconds
// (the training thread's CPU time); a format-2 store is upgraded in place (one ALTER TABLE, its
// runs keep cpu_seconds NULL: not measured) when opened for writing, and read as if it had the
// column (NULL) when opened read-only.
#pragma once

#include <string>

#include "results/sqlite.h"

namespace codelevel::results {

// meta.format of every store this code writes.
inline constexpr const char* kStoreFormat = "codelevel-store-3";

// The previous format, still read (and upgraded when written): runs without cpu_seconds.
inline constexpr const char* kStoreFormat2 = "codelevel-store-2";

// True if this code reads stores of meta.format `format`.
bool readable_store_format(const std::string& format);

// Makes an open store of meta.format `format` look like the current format: a writable format-2
// store is upgraded (ALTER TABLE, meta.format updated, one transaction); a read-only one gets a
// connection-local view `runs` with cpu_seconds NULL (temp objects shadow the file's tables).
void adapt_store_format(const Db& db, const std::string& format, bool writable);

}  // namespace codelevel::results
