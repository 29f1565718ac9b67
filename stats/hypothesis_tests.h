// Two-sample tests for comparing algorithms' per-agent scores on one task: Welch's t-test
// (unequal variances) and the Mann-Whitney U test (normal approximation with tie correction).
// Both p-values are two-sided and use Boost.Math distributions.
#pragma once

#include <span>

namespace codelevel::stats {

// Result of Welch's t-test of mean(x) = mean(y).
struct WelchResult {
  double t = 0.0;        // (mean_x - mean_y) / sqrt(s_x^2/n_x + s_y^2/n_y), unbiased variances
  double df = 0.0;       // Welch-Satterthwaite degrees of freedom (real-valued)
  double p_value = 0.0;  // two-sided p, 2 * P(T_df > |t|); NaN if both variances are 0
};

// Welch's t-test. Throws codelevel::InputError if either sample has fewer than 2 values or
// holds a non-finite value (NaN or +-inf).
WelchResult welch_t_test(std::span<const double> x, std::span<const double> y);

// Result of the Mann-Whitney U test of "x and y come from the same distribution".
struct MannWhitneyResult {
  double u = 0.0;        // U of x: #pairs with x_i > y_j + 0.5 * #ties (scipy's statistic)
  double z = 0.0;        // standardised U_x (after continuity correction toward the mean)
  double p_value = 0.0;  // two-sided p from the normal approximation; NaN if all values tie
};

// Mann-Whitney U with average ranks for ties, mean n_x n_y / 2 and tie-corrected variance
// n_x n_y / 12 * ((n + 1) - sum(t^3 - t) / (n (n - 1))); with `continuity` (default, as
// scipy.stats.mannwhitneyu(method="asymptotic")) |U_x - mean| is reduced by 0.5, and
// p = min(1, 2 * (1 - Phi((|U_x - mean| - 0.5) / sd))). Throws codelevel::InputError if either
// sample is empty or holds a non-finite value.
MannWhitneyResult mann_whitney_u(std::span<const double> x, std::span<const double> y,
                                 bool continuity = true);

}  // namespace codelevel::stats
