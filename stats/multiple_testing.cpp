#include "stats/multiple_testing.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "common/error.h"

namespace codelevel::stats {

int family_size(std::span<const double> p_values) {
  return static_cast<int>(
      std::count_if(p_values.begin(), p_values.end(), [](double p) { return !std::isnan(p); }));
}

std::vector<double> holm_adjusted(std::span<const double> p_values) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < p_values.size(); ++i) {
    const double p = p_values[i];
    if (std::isnan(p)) continue;
    if (!(p >= 0.0 && p <= 1.0)) {
      throw InputError("multiple testing: p-value " + std::to_string(i) +
                       " must be in [0, 1], got " + std::to_string(p));
    }
    order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p_values[a] < p_values[b]; });
  std::vector<double> out(p_values.begin(), p_values.end());
  const double m = static_cast<double>(order.size());
  double running = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const double scaled = std::min(1.0, (m - static_cast<double>(k)) * p_values[order[k]]);
    running = std::max(running, scaled);
    out[order[k]] = running;
  }
  return out;
}

}  // namespace codelevel::stats
