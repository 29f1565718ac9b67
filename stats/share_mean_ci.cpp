#include "stats/share_mean_ci.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <boost/math/distributions/normal.hpp>

#include "common/error.h"

namespace codelevel::stats {

ProportionCi share_mean_ci(std::span<const double> shares, double confidence) {
  if (shares.empty()) throw InputError("share_mean_ci: no agents");
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw InputError("share_mean_ci: confidence " + std::to_string(confidence) +
                     " is not in (0, 1)");
  }
  double sum = 0.0;
  for (double x : shares) {
    if (!(x >= 0.0 && x <= 1.0)) {
      throw InputError("share_mean_ci: a share " + std::to_string(x) + " outside [0, 1]");
    }
    sum += x;
  }
  const double z = boost::math::quantile(boost::math::normal(), 0.5 + confidence / 2.0);
  const double n = static_cast<double>(shares.size());
  const double p = sum / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {p, std::clamp(centre - half, 0.0, p), std::clamp(centre + half, p, 1.0)};
}

}  // namespace codelevel::stats
