// Stored runs as records, for the harness's readers of a store: the runs `numerics verify`
// chooses from, the finished runs whose CPU times calibrate cost estimates, and a read snapshot
// so several reads see one state of a store a sweep may be writing.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "results/store.h"

namespace codelevel::results {

// One stored run (columns of `runs`).
struct StoredRunRecord {
  std::string run_id;            // runs.run_id
  std::string cell;              // runs.cell ('<algo>/<env>[/key=value...]')
  int replicate = 0;             // runs.replicate
  std::string algo;              // runs.algo
  std::string env;               // runs.env
  std::string numerics_version;  // runs.numerics_version
  std::uint64_t seed = 0;        // runs.seed (the bit pattern stored in a signed INTEGER)
  std::string config_toml;       // runs.config_toml
  int iterations_done = 0;       // runs.iterations_done
  double seconds = 0.0;          // runs.seconds: training wall time [s]
  double cpu_seconds = 0.0;      // runs.cpu_seconds: training thread CPU time [s] (0: not measured)
};

// Holds one read transaction on a store for its lifetime (BEGIN, then COMMIT): every read
// through the store in between sees one snapshot.
class ReadSnapshot {
 public:
  // Begins the read transaction; throws StoreError if SQLite refuses.
  explicit ReadSnapshot(const Store& store);
  ~ReadSnapshot();
  ReadSnapshot(const ReadSnapshot&) = delete;
  ReadSnapshot& operator=(const ReadSnapshot&) = delete;

 private:
  const Store& store_;
};

// The number of stored runs per numerics version.
std::map<std::string, int> runs_per_numerics_version(const Store& store);

// The runs of numerics version `version` with at least one stored iteration, ordered by algo,
// env, replicate, cell, run_id.
std::vector<StoredRunRecord> runs_with_iterations(const Store& store, const std::string& version);

// The finished runs trained on `host` by numerics version `numerics` with a recorded CPU time
// (cpu_seconds > 0; runs trained before store format 3 have none). Thread-safe.
std::vector<StoredRunRecord> timed_finished_runs(const Store& store, const std::string& host,
                                                 const std::string& numerics);

}  // namespace codelevel::results
