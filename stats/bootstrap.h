// Bootstrap confidence intervals of the mean over agents (paper Tables 2-3: "95% confidence
// intervals computed via a 1000-sample bootstrap"; the method is not stated, so the percentile
// method is the default and BCa an option).
//
// Resampling scheme (fixed, so a (sample, seed) pair always gives the same interval): one
// codelevel::Rng seeded with `seed`; replicate b = 0..B-1 draws n indices in order with
// rng.below(n) and takes the mean of the drawn values, summed in draw order.
//
// Percentile quantile rule ("type 7", numpy.percentile's default linear rule): for the sorted
// replicates r[0..B-1] and probability p, h = p*(B-1), k = floor(h), q(p) = r[k] +
// (h-k)*(r[k+1]-r[k]) (r[k+1] taken as r[B-1] when k = B-1). With alpha = 1 - confidence the
// percentile interval is [q(alpha/2), q(1-alpha/2)]; for B = 1000, 95%: between r[24] and r[25] (h
// = 24.975), and between r[974] and r[975] (h = 974.025).
//
// BCa (Efron 1987; Efron & Tibshirani 1993 §14.3): z0 = Phi^-1(p0) with p0 = (#{r_b < est} +
// 0.5*#{r_b = est}) / B, clamped to [0.5/B, 1-0.5/B], where r_b = est means |r_b - est| <= 1e-9 *
// max(|est|, max_b |r_b|) (so a discrete statistic such as the IQM or the probability of
// improvement ties with its estimate whatever order its sums were taken in); acceleration a from
// the jackknife values t_(i): a = sum(d^3) / (6 * sum(d^2)^1.5), d_i = mean(t_(.)) - t_(i) (a = 0
// when all d are 0); levels a_lo/hi = Phi(z0 + (z0+z)/(1 - a(z0+z))) with z = Phi^-1(alpha/2),
// Phi^-1(1-alpha/2) (a level whose denominator is <= 0 goes to 0 for lo, 1 for hi); interval
// [q(a_lo), q(a_hi)] with the type-7 rule above.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "common/rng.h"

