// PPO updates exactly as Trainer performs them (Hopper-v2 ppo preset: value clipping off, no
// gradient clipping, Adam eps 1e-5): one 64-sample minibatch update (value step + policy step)
// and one full iteration (10 value epochs then 10 policy epochs, 32 shuffled minibatches each).
// The *Humanoid variants use Humanoid-v2's shapes (obs 376, act 17), where the update is the
// part of a run that is not physics.
#include <benchmark/benchmark.h>

#include <numeric>

#include "algos/optimizer.h"
#include "algos/ppo_loss.h"
#include "algos/value_loss.h"
#include "bench/fixtures.h"

namespace codelevel::bench {
namespace {

// Everything one PPO update touches: both nets, both Adams, both losses, a rollout.
struct PpoSetup {
  // Networks for obs_dim-dimensional observations and act_dim-dimensional actions.
  PpoSetup(int obs_dim, int act_dim)
      : policy(make_policy(obs_dim, act_dim)), vf(make_value_function(obs_dim)) {}
  GaussianPolicy policy;
  ValueFunction vf;
  SyntheticRollout batch = make_rollout(policy, vf);
  Optimizer policy_opt{OptimizerKind::kAdam, policy.num_params(),
                       AdamConfig{3e-4, 0.9, 0.999, 1e-5}};
  Optimizer value_opt{OptimizerKind::kAdam, vf.num_params(), AdamConfig{2.5e-4, 0.9, 0.999, 1e-5}};
  PpoLoss ppo_loss{PpoLossConfig{0.2, 0.0}};
  ValueLoss value_loss{ValueLossConfig{false, 0.2}};
  Vector grad_policy = Vector::Zero(policy.num_params());
  Vector grad_value = Vector::Zero(vf.num_params());

  // Value step then policy step on the rollout columns `idx`; returns the policy loss.
  Real minibatch(std::span<const int> idx) {
    value_loss.evaluate(vf, batch.obs, batch.targets, batch.values, batch.not_done, idx,
                        grad_value);
    value_opt.step(vf.params(), grad_value);
    const PpoLossResult r = ppo_loss.evaluate(policy, batch.obs, batch.actions, batch.log_probs,
                                              batch.advantages, idx, grad_policy);
    policy_opt.step(policy.params(), grad_policy);
    return r.loss;
  }
};

// One minibatch update of both networks on 64 samples.
void ppo_minibatch_update(benchmark::State& state, int obs_dim, int act_dim) {
  PpoSetup s(obs_dim, act_dim);
  const auto parts = make_minibatches(kRolloutSteps, kRolloutSteps / kMinibatch);
  std::size_t j = 0;
  Real sink = 0;
  for (auto _ : state) {
    sink += s.minibatch(parts[j]);
    j = (j + 1) % parts.size();
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations() * kMinibatch);
  state.counters["samples"] = kMinibatch;
}
void BM_PpoMinibatchUpdate(benchmark::State& state) {
  ppo_minibatch_update(state, kObsDim, kActDim);
}
BENCHMARK(BM_PpoMinibatchUpdate);
void BM_PpoMinibatchUpdateHumanoid(benchmark::State& state) {
  ppo_minibatch_update(state, kHumanoidObsDim, kHumanoidActDim);
}
BENCHMARK(BM_PpoMinibatchUpdateHumanoid);

// A full PPO update of one iteration: 10 value epochs, then 10 policy epochs, each over 32
// minibatches of a fresh permutation (Trainer::value_step / ppo_policy_step). Items = env steps.
void ppo_iteration(benchmark::State& state, int obs_dim, int act_dim) {
  PpoSetup s(obs_dim, act_dim);
  constexpr int kEpochs = 10, kParts = 32;
  std::vector<int> order(kRolloutSteps);
  Rng shuffle_rng(5);
  Real sink = 0;
  for (auto _ : state) {
    for (int e = 0; e < kEpochs; ++e) {
      std::iota(order.begin(), order.end(), 0);
      shuffle_rng.shuffle(order);
      for (int j = 0; j < kParts; ++j) {
        std::span<const int> idx(order.data() + j * kMinibatch, kMinibatch);
        sink += s.value_loss
                    .evaluate(s.vf, s.batch.obs, s.batch.targets, s.batch.values, s.batch.not_done,
                              idx, s.grad_value)
                    .loss;
        s.value_opt.step(s.vf.params(), s.grad_value);
      }
    }
    for (int e = 0; e < kEpochs; ++e) {
      std::iota(order.begin(), order.end(), 0);
      shuffle_rng.shuffle(order);
      for (int j = 0; j < kParts; ++j) {
        std::span<const int> idx(order.data() + j * kMinibatch, kMinibatch);
        sink += s.ppo_loss
                    .evaluate(s.policy, s.batch.obs, s.batch.actions, s.batch.log_probs,
                              s.batch.advantages, idx, s.grad_policy)
                    .loss;
        s.policy_opt.step(s.policy.params(), s.grad_policy);
      }
    }
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations() * kRolloutSteps);
  state.counters["minibatch_updates"] = 2 * kEpochs * kParts;
}
void BM_PpoIteration(benchmark::State& state) { ppo_iteration(state, kObsDim, kActDim); }
BENCHMARK(BM_PpoIteration)->Unit(benchmark::kMillisecond);
void BM_PpoIterationHumanoid(benchmark::State& state) {
  ppo_iteration(state, kHumanoidObsDim, kHumanoidActDim);
}
BENCHMARK(BM_PpoIterationHumanoid)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace codelevel::bench
