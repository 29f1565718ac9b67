// The core's float32 multiply-add peak (common/fma_peak.h: 12 independent chains of the widest
// vector FMAs on registers only), to set the network updates' measured multiply-add rate
// against. Items = scalar multiply-adds.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "common/fma_peak.h"

namespace codelevel::bench {
namespace {

// 1024 rounds of the chains per benchmark iteration.
void BM_FmaPeakFloat32(benchmark::State& state) {
  constexpr int kRounds = 1024;
  float sink = 0;
  for (auto _ : state) {
    sink += fma_peak_rounds(kRounds);
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(state.iterations() * kRounds *
                          static_cast<std::int64_t>(fma_peak_multiply_adds_per_round()));
  state.counters["lanes"] = fma_peak_lanes();
}
BENCHMARK(BM_FmaPeakFloat32);

}  // namespace
}  // namespace codelevel::bench
