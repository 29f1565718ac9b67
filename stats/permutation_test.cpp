#include "stats/permutation_test.h"

#include <cmath>
#include <numeric>

#include "common/error.h"
#include "common/rng.h"

namespace codelevel::stats {

double monte_carlo_p(std::span<const double> null, double observed) {
  const double bar = std::abs(observed) * (1.0 - 1e-9);
  std::size_t at_least = 0;
  for (double t : null) at_least += std::abs(t) >= bar;
  return (1.0 + static_cast<double>(at_least)) / (static_cast<double>(null.size()) + 1.0);
}

PermutationTest permutation_test(std::span<const double> a, std::span<const double> b,
                                 int resamples, std::uint64_t seed) {
  if (a.empty() || b.empty()) throw InputError("permutation test: an arm has no values");
  if (resamples < 1) throw InputError("permutation test: resamples must be >= 1");
  std::vector<double> pooled(a.begin(), a.end());
  pooled.insert(pooled.end(), b.begin(), b.end());
  for (double v : pooled) {
    if (!std::isfinite(v)) throw InputError("permutation test: a value is not finite");
  }
  PermutationTest t;
  t.n_a = static_cast<int>(a.size());
  t.n_b = static_cast<int>(b.size());
  const double total = std::accumulate(pooled.begin(), pooled.end(), 0.0);
  const double sum_a = std::accumulate(a.begin(), a.end(), 0.0);
  t.diff = sum_a / t.n_a - (total - sum_a) / t.n_b;
  const double n = static_cast<double>(pooled.size());
  const double mean = total / n;
  double ss = 0.0;
  for (double v : pooled) ss += (v - mean) * (v - mean);
  t.pooled_sd = pooled.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0;
  Rng rng(seed);
  t.null_diffs.reserve(static_cast<std::size_t>(resamples));
  const std::size_t size = pooled.size();
  for (int k = 0; k < resamples; ++k) {
    double s = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::size_t j = i + static_cast<std::size_t>(rng.below(size - i));
      std::swap(pooled[i], pooled[j]);
      s += pooled[i];
    }
    t.null_diffs.push_back(s / t.n_a - (total - s) / t.n_b);
  }
  t.p_value = monte_carlo_p(t.null_diffs, t.diff);
  return t;
}

}  // namespace codelevel::stats
