// Generalised advantage estimation over one 2048-step rollout.
#include <benchmark/benchmark.h>

#include "algos/gae.h"
#include "bench/fixtures.h"

namespace codelevel::bench {
namespace {

// compute_gae() on T = 2048 steps (gamma 0.99, lambda 0.95); items = steps.
void BM_Gae(benchmark::State& state) {
  GaussianPolicy policy = make_policy();
  const ValueFunction vf = make_value_function();
  const SyntheticRollout b = make_rollout(policy, vf);
  Vector adv, targets;
  for (auto _ : state) {
    compute_gae(b.rewards, b.values, b.not_done, 0.99, 0.95, adv, targets);
    benchmark::DoNotOptimize(adv.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kRolloutSteps);
}
BENCHMARK(BM_Gae);

}  // namespace
}  // namespace codelevel::bench
