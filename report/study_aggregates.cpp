#include "report/study_aggregates.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "report/text_format.h"
#include "stats/aggregates.h"

namespace codelevel::report {

namespace {

constexpr int kThresholds = 51;

const CellSummary* grid_free(const std::vector<CellSummary>& s, const std::string& algo,
                             const std::string& env) {
  for (const CellSummary& c : s) {
    if (c.cell->key.algo == algo && c.cell->key.env == env && c.cell->key.grid.empty()) return &c;
  }
  return nullptr;
}

// Per task, the scores of `algo`'s agents, or the reason they cannot be aggregated.
std::optional<stats::Strata> task_scores(const std::vector<CellSummary>& s, const std::string& algo,
                                         const std::vector<std::string>& envs,
                                         std::string& reason) {
  stats::Strata out;
  for (const std::string& env : envs) {
    const CellSummary* c = grid_free(s, algo, env);
    if (c == nullptr) {
      reason = "no " + algo + "/" + env + " cell";
      return std::nullopt;
    }
    if (c->excluded) {
      reason = algo + "/" + env + " is excluded (a diverged run)";
      return std::nullopt;
    }
    if (c->scores.empty()) {
      reason = algo + "/" + env + " has no agent with a score";
      return std::nullopt;
    }
    if (c->scores.size() < kMinAgentsForCi) {
      reason = fmt::format("{}/{} has fewer than 2 agents ({})", algo, env, c->scores.size());
      return std::nullopt;
    }
    out.push_back(c->scores);
  }
  return out;
}

double pooled_mean(const stats::Strata& s) {
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& t : s) {
    for (double v : t) sum += v;
    n += t.size();
  }
  return sum / static_cast<double>(n);
}

double fraction_above(const stats::Strata& s, double tau) {
  std::size_t above = 0, n = 0;
  for (const auto& t : s) {
    for (double v : t) above += v > tau;
    n += t.size();
  }
  return static_cast<double>(above) / static_cast<double>(n);
}

stats::BootstrapParams seeded(const stats::BootstrapParams& p, const std::string& name) {
  stats::BootstrapParams q = p;
  q.seed = cell_seed(p.seed, name);
  return q;
}

}  // namespace

StudyAggregates build_aggregates(const std::vector<CellSummary>& summaries, const Study& study,
                                 const std::optional<stats::PaperTable>& paper,
                                 const stats::BootstrapParams& params) {
  StudyAggregates a;
  a.envs = study.envs;
  for (const std::string& env : study.envs) {
    double one = NAN;
    std::string source;
    if (paper && paper->results.count("ppo") && paper->results.at("ppo").count(env)) {
      one = paper->cell("ppo", env).mean;
      source = "the paper's PPO mean";
    } else {
      for (const std::string& algo : study.algos) {
        const CellSummary* c = grid_free(summaries, algo, env);
        if (c && c->mean && (std::isnan(one) || *c->mean > one)) {
          one = *c->mean;
          source = "the best algorithm mean of this study (" + algo_display_name(algo) + ")";
        }
      }
    }
    if (!(one > 0.0)) {
      a.reason = "no positive score to normalise " + env + " by";
      return a;
    }
    a.one.push_back(one);
    a.one_source.push_back(source);
  }

  std::vector<std::optional<stats::Strata>> normalised(study.algos.size());
  double top = 1.0;
  for (std::size_t i = 0; i < study.algos.size(); ++i) {
    AlgoAggregate g;
    g.algo = study.algos[i];
    if (auto raw = task_scores(summaries, g.algo, study.envs, g.reason)) {
      stats::Strata n;
      for (std::size_t t = 0; t < raw->size(); ++t) {
        n.push_back(stats::normalize_scores((*raw)[t], 0.0, a.one[t]));
        g.agents += static_cast<int>((*raw)[t].size());
        for (double v : n.back()) top = std::max(top, v);
      }
      g.iqm = stats::iqm_ci(n, seeded(params, "iqm/" + g.algo));
      g.mean = stats::stratified_bootstrap_ci(n, pooled_mean, seeded(params, "mean/" + g.algo));
      normalised[i] = std::move(n);
    }
    a.algos.push_back(std::move(g));
  }
  const double tau_max = std::ceil(top * 10.0) / 10.0;
  for (int k = 0; k < kThresholds; ++k) a.thresholds.push_back(tau_max * k / (kThresholds - 1));
  for (std::size_t i = 0; i < a.algos.size(); ++i) {
    if (!normalised[i]) continue;
    AlgoAggregate& g = a.algos[i];
    const stats::BootstrapParams p = seeded(params, "profile/" + g.algo);
    for (double tau : a.thresholds) {
      const stats::StatCi ci = stats::stratified_bootstrap_ci(
          *normalised[i], [tau](const stats::Strata& s) { return fraction_above(s, tau); }, p);
      g.profile.push_back(ci.value);
      g.profile_lo.push_back(ci.lo);
      g.profile_hi.push_back(ci.hi);
    }
  }

  const std::pair<const char*, const char*> pairs[] = {
      {"trpo-plus", "trpo"}, {"ppo", "ppo-m"}, {"ppo-noclip", "ppo-m"}};
  for (const auto& [x, y] : pairs) {
    const bool has_x = std::find(study.algos.begin(), study.algos.end(), x) != study.algos.end();
    const bool has_y = std::find(study.algos.begin(), study.algos.end(), y) != study.algos.end();
    if (!has_x || !has_y) continue;
    ImprovementPair p{x, y, std::nullopt, ""};
    std::string rx, ry;
    const auto sx = task_scores(summaries, x, study.envs, rx);
    const auto sy = task_scores(summaries, y, study.envs, ry);
    if (sx && sy) {
      p.poi = stats::probability_of_improvement_ci(
          *sx, *sy, seeded(params, std::string("poi/") + x + "/" + y));
    } else {
      p.reason = !rx.empty() ? rx : ry;
    }
    a.pairs.push_back(std::move(p));
  }
  return a;
}

}  // namespace codelevel::report
