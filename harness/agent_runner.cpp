#include "harness/agent_runner.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "algos/trainer.h"
#include "common/error.h"
#include "common/thread_cpu_time.h"
#include "harness/agent_driver.h"
#include "harness/checkpoint_seal.h"
#include "results/run_status.h"

namespace codelevel::harness {
namespace {

// The store as a RunSink: iterations and episodes are committed with the checkpoint in one
// transaction at each checkpoint boundary, so the stored rows always match the stored checkpoint.
class StoreSink : public RunSink {
 public:
  // `base_cpu_seconds` is the CPU time stored before a resume (none: not measured, so the run's
  // total stays unknown). Constructed on the agent's thread, whose CPU clock it reads.
  StoreSink(Store& store, const std::string& run_id, const Trainer& trainer, double base_seconds,
            std::optional<double> base_cpu_seconds, std::int64_t work_per_iteration,
            SweepProgress* progress)
      : store_(store),
        base_seconds_(base_seconds),
        base_cpu_seconds_(base_cpu_seconds),
        work_per_iteration_(work_per_iteration),
        progress_(progress),
        episodes_stored_(trainer.episodes().size()) {
    batch_.run_id = run_id;
  }

  void iteration_done(const Trainer&, const IterationMetrics& m) override {
    batch_.iterations.push_back(m);
    if (progress_) progress_->add_work(work_per_iteration_, true);
  }
  void checkpoint(const Trainer& trainer) override {
    flush(trainer, results::RunStatus::kRunning, true);
  }
  void finished(const Trainer& trainer) override {
    flush(trainer, results::RunStatus::kFinished, false);
  }
  void interrupted(const Trainer& trainer) override {
    flush(trainer, results::RunStatus::kPending, true);
  }
  void failed(const Trainer& trainer, const std::string& reason, int iterations_kept) override {
    // The rows of the iterations completed before this one stay; the checkpoint is dropped.
    batch_.status = results::run_status_text(results::RunStatus::kFailed);
    batch_.failure_reason = reason;
    const auto& eps = trainer.episodes();
    batch_.first_episode_index = static_cast<int>(episodes_stored_);
    batch_.episodes.clear();
    for (std::size_t i = episodes_stored_; i < eps.size(); ++i) {
      if (eps[i].iteration < iterations_kept) batch_.episodes.push_back(eps[i]);
    }
    batch_.checkpoint.reset();
    batch_.iterations_done = iterations_kept;
    batch_.seconds = seconds();
    batch_.cpu_seconds = cpu_seconds();
    store_.update_run(batch_);
  }

