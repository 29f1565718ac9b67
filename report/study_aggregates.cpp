#include "report/study_aggregates.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/algorithm_id.h"
#include "common/data_path.h"
#include "common/error.h"
#include "stats/aggregates.h"
#include "stats/data_file.h"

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
                                         AggregateWhy& reason) {
  stats::Strata out;
  for (const std::string& env : envs) {
    const CellSummary* c = grid_free(s, algo, env);
    AggregateReason why = AggregateReason::none;
    if (c == nullptr) {
      why = AggregateReason::no_cell;
    } else if (c->excluded) {
      why = AggregateReason::excluded;
    } else if (c->scores.empty()) {
      why = AggregateReason::no_score;
    } else if (c->scores.size() < kMinAgentsForCi) {
      why = AggregateReason::few_agents;
    }
    if (why != AggregateReason::none) {
      reason = {why, algo, env, c != nullptr ? c->scores.size() : 0, ""};
      return std::nullopt;
    }
    out.push_back(c->scores);
  }
  return out;
}

stats::BootstrapParams seeded(const stats::BootstrapParams& p, int resamples,
                              const std::string& name) {
  stats::BootstrapParams q = p;
  q.resamples = resamples;
  q.seed = cell_seed(p.seed, name);
  return q;
}

// The random-policy score of one task, as stored.
struct RandomScore {
  double mean_return = 0.0;  // mean episode return, episode-return units
  int episodes = 0;          // episodes it averages
  double seed = 0.0;         // root seed of the run that measured it
};

// The random-policy score of `env` in the parsed file, or nullopt if the file has none for it.
// Throws codelevel::InputError naming the file and key for a malformed entry.
std::optional<RandomScore> random_score(const std::string& label, const toml::table& file,
                                        const std::string& env) {
  const toml::table& envs = stats::data_file::need_table(label, file, "env", "");
  const toml::node* n = envs.get(env);
  if (n == nullptr) return std::nullopt;
  if (!n->is_table()) stats::data_file::fail(label, n, "'env." + env + "' is not a table");
  const toml::table& t = *n->as_table();
  const std::string where = "env." + env + ".";
  RandomScore r;
  r.mean_return = stats::data_file::need_number(label, t, "mean_return", where);
  r.episodes = static_cast<int>(stats::data_file::need_number(label, t, "episodes", where));
  r.seed = stats::data_file::need_number(label, t, "seed", where);
  if (!std::isfinite(r.mean_return)) {
    stats::data_file::fail(label, &t, "'" + where + "mean_return' is not finite");
  }
  if (r.episodes < 1) stats::data_file::fail(label, &t, "'" + where + "episodes' is < 1");
  return r;
}

void validate(const AggregateOptions& o) {
  if (o.resamples < 1) {
    throw InputError("aggregate options: resamples must be >= 1, got " +
                     std::to_string(o.resamples));
  }
  if (o.profile_resamples < 1) {
    throw InputError("aggregate options: profile resamples must be >= 1, got " +
                     std::to_string(o.profile_resamples));
  }
  if (!std::isfinite(o.gamma)) throw InputError("aggregate options: gamma is not finite");
}

}  // namespace

