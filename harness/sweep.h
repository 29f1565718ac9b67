// `codelevel sweep`: trains every run of a study (or of one shard of it) into a store with a pool
// of worker threads, one agent per thread. Finished runs are skipped, interrupted runs resume from
// their checkpoint, diverged runs are recorded as failed and the sweep carries on.
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "harness/run_plan.h"
#include "harness/shard.h"
#include "results/study.h"

namespace codelevel::harness {

// Options of a sweep.
struct SweepOptions {
  std::string store_path = "results.db";  // --store
  int jobs = 1;                           // --jobs: worker threads
  std::optional<Shard> shard;             // --shard K/N
  int checkpoint_every = 10;              // --checkpoint-every: iterations between commits
  bool retry_failed = false;              // --retry-failed
  bool progress = true;                   // progress display on stderr
  double progress_period = 10.0;          // seconds between progress lines off a terminal
  bool print_plan = false;                // print every run's cell, replicate, seed and id
  std::optional<int> only_agents;         // --only-agents N: train replicates 0..N-1 only
  std::vector<std::string> only_envs;     // --only-envs a,b: train these tasks' cells only
};

// What a sweep did.
struct SweepSummary {
  int planned = 0;           // runs in this sweep (the shard's, if sharded)
  int already_finished = 0;  // found finished in the store
  int finished = 0;          // trained to completion now
  int failed = 0;            // failed (now or earlier)
  int interrupted = 0;       // stopped by a signal; resumable
  std::vector<std::pair<std::string, std::string>> failures;  // (cell#replicate, reason)
  double seconds = 0.0;
};

// The estimated relative cost of one env step of `env` (for scheduling and the ETA).
double env_step_cost(const std::string& env);

// The runs of `plan` that a sweep with `options` trains: the --only-agents/--only-envs selection
// (which, unlike --agents/--envs, leaves the study's definition and plan as they are), then the
// shard. Throws InputError on a selection that names no task of the study or is < 1.
std::vector<PlannedRun> select_runs(const Study& study, const std::vector<PlannedRun>& plan,
                                    const SweepOptions& options);

// Runs the sweep; returns once every run ended or `stop` was set and the workers checkpointed.
SweepSummary run_sweep(const Study& study, const SweepOptions& options,
                       const std::atomic<bool>& stop);

}  // namespace codelevel::harness
