#include "report/grid_contrast.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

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

std::vector<GridContrast> grid_contrasts(const std::vector<CellSummary>& summaries,
                                         const Study& study, const std::string& key,
                                         const std::string& baseline,
                                         const stats::BootstrapParams& params) {
  std::vector<GridContrast> out;
  for (const std::string& algo : study.algos) {
    for (const std::string& env : study.envs) {
      // The cells of this algorithm and task, grouped by their grid values other than `key`.
      std::map<std::string, std::pair<ContrastArm, ContrastArm>> groups;
      std::vector<std::string> order;
      for (const CellSummary& s : summaries) {
        const Cell& k = s.cell->key;
        if (k.algo != algo || k.env != env) continue;
        std::string rest, level;
        for (const auto& [g, v] : k.grid) {
          if (g == key) {
            level = v;
          } else {
            rest += g + "=" + v + "/";
          }
        }
        if (!groups.count(rest)) order.push_back(rest);
        ContrastArm arm{cell_string(k), s.excluded ? std::vector<double>{} : s.scores};
        auto& pair = groups[rest];
        (level == baseline ? pair.first : pair.second) = std::move(arm);
      }
      for (const std::string& rest : order) {
        auto& [b, o] = groups[rest];
        out.push_back(compare_arms(algo, env, std::move(b), std::move(o), params));
      }
    }
  }
  return out;
}

}  // namespace codelevel::report
