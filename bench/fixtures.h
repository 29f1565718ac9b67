// Synthetic inputs shared by the micro-benchmarks: a Hopper-shaped (obs 11, act 3) policy and
// value net with orthogonal init, and a fake 2048-step rollout drawn from that policy (so the
// PPO ratios start at 1 exactly as in training). Nothing here touches the physics.
#pragma once

#include <vector>

#include "algos/gaussian_policy.h"
#include "algos/real.h"
#include "algos/value_function.h"
#include "common/rng.h"

namespace codelevel::bench {

// Observation size of Hopper-v2 (and of the peer script).
inline constexpr int kObsDim = 11;
// Action size of Hopper-v2.
inline constexpr int kActDim = 3;
// Observation size of Humanoid-v2.
inline constexpr int kHumanoidObsDim = 376;
// Action size of Humanoid-v2.
inline constexpr int kHumanoidActDim = 17;
// Env steps per iteration (T) of every preset.
inline constexpr int kRolloutSteps = 2048;
// PPO minibatch size: T / num_minibatches = 2048 / 32.
inline constexpr int kMinibatch = 64;

// A fake rollout batch (columns are time steps) with everything the updates read.
struct SyntheticRollout {
  Matrix obs;         // obs_dim x T, standard normal (as normalised observations)
  Matrix actions;     // act_dim x T, sampled from the policy
  Vector log_probs;   // T, sampling-time log-probs
  Vector advantages;  // T, standard normal
  Vector values;      // T, V_old(s_t)
  Vector targets;     // T, values + advantages
  Vector rewards;     // T, standard normal
  Vector not_done;    // T, 0 every 97th step, else 1
};

// Orthogonally initialised policy of the benchmark shapes.
GaussianPolicy make_policy(int obs_dim = kObsDim, int act_dim = kActDim, std::uint64_t seed = 1);

// Orthogonally initialised value function of the benchmark shapes.
ValueFunction make_value_function(int obs_dim = kObsDim, std::uint64_t seed = 2);

// A rollout of T steps drawn from `policy` (which is only used through sample()).
SyntheticRollout make_rollout(GaussianPolicy& policy, const ValueFunction& vf,
                              int steps = kRolloutSteps, std::uint64_t seed = 3);

// The minibatch index lists of one epoch: a shuffled permutation of 0..T-1 cut into k parts.
std::vector<std::vector<int>> make_minibatches(int steps, int k, std::uint64_t seed = 4);

}  // namespace codelevel::bench
