// What a file must hold to be read or written as a codelevel store, beyond its meta.format: a
// store handed over by a stranger is input. It may hold no trigger (a trigger is code that runs on
// our writes) and no view (a view named like one of our tables would stand in for it); our tables
// are plain ones (not virtual, not WITHOUT ROWID) with no column that results/schema.sql does not
// define (merge copies a source's columns by name into its SQL). Extra tables and indexes are left
// alone: nothing reads or copies them.
#pragma once

#include <string>

#include "results/sqlite.h"

namespace codelevel::results {

// "" if the schema of `db` (a store at `path`) has the shape above, else the first problem, e.g.
// "has a trigger 'evil' (a codelevel store has none; it would run on every write)".
std::string store_shape_problem(const Db& db);

}  // namespace codelevel::results
