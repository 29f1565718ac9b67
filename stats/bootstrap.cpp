#include "stats/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <boost/math/distributions/normal.hpp>

#include "common/error.h"

namespace codelevel::stats {

std::string_view ci_method_name(CiMethod method) {
  switch (method) {
    case CiMethod::percentile:
      return "percentile";
    case CiMethod::bca:
      return "bca";
  }
  return "unknown";
}

CiMethod parse_ci_method(std::string_view name) {
  for (CiMethod m : {CiMethod::percentile, CiMethod::bca}) {
    if (ci_method_name(m) == name) return m;
  }
  throw InputError("unknown bootstrap CI method '" + std::string(name) +
                   "' (expected percentile or bca)");
}

void validate(const BootstrapParams& params) {
  if (params.resamples < 1) {
    throw InputError("bootstrap resamples must be >= 1, got " + std::to_string(params.resamples));
  }
  if (!(params.confidence > 0.0 && params.confidence < 1.0)) {
    throw InputError("bootstrap confidence must be in (0, 1), got " +
                     std::to_string(params.confidence));
  }
}

double mean_of(std::span<const double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double quantile_sorted(std::span<const double> sorted, double p) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  p = std::clamp(p, 0.0, 1.0);
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(h));
  const std::size_t k1 = std::min(k + 1, sorted.size() - 1);
  return sorted[k] + (h - static_cast<double>(k)) * (sorted[k1] - sorted[k]);
}

Interval percentile_interval(std::vector<double> replicates, double confidence) {
  std::sort(replicates.begin(), replicates.end());
  const double alpha = 1.0 - confidence;
  return {quantile_sorted(replicates, alpha / 2.0), quantile_sorted(replicates, 1.0 - alpha / 2.0)};
}

double bca_tie_tolerance(double estimate, std::span<const double> replicates) {
  double scale = std::abs(estimate);
  for (double r : replicates) scale = std::max(scale, std::abs(r));
  return kBcaTieRelativeTolerance * scale;
}

double bca_bias_correction(double estimate, std::span<const double> replicates) {
  const auto b = static_cast<double>(replicates.size());
  const double tie = bca_tie_tolerance(estimate, replicates);
  double below = 0.0;
  for (double r : replicates) {
    if (std::abs(r - estimate) <= tie) {
      below += 0.5;
    } else if (r < estimate) {
      below += 1.0;
    }
  }
  const double p0 = std::clamp(below / b, 0.5 / b, 1.0 - 0.5 / b);
  if (p0 >= 1.0 || p0 <= 0.0) return 0.0;  // B = 1: no information
  return boost::math::quantile(boost::math::normal(), p0);
}

double jackknife_acceleration(std::span<const double> jackknife) {
  if (jackknife.size() < 2) return 0.0;
  const double center = mean_of(jackknife);
  double s2 = 0.0;
  double s3 = 0.0;
  for (double t : jackknife) {
    const double d = center - t;
    s2 += d * d;
    s3 += d * d * d;
  }
  if (s2 == 0.0) return 0.0;
  return s3 / (6.0 * std::pow(s2, 1.5));
}

std::pair<double, double> bca_levels(double z0, double acceleration, double confidence) {
  const boost::math::normal phi;
  const double alpha = 1.0 - confidence;
  auto level = [&](double p, double extreme) {
    const double z = boost::math::quantile(phi, p);
    const double denom = 1.0 - acceleration * (z0 + z);
    if (denom <= 0.0) return extreme;
    return boost::math::cdf(phi, z0 + (z0 + z) / denom);
  };
  return {level(alpha / 2.0, 0.0), level(1.0 - alpha / 2.0, 1.0)};
}

Interval bca_interval(double estimate, std::vector<double> replicates,
                      std::span<const double> jackknife, double confidence) {
  if (replicates.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan};
  }
  std::sort(replicates.begin(), replicates.end());
  if (replicates.front() == replicates.back()) return {replicates.front(), replicates.back()};
  const double z0 = bca_bias_correction(estimate, replicates);
  const double a = jackknife_acceleration(jackknife);
  const auto [p_lo, p_hi] = bca_levels(z0, a, confidence);
  return {quantile_sorted(replicates, p_lo), quantile_sorted(replicates, p_hi)};
}

