// Critical values, power and confidence intervals from a permutation distribution under the
// shift model: a true effect e moves the statistic by e and leaves its permutation distribution
// otherwise as it is (exact for a location shift of one arm's values when the pooled spread is
// unchanged; approximate otherwise, and optimistic by the spread the shift adds to the pooled
// values). `null` holds B draws T_k of the statistic under H0 (stats/permutation_test.h).
//   critical c(alpha):  the (J + 1)-th largest |T_k|, J = ceil(alpha (B + 1) - 1) - 1 the most
//                       draws that may exceed |T| for the Monte-Carlo p to stay below alpha; a
//                       statistic beyond c has p < alpha (+infinity when J < 0: B too small).
//   CI at 1 - alpha:    T +- c(alpha).
//   power(e):           #{k : |T_k + e| > c} / B.
//   smallest detectable difference with power p: max(c - T_(B - ceil(pB)), c + T_(ceil(pB) - 1))
//                       over the ascending order statistics T_(0..B-1): one tail in each
//                       direction, the far tail neglected, so the power there is at least p.
#pragma once

#include <span>

namespace codelevel::stats {

// The critical value c(alpha) of the Monte-Carlo permutation test (header); `alpha` in (0, 1).
// Throws codelevel::InputError for an empty `null` or alpha outside (0, 1).
double shift_critical(std::span<const double> null, double alpha);

// Power of the level-alpha test against a true effect `effect` under the shift model (header).
double shift_power(std::span<const double> null, double effect, double alpha);

// The smallest effect, in either direction, that the level-alpha test detects with `power` in
// (0, 1) under the shift model (header); +infinity when c(alpha) is.
double shift_min_detectable(std::span<const double> null, double alpha, double power);

}  // namespace codelevel::stats
