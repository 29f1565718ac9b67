#include "stats/share_mean_ci.h"

#include <string>

#include "common/error.h"
#include "stats/proportion_ci.h"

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
  return wilson_score(sum / static_cast<double>(shares.size()), static_cast<double>(shares.size()),
                      confidence);
}

}  // namespace codelevel::stats
