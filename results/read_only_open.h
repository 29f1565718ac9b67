// Opening a store for reading only, wherever it lies. SQLite needs the WAL index (<store>-shm) to
// read a WAL-mode database; in a read-only directory it cannot create it ("attempt to write a
// readonly database"). A store with no pending WAL content is then opened as immutable (nothing
// can be writing it: a writer needs the directory), so status, report and merge read stores on
// read-only media, archives and other users' directories.
#pragma once

#include <sqlite3.h>

#include <string>

#include "results/sqlite.h"

namespace codelevel::results {

// Opens `path` read-only, as immutable when its directory does not let SQLite create the WAL
// index; throws StoreError naming the store if SQLite cannot open it, or cannot read it from a
// read-only directory (e.g. its <store>-wal holds commits not yet in the main file). Other errors
// (not a database, ...) surface at the caller's first query. The caller owns the handle
// (sqlite3_close_v2).
sqlite3* open_read_only_handle(const std::string& path);

// open_read_only_handle wrapped in a Db.
Db open_read_only(const std::string& path);

}  // namespace codelevel::results
