// Writing a trainer's output into a store: one transactional update of a run (its new iteration,
// diagnostic and episode rows, status and checkpoint; Store::update_run). The rows are the
// trainer's own metric types (algos/trainer.h), so this part of the results layer is its own
// library, codelevel_results_training; readers (report, status, export) never link it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "algos/trainer.h"
#include "results/store.h"

namespace codelevel::results {

// One transactional update of a run: new metric rows plus its new state.
struct RunUpdate {
  std::string run_id;
  std::vector<IterationMetrics> iterations;  // iterations completed since the last update
  std::vector<EpisodeRecord> episodes;       // episodes completed since the last update
  int first_episode_index = 0;               // idx of episodes[0]
  std::string status;                        // new status
  std::string failure_reason;                // for status "failed"
  std::optional<std::string> checkpoint;     // new checkpoint (empty: cleared)
  int iterations_done = 0;                   // iterations whose metrics are stored after it
  double seconds = 0.0;                      // training wall time so far [s]
  std::optional<double> cpu_seconds;         // training thread CPU time so far [s]; none: unknown
};

}  // namespace codelevel::results
