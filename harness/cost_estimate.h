// The cost of a sweep before it runs (`codelevel sweep/slurm --estimate`): which runs are left
// after reuse of the store (finished runs are reused, runs with a checkpoint count only their
// remaining iterations, failed runs only with --retry-failed), their predicted core-hours per
// (algorithm preset, task) and in total, and the wall time on a number of workers. Nothing is
// trained and no store is written; the costs come from step_cost.h.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "harness/run_plan.h"
#include "harness/step_cost.h"
#include "results/store.h"

namespace codelevel::harness {

// Options of an estimate.
struct EstimateOptions {
  bool retry_failed = false;       // sweep --retry-failed: failed runs are trained again
  bool measured_only = false;      // --calibration measured: ignore the stores' finished runs
  bool recalibrate = false;        // --recalibrate: measure now even if the cache has it
  int calibration_iterations = 2;  // iterations per (step, task) of a measured calibration
  std::string host;                // this machine (finished runs of other hosts do not count)
};

// The predicted work of the runs of one (algorithm preset, task).
struct CostGroup {
  std::string algo;             // preset name
  std::string env;              // task id
  int runs = 0;                 // runs to train (fully or the rest after a checkpoint)
  std::int64_t iterations = 0;  // iterations to train
  std::int64_t env_steps = 0;   // env steps to simulate (training + heldout batches)
  double seconds = 0.0;         // [s] predicted CPU seconds
  std::string calibration;      // where its cost per step comes from
};

// A whole estimate.
struct CostEstimate {
  int planned = 0;                  // runs selected (the shard's, if sharded)
  int reused = 0;                   // finished in the store: reused
  int resumed = 0;                  // with a checkpoint: only the remaining iterations count
  int failed_skipped = 0;           // failed in the store and not retried
  int to_train = 0;                 // runs that train (fresh or resumed)
  std::vector<CostGroup> groups;    // plan order of first appearance
  std::vector<double> run_seconds;  // [s] predicted seconds of each run to train, plan order
  std::vector<int> run_slot;        // the store index (shard) of each run to train
  std::vector<std::string> notes;   // calibration sources, one line each
  // Predicted CPU seconds in total.
  double total_seconds() const;
};

// Estimates `runs`; run i is looked up in stores[slot_of_run[i]] (a null store holds nothing).
// Finished runs of all stores on options.host with this build's numerics version calibrate their
// (preset, task); every other (step, task) gets a measured calibration (cached).
CostEstimate estimate_cost(const std::vector<PlannedRun>& runs,
                           const std::vector<const results::Store*>& stores,
                           const std::vector<int>& slot_of_run, const EstimateOptions& options);

// The wall time of `seconds` (one job each) on `workers` workers taking the longest job first, as
// the sweep does.
double makespan(std::vector<double> seconds, int workers);

// The estimate as text: counts, calibration, a table per (preset, task), totals per task and in
// total (core-hours). The caller adds the wall time.
std::string cost_estimate_text(const CostEstimate& estimate);

// "3 h 25 min" / "12 min" / "40 s".
std::string duration_text(double seconds);

}  // namespace codelevel::harness