std::vector<double> jackknife_means(std::span<const double> sample) {
  const std::size_t n = sample.size();
  std::vector<double> out;
  if (n < 2) return out;
  double total = 0.0;
  for (double v : sample) total += v;
  out.reserve(n);
  for (double v : sample) out.push_back((total - v) / static_cast<double>(n - 1));
  return out;
}

std::vector<double> bootstrap_mean_replicates(std::span<const double> sample, int resamples,
                                              Rng& rng) {
  const std::size_t n = sample.size();
  std::vector<double> out(static_cast<std::size_t>(std::max(resamples, 0)));
  for (double& rep : out) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += sample[static_cast<std::size_t>(rng.below(n))];
    rep = sum / static_cast<double>(n);
  }
  return out;
}

Interval interval_from_replicates(double estimate, std::vector<double> replicates,
                                  std::span<const double> jackknife,
                                  const BootstrapParams& params) {
  if (params.method == CiMethod::bca) {
    return bca_interval(estimate, std::move(replicates), jackknife, params.confidence);
  }
  return percentile_interval(std::move(replicates), params.confidence);
}

MeanCi bootstrap_mean_ci(std::span<const double> sample, const BootstrapParams& params) {
  validate(params);
  if (sample.empty()) throw InputError("bootstrap of the mean: the sample is empty (no agents)");
  for (std::size_t i = 0; i < sample.size(); ++i) {
    if (!std::isfinite(sample[i])) {
      throw InputError("bootstrap of the mean: sample value " + std::to_string(i) +
                       " is not finite (NaN or infinite: an agent without a score, or diverged)");
    }
  }
  Rng rng(params.seed);
  MeanCi ci;
  ci.mean = mean_of(sample);
  ci.resamples = params.resamples;
  ci.seed = params.seed;
  ci.method = params.method;
  ci.confidence = params.confidence;
  ci.n = sample.size();
  const std::vector<double> jack =
      params.method == CiMethod::bca ? jackknife_means(sample) : std::vector<double>{};
  const Interval iv = interval_from_replicates(
      ci.mean, bootstrap_mean_replicates(sample, params.resamples, rng), jack, params);
  ci.lo = iv.lo;
  ci.hi = iv.hi;
  return ci;
}

StatCi stratified_bootstrap_ci(const Strata& strata, const StrataStatistic& statistic,
                               const BootstrapParams& params) {
  validate(params);
  if (strata.empty()) throw InputError("stratified bootstrap: no strata given");
  for (std::size_t s = 0; s < strata.size(); ++s) {
    if (strata[s].empty()) {
      throw InputError("stratified bootstrap: stratum " + std::to_string(s) + " is empty");
    }
    for (double v : strata[s]) {
      if (!std::isfinite(v)) {
        throw InputError("stratified bootstrap: stratum " + std::to_string(s) +
                         " holds a non-finite value (NaN or infinite)");
      }
    }
  }

  const double value = statistic(strata);
  Rng rng(params.seed);
  Strata resampled = strata;
  std::vector<double> replicates(static_cast<std::size_t>(params.resamples));
  for (double& rep : replicates) {
    for (std::size_t s = 0; s < strata.size(); ++s) {
      const std::size_t n = strata[s].size();
      for (std::size_t i = 0; i < n; ++i) {
        resampled[s][i] = strata[s][static_cast<std::size_t>(rng.below(n))];
      }
    }
    rep = statistic(resampled);
  }

  std::vector<double> jackknife;
  if (params.method == CiMethod::bca) {
    for (std::size_t s = 0; s < strata.size(); ++s) {
      if (strata[s].size() < 2) continue;
      for (std::size_t i = 0; i < strata[s].size(); ++i) {
        Strata loo = strata;
        loo[s].erase(loo[s].begin() + static_cast<std::ptrdiff_t>(i));
        jackknife.push_back(statistic(loo));
      }
    }
  }

  const Interval iv = interval_from_replicates(value, std::move(replicates), jackknife, params);
  return {value, iv.lo, iv.hi, params.resamples, params.seed, params.method, params.confidence};
}

}  // namespace codelevel::stats
