// `codelevel train`: trains one agent with a progress line, writes per-iteration metrics.
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "algos/trainer.h"
#include "apps/cli_options.h"
#include "apps/commands.h"
#include "apps/run_files.h"
#include "common/data_path.h"
#include "common/error.h"
#include "harness/step_budget.h"
#include "stats/scores.h"

namespace po = boost::program_options;

namespace codelevel::cli {

int run_train(const Args& args) {
  po::options_description desc(
      "codelevel train: train one agent (PPO or TRPO preset) on one task.\n"
      "Writes DIR/config.toml, DIR/metrics.csv (one row per iteration), DIR/episodes.csv and\n"
      "DIR/summary.toml; the scores are final5 (mean of the last 5 iterations' mean return) and\n"
      "max (max over iterations)");
  std::string algo, env, out;
  std::uint64_t seed = 0;
  std::int64_t steps = -1;
  std::vector<std::string> sets;
  bool quiet = false, resume = false;
  int checkpoint_every = 0;
  desc.add_options()("help,h", "show this help")("algo", po::value(&algo)->required(),
                                                 "ppo | ppo-m | ppo-noclip | trpo | trpo-plus")(
      "env", po::value(&env)->required(), "env id (codelevel env list)")(
      "seed", po::value(&seed), "agent seed (default 0); every random stream derives from it")(
      "steps", po::value(&steps),
      "env-step budget; iterations = steps / steps_per_iteration (default: the preset's 488)")(
      "set", po::value(&sets)->composing(), "override any config key: --set key=value")(
      "out", po::value(&out), "output directory (default: runs/<algo>-<env>-seed<seed>)")(
      "checkpoint-every", po::value(&checkpoint_every),
      "write DIR/checkpoint.bin every K iterations and at the end (atomic replace)")(
      "resume", po::bool_switch(&resume),
      "continue the run in DIR from DIR/checkpoint.bin (bit-identical to an uninterrupted run)")(
      "quiet,q", po::bool_switch(&quiet), "no progress line");
  po::variables_map vm;
  if (!parse_or_help(desc, args, vm)) return 0;
  harness::reject_iterations_override(sets);
  TrainConfig config = resolve_config(algo, env, sets);
  if (vm.count("steps")) {
    config.iterations = harness::iterations_for_steps(steps, config.steps_per_iteration, "--steps");
    config.validate();
  }
  if (out.empty()) out = "runs/" + algo + "-" + env + "-seed" + std::to_string(seed);
  if (checkpoint_every < 0) throw InputError("--checkpoint-every must be >= 1");
  RunFiles files(out, config, seed, resume);

  Trainer trainer(config, seed);
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> curve;
  double recent = -1.0;
  if (resume) {
    trainer.restore(files.read_checkpoint());
    curve = files.resume_metrics(trainer.iteration());
    for (double r : curve) {
      if (r != stats::kNoEpisodeSentinel) recent = r;
    }
    if (!quiet) {
      std::fprintf(stderr, "resuming %s at iteration %d\n", out.c_str(), trainer.iteration());
    }
  }
  const int first_iteration = trainer.iteration();
  while (!trainer.finished()) {
    IterationMetrics m;
    try {
      m = trainer.run_iteration();
    } catch (const DivergenceError& e) {
      files.write_failure(e.what());
      std::fprintf(stderr, "\ncodelevel train: run diverged: %s\n", e.what());
      return 3;
    }
    files.append_iteration(m);
    curve.push_back(m.mean_return);
    if (checkpoint_every > 0 &&
        (trainer.iteration() % checkpoint_every == 0 || trainer.finished())) {
      files.write_checkpoint(trainer.checkpoint());
    }
    if (m.mean_return != stats::kNoEpisodeSentinel) recent = m.mean_return;
    if (!quiet) {
      const double el =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const int done_now = m.iteration + 1 - first_iteration;
      const double sps =
          static_cast<double>(done_now) * static_cast<double>(config.steps_per_iteration) / el;
      const double eta = el / done_now * (config.iterations - m.iteration - 1);
      std::fprintf(
          stderr,
          "\r[%s %s seed %llu] iter %d/%d  steps %lld  return %.1f  %.0f steps/s  ETA %.0fs   ",
          algo.c_str(), env.c_str(), static_cast<unsigned long long>(seed), m.iteration + 1,
          config.iterations, static_cast<long long>(m.env_steps), recent, sps, eta);
    }
  }
  if (!quiet) std::fprintf(stderr, "\n");
  files.write_episodes(trainer.episodes());
  const double final5 = stats::score_final5(curve);
  const double maxs = stats::score_max(curve);
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  files.write_summary(final5, maxs, secs);
  std::printf("%s %s seed %llu: final5 %.1f  max %.1f  (%d iterations, %.1f s) -> %s\n",
              algo.c_str(), env.c_str(), static_cast<unsigned long long>(seed), final5, maxs,
              config.iterations, secs, out.c_str());
  return 0;
}

}  // namespace codelevel::cli