namespace codelevel::stats {

// How a bootstrap interval is formed from the replicates.
enum class CiMethod {
  percentile,  // quantiles of the replicates (default; what "1000-sample bootstrap" suggests)
  bca,         // bias-corrected and accelerated, jackknife acceleration
};

// The method's id ("percentile", "bca").
std::string_view ci_method_name(CiMethod method);

// Parses a method id; throws codelevel::InputError naming an unknown id.
CiMethod parse_ci_method(std::string_view name);

// Parameters of every bootstrap in stats/.
struct BootstrapParams {
  int resamples = 1000;                    // number of bootstrap replicates B (>= 1); paper: 1000
  double confidence = 0.95;                // two-sided coverage, in (0, 1); paper: 95%
  std::uint64_t seed = 0;                  // seed of the codelevel::Rng that draws the resamples
  CiMethod method = CiMethod::percentile;  // interval construction
};

// Throws codelevel::InputError if `params` is unusable (resamples < 1, confidence not in (0,1)).
void validate(const BootstrapParams& params);

// A bootstrap CI of the mean over agents, with everything needed to reproduce it.
struct MeanCi {
  double mean = 0.0;       // sample mean (the point estimate), in the sample's units
  double lo = 0.0;         // lower end of the CI, same units
  double hi = 0.0;         // upper end of the CI, same units
  int resamples = 0;       // number of bootstrap replicates used
  std::uint64_t seed = 0;  // Rng seed of the resamples
  CiMethod method = CiMethod::percentile;  // how [lo, hi] was formed
  double confidence = 0.0;                 // two-sided coverage of [lo, hi]
  std::size_t n = 0;                       // sample size (number of agents)
};

// A point value with a bootstrap CI and its reproduction data.
struct StatCi {
  double value = 0.0;      // point estimate from the full sample(s), in the statistic's units
  double lo = 0.0;         // lower end of the CI, same units
  double hi = 0.0;         // upper end of the CI, same units
  int resamples = 0;       // bootstrap replicates used
  std::uint64_t seed = 0;  // Rng seed of the resamples
  CiMethod method = CiMethod::percentile;  // interval construction
  double confidence = 0.0;                 // two-sided coverage of [lo, hi]
};

// A lower and upper bound.
struct Interval {
  double lo = 0.0;  // lower bound
  double hi = 0.0;  // upper bound
};

// Bootstrap CI of the mean of `sample` (one score per agent). Throws codelevel::InputError if the
// sample is empty or holds a non-finite value (NaN or +-inf), or if `params` is invalid. One value
// gives the zero-width interval [x, x]: callers that show CIs need n >= 2.
MeanCi bootstrap_mean_ci(std::span<const double> sample, const BootstrapParams& params = {});

// Arithmetic mean (NaN for an empty span).
double mean_of(std::span<const double> values);

// The type-7 quantile q(p) of already sorted values (see the header comment); p in [0, 1].
double quantile_sorted(std::span<const double> sorted, double p);

// Percentile interval of the replicates at `confidence` (replicates need not be sorted).
Interval percentile_interval(std::vector<double> replicates, double confidence);

// BCa interval of the replicates for point estimate `estimate`, with jackknife (leave-one-out)
// values of the same statistic for the acceleration. All replicates equal: [that value, that
// value]. No replicates: [NaN, NaN].
Interval bca_interval(double estimate, std::vector<double> replicates,
                      std::span<const double> jackknife, double confidence);

// Relative tolerance under which a replicate counts as equal to the estimate in BCa's p0.
inline constexpr double kBcaTieRelativeTolerance = 1e-9;

// The absolute tie tolerance of BCa's p0: kBcaTieRelativeTolerance * max(|estimate|, max |r_b|).
double bca_tie_tolerance(double estimate, std::span<const double> replicates);

// BCa bias correction z0 of `estimate` relative to its replicates (see the header comment).
double bca_bias_correction(double estimate, std::span<const double> replicates);

// BCa acceleration a from jackknife values (see the header comment).
double jackknife_acceleration(std::span<const double> jackknife);

// BCa adjusted probability levels {lo, hi} for bias correction z0 and acceleration a.
std::pair<double, double> bca_levels(double z0, double acceleration, double confidence);

// Leave-one-out means of `sample` (element i is the mean without sample[i]); empty if n < 2.
std::vector<double> jackknife_means(std::span<const double> sample);

// `resamples` bootstrap means of `sample`, drawn from `rng` by the scheme in the header comment.
std::vector<double> bootstrap_mean_replicates(std::span<const double> sample, int resamples,
                                              Rng& rng);

// The interval for `params.method` from replicates (and, for BCa, jackknife values).
Interval interval_from_replicates(double estimate, std::vector<double> replicates,
                                  std::span<const double> jackknife, const BootstrapParams& params);

// Groups of observations resampled separately (cells, tasks): strata[s][i] is observation i of
// group s.
using Strata = std::vector<std::vector<double>>;

// A statistic of a whole set of strata (e.g. the AAI of four cells, the IQM over tasks).
using StrataStatistic = std::function<double(const Strata&)>;

// Stratified bootstrap CI of `statistic`: the point value is statistic(strata); each replicate
// resamples every stratum with replacement independently, keeping its size (one Rng seeded with
// params.seed; per replicate, strata in order, stratum s drawing n_s indices with rng.below(n_s)
// -- so one stratum with the mean gives exactly bootstrap_mean_ci's replicates). BCa uses the
// stratified jackknife: one leave-one-out value per observation of every stratum with >= 2
// observations. Throws codelevel::InputError if there are no strata, a stratum is empty or holds
// a non-finite value (naming the stratum index), or `params` is invalid.
StatCi stratified_bootstrap_ci(const Strata& strata, const StrataStatistic& statistic,
                               const BootstrapParams& params = {});

}  // namespace codelevel::stats
