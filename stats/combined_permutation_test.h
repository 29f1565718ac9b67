// One test of several independent two-sample permutation tests together (a study's cells against
// a reference store): is there a difference common to all of them? The statistic is the sum of
// the tests' standardised differences,
//   S = sum_k w_k T_k,   w_k = 1 / (pooled_sd_k sqrt(1/n_a,k + 1/n_b,k)),
// each term having mean 0 and variance 1 over its permutations (the permutation variance of a
// difference in means is pooled_sd^2 (1/n_a + 1/n_b)), so S has variance K, the number of tests
// with a spread (a test whose pooled values are all equal has weight 0). Its permutation
// distribution is that of the product of the tests' own: the tests draw their permutations from
// independent streams, so draw k of every test together is one draw of S,
//   S_k = sum_j w_j T_{j,k},
// and the two-sided p is monte_carlo_p(S_k, S) (stats/permutation_test.h). Every test must hold
// the same number of draws.
#pragma once

#include <vector>

#include "stats/permutation_test.h"

namespace codelevel::stats {

// The combined test of several permutation tests.
struct CombinedPermutationTest {
  double statistic = 0.0;       // S
  std::vector<double> weights;  // w_k, in the input's order (0: no spread)
  int tests = 0;                // K: tests with a nonzero weight
  double p_value = 1.0;         // two-sided Monte-Carlo p of S
  std::vector<double> null;     // S_k, k = 0..B-1
};

// Combines `tests` (header). Throws codelevel::InputError if there are none or their numbers of
// draws differ.
CombinedPermutationTest combine_permutation_tests(const std::vector<const PermutationTest*>& tests);

}  // namespace codelevel::stats
