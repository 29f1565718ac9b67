#include "report/grid_contrast.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "common/error.h"
#include "common/rng.h"
#include "stats/contrast_ci.h"
#include "stats/hypothesis_tests.h"
#include "stats/multiple_testing.h"
#include "stats/permutation_test.h"
#include "stats/power.h"
#include "stats/sd_ratio_ci.h"

namespace codelevel::report {
namespace {

stats::StatCi interval(const stats::Strata& strata, const stats::StrataStatistic& f,
                       stats::BootstrapParams params, const std::string& name) {
  params.seed = derive_seed(params.seed, name);
  params.method = stats::CiMethod::percentile;
  return stats::stratified_bootstrap_ci(strata, f, params);
}

bool varies(const std::vector<double>& v) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return lo != v.end() && *lo < *hi;
}

// The registered test of one contrast before Holm (holm_p = p).
RegisteredContrast registered_contrast(const GridContrast& c, const ContrastTestDeclaration& d,
                                       const stats::BootstrapParams& params) {
  RegisteredContrast r;
  r.registered = d.registered;
  r.other_label = d.other_label;
  r.alpha = d.alpha;
  r.family = d.tests;
  r.permutations = d.permutations;
  r.other_from = d.other_first(c.algo, c.env);
  r.other_agents = d.other_agents;
  r.baseline_agents = d.baseline_size(c.algo, c.env);
  const std::vector<double> other =
      tested_scores(c.other, r.other_from, r.other_from + r.other_agents);
  const std::vector<double> baseline = tested_scores(c.baseline, 0, r.baseline_agents);
  r.other_found = static_cast<int>(other.size());
  r.baseline_found = static_cast<int>(baseline.size());
  r.other_outside = static_cast<int>(c.other.replicates.size()) - r.other_found;
  r.baseline_outside = static_cast<int>(c.baseline.replicates.size()) - r.baseline_found;
  r.tested = r.other_found == r.other_agents && r.baseline_found == r.baseline_agents;
  const std::string base = "contrast/" + c.algo + "/" + c.env + "/";
  for (ContrastStatistic st : d.statistics) {
    RegisteredTest t{.statistic = st};
    if (r.tested && st == ContrastStatistic::mean) {
      t.estimate = stats::welch_contrast_ci(other, baseline, params.confidence).value;
      t.p = welch_permutation_p(baseline, other, d.permutations,
                                derive_seed(params.seed, base + "mean-permutation"));
      t.computed = true;
    } else if (r.tested && st == ContrastStatistic::sd &&
               other.size() >= stats::kSdRatioMinSample &&
               baseline.size() >= stats::kSdRatioMinSample && varies(other) && varies(baseline)) {
      t.estimate = stats::bonett_sd_ratio_ci(other, baseline, params.confidence).ratio;
      t.p = stats::bonett_sd_ratio_p(other, baseline);
      t.computed = true;
    }
    t.holm_p = t.p;
    r.tests.push_back(t);
  }
  if (r.tested) {
    r.min_detectable =
        stats::welch_power(stats::arm_from_sample(other), stats::arm_from_sample(baseline), 0.05)
            .min_detectable;
  }
  return r;
}

}  // namespace

std::vector<double> tested_scores(const ContrastArm& arm, int from, int to) {
  std::vector<std::pair<int, double>> picked;
  for (std::size_t i = 0; i < arm.scores.size() && i < arm.replicates.size(); ++i) {
    if (arm.replicates[i] >= from && arm.replicates[i] < to) {
      picked.emplace_back(arm.replicates[i], arm.scores[i]);
    }
  }
  std::sort(picked.begin(), picked.end());
  std::vector<double> out;
  for (const auto& [replicate, score] : picked) out.push_back(score);
  return out;
}

const RegisteredTest* RegisteredContrast::find(ContrastStatistic statistic) const {
  for (const RegisteredTest& t : tests) {
    if (t.statistic == statistic) return &t;
  }
  return nullptr;
}

void adjust_contrast_family(std::vector<GridContrast>& contrasts, int family, double alpha) {
  std::vector<double> p;
  for (const GridContrast& c : contrasts) {
    if (!c.registered) continue;
    for (const RegisteredTest& t : c.registered->tests) p.push_back(t.p);
  }
  if (p.size() > static_cast<std::size_t>(family)) {
    throw InputError("contrast test: " + std::to_string(p.size()) +
                     " tests, more than the registered family of " + std::to_string(family));
  }
  p.resize(static_cast<std::size_t>(family), 1.0);
  const std::vector<double> holm = stats::holm_adjusted(p);
  std::size_t k = 0;
  for (GridContrast& c : contrasts) {
    if (!c.registered) continue;
    for (RegisteredTest& t : c.registered->tests) {
      t.holm_p = holm[k++];
      t.differs = t.holm_p < alpha;
    }
  }
}

void apply_contrast_test(std::vector<GridContrast>& contrasts, const ContrastTestDeclaration& test,
                         const stats::BootstrapParams& params) {
  for (GridContrast& c : contrasts) c.registered = registered_contrast(c, test, params);
  adjust_contrast_family(contrasts, test.tests, test.alpha);
}

