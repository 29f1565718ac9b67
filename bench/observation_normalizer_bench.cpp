// Observation normaliser update (push into the running stats, normalise, clip) per env step, at
// Hopper's (11), Walker2d's (17) and Humanoid's (376) observation sizes.
#include <benchmark/benchmark.h>

#include "algos/observation_normalizer.h"
#include "common/rng.h"

namespace codelevel::bench {
namespace {

// ObservationNormalizer::filter() on one observation of state.range(0) dimensions.
void BM_ObservationNormalizerFilter(benchmark::State& state) {
  const int dim = static_cast<int>(state.range(0));
  ObservationNormalizer norm(dim, true, 10.0);
  Rng rng(8);
  constexpr int kPool = 256;
  Eigen::MatrixXd raw(dim, kPool);  // raw observations are double, as the env returns them
  for (int j = 0; j < kPool; ++j)
    for (int i = 0; i < dim; ++i) raw(i, j) = rng.normal();
  Vector out(dim);
  int j = 0;
  for (auto _ : state) {
    norm.filter(raw.col(j), out);
    j = (j + 1) % kPool;
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ObservationNormalizerFilter)->Arg(11)->Arg(17)->Arg(376);

}  // namespace
}  // namespace codelevel::bench
