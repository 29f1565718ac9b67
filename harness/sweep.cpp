#include "harness/sweep.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "common/error.h"
#include "envs/task.h"
#include "harness/agent_runner.h"
#include "harness/file_identity.h"
#include "harness/run_plan.h"
#include "harness/sweep_progress.h"
#include "results/run_status.h"
#include "results/store.h"
#include "results/store_lock.h"

namespace codelevel::harness {

double env_step_cost(const std::string& env) { return task_info(env).relative_step_cost; }

std::vector<PlannedRun> select_runs(const Study& study, const std::vector<PlannedRun>& plan,
                                    const SweepOptions& options) {
  if (options.only_agents && *options.only_agents < 1) {
    throw InputError("--only-agents must be >= 1, got " + std::to_string(*options.only_agents));
  }
  for (const auto& env : options.only_envs) {
    if (std::find(study.envs.begin(), study.envs.end(), env) == study.envs.end()) {
      throw InputError("--only-envs: study " + study.name + " has no task '" + env + "'");
    }
  }
  std::vector<PlannedRun> selected;
  for (const auto& r : plan) {
    if (options.only_agents && r.replicate >= *options.only_agents) continue;
    if (!options.only_envs.empty() && std::find(options.only_envs.begin(), options.only_envs.end(),
                                                r.config.env) == options.only_envs.end()) {
      continue;
    }
    selected.push_back(r);
  }
  return options.shard ? select_shard(selected, *options.shard) : selected;
}

SweepSummary run_sweep(const Study& study, const SweepOptions& options,
                       const std::atomic<bool>& stop) {
  if (options.jobs < 1)
    throw InputError("--jobs must be >= 1, got " + std::to_string(options.jobs));
  if (options.checkpoint_every < 1) {
    throw InputError("--checkpoint-every must be >= 1, got " +
                     std::to_string(options.checkpoint_every));
  }
  const std::vector<PlannedRun> plan = plan_study(study);
  const std::vector<PlannedRun> mine = select_runs(study, plan, options);

  std::error_code ec;
  if (std::filesystem::exists(options.store_path, ec))
    results::Store::validate_file(options.store_path);
  results::StoreLock lock(options.store_path);
  results::Store store = results::Store::open_or_create(options.store_path);
  lock.lock_store_file();  // a store created just now: lock it by its identity too
  const std::optional<FileIdentity> store_identity = file_identity(options.store_path);
  store.register_study(study, run_identities(plan), run_identities(mine));

  if (options.print_plan) {
    if (study.design) std::printf("%s", design_plan_text(*study.design).c_str());
    for (const auto& r : mine) {
      const auto stored = store.find_run(r.run_id);
      std::string mark;
      if (stored && results::is_status(stored->status, results::RunStatus::kFinished)) {
        mark = stored->owner_study == study.name
                   ? " (finished: reused)"
                   : " (finished: reused from study " + stored->owner_study + ")";
      } else if (stored && stored->iterations_done > 0) {
        mark = " (" + stored->status + ": resumes at iteration " +
               std::to_string(stored->iterations_done) + ")";
      }
      std::printf("plan %s #%d seed %llu run %s%s\n", r.cell.c_str(), r.replicate,
                  static_cast<unsigned long long>(r.seed), r.run_id.c_str(), mark.c_str());
    }
    std::fflush(stdout);
  }

  // Work units: env steps weighted by the env's step cost.
  auto unit = [](const PlannedRun& r) {
    return static_cast<std::int64_t>(env_step_cost(r.config.env) * 100.0) *
           r.config.steps_per_iteration;
  };
  std::map<std::string, int> per_cell;
  std::int64_t total_work = 0;
  for (const auto& r : mine) {
    ++per_cell[r.cell];
    total_work += unit(r) * r.config.iterations;
  }
  SweepProgress progress(per_cell, total_work);

  // Most expensive runs first so the pool drains evenly; among runs of equal cost, replicate 0 of
  // every cell before replicate 1 of any, so an interrupted sweep leaves its cells with agent
  // counts that differ by at most one; remaining ties keep plan order.
  std::vector<const PlannedRun*> order;
  for (const auto& r : mine) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(), [&](const PlannedRun* a, const PlannedRun* b) {
    const auto ca = unit(*a) * a->config.iterations, cb = unit(*b) * b->config.iterations;
    if (ca != cb) return ca > cb;
    return a->replicate < b->replicate;
  });
  // Runs the store already holds as finished (or failed, not retried) go first: the workers pass
  // them at once, so the progress line counts them and its ETA covers only what is left to train.
  std::stable_partition(order.begin(), order.end(), [&](const PlannedRun* r) {
    const auto stored = store.find_run(r->run_id);
    return stored && (results::is_status(stored->status, results::RunStatus::kFinished) ||
                      (results::is_status(stored->status, results::RunStatus::kFailed) &&
                       !options.retry_failed));
  });

