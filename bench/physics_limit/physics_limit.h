// The physics-limit benchmark (`codelevel bench physics-limit`): times a training run
// (Trainer::run_iteration) and the physics alone for the same number of simulated env steps with
// uniform random actions (Task::step with resets), and the bare simulator loop of the same model,
// interleaved iteration by iteration; wall clock and thread CPU time, per repeat.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "algos/train_config.h"

namespace codelevel::bench {

// Wall-clock and thread-CPU seconds of one timed section.
struct Timing {
  double wall = 0.0;  // [s]
  double cpu = 0.0;   // [s] this thread
};

// One repeat: the training run, each iteration followed by the physics alone (and the bare
// loop) for the env steps that iteration simulated, so that a drift of the machine's speed
// during the repeat affects both sides alike.
struct RepeatTiming {
  Timing trainer, physics, bare;                       // summed over the iterations
  double rollout = 0, gae = 0, value = 0, policy = 0;  // [s] per-phase wall time (summed)
  std::int64_t simulated_steps = 0;                    // training + heldout env steps
  double fma_peak = 0.0;  // [multiply-adds/s] float32 FMA peak measured after the repeat
};

// Every repeat of one benchmark and the medians over them.
struct PhysicsLimitResult {
  std::vector<RepeatTiming> repeats;
  double trainer_wall = 0, trainer_cpu = 0;  // [s] medians
  double physics_wall = 0, physics_cpu = 0;  // [s] medians
  double bare_wall = 0, bare_cpu = 0;        // [s] medians
  double ratio_wall = 0, ratio_cpu = 0;      // medians of per-repeat trainer / physics
  double rollout = 0;                        // [s] median rollout phase
  double fma_peak = 0;                       // [multiply-adds/s] median peak
  // Share of the simulated env steps that are training steps (the rest: heldout batches).
  double train_share = 1.0;
  // PPO only: multiply-adds of one iteration's value + policy epochs (0 for TRPO).
  double update_multiply_adds = 0;
};

// Runs `repeats` repeats of `config` (agent seed `seed`; the physics' actions from seed + 1000 +
// repeat), calling `on_repeat(index, timing)` after each.
PhysicsLimitResult run_physics_limit(
    const TrainConfig& config, int repeats, std::uint64_t seed,
    const std::function<void(int, const RepeatTiming&)>& on_repeat);

// Multiply-adds of one sample's forward + backward pass through in -> hidden... -> out: every
// layer's product forward and its weight gradient, plus the input gradient of every layer but
// the first (the input needs none).
double mlp_multiply_adds(int in, const std::vector<int>& hidden, int out);

}  // namespace codelevel::bench
