// The core's float32 multiply-add peak: 12 independent chains of vector FMAs on registers only
// (the widest vectors the build targets), to set the network updates' measured multiply-add
// rate against. Items = scalar multiply-adds.
#include <benchmark/benchmark.h>
#include <immintrin.h>

#include <cmath>

// GCC 12 flags the undefined-vector idiom inside avx512fintrin.h's set1 (a false positive).
#pragma GCC diagnostic ignored "-Wuninitialized"

namespace codelevel::bench {
namespace {

constexpr int kChains = 12;  // independent accumulators, enough to cover FMA latency x pipes

#if defined(__AVX512F__)
using Packet = __m512;
constexpr int kLanes = 16;
inline Packet set1(float v) { return _mm512_set1_ps(v); }
inline Packet fma(Packet a, Packet b, Packet c) { return _mm512_fmadd_ps(a, b, c); }
inline float sum(Packet a) { return _mm512_reduce_add_ps(a); }
#elif defined(__AVX2__) && defined(__FMA__)
using Packet = __m256;
constexpr int kLanes = 8;
inline Packet set1(float v) { return _mm256_set1_ps(v); }
inline Packet fma(Packet a, Packet b, Packet c) { return _mm256_fmadd_ps(a, b, c); }
inline float sum(Packet a) {
  alignas(32) float t[8];
  _mm256_store_ps(t, a);
  float s = 0;
  for (float v : t) s += v;
  return s;
}
#else
using Packet = float;
constexpr int kLanes = 1;
inline Packet set1(float v) { return v; }
inline Packet fma(Packet a, Packet b, Packet c) { return std::fma(a, b, c); }
inline float sum(Packet a) { return a; }
#endif

// 1024 rounds of kChains vector FMAs per benchmark iteration.
void BM_FmaPeakFloat32(benchmark::State& state) {
  Packet acc[kChains];
  for (int i = 0; i < kChains; ++i) acc[i] = set1(static_cast<float>(i));
  const Packet b = set1(1.0000001f), c = set1(1e-7f);
  constexpr int kRounds = 1024;
  for (auto _ : state) {
    for (int r = 0; r < kRounds; ++r) {
#pragma GCC unroll 12
      for (int i = 0; i < kChains; ++i) acc[i] = fma(acc[i], b, c);
    }
  }
  float s = 0;
  for (int i = 0; i < kChains; ++i) s += sum(acc[i]);
  benchmark::DoNotOptimize(s);
  state.SetItemsProcessed(state.iterations() * kRounds * kChains * kLanes);
  state.counters["lanes"] = kLanes;
}
BENCHMARK(BM_FmaPeakFloat32);

}  // namespace
}  // namespace codelevel::bench
