// One TRPO policy step on a 2048-sample rollout (trpo preset: FVP on 10% of the states, 10 CG
// iterations, damping 0.1, delta 0.01, up to 10 line-search halvings), from the same parameters
// every time. Also the Fisher-vector product alone (204 states), the CG inner operation.
#include <benchmark/benchmark.h>

#include "algos/fisher_vector_product.h"
#include "algos/trpo_step.h"
#include "bench/fixtures.h"

namespace codelevel::bench {
namespace {

// trpo_step() end to end; the policy is reset to theta0 before each step.
void BM_TrpoStep(benchmark::State& state) {
  GaussianPolicy policy = make_policy();
  const ValueFunction vf = make_value_function();
  const SyntheticRollout b = make_rollout(policy, vf);
  const Vector theta0 = policy.params();
  Rng fisher_rng(6);
  TrpoConfig config;
  double tries = 0, accepted = 0;
  for (auto _ : state) {
    policy.params() = theta0;
    const TrpoResult r =
        trpo_step(policy, b.obs, b.actions, b.log_probs, b.advantages, config, fisher_rng);
    tries += r.tries;
    accepted += r.accepted_step >= 0 ? 1 : 0;
    benchmark::DoNotOptimize(policy.params().data());
  }
  state.SetItemsProcessed(state.iterations() * kRolloutSteps);
  state.counters["line_search_tries"] = tries / static_cast<double>(state.iterations());
  state.counters["accepted"] = accepted / static_cast<double>(state.iterations());
}
BENCHMARK(BM_TrpoStep)->Unit(benchmark::kMillisecond);

// One damped Fisher-vector product on int(0.1 * 2048) = 204 states.
void BM_FisherVectorProduct(benchmark::State& state) {
  GaussianPolicy policy = make_policy();
  const ValueFunction vf = make_value_function();
  const SyntheticRollout b = make_rollout(policy, vf);
  const int m = kRolloutSteps / 10;
  FisherVectorProduct fvp(policy, b.obs.leftCols(m), 0.1);
  Vector v = Vector::Random(policy.num_params()), out(policy.num_params());
  for (auto _ : state) {
    fvp.apply(v, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * m);
}
BENCHMARK(BM_FisherVectorProduct);

}  // namespace
}  // namespace codelevel::bench
