// A confidence interval for a standard deviation that keeps its level when the data are not
// normal: Bonett's adjusted interval for the variance (D. G. Bonett, "Approximate confidence
// interval for standard deviation of nonnormal distributions", Computational Statistics & Data
// Analysis 50 (2006) 775-782), with the square root taken of its bounds. Deterministic (no
// resampling). The chi-square interval assumes normal data and the percentile bootstrap of the sd
// is too narrow on heavy-tailed samples (bench/interval_coverage/RESULTS.md).
//
// For a sample y_1..y_n with mean ybar, sample variance s^2 (n - 1 in the denominator),
// alpha = 1 - confidence and z = Phi^-1(1 - alpha/2):
//   m        = the trimmed mean of y with trim proportion 1 / (2 sqrt(n - 4)): floor(n * trim)
//              values cut from each end of the sorted sample (R's mean(y, trim)); the median when
//              that proportion is 0.5 or more or undefined (n <= 5)
//   gamma4   = n * sum (y_i - m)^4 / (sum (y_i - ybar)^2)^2   (kurtosis estimate; 3 for normal)
//   c        = n / (n - z)                                      (small-sample adjustment)
//   se       = c * sqrt((gamma4 - (n - 3) / n) / (n - 1))       (se of ln(c s^2))
//   variance : [exp(ln(c s^2) - z se), exp(ln(c s^2) + z se)]
//   sd       : the square roots, s sqrt(c) exp(-+ z se / 2).
// gamma4 >= 1 > (n - 3) / n always, as sum (y_i - m)^4 >= (sum (y_i - m)^2)^2 / n >=
// (sum (y_i - ybar)^2)^2 / n, so se is real. The interval needs n > z (c > 0): n >= 3 at confidence
// below 0.9973. A sample whose values are all equal has s = 0 and the interval [0, 0].
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

namespace codelevel::stats {

// A standard deviation with Bonett's confidence interval and what it was formed from.
struct SdCi {
  double sd = 0.0;          // sample sd (n - 1 in the denominator), in the sample's units
  double lo = 0.0;          // lower end of the CI, same units
  double hi = 0.0;          // upper end of the CI, same units
  double kurtosis = 0.0;    // gamma4 above (dimensionless, 3 for normal data); NaN when s = 0
  double confidence = 0.0;  // two-sided coverage of [lo, hi]
  std::size_t n = 0;        // sample size
};

// The kurtosis estimate (SdCi::kurtosis) at and above which Bonett's interval is measured to fall
// below its level. On the shipped Table 2/3 cells under the three score definitions (45 cells,
// bench/interval_coverage/RESULTS.md, 2000 data sets each, nominal 0.95) the 28 with an estimate
// below 5 cover 0.903-0.954, and the 17 at 5 or more (5.0-49.3) cover 0.612-0.941 (final5: the
// two PPO-NoClip cells at 9.4 and 10.9 cover 0.802 and 0.868). On synthetic data
// (tests/stats/sd_ci_test.cpp) kurtosis 3 (normal) covers 0.94-0.95, 6 (Laplace) 0.92, 8.3-9
// (t(5), lognormal(0, 0.5), a 9:1 normal scale mixture) 0.85-0.91. A bootstrap-t on log s^2 does
// not repair the PPO-NoClip cells (0.789 and 0.904, the latter 5 times as wide): their misses are
// data sets that drew none of the one or two extreme agents, and no interval formed from such a
// sample knows of them.
inline constexpr double kBonettHeavyTailKurtosis = 5.0;

// The measured coverage of Bonett's interval on the shipped cells at or above
// kBonettHeavyTailKurtosis (the lowest and highest of them, nominal 0.95).
inline constexpr double kBonettHeavyTailCoverageLow = 0.612;
inline constexpr double kBonettHeavyTailCoverageHigh = 0.941;

// Whether `ci` came from a sample whose kurtosis estimate is at least kBonettHeavyTailKurtosis,
// where the interval's coverage is measured below its level (false for s = 0, kurtosis NaN).
bool bonett_below_level(const SdCi& ci);

// The smallest sample Bonett's interval is defined for at `confidence`: n >= 3 and n > z.
std::size_t bonett_min_sample(double confidence);

// Bonett's CI of the standard deviation of `sample` at two-sided `confidence`. Throws
// codelevel::InputError naming `name` if the sample has fewer than bonett_min_sample(confidence)
// values or a non-finite one, or if confidence is not in (0, 1).
SdCi bonett_sd_ci(std::span<const double> sample, double confidence,
                  std::string_view name = "sample");

}  // namespace codelevel::stats
