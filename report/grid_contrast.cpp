#include "report/grid_contrast.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/rng.h"
#include "stats/hypothesis_tests.h"
#include "stats/power.h"

namespace codelevel::report {
namespace {

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double sd(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

stats::StatCi interval(const stats::Strata& strata, const stats::StrataStatistic& f,
                       stats::BootstrapParams params, const std::string& name) {
  params.seed = derive_seed(params.seed, name);
  params.method = stats::CiMethod::percentile;
  return stats::stratified_bootstrap_ci(strata, f, params);
}

}  // namespace

double upper_tail(std::vector<double> scores) {
  if (scores.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(scores.begin(), scores.end());
  return stats::quantile_sorted(scores, 0.9);
}

GridContrast compare_arms(const std::string& algo, const std::string& env, ContrastArm baseline,
                          ContrastArm other, const stats::BootstrapParams& params) {
  GridContrast c{algo, env, std::move(baseline), std::move(other)};
  if (c.baseline.scores.size() < 2 || c.other.scores.size() < 2) return c;
  c.compared = true;
  const stats::Strata strata = {c.baseline.scores, c.other.scores};
  const std::string base = "contrast/" + algo + "/" + env + "/";
  c.mean_diff = interval(
      strata, [](const stats::Strata& s) { return mean(s[1]) - mean(s[0]); }, params,
      base + "mean");
  c.sd_ratio = interval(
      strata, [](const stats::Strata& s) { return sd(s[1]) / sd(s[0]); }, params, base + "sd");
  c.p90_diff = interval(
      strata, [](const stats::Strata& s) { return upper_tail(s[1]) - upper_tail(s[0]); }, params,
      base + "p90");
  c.welch_p = stats::welch_t_test(c.other.scores, c.baseline.scores).p_value;
  const stats::WelchPower w = stats::welch_power(stats::arm_from_sample(c.other.scores),
                                                 stats::arm_from_sample(c.baseline.scores), 0.05);
  c.min_detectable = w.min_detectable;
  return c;
}

}  // namespace codelevel::report
