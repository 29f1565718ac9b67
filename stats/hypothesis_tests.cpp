#include "stats/hypothesis_tests.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include "common/error.h"

namespace codelevel::stats {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check_sample(std::span<const double> s, const char* test, const char* name,
                  std::size_t min_size) {
  if (s.size() < min_size) {
    throw InputError(std::string(test) + ": sample " + name + " has " + std::to_string(s.size()) +
                     " values, needs at least " + std::to_string(min_size));
  }
  for (double v : s) {
    if (!std::isfinite(v)) {
      throw InputError(std::string(test) + ": sample " + name +
                       " holds a non-finite value (NaN or infinite)");
    }
  }
}

// Mean and unbiased variance.
std::pair<double, double> mean_var(std::span<const double> s) {
  double mean = 0.0;
  for (double v : s) mean += v;
  mean /= static_cast<double>(s.size());
  double ss = 0.0;
  for (double v : s) ss += (v - mean) * (v - mean);
  return {mean, ss / static_cast<double>(s.size() - 1)};
}

}  // namespace

WelchResult welch_t_test(std::span<const double> x, std::span<const double> y) {
  check_sample(x, "Welch's t-test", "x", 2);
  check_sample(y, "Welch's t-test", "y", 2);
  const auto [mx, vx] = mean_var(x);
  const auto [my, vy] = mean_var(y);
  const double nx = static_cast<double>(x.size());
  const double ny = static_cast<double>(y.size());
  const double ax = vx / nx;
  const double ay = vy / ny;
  const double se2 = ax + ay;
  WelchResult r;
  if (se2 == 0.0) {
    r.t = kNaN;
    r.df = kNaN;
    r.p_value = kNaN;
    return r;
  }
  r.t = (mx - my) / std::sqrt(se2);
  r.df = se2 * se2 / (ax * ax / (nx - 1.0) + ay * ay / (ny - 1.0));
  const boost::math::students_t dist(r.df);
  r.p_value = 2.0 * boost::math::cdf(boost::math::complement(dist, std::abs(r.t)));
  return r;
}

MannWhitneyResult mann_whitney_u(std::span<const double> x, std::span<const double> y,
                                 bool continuity) {
  check_sample(x, "Mann-Whitney U", "x", 1);
  check_sample(y, "Mann-Whitney U", "y", 1);
  const std::size_t nx = x.size();
  const std::size_t n = nx + y.size();
  // (value, from x?) sorted; average ranks over runs of ties.
  std::vector<std::pair<double, bool>> all;
  all.reserve(n);
  for (double v : x) all.emplace_back(v, true);
  for (double v : y) all.emplace_back(v, false);
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  double rank_sum_x = 0.0;
  double tie_term = 0.0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && all[j].first == all[i].first) ++j;
    const double avg_rank = 0.5 * static_cast<double>(i + 1 + j);  // ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k) {
      if (all[k].second) rank_sum_x += avg_rank;
    }
    const auto t = static_cast<double>(j - i);
    tie_term += t * t * t - t;
    i = j;
  }
  const double dnx = static_cast<double>(nx);
  const double dny = static_cast<double>(n - nx);
  const double dn = static_cast<double>(n);
  MannWhitneyResult r;
  r.u = rank_sum_x - dnx * (dnx + 1.0) / 2.0;
  const double mu = dnx * dny / 2.0;
  const double tie_fraction = n > 1 ? tie_term / (dn * (dn - 1.0)) : 0.0;
  const double var = dnx * dny / 12.0 * ((dn + 1.0) - tie_fraction);
  if (!(var > 0.0)) {
    r.z = kNaN;
    r.p_value = kNaN;
    return r;
  }
  const double sd = std::sqrt(var);
  const double dev = r.u - mu;
  const double z_abs = (std::abs(dev) - (continuity ? 0.5 : 0.0)) / sd;
  r.z = dev < 0.0 ? -z_abs : z_abs;
  const double sf = boost::math::cdf(boost::math::complement(boost::math::normal(), z_abs));
  r.p_value = std::min(1.0, 2.0 * sf);
  return r;
}

}  // namespace codelevel::stats
