// The one loop that trains an agent, for `train` (run files) and `sweep` (the store): it runs
// the Trainer's iterations, applies the one divergence rule (a DivergenceError, or a non-finite
// metric: harness/divergence_check.h, fails the run), checkpoints on the one cadence (after every
// K-th iteration that is not the last) and stops at an iteration boundary when asked. Where the
// results go is a RunSink.
#pragma once

#include <atomic>
#include <string>

#include "algos/trainer.h"

namespace codelevel::harness {

// Where one agent's results go (the run directory of `train`, the store of `sweep`).
class RunSink {
 public:
  virtual ~RunSink() = default;
  // One completed, finite iteration.
  virtual void iteration_done(const Trainer& trainer, const IterationMetrics& m) = 0;
  // A checkpoint boundary: the trainer's state after a K-th iteration that is not the last.
  virtual void checkpoint(const Trainer& trainer) = 0;
  // The run trained to the end.
  virtual void finished(const Trainer& trainer) = 0;
  // The run diverged in iteration `iterations_kept` (0-based); the iterations before it stay.
  virtual void failed(const Trainer& trainer, const std::string& reason, int iterations_kept) = 0;
  // The run stopped at an iteration boundary because the stop flag was set.
  virtual void interrupted(const Trainer& trainer) = 0;
};

// How drive_agent ended.
enum class DriveResult { kFinished, kFailed, kInterrupted };

// The outcome of drive_agent.
struct DriveOutcome {
  DriveResult result = DriveResult::kFinished;
  std::string reason;  // failure reason ("diverged ...")
};

// Trains `trainer` from its current iteration to the end into `sink`, checkpointing after every
// `checkpoint_every`-th iteration (<= 0: never) and stopping before an iteration once `stop`
// (may be null) is set.
DriveOutcome drive_agent(Trainer& trainer, RunSink& sink, int checkpoint_every,
                         const std::atomic<bool>* stop);

}  // namespace codelevel::harness
