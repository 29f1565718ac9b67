#include "stats/proportion_ci.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <boost/math/distributions/normal.hpp>

#include "common/error.h"

namespace codelevel::stats {

ProportionCi wilson_interval(int successes, int trials, double confidence) {
  if (trials < 1 || successes < 0 || successes > trials) {
    throw InputError("wilson_interval: " + std::to_string(successes) + " successes out of " +
                     std::to_string(trials) + " trials");
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw InputError("wilson_interval: confidence " + std::to_string(confidence) +
                     " is not in (0, 1)");
  }
  return wilson_score(static_cast<double>(successes) / trials, trials, confidence);
}

ProportionCi wilson_score(double p, double n, double confidence) {
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + confidence / 2.0);
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {p, std::clamp(centre - half, 0.0, p), std::clamp(centre + half, p, 1.0)};
}

}  // namespace codelevel::stats