  SweepSummary summary;
  summary.planned = static_cast<int>(mine.size());
  std::mutex mu;
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::atomic<bool> abort{false};
  const std::string host = results::host_name();

  // Set by the caller's stop flag (via the watcher) or by a worker's unexpected error.
  std::atomic<bool> any_stop{false};

  auto worker = [&] {
    while (true) {
      if (stop.load() || abort.load()) any_stop = true;
      const std::size_t i = next++;
      if (i >= order.size()) return;
      const PlannedRun& run = *order[i];
      if (any_stop.load()) {
        std::lock_guard g(mu);
        ++summary.interrupted;
        continue;
      }
      AgentOptions ao;
      ao.checkpoint_every = options.checkpoint_every;
      ao.retry_failed = options.retry_failed;
      ao.host = host;
      ao.work_per_iteration = unit(run);
      AgentOutcome out;
      try {
        out = run_agent(store, run, ao, any_stop, &progress);
      } catch (...) {
        std::lock_guard g(mu);
        if (!error) error = std::current_exception();
        abort = true;
        any_stop = true;
        return;
      }
      std::lock_guard g(mu);
      switch (out.result) {
        case AgentResult::kFinished:
          ++summary.finished;
          break;
        case AgentResult::kAlreadyFinished:
          ++summary.already_finished;
          break;
        case AgentResult::kFailed:
          ++summary.failed;
          summary.failures.emplace_back(run.cell + "#" + std::to_string(run.replicate), out.reason);
          break;
        case AgentResult::kAlreadyFailed:
          ++summary.failed;
          summary.failures.emplace_back(run.cell + "#" + std::to_string(run.replicate),
                                        "failed in an earlier sweep (use --retry-failed)");
          break;
        case AgentResult::kInterrupted:
          ++summary.interrupted;
          break;
      }
    }
  };

  // A store path that no longer names the file this sweep writes (deleted, or replaced by another
  // file) stops the sweep with an error: its commits would be lost or go unseen.
  auto check_store = [&] {
    if (file_identity(options.store_path) == store_identity) return;
    std::lock_guard g(mu);
    if (!error) {
      error = std::make_exception_ptr(results::StoreError(
          "store '" + options.store_path +
          "' was deleted or replaced while the sweep ran; stopped (commits since then went to "
          "the old file, not to the file now at that path)"));
    }
    abort = true;
    any_stop = true;
  };
  // Watches the caller's stop flag and the store's identity while workers run.
  std::atomic<bool> workers_done{false};
  std::thread watcher([&] {
    for (int tick = 1; !workers_done.load(); ++tick) {
      if (stop.load()) any_stop = true;
      if (tick % 10 == 0) check_store();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  {
    std::unique_ptr<ProgressDisplay> display;
    std::string label = study.name;
    if (options.shard) {
      label += " shard " + std::to_string(options.shard->index) + "/" +
               std::to_string(options.shard->count);
    }
    if (options.progress) {
      display = std::make_unique<ProgressDisplay>(progress, label, options.progress_period);
    }
    const int n = std::min<int>(options.jobs, std::max<int>(1, static_cast<int>(order.size())));
    std::vector<std::thread> pool;
    for (int t = 0; t < n; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  workers_done = true;
  watcher.join();
  check_store();
  if (error) std::rethrow_exception(error);
  summary.seconds = progress.elapsed();
  std::sort(summary.failures.begin(), summary.failures.end());
  return summary;
}

}  // namespace codelevel::harness
