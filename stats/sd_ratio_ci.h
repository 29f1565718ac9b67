// A confidence interval for the ratio of two standard deviations, sd(a) / sd(b), that keeps its
// level when the data are not normal: Bonett's log-scale interval (D. G. Bonett, "Robust
// confidence interval for a ratio of standard deviations", Applied Psychological Measurement 30
// (2006) 432-439), in the form whose pooled kurtosis does not assume equal variances (as R's
// statpsych::ci.ratio.sd2). Deterministic (no resampling). The percentile bootstrap of the ratio
// is too narrow at 16 agents (bench/interval_coverage/push_coverage.h).
//
// For samples a (n_a values) and b (n_b values), sample variances v_a, v_b (n - 1 in the
// denominator), alpha = 1 - confidence and z = Phi^-1(1 - alpha/2):
//   m_j   = the trimmed mean of sample j with trim proportion 1 / (2 sqrt(n_j - 4)) (R's
//           mean(y, trim); the median when that proportion is 0.5 or more)
//   A_j   = sum_i (y_ji - m_j)^4
//   c0    = (n_a / (n_a - z)) ((n_b - z) / n_b)               (small-sample adjustment)
//   g_j   = (n_j - 3) / n_j
//   k(r)  = (n_a + n_b) (A_a + r^4 A_b) / ((n_a - 1) v_a + r^2 (n_b - 1) v_b)^2
//           (pooled kurtosis, sample b rescaled by the ratio r so that the two spreads agree)
//   se(r) = sqrt((k(r) - g_a) / (n_a - 1) + (k(r) - g_b) / (n_b - 1))
//   lo    = sqrt(exp(ln(c0 v_a / v_b) - z se(r_lo))), hi = sqrt(exp(ln(c0 v_a / v_b) + z se(r_hi)))
//           with r_lo = r_hi = 1 to start and each end recomputed from the previous one, 10 times.
// The test of sd(a) = sd(b) inverts the interval: p is the largest alpha whose interval still
// holds 1, by bisection on alpha in [a0, 1 - 1e-12] to 1e-12 (a0 below, 1 above that range), where
// a0 is 1e-12 or, for small arms, just above the alpha at which z reaches the smaller n (the
// interval needs n > z: a0 = 5.7e-7 at n = 5). Where the interval excludes 1 at a0 (small arms of
// unequal sizes, c0 unbounded there), the bisection starts from the largest of 0.5, 0.25, ...
// whose interval holds 1.
#pragma once

#include <cstddef>
#include <span>

namespace codelevel::stats {

// A ratio of standard deviations with Bonett's interval.
struct SdRatioCi {
  double ratio = 0.0;       // sd(a) / sd(b), dimensionless
  double lo = 0.0;          // lower end of the interval, dimensionless
  double hi = 0.0;          // upper end of the interval, dimensionless
  double confidence = 0.0;  // two-sided coverage of [lo, hi], in (0, 1)
};

// The smallest sample the interval is defined for: 5 values per arm (the trim needs n > 4).
inline constexpr std::size_t kSdRatioMinSample = 5;

// Bonett's interval of sd(a) / sd(b) at two-sided `confidence`. Throws codelevel::InputError if an
// arm has fewer than kSdRatioMinSample values, a non-finite value or zero variance, or if
// confidence is not in (0, 1).
SdRatioCi bonett_sd_ratio_ci(std::span<const double> a, std::span<const double> b,
                             double confidence);

// Two-sided p of sd(a) = sd(b) from the inverted interval (header). Throws as
// bonett_sd_ratio_ci does.
double bonett_sd_ratio_p(std::span<const double> a, std::span<const double> b);

}  // namespace codelevel::stats
