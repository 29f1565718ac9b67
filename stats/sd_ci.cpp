#include "stats/sd_ci.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <boost/math/distributions/normal.hpp>

#include "common/error.h"
#include "stats/bonett_centre.h"

namespace codelevel::stats {

namespace {

// z = Phi^-1(1 - alpha / 2) of a two-sided `confidence` in (0, 1).
double two_sided_z(double confidence, std::string_view name) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw InputError("Bonett sd CI of " + std::string(name) + ": confidence " +
                     std::to_string(confidence) + " is not in (0, 1)");
  }
  return boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * confidence);
}

}  // namespace

bool bonett_below_level(const SdCi& ci) { return ci.kurtosis >= kBonettHeavyTailKurtosis; }

std::size_t bonett_min_sample(double confidence) {
  const double z = two_sided_z(confidence, "a sample");
  return std::max<std::size_t>(3, static_cast<std::size_t>(std::floor(z)) + 1);
}

SdCi bonett_sd_ci(std::span<const double> sample, double confidence, std::string_view name) {
  const double z = two_sided_z(confidence, name);
  const std::size_t n = sample.size();
  if (n < bonett_min_sample(confidence)) {
    throw InputError("Bonett sd CI of " + std::string(name) + ": " + std::to_string(n) +
                     " values, needs at least " + std::to_string(bonett_min_sample(confidence)) +
                     " at confidence " + std::to_string(confidence));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(sample[i])) {
      throw InputError("Bonett sd CI of " + std::string(name) + ": value " + std::to_string(i) +
                       " is not finite");
    }
  }
  const double dn = static_cast<double>(n);
  double sum = 0.0;
  for (double v : sample) sum += v;
  const double mean = sum / dn;
  double ss = 0.0;
  for (double v : sample) ss += (v - mean) * (v - mean);
  SdCi out;
  out.n = n;
  out.confidence = confidence;
  out.sd = std::sqrt(ss / (dn - 1.0));
  if (ss == 0.0) {
    out.kurtosis = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  const double m = bonett_centre(std::vector<double>(sample.begin(), sample.end()));
  double q4 = 0.0;
  for (double v : sample) {
    const double d2 = (v - m) * (v - m);
    q4 += d2 * d2;
  }
  out.kurtosis = dn * q4 / (ss * ss);
  const double c = dn / (dn - z);
  const double se = c * std::sqrt((out.kurtosis - (dn - 3.0) / dn) / (dn - 1.0));
  const double log_centre = std::log(c * ss / (dn - 1.0));
  out.lo = std::sqrt(std::exp(log_centre - z * se));
  out.hi = std::sqrt(std::exp(log_centre + z * se));
  return out;
}

}  // namespace codelevel::stats
