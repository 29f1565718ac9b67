// Two-sample permutation test of the difference in means, for regression checks at small sample
// sizes (2 to 8 agents against a reference's 30): under H0 "both samples come from one
// distribution" the n_a + n_b values are exchangeable, so the test holds its level at any sample
// size and whatever the scores' distribution, unlike Welch's test, whose variance estimate and
// degrees of freedom come from 2 to 4 values.
//
// Scheme (fixed, so a (samples, seed) pair always gives the same p): the statistic is
// T = mean(a) - mean(b). One codelevel::Rng seeded with `seed` draws B permutations; permutation
// k picks the n_a values of its first arm by a partial Fisher-Yates shuffle (rng.below) of the
// pooled values (a then b, the shuffle continuing from permutation k - 1's order), and T_k is
// sum(first n_a) / n_a - (total - sum(first n_a)) / n_b. The two-sided Monte-Carlo p is
//   p = (1 + #{k : |T_k| >= |T|}) / (B + 1),
// valid at every B (Phipson & Smyth 2010); |T_k| >= |T| is judged with a relative slack of 1e-9
// so that a permutation holding the observed split counts despite rounding.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace codelevel::stats {

// The permutation test of mean(a) - mean(b) and its permutation distribution.
struct PermutationTest {
  double diff = 0.0;               // mean(a) - mean(b), score units
  int n_a = 0;                     // values of arm a
  int n_b = 0;                     // values of arm b
  double pooled_sd = 0.0;          // sd (divisor n - 1) of the n_a + n_b values together; the
                                   // same for every permutation
  double p_value = 1.0;            // two-sided Monte-Carlo p (header)
  std::vector<double> null_diffs;  // T_k of the B permutations, in draw order
};

// Permutation test of a against b with `resamples` (B >= 1) permutations from an Rng seeded with
// `seed`. Throws codelevel::InputError if an arm is empty, a value is not finite, or B < 1.
PermutationTest permutation_test(std::span<const double> a, std::span<const double> b,
                                 int resamples, std::uint64_t seed);

// The Monte-Carlo p of `observed` against the draws `null` of its statistic under H0:
// (1 + #{|null_k| >= |observed|}) / (B + 1), with the header's slack.
double monte_carlo_p(std::span<const double> null, double observed);

}  // namespace codelevel::stats
