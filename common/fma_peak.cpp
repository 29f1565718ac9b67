#include "common/fma_peak.h"

#include <algorithm>
#include <cmath>

#include "common/thread_cpu_time.h"

#if defined(__AVX512F__) || (defined(__AVX2__) && defined(__FMA__))
#include <immintrin.h>
#endif

// GCC 12 flags the undefined-vector idiom inside avx512fintrin.h's set1 (a false positive).
#pragma GCC diagnostic ignored "-Wuninitialized"

namespace codelevel {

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

}  // namespace

int fma_peak_lanes() { return kLanes; }

int fma_peak_multiply_adds_per_round() { return kChains * kLanes; }

float fma_peak_rounds(int rounds) {
  Packet acc[kChains];
  for (int i = 0; i < kChains; ++i) acc[i] = set1(static_cast<float>(i));
  const Packet b = set1(1.0000001f), c = set1(1e-7f);
  for (int r = 0; r < rounds; ++r) {
#pragma GCC unroll 12
    for (int i = 0; i < kChains; ++i) acc[i] = fma(acc[i], b, c);
  }
  float s = 0;
  for (int i = 0; i < kChains; ++i) s += sum(acc[i]);
  return s;
}

double measure_fma_peak(int trials) {
  constexpr int kRounds = 1 << 20;
  double best = 0;
  volatile float sink = 0;
  for (int t = 0; t < std::max(trials, 1); ++t) {
    const double t0 = thread_cpu_seconds();
    sink = sink + fma_peak_rounds(kRounds);
    const double dt = thread_cpu_seconds() - t0;
    if (dt > 0) {
      best = std::max(best, static_cast<double>(kRounds) * fma_peak_multiply_adds_per_round() / dt);
    }
  }
  return best;
}

}  // namespace codelevel
