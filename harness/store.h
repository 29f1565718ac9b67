// The result store: one SQLite file (WAL mode) with the schema of harness/schema.sql. Opening
// validates the file read-only first (exists, is SQLite, meta.format is ours) and throws
// InputError otherwise, so a foreign or unreadable file is never written. All methods are
// thread-safe (one connection, serialized by a mutex); every write is one transaction.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "algos/trainer.h"
#include "harness/run_plan.h"
#include "harness/sqlite.h"
#include "harness/study.h"

namespace codelevel::harness {

// The stored state of one run.
struct StoredRun {
  std::string status;                     // pending | running | finished | failed
  std::string owner_study;                // the study that first registered it (runs.study)
  int iterations_done = 0;                // iterations whose metrics are stored
  double seconds = 0.0;                   // training wall time so far
  std::optional<std::string> checkpoint;  // Trainer::checkpoint() at iterations_done
};

// One transactional update of a run: new metric rows plus its new state.
struct RunUpdate {
  std::string run_id;
  std::vector<IterationMetrics> iterations;  // iterations completed since the last update
  std::vector<EpisodeRecord> episodes;       // episodes completed since the last update
  int first_episode_index = 0;               // idx of episodes[0]
  std::string status;                        // new status
  std::string failure_reason;                // for status "failed"
  std::optional<std::string> checkpoint;     // new checkpoint (empty: cleared)
  int iterations_done = 0;
  double seconds = 0.0;
};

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

  // The connection (callers must hold mutex() while using it from several threads).
  const Db& db() const { return db_; }
  // The mutex serializing use of the connection.
  std::mutex& mutex() const { return *mu_; }
  // The path.
  const std::string& path() const { return db_.path(); }

  // Records the study definition and its full plan (study_runs), and inserts the runs of
  // `mine` as pending unless already present. One transaction.
  void register_study(const Study& study, const std::vector<PlannedRun>& plan,
                      const std::vector<PlannedRun>& mine);
  // The stored state of a run, if present.
  std::optional<StoredRun> find_run(const std::string& run_id) const;
  // Marks a run as running on `host`; `fresh` also deletes any metric rows of an earlier attempt
  // and resets its counters.
  void start_run(const std::string& run_id, const std::string& host, bool fresh);
  // Applies one update (metric rows + status + checkpoint) in a single transaction.
  void update_run(const RunUpdate& update);

 private:
  explicit Store(Db db);
  Db db_;
  std::unique_ptr<std::mutex> mu_;
};

// The current UTC time as ISO-8601 ("2024-05-01T12:00:00Z").
std::string utc_now();

// This machine's host name.
std::string host_name();

}  // namespace codelevel::harness
