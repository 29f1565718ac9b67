// The deterministic stored rows of a run's first K iterations, typed exactly as SQLite holds them
// (NULL, INTEGER, REAL bits, TEXT): its iterations rows without the seconds_* wall times, its
// diagnostics rows and its episodes rows, as Store::update_run writes them. Two sets of rows are
// compared bit for bit, iteration by iteration. A store need not hold every value: runs brought
// in by `codelevel import` lack the per-iteration losses, entropy, learning rates and TRPO step
// (NULL) and, before their last 100 episodes, every episode that did not reach the time limit
// (reference/results/README.md). Those values are "not stored" and counted, not compared; a
// sweep's own rows are never NULL and start at episode 0.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "results/sqlite.h"
#include "results/store.h"

namespace codelevel::results {

// One stored value.
struct StoredValue {
  int type = SQLITE_NULL;    // SQLITE_NULL, SQLITE_INTEGER, SQLITE_FLOAT or SQLITE_TEXT
  std::int64_t integer = 0;  // for SQLITE_INTEGER
  double real = 0.0;         // for SQLITE_FLOAT
  std::string text;          // for SQLITE_TEXT (and SQLITE_BLOB bytes)
};

// The rows of one table, each starting with its iteration (the episodes' idx follows it).
struct StoredTable {
  std::string name;                            // iterations | diagnostics | episodes
  std::vector<std::string> columns;            // column names, "iteration" first
  std::vector<std::vector<StoredValue>> rows;  // ordered by iteration, then batch / idx
};

// A run's rows of iterations 0 .. K-1.
struct StoredRows {
  StoredTable iterations;
  StoredTable diagnostics;
  StoredTable episodes;
  std::int64_t first_episode_idx = 0;  // start of the contiguous tail of stored idx (0 if none);
                                       // below it only the stored ones are compared
};

// The outcome of comparing stored rows with recomputed ones.
struct RowComparison {
  std::string difference;       // the first difference, "" when every stored value is identical
  std::int64_t compared = 0;    // values compared (all identical when difference is "")
  std::int64_t not_stored = 0;  // recomputed values the store does not hold (not compared)
};

// Reads the rows of `run_id` with iteration < `iterations` from the store.
StoredRows read_stored_rows(const Store& store, const std::string& run_id, int iterations);

// A value as printed in a difference: NULL, a decimal integer, a hex float ("0x1.8p+3") or a
// quoted text.
std::string format_stored_value(const StoredValue& v);

// Compares `stored` with `recomputed` over iterations 0 .. `iterations`-1, iteration by iteration
// (its iterations row, then its diagnostics rows, then its episodes); the first difference reads
// e.g. "iteration 1: iterations.mean_return stored 0x1.8p+3, recomputed 0x1.9p+3".
RowComparison compare_stored_rows(const StoredRows& stored, const StoredRows& recomputed,
                                  int iterations);

}  // namespace codelevel::results