StudyAggregates build_aggregates(const std::vector<CellSummary>& summaries, const Study& study,
                                 const std::optional<stats::PaperTable>& paper,
                                 const stats::BootstrapParams& params,
                                 const AggregateOptions& options) {
  validate(options);
  stats::validate(params);
  StudyAggregates a;
  a.envs = study.envs;
  a.resamples = options.resamples;
  a.profile_resamples = options.profile_resamples;
  a.gamma = options.gamma;
  a.random_file = options.random_scores_file.empty() ? data_path(kRandomPolicyScoresFile)
                                                     : options.random_scores_file;
  const std::string label = "random-policy scores " + a.random_file;
  const std::string shown_file =
      options.random_scores_file.empty() ? kRandomPolicyScoresFile : options.random_scores_file;
  const toml::table random_file = stats::data_file::parse(label, a.random_file);
  std::vector<stats::TaskAnchors> anchors;
  for (const std::string& env : study.envs) {
    const std::optional<RandomScore> random = random_score(label, random_file, env);
    if (!random) {
      a.reason = {AggregateReason::no_random_score, "", env, 0, a.random_file};
      return a;
    }
    double one = NAN;
    OneAnchorSource source;
    const std::string ppo = algorithm_id_text(AlgorithmId::kPpo);
    if (paper && paper->results.count(ppo) && paper->results.at(ppo).count(env)) {
      one = paper->cell(ppo, env).mean;
      source.paper = true;
    } else {
      for (const std::string& algo : study.algos) {
        const CellSummary* c = grid_free(summaries, algo, env);
        if (c && c->mean && (std::isnan(one) || *c->mean > one)) {
          one = *c->mean;
          source.algo = algo;
        }
      }
    }
    if (!(one > random->mean_return)) {
      a.reason = {AggregateReason::no_score_above_random, "", env, 0, ""};
      return a;
    }
    a.one.push_back(one);
    a.one_source.push_back(source);
    a.random.push_back(random->mean_return);
    a.random_source.push_back({random->episodes, random->seed, shown_file});
    anchors.push_back({random->mean_return, one});
  }

  std::vector<std::optional<stats::Strata>> normalised(study.algos.size());
  double top = 1.0;
  const double gamma = options.gamma;
  for (std::size_t i = 0; i < study.algos.size(); ++i) {
    AlgoAggregate g;
    g.algo = study.algos[i];
    if (auto raw = task_scores(summaries, g.algo, study.envs, g.reason)) {
      stats::Strata n = stats::normalize_task_scores(*raw, anchors);
      for (const auto& t : n) {
        g.agents += static_cast<int>(t.size());
        g.task_agents.push_back(static_cast<int>(t.size()));
        for (double v : t) top = std::max(top, v);
      }
      const int b = options.resamples;
      g.iqm = stats::stratified_bootstrap_ci(n, stats::equal_weight_iqm,
                                             seeded(params, b, "iqm/" + g.algo));
      g.mean = stats::stratified_bootstrap_ci(n, stats::equal_weight_mean,
                                              seeded(params, b, "mean/" + g.algo));
      g.median = stats::stratified_bootstrap_ci(n, stats::median_of_task_means,
                                                seeded(params, b, "median/" + g.algo));
      g.optimality_gap = stats::stratified_bootstrap_ci(
          n, [gamma](const stats::Strata& s) { return stats::optimality_gap(s, gamma); },
          seeded(params, b, "optimality-gap/" + g.algo));
      normalised[i] = std::move(n);
    }
    a.algos.push_back(std::move(g));
  }
  const double tau_max = std::ceil(top * 10.0) / 10.0;
  for (int k = 0; k < kThresholds; ++k) a.thresholds.push_back(tau_max * k / (kThresholds - 1));
  for (std::size_t i = 0; i < a.algos.size(); ++i) {
    if (!normalised[i]) continue;
    AlgoAggregate& g = a.algos[i];
    const stats::BootstrapParams p = seeded(params, options.profile_resamples, "profile/" + g.algo);
    for (double tau : a.thresholds) {
      const stats::StatCi ci = stats::stratified_bootstrap_ci(
          *normalised[i],
          [tau](const stats::Strata& s) { return stats::equal_weight_fraction_above(s, tau); }, p);
      g.profile.push_back(ci.value);
      g.profile_lo.push_back(ci.lo);
      g.profile_hi.push_back(ci.hi);
    }
  }

  const std::pair<AlgorithmId, AlgorithmId> pairs[] = {
      {AlgorithmId::kTrpoPlus, AlgorithmId::kTrpo},
      {AlgorithmId::kPpo, AlgorithmId::kPpoM},
      {AlgorithmId::kPpoNoClip, AlgorithmId::kPpoM}};
  for (const auto& [x_id, y_id] : pairs) {
    const std::string x = algorithm_id_text(x_id), y = algorithm_id_text(y_id);
    const bool has_x = std::find(study.algos.begin(), study.algos.end(), x) != study.algos.end();
    const bool has_y = std::find(study.algos.begin(), study.algos.end(), y) != study.algos.end();
    if (!has_x || !has_y) continue;
    ImprovementPair p{x, y, std::nullopt, {}};
    AggregateWhy rx, ry;
    const auto sx = task_scores(summaries, x, study.envs, rx);
    const auto sy = task_scores(summaries, y, study.envs, ry);
    if (sx && sy) {
      p.poi = stats::probability_of_improvement_ci(
          *sx, *sy, seeded(params, options.resamples, "poi/" + x + "/" + y));
    } else {
      p.reason = !rx.empty() ? rx : ry;
    }
    a.pairs.push_back(std::move(p));
  }
  return a;
}

}  // namespace codelevel::report