 private:
  double seconds() const {
    return base_seconds_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  std::optional<double> cpu_seconds() const {
    if (!base_cpu_seconds_) return std::nullopt;
    return *base_cpu_seconds_ + (thread_cpu_seconds() - cpu_start_);
  }
  void flush(const Trainer& trainer, results::RunStatus status, bool with_checkpoint) {
    batch_.status = results::run_status_text(status);
    const auto& eps = trainer.episodes();
    batch_.first_episode_index = static_cast<int>(episodes_stored_);
    batch_.episodes.assign(eps.begin() + static_cast<std::ptrdiff_t>(episodes_stored_), eps.end());
    batch_.checkpoint.reset();
    if (with_checkpoint) batch_.checkpoint = seal_checkpoint(trainer.checkpoint());
    batch_.iterations_done = trainer.iteration();
    batch_.seconds = seconds();
    batch_.cpu_seconds = cpu_seconds();
    store_.update_run(batch_);
    episodes_stored_ = eps.size();
    batch_.iterations.clear();
    batch_.failure_reason.clear();
  }

  Store& store_;
  double base_seconds_;
  std::optional<double> base_cpu_seconds_;
  std::int64_t work_per_iteration_;
  SweepProgress* progress_;
  std::size_t episodes_stored_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  const double cpu_start_ = thread_cpu_seconds();
  RunUpdate batch_;
};

// Records `run` as failed because its stored state cannot be resumed (`problem`).
AgentOutcome refuse_resume(Store& store, const PlannedRun& run, const StoredRun& stored,
                           const std::string& problem, std::int64_t total_work,
                           SweepProgress* progress) {
  RunUpdate failed;
  failed.run_id = run.run_id;
  failed.status = results::run_status_text(results::RunStatus::kFailed);
  failed.failure_reason = "cannot resume run " + run.run_id + ": " + problem +
                          " (not resumed; --retry-failed trains it from scratch)";
  failed.iterations_done = stored.iterations_done;
  failed.seconds = stored.seconds;
  failed.cpu_seconds = stored.cpu_seconds;
  store.update_run(failed);
  if (progress) {
    progress->add_work(total_work, false);
    progress->run_ended(run.cell, false, false, true);
  }
  return {AgentResult::kFailed, failed.failure_reason};
}

}  // namespace

AgentOutcome run_agent(Store& store, const PlannedRun& run, const AgentOptions& options,
                       const std::atomic<bool>& stop, SweepProgress* progress) {
  const std::int64_t total_work = options.work_per_iteration * run.config.iterations;
  const auto stored = store.find_run(run.run_id);
  if (stored && results::is_status(stored->status, results::RunStatus::kFinished)) {
    if (progress) {
      progress->add_work(total_work, false);
      progress->run_ended(run.cell, false, true, false);
    }
    return {AgentResult::kAlreadyFinished, ""};
  }
  if (stored && results::is_status(stored->status, results::RunStatus::kFailed) &&
      !options.retry_failed) {
    if (progress) {
      progress->add_work(total_work, false);
      progress->run_ended(run.cell, false, false, true);
    }
    return {AgentResult::kAlreadyFailed, ""};
  }

  auto trainer_ptr = std::make_unique<Trainer>(run.config, run.seed);
  bool resumed = false;
  double base_seconds = 0.0;
  std::optional<double> base_cpu_seconds = 0.0;
  // A run with stored iterations that cannot be resumed exactly (no checkpoint, checksum
  // mismatch, other configuration, or rows that disagree with it) is never replaced silently by a
  // fresh start: the run is recorded as failed with the reason, and --retry-failed trains it from
  // scratch.
  const bool resumable = stored && !results::is_status(stored->status, results::RunStatus::kFailed);
  if (resumable && !stored->checkpoint && stored->iterations_done > 0) {
    return refuse_resume(store, run, *stored,
                         "the store has " + std::to_string(stored->iterations_done) +
                             " iterations but no checkpoint",
                         total_work, progress);
  }
  if (resumable && stored->checkpoint) {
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
    if (!problem.empty()) return refuse_resume(store, run, *stored, problem, total_work, progress);
    resumed = true;
  }
  Trainer& trainer = *trainer_ptr;
  if (resumed) {
    base_seconds = stored->seconds;
    base_cpu_seconds = stored->cpu_seconds;
  }
  store.start_run(run.run_id, options.host, !resumed);
  if (progress) {
    progress->run_started();
    if (resumed) progress->add_work(options.work_per_iteration * trainer.iteration(), false);
  }

  StoreSink sink(store, run.run_id, trainer, base_seconds, base_cpu_seconds,
                 options.work_per_iteration, progress);
  const DriveOutcome outcome =
      drive_agent(trainer, sink, std::max(1, options.checkpoint_every), &stop);
  switch (outcome.result) {
    case DriveResult::kInterrupted:
      if (progress) progress->run_ended(run.cell, true, false, false);
      return {AgentResult::kInterrupted, ""};
    case DriveResult::kFailed:
      if (progress) progress->run_ended(run.cell, true, false, true);
      return {AgentResult::kFailed, outcome.reason};
    case DriveResult::kFinished:
      break;
  }
  if (progress) progress->run_ended(run.cell, true, true, false);
  return {AgentResult::kFinished, ""};
}

}  // namespace codelevel::harness
