#include "harness/agent_driver.h"

#include "harness/divergence_check.h"

namespace codelevel::harness {

DriveOutcome drive_agent(Trainer& trainer, RunSink& sink, int checkpoint_every,
                         const std::atomic<bool>* stop) {
  while (!trainer.finished()) {
    if (stop != nullptr && stop->load()) {
      sink.interrupted(trainer);
      return {DriveResult::kInterrupted, ""};
    }
    const int before = trainer.iteration();
    IterationMetrics m;
    std::string reason;
    try {
      m = trainer.run_iteration();
      reason = divergence_reason(m);
      if (!reason.empty()) reason = "diverged: " + reason;
    } catch (const DivergenceError& e) {
      reason = "diverged at iteration " + std::to_string(before) + ": " + e.what();
    }
    if (!reason.empty()) {
      sink.failed(trainer, reason, before);
      return {DriveResult::kFailed, reason};
    }
    sink.iteration_done(trainer, m);
    if (checkpoint_every > 0 && !trainer.finished() &&
        trainer.iteration() % checkpoint_every == 0) {
      sink.checkpoint(trainer);
    }
  }
  sink.finished(trainer);
  return {DriveResult::kFinished, ""};
}

}  // namespace codelevel::harness
