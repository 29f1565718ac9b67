// What an iteration of training costs on this machine, for estimates before a sweep
// (`codelevel sweep/slurm --estimate`). Two calibrations:
//   measured  a short in-process calibration: a few iterations of the `ppo` and of the `trpo`
//             preset on each task (diagnostics off), repeated kCalibrationRepeats times (the
//             same work each time; the repeat with the least CPU time counts, since a busy
//             neighbour inflates even thread CPU time), timed phase by phase in thread CPU time and
//             cached in a small file keyed by the CPU model and the numerics version; a config's
//             iteration then costs rollout x env steps (training + heldout batch) + value epochs
//             x samples + policy (PPO: epochs x samples; TRPO: samples), so PPO and TRPO differ in
//             update cost and diagnostics add env steps; the rollout is scaled by a per-task
//             factor for the later, learned part of a run (learned_rollout_factor);
//   store     the measured `cpu_seconds` (the training thread's CPU time, not wall time, which
//             on a shared machine is several times larger) of finished runs in a store, trained
//             on this host with this numerics version: CPU seconds per simulated env step
//             (heldout batches included) for each (algorithm preset, task). Runs of stores
//             written before format 3 have no CPU time and do not calibrate.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "algos/train_config.h"
#include "results/store.h"

namespace codelevel::harness {

// Repeats of a measured calibration; the least CPU time of them counts.
inline constexpr int kCalibrationRepeats = 3;

// The measured phase costs of one (policy step method, task) on this machine.
struct StepCost {
  std::string step;                     // "ppo" or "trpo"
  std::string env;                      // task id
  double rollout_per_env_step = 0.0;    // [s] policy sampling + physics + normalisers, per env step
  double gae_per_sample = 0.0;          // [s] value prediction + GAE, per training sample
  double value_per_sample_epoch = 0.0;  // [s] value step, per sample and epoch
  double policy_per_unit = 0.0;         // [s] PPO: per sample and epoch; TRPO: per sample
  double calibration_seconds = 0.0;     // [s] CPU time the calibration took
};

// The measured cost of finished runs of one (preset, task).
struct StoreRate {
  double seconds = 0.0;    // [s] sum of runs.cpu_seconds (training thread CPU time)
  double env_steps = 0.0;  // sum of their simulated env steps (training + heldout)
  int runs = 0;            // finished runs summed
  // Seconds per simulated env step.
  double per_env_step() const { return env_steps > 0 ? seconds / env_steps : 0.0; }
};

// Env steps that iterations [from, to) of `config` simulate: the training batches plus one
// heldout batch on every iteration with diagnostics (iteration % diagnostics_every == 0).
std::int64_t simulated_env_steps(const TrainConfig& config, int from, int to);

// How much more a full-budget run's rollout costs per env step than the calibration's first
// iterations (a learning policy keeps the body up longer and in other contacts): the full-run
// thread CPU time of one agent of the `step` preset against the calibration's prediction, minus
// the update: the task's TaskInfo::rollout_factor_ppo / _trpo (envs/<task>.h). Measured on vm-epyc
// (BENCHMARKS.md, "Cost estimates"); a constant of the physics, not of the machine.
double learned_rollout_factor(const std::string& step, const std::string& env);

// The predicted CPU seconds of iterations [from, to) of `config` under `cost` (the rollout scaled
// by learned_rollout_factor).
double predicted_seconds(const StepCost& cost, const TrainConfig& config, int from, int to);

// The cache file of measured calibrations: $XDG_CACHE_HOME/codelevel/step-costs.tsv, else
// $HOME/.cache/codelevel/step-costs.tsv (empty if neither variable is set).
std::string step_cost_cache_path();

// The machine and build a calibration belongs to: the CPU model name, the numerics version and
// the calibration method (its repeats).
std::string calibration_key();

// Measured calibrations for every (step, env) in `needed`: from the cache file if it holds them
// for calibration_key() (unless `recalibrate`), else measured now (`iterations` iterations of the
// `ppo` or `trpo` preset, seed 0, diagnostics off) and written back to the cache (best effort: an
// unwritable cache is not an error). `measured_now` receives the pairs measured in this call.
std::map<std::pair<std::string, std::string>, StepCost> calibrate_step_costs(
    const std::vector<std::pair<std::string, std::string>>& needed, bool recalibrate,
    int iterations, std::vector<std::pair<std::string, std::string>>* measured_now);

// Measures one (step, env) now: `iterations` iterations of the `step` preset on `env`.
StepCost measure_step_cost(const std::string& step, const std::string& env, int iterations);

// The measured cost of the finished runs in `store` trained on `host` with the numerics version
// `numerics`, per (algorithm preset, task).
std::map<std::pair<std::string, std::string>, StoreRate> store_rates(const results::Store& store,
                                                                     const std::string& host,
                                                                     const std::string& numerics);

}  // namespace codelevel::harness
