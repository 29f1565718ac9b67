// Opening a store for reading only, wherever it lies. SQLite needs the WAL index (<store>-shm) to
// read a WAL-mode database; in a read-only directory it cannot create it ("attempt to write a
// readonly database"). A store with no pending WAL content is then opened as immutable (nothing
// can be writing it: a writer needs the directory), so status, report and merge read stores on
// read-only media, archives and other users' directories.
#pragma once

#include <sqlite3.h>

#include <string>

#include "harness/sqlite.h"

namespace codelevel::harness {

// Opens `path` read-only and checks that its schema can be read; throws StoreError naming the
// store if it cannot (including a read-only directory whose <store>-wal holds commits not yet in
// the main file). The caller owns the handle (sqlite3_close_v2).
sqlite3* open_read_only_handle(const std::string& path);

// open_read_only_handle wrapped in a Db.
Db open_read_only(const std::string& path);

}  // namespace codelevel::harness
