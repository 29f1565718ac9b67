// The result store: one SQLite file (WAL mode) with the schema of results/schema.sql. Opening
// validates the file read-only first (exists, is SQLite, meta.format is ours) and throws
// InputError otherwise, so a foreign or unreadable file is never written. All methods are
// thread-safe (one connection, serialized by a mutex); every write is one transaction. The
// connection stays inside the results layer (results/store_connection.h); everything else reads
// and writes through the functions of results/.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "results/run_identity.h"
#include "results/sqlite.h"
#include "results/study.h"

namespace codelevel::results {

// The stored state of one run.
struct StoredRun {
  std::string status;                     // pending | running | finished | failed
  std::string owner_study;                // the study that first registered it (runs.study)
  int iterations_done = 0;                // iterations whose metrics are stored
  double seconds = 0.0;                   // training wall time so far [s]
  std::optional<double> cpu_seconds;      // training thread CPU time so far [s]; none: not measured
  std::optional<std::string> checkpoint;  // Trainer::checkpoint() at iterations_done
};

// One transactional update of a run (results/run_update.h: rows of the trainer's metric types).
struct RunUpdate;

// An open result store.
class Store {
 public:
  // Opens an existing store; throws InputError if it is missing, unreadable or not a codelevel
  // store. `writable` = false opens it read-only.
  static Store open_existing(const std::string& path, bool writable);
  // Opens `path` for writing, creating and initializing it if it does not exist.
  static Store open_or_create(const std::string& path);
  // An in-memory store with the schema and nothing on disk: update_run() writes rows into it in
  // exactly the representation a file store holds (used to compare recomputed runs).
  static Store open_scratch();
  // Throws InputError unless `path` is a readable codelevel store (checked read-only).
  static void validate_file(const std::string& path);

  // The path.
  const std::string& path() const { return db_.path(); }

  // Records the study definition and its full plan (study_runs), and inserts the runs of
  // `mine` as pending unless already present. One transaction.
  void register_study(const Study& study, const std::vector<RunIdentity>& plan,
                      const std::vector<RunIdentity>& mine);
  // The stored state of a run, if present.
  std::optional<StoredRun> find_run(const std::string& run_id) const;
  // Marks a run as running on `host`; `fresh` also deletes any metric rows of an earlier attempt
  // and resets its counters.
  void start_run(const std::string& run_id, const std::string& host, bool fresh);
  // Applies one update (metric rows + status + checkpoint) in a single transaction (defined in
  // results/run_update.cpp, library codelevel_results_training).
  void update_run(const RunUpdate& update);

 private:
  friend const Db& store_connection(const Store& store);
  friend std::mutex& store_mutex(const Store& store);
  explicit Store(Db db);
  Db db_;
  std::unique_ptr<std::mutex> mu_;
};

// The current UTC time as ISO-8601 ("2024-05-01T12:00:00Z").
std::string utc_now();

// This machine's host name.
std::string host_name();

}  // namespace codelevel::results
