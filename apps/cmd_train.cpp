// `codelevel train`: trains one agent with a progress line, writes per-iteration metrics.
#include <boost/program_options.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "algos/trainer.h"
#include "apps/cli_options.h"
#include "apps/commands.h"
#include "apps/run_files.h"
#include "common/data_path.h"
#include "common/error.h"
#include "harness/agent_driver.h"
#include "harness/step_budget.h"
#include "stats/scores.h"

namespace po = boost::program_options;

namespace codelevel::cli {
namespace {

// The run files plus the progress line and the return curve of `codelevel train`.
class ProgressSink : public harness::RunSink {
 public:
  ProgressSink(RunFiles& files, const std::string& algo, const std::string& env, std::uint64_t seed,
               bool quiet)
      : files_(files), algo_(algo), env_(env), seed_(seed), quiet_(quiet) {}

  // Continues after `iterations` stored iterations whose mean returns are `curve`.
  void resume(std::vector<double> curve, int iterations) {
    curve_ = std::move(curve);
    first_iteration_ = iterations;
    for (double r : curve_) {
      if (r != stats::kNoEpisodeSentinel) recent_ = r;
    }
  }
  // The mean return of every iteration so far.
  const std::vector<double>& curve() const { return curve_; }
  // Wall time since construction (s).
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

  void iteration_done(const Trainer& trainer, const IterationMetrics& m) override {
    files_.iteration_done(trainer, m);
    curve_.push_back(m.mean_return);
    if (m.mean_return != stats::kNoEpisodeSentinel) recent_ = m.mean_return;
    if (quiet_) return;
    const int iterations = trainer.config().iterations;
    const double el = seconds();
    const int done_now = m.iteration + 1 - first_iteration_;
    const double sps = static_cast<double>(done_now) *
                       static_cast<double>(trainer.config().steps_per_iteration) / el;
    const double eta = el / done_now * (iterations - m.iteration - 1);
    std::fprintf(
        stderr,
        "\r[%s %s seed %llu] iter %d/%d  steps %lld  return %.1f  %.0f steps/s  ETA %.0fs   ",
        algo_.c_str(), env_.c_str(), static_cast<unsigned long long>(seed_), m.iteration + 1,
        iterations, static_cast<long long>(m.env_steps), recent_, sps, eta);
  }
  void checkpoint(const Trainer& trainer) override { files_.checkpoint(trainer); }
  void finished(const Trainer& trainer) override { files_.finished(trainer); }
  void failed(const Trainer& trainer, const std::string& reason, int kept) override {
    files_.failed(trainer, reason, kept);
  }
  void interrupted(const Trainer& trainer) override { files_.interrupted(trainer); }

 private:
  RunFiles& files_;
  std::string algo_, env_;
  std::uint64_t seed_;
  bool quiet_;
  std::vector<double> curve_;
  double recent_ = -1.0;
  int first_iteration_ = 0;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

int run_train(const Args& args) {
  po::options_description desc(
      "codelevel train: train one agent (PPO or TRPO preset) on one task.\n"
      "Writes DIR/config.toml, DIR/metrics.csv (one row per iteration), DIR/episodes.csv and\n"
      "DIR/summary.toml; the scores are final5 (mean of the last 5 iterations' mean return) and\n"
      "max (max over iterations)");
  std::string algo, env, out;
  Seed seed_flag;
  std::int64_t steps = -1;
  std::vector<std::string> sets;
  bool quiet = false, resume = false;
  int checkpoint_every = 0;
  desc.add_options()("help,h", "show this help")("algo", po::value(&algo)->required(),
                                                 "ppo | ppo-m | ppo-noclip | trpo | trpo-plus")(
      "env", po::value(&env)->required(), "env id (codelevel env list)")(
      "seed", po::value(&seed_flag), "agent seed (default 0); every random stream derives from it")(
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
  const std::uint64_t seed = seed_flag.value;
  const TrainConfig config = harness::budgeted_config(
      algo, env, sets, vm.count("steps") ? std::optional<std::int64_t>(steps) : std::nullopt,
      "--steps");
  if (out.empty()) out = "runs/" + algo + "-" + env + "-seed" + std::to_string(seed);
  if (checkpoint_every < 0) throw InputError("--checkpoint-every must be >= 1");
  RunFiles files(out, config, seed, resume);

  files.set_checkpointing(checkpoint_every > 0);

  Trainer trainer(config, seed);
  ProgressSink sink(files, algo, env, seed, quiet);
  if (resume) {
    const std::string checkpoint = files.read_checkpoint();
    try {
      trainer.restore(checkpoint);
    } catch (const InputError& e) {  // the trainer's messages do not name the file
      throw InputError("--resume: '" + out + "/checkpoint.bin': " + e.what());
    }
    sink.resume(files.resume_metrics(trainer.iteration()), trainer.iteration());
    if (!quiet) {
      std::fprintf(stderr, "resuming %s at iteration %d\n", out.c_str(), trainer.iteration());
    }
  }
  const harness::DriveOutcome outcome =
      harness::drive_agent(trainer, sink, checkpoint_every, nullptr);
  if (outcome.result == harness::DriveResult::kFailed) {
    std::fprintf(stderr, "\ncodelevel train: run %s\n", outcome.reason.c_str());
    return 3;
  }
  if (!quiet) std::fprintf(stderr, "\n");
  const std::vector<double>& curve = sink.curve();
  const double final5 = stats::score_final5(curve);
  const double maxs = stats::score_max(curve);
  const double secs = sink.seconds();
  files.write_summary(final5, maxs, secs);
  std::printf("%s %s seed %llu: final5 %.1f  max %.1f  (%d iterations, %.1f s) -> %s\n",
              algo.c_str(), env.c_str(), static_cast<unsigned long long>(seed), final5, maxs,
              config.iterations, secs, out.c_str());
  return 0;
}

}  // namespace codelevel::cli
