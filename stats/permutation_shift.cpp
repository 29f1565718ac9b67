#include "stats/permutation_shift.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "common/error.h"

namespace codelevel::stats {

namespace {

void check_level(std::span<const double> null, double level, const char* name) {
  if (null.empty()) throw InputError("permutation shift model: no permutation draws");
  if (!(level > 0.0 && level < 1.0)) {
    throw InputError(std::string("permutation shift model: ") + name + " must be in (0, 1)");
  }
}

}  // namespace

double shift_critical(std::span<const double> null, double alpha) {
  check_level(null, alpha, "alpha");
  const double b = static_cast<double>(null.size());
  const long exceed = static_cast<long>(std::ceil(alpha * (b + 1.0) - 1.0)) - 1;
  if (exceed < 0) return std::numeric_limits<double>::infinity();
  std::vector<double> mag;
  mag.reserve(null.size());
  for (double t : null) mag.push_back(std::abs(t));
  const auto k = static_cast<std::size_t>(exceed);
  if (k >= mag.size()) return 0.0;
  std::nth_element(mag.begin(), mag.begin() + static_cast<std::ptrdiff_t>(k), mag.end(),
                   std::greater<>());
  return mag[k];
}

double shift_power(std::span<const double> null, double effect, double alpha) {
  const double c = shift_critical(null, alpha);
  std::size_t hits = 0;
  for (double t : null) hits += std::abs(t + effect) > c;
  return static_cast<double>(hits) / static_cast<double>(null.size());
}

double shift_min_detectable(std::span<const double> null, double alpha, double power) {
  check_level(null, power, "power");
  const double c = shift_critical(null, alpha);
  if (!std::isfinite(c)) return c;
  std::vector<double> sorted(null.begin(), null.end());
  std::sort(sorted.begin(), sorted.end());
  const std::size_t b = sorted.size();
  const auto need =
      std::min(b, static_cast<std::size_t>(std::ceil(power * static_cast<double>(b))));
  const double up = c - sorted[b - need];
  const double down = c + sorted[need - 1];
  return std::max(up, down);
}

}  // namespace codelevel::stats