double upper_tail(std::vector<double> scores) {
  if (scores.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(scores.begin(), scores.end());
  return stats::quantile_sorted(scores, 0.9);
}

double welch_permutation_p(const std::vector<double>& baseline, const std::vector<double>& other,
                           int resamples, std::uint64_t seed) {
  std::vector<double> pooled = baseline;
  pooled.insert(pooled.end(), other.begin(), other.end());
  const std::size_t nb = baseline.size(), n = pooled.size();
  const auto welch_t = [&](const std::vector<double>& v) {
    double sb = 0.0, so = 0.0;
    for (std::size_t i = 0; i < n; ++i) (i < nb ? sb : so) += v[i];
    const double mb = sb / static_cast<double>(nb), mo = so / static_cast<double>(n - nb);
    double vb = 0.0, vo = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (i < nb) {
        vb += (v[i] - mb) * (v[i] - mb);
      } else {
        vo += (v[i] - mo) * (v[i] - mo);
      }
    }
    const double se2 = vb / static_cast<double>(nb - 1) / static_cast<double>(nb) +
                       vo / static_cast<double>(n - nb - 1) / static_cast<double>(n - nb);
    return se2 > 0.0 ? (mo - mb) / std::sqrt(se2) : 0.0;
  };
  const double observed = welch_t(pooled);
  Rng rng(seed);
  std::vector<double> null(static_cast<std::size_t>(resamples));
  for (double& t : null) {
    rng.shuffle(pooled);
    t = welch_t(pooled);
  }
  return stats::monte_carlo_p(null, observed);
}

double tail_permutation_p(const std::vector<double>& baseline, const std::vector<double>& other,
                          int resamples, std::uint64_t seed) {
  std::vector<double> pooled = baseline;
  pooled.insert(pooled.end(), other.begin(), other.end());
  const auto nb = static_cast<std::ptrdiff_t>(baseline.size());
  const double observed = upper_tail(other) - upper_tail(baseline);
  Rng rng(seed);
  std::vector<double> null(static_cast<std::size_t>(resamples));
  for (double& t : null) {
    rng.shuffle(pooled);
    t = upper_tail({pooled.begin() + nb, pooled.end()}) -
        upper_tail({pooled.begin(), pooled.begin() + nb});
  }
  return stats::monte_carlo_p(null, observed);
}

GridContrast compare_arms(const std::string& algo, const std::string& env, ContrastArm baseline,
                          ContrastArm other, const stats::BootstrapParams& params) {
  GridContrast c{algo, env, std::move(baseline), std::move(other)};
  if (c.baseline.scores.size() < 2 || c.other.scores.size() < 2) return c;
  c.compared = true;
  const stats::Strata strata = {c.baseline.scores, c.other.scores};
  const std::string base = "contrast/" + algo + "/" + env + "/";
  const stats::ContrastCi welch =
      stats::welch_contrast_ci(c.other.scores, c.baseline.scores, params.confidence);
  c.mean_diff = {welch.value, welch.lo, welch.hi, 0, 0, params.method, params.confidence};
  const auto spread = [](const std::vector<double>& v) {
    return std::minmax_element(v.begin(), v.end());
  };
  const auto [blo, bhi] = spread(c.baseline.scores);
  const auto [olo, ohi] = spread(c.other.scores);
  if (c.baseline.scores.size() >= stats::kSdRatioMinSample &&
      c.other.scores.size() >= stats::kSdRatioMinSample && *blo < *bhi && *olo < *ohi) {
    const stats::SdRatioCi r =
        stats::bonett_sd_ratio_ci(c.other.scores, c.baseline.scores, params.confidence);
    c.sd_ratio = {r.ratio, r.lo, r.hi, 0, 0, params.method, params.confidence};
    c.sd_p = stats::bonett_sd_ratio_p(c.other.scores, c.baseline.scores);
    c.sd_compared = true;
  }
  c.p90_diff = interval(
      strata, [](const stats::Strata& s) { return upper_tail(s[1]) - upper_tail(s[0]); }, params,
      base + "p90");
  c.p90_below_level = c.other.scores.size() < static_cast<std::size_t>(kTailIntervalMinAgents) ||
                      c.baseline.scores.size() < static_cast<std::size_t>(kTailBaselineMinAgents);
  c.p90_p = tail_permutation_p(c.baseline.scores, c.other.scores, params.resamples,
                               derive_seed(params.seed, base + "p90-permutation"));
  c.welch_p = stats::welch_t_test(c.other.scores, c.baseline.scores).p_value;
  c.mean_p = welch_permutation_p(c.baseline.scores, c.other.scores, params.resamples,
                                 derive_seed(params.seed, base + "mean-permutation"));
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
        ContrastArm arm{cell_string(k), s.excluded ? std::vector<double>{} : s.scores, {}};
        if (!s.excluded) {
          for (const AgentRun* run : s.score_runs) arm.replicates.push_back(run->replicate);
        }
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

std::vector<std::pair<std::string, std::vector<const GridContrast*>>> contrasts_by_task(
    const std::vector<const GridContrast*>& cells) {
  std::vector<std::pair<std::string, std::vector<const GridContrast*>>> groups;
  for (const GridContrast* c : cells) {
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const auto& g) { return g.first == c->env; });
    if (it == groups.end()) it = groups.insert(groups.end(), {c->env, {}});
    it->second.push_back(c);
  }
  return groups;
}

}  // namespace codelevel::report
