// Runs one planned agent against the store: skips it if finished, resumes it from its stored
// checkpoint if it was interrupted (a run whose stored state cannot be resumed exactly is recorded
// as failed, never restarted silently), and trains it with the one agent driver
// (harness/agent_driver.h) into the store: metrics + checkpoint are committed every K iterations
// in one transaction, so the stored rows always match the stored checkpoint; the driver's
// divergence rule records the run as failed.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "harness/run_plan.h"
#include "harness/sweep_progress.h"
#include "results/run_update.h"

namespace codelevel::harness {

// The results layer's store types an agent's run is written with.
using results::RunUpdate;
using results::Store;
using results::StoredRun;

// How a run ended in this session.
enum class AgentResult {
  kFinished,         // trained to the end now
  kAlreadyFinished,  // found finished in the store
  kFailed,           // diverged now
  kAlreadyFailed,    // found failed in the store (not retried)
  kInterrupted,      // stopped at an iteration boundary; checkpoint stored, status pending
};

// Options of run_agent.
struct AgentOptions {
  int checkpoint_every = 10;            // iterations between commits (>= 1)
  bool retry_failed = false;            // rerun runs stored as failed
  std::string host;                     // recorded in runs.host
  std::int64_t work_per_iteration = 1;  // progress units per iteration
};

// The outcome of run_agent.
struct AgentOutcome {
  AgentResult result = AgentResult::kFinished;
  std::string reason;  // failure reason
};

// Runs (or resumes, or skips) `run`; stops at the next iteration boundary once `stop` is set.
AgentOutcome run_agent(Store& store, const PlannedRun& run, const AgentOptions& options,
                       const std::atomic<bool>& stop, SweepProgress* progress);

}  // namespace codelevel::harness
