#include "harness/agent_runner.h"

#include <chrono>
#include <cmath>
#include <memory>

#include "algos/trainer.h"
#include "common/error.h"
#include "harness/checkpoint_seal.h"
#include "harness/divergence_check.h"

namespace codelevel::harness {
AgentOutcome run_agent(Store& store, const PlannedRun& run, const AgentOptions& options,
                       const std::atomic<bool>& stop, SweepProgress* progress) {
  const std::int64_t total_work = options.work_per_iteration * run.config.iterations;
  const auto stored = store.find_run(run.run_id);
  if (stored && stored->status == "finished") {
    if (progress) {
      progress->add_work(total_work, false);
      progress->run_ended(run.cell, false, true, false);
    }
    return {AgentResult::kAlreadyFinished, ""};
  }
  if (stored && stored->status == "failed" && !options.retry_failed) {
    if (progress) {
      progress->add_work(total_work, false);
      progress->run_ended(run.cell, false, false, true);
    }
    return {AgentResult::kAlreadyFailed, ""};
  }

  auto trainer_ptr = std::make_unique<Trainer>(run.config, run.seed);
  bool resumed = false;
  double base_seconds = 0.0;
  if (stored && stored->status != "failed" && stored->checkpoint) {
    // A checkpoint that cannot be resumed exactly (checksum mismatch, other configuration, or
    // rows that disagree with it) is never replaced silently by a fresh start: the run is
    // recorded as failed with the reason, and --retry-failed trains it from scratch.
    std::string problem;
    try {
      trainer_ptr->restore(unseal_checkpoint(*stored->checkpoint, "its stored checkpoint"));
      if (trainer_ptr->iteration() != stored->iterations_done) {
        problem = "its stored checkpoint is at iteration " +
                  std::to_string(trainer_ptr->iteration()) + " but the store has " +
                  std::to_string(stored->iterations_done) + " iterations";
      }
    } catch (const InputError& e) {
      problem = e.what();
    }
    if (!problem.empty()) {
      RunUpdate failed;
      failed.run_id = run.run_id;
      failed.status = "failed";
      failed.failure_reason = "cannot resume run " + run.run_id + ": " + problem +
                              " (not resumed; --retry-failed trains it from scratch)";
      failed.iterations_done = stored->iterations_done;
      failed.seconds = stored->seconds;
      store.update_run(failed);
      if (progress) {
        progress->add_work(total_work, false);
        progress->run_ended(run.cell, false, false, true);
      }
      return {AgentResult::kFailed, failed.failure_reason};
    }
    resumed = true;
  }
  Trainer& trainer = *trainer_ptr;
  if (resumed) base_seconds = stored->seconds;
  store.start_run(run.run_id, options.host, !resumed);
  if (progress) {
    progress->run_started();
    if (resumed) progress->add_work(options.work_per_iteration * trainer.iteration(), false);
  }

  const auto start = std::chrono::steady_clock::now();
  auto seconds = [&] {
    return base_seconds +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  RunUpdate batch;
  batch.run_id = run.run_id;
  std::size_t episodes_stored = trainer.episodes().size();
  auto flush = [&](const std::string& status, bool with_checkpoint) {
    batch.status = status;
    const auto& eps = trainer.episodes();
    batch.first_episode_index = static_cast<int>(episodes_stored);
    batch.episodes.assign(eps.begin() + static_cast<std::ptrdiff_t>(episodes_stored), eps.end());
    batch.checkpoint.reset();
    if (with_checkpoint) batch.checkpoint = seal_checkpoint(trainer.checkpoint());
    batch.iterations_done = trainer.iteration();
    batch.seconds = seconds();
    store.update_run(batch);
    episodes_stored = eps.size();
    batch.iterations.clear();
    batch.failure_reason.clear();
  };

  const int k = std::max(1, options.checkpoint_every);
  while (!trainer.finished()) {
    if (stop.load()) {
      flush("pending", true);
      if (progress) progress->run_ended(run.cell, true, false, false);
      return {AgentResult::kInterrupted, ""};
    }
    const int before = trainer.iteration();
    IterationMetrics m;
    std::string reason;
    try {
      m = trainer.run_iteration();
      reason = divergence_reason(m);
      if (!reason.empty()) reason = "diverged: " + reason;
    } catch (const DivergenceError& e) {
      reason = std::string("diverged at iteration ") + std::to_string(trainer.iteration()) + ": " +
               e.what();
    }
    if (!reason.empty()) {
      // The rows of the iterations completed before this one stay; the checkpoint is dropped.
      batch.status = "failed";
      batch.failure_reason = reason;
      const auto& eps = trainer.episodes();
      batch.first_episode_index = static_cast<int>(episodes_stored);
      batch.episodes.clear();
      for (std::size_t i = episodes_stored; i < eps.size(); ++i) {
        if (eps[i].iteration < before) batch.episodes.push_back(eps[i]);
      }
      batch.checkpoint.reset();
      batch.iterations_done = before;
      batch.seconds = seconds();
      store.update_run(batch);
      if (progress) progress->run_ended(run.cell, true, false, true);
      return {AgentResult::kFailed, reason};
    }
    batch.iterations.push_back(m);
    if (progress) progress->add_work(options.work_per_iteration, true);
    if (trainer.finished()) break;
    if (trainer.iteration() % k == 0) flush("running", true);
  }
  flush("finished", false);
  if (progress) progress->run_ended(run.cell, true, true, false);
  return {AgentResult::kFinished, ""};
}

}  // namespace codelevel::harness
