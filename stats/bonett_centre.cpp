#include "stats/bonett_centre.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace codelevel::stats {

double bonett_centre(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  const double trim = 1.0 / (2.0 * std::sqrt(static_cast<double>(n) - 4.0));
  if (!(trim < 0.5)) {
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  }
  const auto cut = static_cast<std::size_t>(std::floor(static_cast<double>(n) * trim));
  double sum = 0.0;
  for (std::size_t i = cut; i < n - cut; ++i) sum += values[i];
  return sum / static_cast<double>(n - 2 * cut);
}

}  // namespace codelevel::stats
