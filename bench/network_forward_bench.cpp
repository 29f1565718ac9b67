// Forward passes of the two networks: policy sampling at batch 1 (the rollout's per-step cost),
// policy mean forward at batch 1 and 2048 (the GAE/diagnostic batch), value forward likewise.
#include <benchmark/benchmark.h>

#include "bench/fixtures.h"

namespace codelevel::bench {
namespace {

// policy.sample(): batch-1 forward + Gaussian draw + log-prob, as called once per env step.
void BM_PolicySample(benchmark::State& state) {
  GaussianPolicy policy = make_policy();
  Rng rng(7);
  Vector obs = Vector::Random(kObsDim), action(kActDim);
  Real sink = 0;
  for (auto _ : state) {
    sink += policy.sample(obs, rng, action);
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PolicySample);

// Policy mean-network forward on a batch of state.range(0) observations.
void BM_PolicyForward(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  GaussianPolicy policy = make_policy();
  GaussianPolicyWorkspace ws;
  ws.resize(policy, n);
  ws.mlp.input() = Matrix::Random(kObsDim, n);
  for (auto _ : state) {
    policy.forward(ws);
    benchmark::DoNotOptimize(ws.mean().data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_PolicyForward)->Arg(1)->Arg(kRolloutSteps);

// Value-network forward on a batch of state.range(0) observations.
void BM_ValueForward(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  ValueFunction vf = make_value_function();
  MlpWorkspace ws(vf.net(), n);
  ws.input() = Matrix::Random(kObsDim, n);
  for (auto _ : state) {
    vf.forward(ws);
    benchmark::DoNotOptimize(ws.output().data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_ValueForward)->Arg(1)->Arg(kRolloutSteps);

}  // namespace
}  // namespace codelevel::bench
