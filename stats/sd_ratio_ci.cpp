#include "stats/sd_ratio_ci.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <boost/math/distributions/normal.hpp>

#include "common/error.h"
#include "stats/bonett_centre.h"

namespace codelevel::stats {
namespace {

// What the interval needs of one arm: n, the variance and the fourth-moment sum A.
struct ArmMoments {
  double n = 0.0;    // values
  double var = 0.0;  // sample variance (n - 1), squared units
  double a4 = 0.0;   // sum (y - m)^4 about the trimmed centre, fourth-power units
};

ArmMoments moments(std::span<const double> y, const char* name) {
  if (y.size() < kSdRatioMinSample) {
    throw InputError(std::string("sd ratio CI: arm ") + name + " has " + std::to_string(y.size()) +
                     " values, needs at least " + std::to_string(kSdRatioMinSample));
  }
  double sum = 0.0;
  for (double x : y) {
    if (!std::isfinite(x)) {
      throw InputError(std::string("sd ratio CI: arm ") + name + " has a non-finite value");
    }
    sum += x;
  }
  const double n = static_cast<double>(y.size());
  const double mean = sum / n;
  double ss = 0.0;
  for (double x : y) ss += (x - mean) * (x - mean);
  if (!(ss > 0.0)) {
    throw InputError(std::string("sd ratio CI: arm ") + name + " has zero variance");
  }
  const double m = bonett_centre(std::vector<double>(y.begin(), y.end()));
  double a4 = 0.0;
  for (double x : y) a4 += std::pow(x - m, 4);
  return {n, ss / (n - 1.0), a4};
}

SdRatioCi interval(const ArmMoments& a, const ArmMoments& b, double confidence) {
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + 0.5 * confidence);
  const double c0 = (a.n / (a.n - z)) * ((b.n - z) / b.n);
  const double ga = (a.n - 3.0) / a.n, gb = (b.n - 3.0) / b.n;
  const auto se = [&](double r) {
    const double d = (a.n - 1.0) * a.var + r * r * (b.n - 1.0) * b.var;
    const double k = (a.n + b.n) * (a.a4 + std::pow(r, 4) * b.a4) / (d * d);
    return std::sqrt((k - ga) / (a.n - 1.0) + (k - gb) / (b.n - 1.0));
  };
  const double centre = std::log(c0 * a.var / b.var);
  double lo = 1.0, hi = 1.0;
  for (int i = 0; i < 10; ++i) {
    lo = std::sqrt(std::exp(centre - z * se(lo)));
    hi = std::sqrt(std::exp(centre + z * se(hi)));
  }
  return {std::sqrt(a.var / b.var), lo, hi, confidence};
}

void check_confidence(double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw InputError("sd ratio CI: confidence " + std::to_string(confidence) + " is not in (0, 1)");
  }
}

}  // namespace

SdRatioCi bonett_sd_ratio_ci(std::span<const double> a, std::span<const double> b,
                             double confidence) {
  check_confidence(confidence);
  return interval(moments(a, "a"), moments(b, "b"), confidence);
}

double bonett_sd_ratio_p(std::span<const double> a, std::span<const double> b) {
  const ArmMoments ma = moments(a, "a"), mb = moments(b, "b");
  const auto holds_one = [&](double alpha) {
    const SdRatioCi c = interval(ma, mb, 1.0 - alpha);
    return c.lo <= 1.0 && 1.0 <= c.hi;
  };
  // The interval narrows as alpha grows; p is where it stops holding 1. It is defined only while
  // z < n for both arms (c0 > 0), so the search starts just above the alpha where z reaches the
  // smaller n (5.7e-7 at n = 5; below 1e-12 from n = 8 on). Near that floor c0 grows without bound
  // when the arms' sizes differ, and the interval can exclude 1 there again: then the largest
  // holding alpha is bracketed by halving down from 0.5.
  const double smaller_n = std::min(ma.n, mb.n);
  const double floor_alpha =
      2.0 * boost::math::cdf(boost::math::complement(boost::math::normal(), smaller_n));
  const double lowest = std::max(1e-12, floor_alpha * (1.0 + 1e-6));
  double held = lowest, excluded = 1.0 - 1e-12;
  if (holds_one(excluded)) return 1.0;
  if (!holds_one(held)) {
    bool found = false;
    for (double a = 0.5; a > lowest; a *= 0.5) {
      if (holds_one(a)) {
        held = a;
        found = true;
        break;
      }
      excluded = a;
    }
    if (!found) return lowest;
  }
  while (excluded - held > 1e-12) {
    const double mid = 0.5 * (held + excluded);
    (holds_one(mid) ? held : excluded) = mid;
  }
  return held;
}

}  // namespace codelevel::stats
