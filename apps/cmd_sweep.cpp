// `codelevel sweep`: trains every run of a study into a result store with a worker pool.
#include <boost/program_options.hpp>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "apps/cli_options.h"
#include "apps/commands.h"
#include "apps/estimate_flags.h"
#include "common/error.h"
#include "harness/cost_estimate.h"
#include "harness/sweep.h"
#include "results/store.h"
#include "results/study.h"

namespace po = boost::program_options;

namespace codelevel::cli {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int sig) {
  if (g_stop.exchange(true)) {  // second signal: give up immediately (the store stays consistent)
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  const char msg[] = "\ncodelevel sweep: stopping at the next iteration boundary (checkpointing)\n";
  (void)!write(STDERR_FILENO, msg, sizeof(msg) - 1);
}

}  // namespace

int run_sweep(const Args& args) {
  po::options_description desc(
      "codelevel sweep: train every agent of a study into a result store (SQLite).\n"
      "Finished runs in the store are reused, interrupted runs resume from their last checkpoint,\n"
      "diverged runs are recorded as failed. Exit status: 0 all finished, 3 some failed,\n"
      "130 interrupted (rerun the same command to continue). --estimate: the runs left, their\n"
      "predicted core-hours and wall time, without training or writing anything");
  std::string study_arg, store = "results.db", shard, only_envs;
  int only_agents = 0;
  int jobs = 1, checkpoint_every = 10;
  double progress_every = 10.0;
  StudyOverrideFlags flags;
  bool quiet = false, retry = false, print_plan = false;
  EstimateFlags estimate;
  desc.add_options()("help,h", "show this help")(
      "study", po::value(&study_arg)->required(),
      "study name (reference/studies/<name>.toml) or path to a .toml file");
  flags.add_to(desc);
  desc.add_options()("jobs,j", po::value(&jobs), "worker threads, one agent each (default 1)")(
      "store", po::value(&store), "result store (default results.db; created if missing)")(
      "shard", po::value(&shard), "run only slice K of N (1 <= K <= N): --shard K/N")(
      "checkpoint-every", po::value(&checkpoint_every),
      "iterations between commits of metrics + checkpoint (default 10)")(
      "retry-failed", po::bool_switch(&retry), "rerun runs recorded as failed")(
      "print-plan", po::bool_switch(&print_plan),
      "print every run (cell, replicate, seed, run id; runs already finished in the store, by this "
      "or another study sharing the cell, are marked reused) before training")(
      "only-agents", po::value(&only_agents),
      "train only replicates 0..N-1 of each cell; unlike --agents, the study keeps its definition")(
      "only-envs", po::value(&only_envs),
      "train only the cells of these tasks (comma-separated); unlike --envs, the study keeps its "
      "definition")("progress-every", po::value(&progress_every),
                    "seconds between progress lines when stderr is not a terminal (default 10)")(
      "quiet,q", po::bool_switch(&quiet), "no progress display");
  estimate.add_to(desc);
  po::variables_map vm;
  if (!parse_or_help(desc, args, vm)) return 0;

  results::Study study = load_study_to_train(study_arg);
  results::apply_overrides(study, flags.overrides(vm));

  harness::SweepOptions opt;
  opt.store_path = store;
  opt.jobs = jobs;
  if (vm.count("shard")) opt.shard = harness::parse_shard(shard);
  opt.checkpoint_every = checkpoint_every;
  opt.retry_failed = retry;
  opt.progress = !quiet;
  if (!(progress_every > 0.0)) {
    std::ostringstream given;
    given << progress_every;
    throw InputError("--progress-every must be a positive number of seconds, got " + given.str());
  }
  opt.progress_period = progress_every;
  opt.print_plan = print_plan;
  if (vm.count("only-agents")) opt.only_agents = only_agents;
  if (vm.count("only-envs")) opt.only_envs = results::split_list(only_envs, "--only-envs");

  if (estimate.estimate) {
    if (jobs < 1) throw InputError("--jobs must be >= 1, got " + std::to_string(jobs));
    // The sweep it estimates refuses this too (harness/sweep.cpp); the estimate said nothing.
    if (checkpoint_every < 1) {
      throw InputError("--checkpoint-every must be >= 1, got " + std::to_string(checkpoint_every));
    }
    const auto plan = harness::plan_study(study);
    const auto mine = harness::select_runs(study, plan, opt);
    std::optional<results::Store> existing;
    std::error_code ec;
    if (std::filesystem::exists(store, ec)) existing = results::Store::open_existing(store, false);
    const harness::CostEstimate e = harness::estimate_cost(mine, {existing ? &*existing : nullptr},
                                                           {}, estimate.options(retry));
    std::printf("estimate for study %s%s%s (nothing is trained or written); store %s%s\n",
                study.name.c_str(), study.reduced ? " (reduced)" : "",
                opt.shard ? (" shard " + shard).c_str() : "", store.c_str(),
                existing ? "" : " (absent: nothing to reuse)");
    std::printf("%s", harness::cost_estimate_text(e).c_str());
    const double wall = harness::makespan(e.run_seconds, jobs);
    std::printf(
        "wall time with --jobs %d: %s (longest run first, each worker on a core of its "
        "own; this machine has %u)\n",
        jobs, harness::duration_text(wall).c_str(), std::thread::hardware_concurrency());
    return 0;
  }

  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  const harness::SweepSummary s = harness::run_sweep(study, opt, g_stop);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  std::printf(
      "study %s%s: %d runs: %d trained now, %d already finished, %d failed, %d "
      "interrupted (store %s, %.1f s)\n",
      study.name.c_str(), study.reduced ? " (reduced)" : "", s.planned, s.finished,
      s.already_finished, s.failed, s.interrupted, store.c_str(), s.seconds);
  for (const auto& [run, reason] : s.failures) {
    std::printf("  failed %s: %s\n", run.c_str(), reason.c_str());
  }
  if (s.interrupted > 0) {
    std::printf("interrupted: rerun the same command to continue\n");
    return 130;
  }
  return s.failed > 0 ? 3 : 0;
}

}  // namespace codelevel::cli
