// Bootstrap CI of the mean of 80 agents' scores with 1000 resamples (paper Tables 2-3).
#include <benchmark/benchmark.h>

#include <vector>

#include "common/rng.h"
#include "stats/bootstrap.h"

namespace codelevel::bench {
namespace {

// stats::bootstrap_mean_ci() with the given method; items = resampled draws (80 x 1000).
void BM_BootstrapMeanCi(benchmark::State& state, stats::CiMethod method) {
  constexpr int kAgents = 80, kResamples = 1000;
  Rng rng(9);
  std::vector<double> scores(kAgents);
  for (double& s : scores) s = 2000.0 + 500.0 * rng.normal();
  stats::BootstrapParams params;
  params.resamples = kResamples;
  params.method = method;
  for (auto _ : state) {
    const stats::MeanCi ci = stats::bootstrap_mean_ci(scores, params);
    benchmark::DoNotOptimize(ci.lo);
  }
  state.SetItemsProcessed(state.iterations() * kAgents * kResamples);
}
BENCHMARK_CAPTURE(BM_BootstrapMeanCi, percentile, stats::CiMethod::percentile)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BootstrapMeanCi, bca, stats::CiMethod::bca)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace codelevel::bench
