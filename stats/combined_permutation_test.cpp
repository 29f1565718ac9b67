#include "stats/combined_permutation_test.h"

#include <cmath>

#include "common/error.h"

namespace codelevel::stats {

CombinedPermutationTest combine_permutation_tests(
    const std::vector<const PermutationTest*>& tests) {
  if (tests.empty()) throw InputError("combined permutation test: no tests to combine");
  const std::size_t draws = tests.front()->null_diffs.size();
  CombinedPermutationTest c;
  c.null.assign(draws, 0.0);
  for (const PermutationTest* t : tests) {
    if (t->null_diffs.size() != draws) {
      throw InputError("combined permutation test: the tests hold different numbers of draws");
    }
    const double scale = t->pooled_sd * std::sqrt(1.0 / t->n_a + 1.0 / t->n_b);
    const double w = scale > 0.0 ? 1.0 / scale : 0.0;
    c.weights.push_back(w);
    if (w == 0.0) continue;
    ++c.tests;
    c.statistic += w * t->diff;
    for (std::size_t k = 0; k < draws; ++k) c.null[k] += w * t->null_diffs[k];
  }
  c.p_value = monte_carlo_p(c.null, c.statistic);
  return c;
}

}  // namespace codelevel::stats
