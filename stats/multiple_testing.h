// Family-wise error control for a set of tests checked together (a study's cells against the
// paper or a reference store): Holm's step-down procedure (Holm, "A simple sequentially rejective
// multiple test procedure", Scand. J. Statist. 1979).
//
// With the m p-values sorted ascending, p_(1) <= ... <= p_(m), the adjusted values are
//   q_(k) = max_{j <= k} min(1, (m - j + 1) p_(j)),
// and rejecting every hypothesis with q < alpha keeps the probability of any false rejection
// <= alpha, under any dependence between the tests. Every adjusted value is at most m times its
// p-value (Bonferroni) and at least the p-value itself.
#pragma once

#include <span>
#include <vector>

namespace codelevel::stats {

// Holm-adjusted p-values, in the input's order; NaN entries are not tests of the family (they
// neither count in m nor change the others) and stay NaN. Throws codelevel::InputError for a
// value outside [0, 1] or an infinite one.
std::vector<double> holm_adjusted(std::span<const double> p_values);

// Number of tests in a family: the non-NaN entries of `p_values`.
int family_size(std::span<const double> p_values);

}  // namespace codelevel::stats
