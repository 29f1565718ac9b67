#include "report/trust_region_claims.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

#include "algos/config_options.h"
#include "common/algorithm_id.h"
#include "report/run_config.h"
#include "report/text_format.h"
#include "stats/share_mean_ci.h"

namespace codelevel::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kMajority = 0.5;  // "most measurements": a share above one half

// The finite entries of `values`, in order (an agent without a measurement is NaN).
std::vector<double> finite_of(const std::vector<double>& values) {
  std::vector<double> v;
  for (double x : values) {
    if (std::isfinite(x)) v.push_back(x);
  }
  return v;
}

// The mean of the finite `values` and its bootstrap CI from stream `name`.
AgentMean agent_mean(const std::vector<double>& values, const stats::BootstrapParams& params,
                     const std::string& name) {
  const std::vector<double> v = finite_of(values);
  AgentMean m;
  m.agents = static_cast<int>(v.size());
  m.value = v.empty() ? kNaN : stats::mean_of(v);
  if (v.size() >= kMinAgentsForCi) {
    stats::BootstrapParams p = params;
    p.seed = cell_seed(params.seed, name);
    m.ci = stats::bootstrap_mean_ci(v, p);
  }
  return m;
}

// The mean of the finite per-agent shares in `values` and its Wilson interval over agents
// (stats/share_mean_ci.h): a bootstrap returns [1, 1] when every agent sits at 1.
AgentMean share_mean(const std::vector<double>& values, double confidence) {
  const std::vector<double> v = finite_of(values);
  AgentMean m;
  m.agents = static_cast<int>(v.size());
  m.value = v.empty() ? kNaN : stats::mean_of(v);
  if (v.size() >= kMinAgentsForCi) {
    const stats::ProportionCi w = stats::share_mean_ci(v, confidence);
    stats::MeanCi ci;
    ci.mean = w.value;
    ci.lo = w.lo;
    ci.hi = w.hi;
    ci.confidence = confidence;
    ci.n = v.size();
    m.ci = ci;
  }
  return m;
}

// The first run of the env's cells (no grid, not excluded) that satisfies `pick`.
template <typename Pick>
const AgentRun* first_run(const std::vector<CellSummary>& summaries, const std::string& env,
                          Pick pick) {
  for (const CellSummary& s : summaries) {
    const CellResults& c = *s.cell;
    if (c.key.env != env || !c.key.grid.empty() || s.excluded || c.finished.empty()) continue;
    if (pick(c)) return &c.finished.front();
  }
  return nullptr;
}

// 1 + eps of the env's PPO cells (NaN: none, or only PPO-NoClip's unbounded clip).
double ratio_bound_of(const std::vector<CellSummary>& summaries, const std::string& env) {
  const AgentRun* run = first_run(summaries, env, [](const CellResults& c) {
    return ppo_clip_eps(c.finished.front()).has_value();
  });
  return run ? 1.0 + *ppo_clip_eps(*run) : kNaN;
}

// delta of the env's TRPO cell (NaN: none).
double kl_bound_of(const std::vector<CellSummary>& summaries, const std::string& env) {
  const AgentRun* run = first_run(summaries, env, [](const CellResults& c) {
    return c.key.algo == algorithm_id_string(AlgorithmId::kTrpo) &&
           config_number(c.finished.front(), "max_kl");
  });
  return run ? *config_number(*run, "max_kl") : kNaN;
}

// Whether a mean's CI lies above `threshold` (holds), below it (reversed), or neither.
Resolution side_of(const AgentMean& m, double threshold) {
  if (!m.ci) return Resolution::not_resolved;
  if (m.ci->lo > threshold) return Resolution::holds;
  if (m.ci->hi < threshold) return Resolution::reversed;
  return Resolution::not_resolved;
}

// A TRPO-step cell's own delta (absent for a PPO-step cell or a cell without finished runs).
std::optional<double> own_kl_bound(const CellResults& c) {
  if (c.finished.empty() ||
      config_string(c.finished.front(), "step") != option_name(PolicyStep::kTrpo))
    return std::nullopt;
  return config_number(c.finished.front(), "max_kl");
}

// Every part holds: holds; any reversed: reversed; else not resolved.
Resolution all_of(const std::vector<Resolution>& parts) {
  if (parts.empty()) return Resolution::not_resolved;
  if (std::find(parts.begin(), parts.end(), Resolution::reversed) != parts.end())
    return Resolution::reversed;
  return std::all_of(parts.begin(), parts.end(),
                     [](Resolution r) { return r == Resolution::holds; })
             ? Resolution::holds
             : Resolution::not_resolved;
}

// The claims on one task from its cells' statistics on `batch` (the header's list).
std::vector<TrustRegionClaim> env_claims(const std::vector<CellSummary>& summaries,
                                         std::span<const TrustRegionCell> cells,
                                         const std::string& env, double ratio_bound,
                                         double kl_bound, const std::string& batch) {
  using Kind = TrustRegionClaimKind;
  std::vector<TrustRegionClaim> out;
  // The cell of algorithm `algo` on `batch`, if any.
  const auto on_batch = [&](AlgorithmId algo) -> const TrustRegionCell* {
    for (const TrustRegionCell& tc : cells) {
      if (tc.batch == batch && summaries[tc.summary].cell->key.algo == algorithm_id_string(algo)) {
        return &tc;
      }
    }
    return nullptr;
  };
  // A "most measurements" claim over the cells of `algos` that have measurements: each cell's
  // share (`share`, with `count` of its measurements) must lie above one half.
  const auto share_claim = [&](Kind kind, std::initializer_list<AlgorithmId> algos, double bound,
                               const AgentMean TrustRegionCell::*share,
                               int TrustRegionCell::*count) {
    TrustRegionClaim c{.env = env, .id = {kind, {}, bound}};
    std::vector<Resolution> parts;
    for (const AlgorithmId algo : algos) {
      const TrustRegionCell* tc = on_batch(algo);
      if (tc == nullptr) continue;
      parts.push_back(side_of(tc->*share, kMajority));
      c.id.algos.push_back(algorithm_id_text(algo));
      c.shares.push_back({algorithm_id_text(algo), tc->*share, tc->agents, tc->*count, tc->points});
    }
    if (parts.empty()) return;
    c.status = all_of(parts);
    out.push_back(std::move(c));
  };
  share_claim(Kind::no_ratio_region, {AlgorithmId::kPpo, AlgorithmId::kPpoM, AlgorithmId::kTrpo},
              ratio_bound, &TrustRegionCell::ratio_share, &TrustRegionCell::above_ratio);
  if (!std::isnan(kl_bound)) {
    if (const TrustRegionCell* tc = on_batch(AlgorithmId::kTrpo)) {
      TrustRegionClaim c{
          .env = env,
          .id = {Kind::trpo_kl_region, {algorithm_id_text(AlgorithmId::kTrpo)}, tc->kl_bound}};
      c.status = tc->within_kl == tc->points ? Resolution::holds : Resolution::reversed;
      c.within = tc->within_kl;
      c.points = tc->points;
      c.agents = tc->agents;
      c.max_mean_kl = tc->max_mean_kl;
      out.push_back(std::move(c));
    }
    share_claim(Kind::kl_within_trpo, {AlgorithmId::kPpo, AlgorithmId::kPpoM}, kl_bound,
                &TrustRegionCell::kl_share, &TrustRegionCell::within_kl);
  }
  if (const TrustRegionCell* tc = on_batch(AlgorithmId::kPpoM)) {
    TrustRegionClaim c{.env = env,
                       .id = {Kind::ppo_m_kl_trend, {algorithm_id_text(AlgorithmId::kPpoM)}, 0.0}};
    c.status = side_of(tc->kl_last_minus_first, 0.0);
    std::copy(std::begin(tc->kl_third), std::end(tc->kl_third), c.kl_third);
    c.contrast = tc->kl_last_minus_first;
    out.push_back(std::move(c));
  }
  if (const TrustRegionCell* tc = on_batch(AlgorithmId::kPpo)) {
    TrustRegionClaim c{.env = env,
                       .id = {Kind::ppo_kl_peak, {algorithm_id_text(AlgorithmId::kPpo)}, 0.0}};
    c.status =
        all_of({side_of(tc->kl_middle_minus_first, 0.0), side_of(tc->kl_middle_minus_last, 0.0)});
    std::copy(std::begin(tc->kl_third), std::end(tc->kl_third), c.kl_third);
    c.contrast = tc->kl_middle_minus_first;
    c.second_contrast = tc->kl_middle_minus_last;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

// "The heldout batch gives the same verdicts": every claim of `train` against its heldout twin.
TrustRegionClaim heldout_agreement(const std::string& env,
                                   const std::vector<TrustRegionClaim>& train,
                                   const std::vector<TrustRegionClaim>& heldout) {
  TrustRegionClaim c{.env = env, .id = {TrustRegionClaimKind::heldout_agreement, {}, 0.0}};
  c.status = Resolution::holds;
  for (const TrustRegionClaim& t : train) {
    for (const TrustRegionClaim& h : heldout) {
      if (!(h.id == t.id)) continue;
      ++c.compared;
      if (h.status == t.status) continue;
      const bool opposite = (h.status == Resolution::holds && t.status == Resolution::reversed) ||
                            (h.status == Resolution::reversed && t.status == Resolution::holds);
      if (opposite) c.status = Resolution::reversed;
      if (!opposite && c.status == Resolution::holds) c.status = Resolution::not_resolved;
      c.flips.push_back({t.id, t.status, h.status});
    }
  }
  if (c.compared == 0) c.status = Resolution::not_resolved;
  return c;
}

TrustRegionAgent trust_region_agent(std::span<const DiagnosticPoint> points, int iterations,
                                    double ratio_bound, double kl_bound) {
  TrustRegionAgent a;
  a.points = static_cast<int>(points.size());
  double sum[3] = {0, 0, 0};
  int n[3] = {0, 0, 0};
  for (const DiagnosticPoint& p : points) {
    if (p.max_ratio > ratio_bound) ++a.above_ratio;
    if (p.mean_kl <= kl_bound) ++a.within_kl;
    a.max_mean_kl = std::max(a.max_mean_kl, p.mean_kl);
    const int third = iterations > 0 ? std::clamp(3 * p.iteration / iterations, 0, 2) : 0;
    sum[third] += p.mean_kl;
    ++n[third];
  }
  const double count = static_cast<double>(a.points);
  a.ratio_share = a.points > 0 ? a.above_ratio / count : kNaN;
  a.kl_share = a.points > 0 && !std::isnan(kl_bound) ? a.within_kl / count : kNaN;
  for (int t = 0; t < 3; ++t) a.kl_thirds[t] = n[t] > 0 ? sum[t] / n[t] : kNaN;
  return a;
}

TrustRegionSummary trust_region_summary(const std::vector<CellSummary>& summaries,
                                        const std::vector<std::string>& envs,
                                        const stats::BootstrapParams& params) {
  TrustRegionSummary out;
  for (const std::string& env : envs) {
    const double ratio_bound = ratio_bound_of(summaries, env);
    if (std::isnan(ratio_bound)) continue;
    const double kl_bound = kl_bound_of(summaries, env);  // TRPO's, for the PPO-step cells
    const std::size_t first_cell = out.cells.size();
    for (std::size_t i = 0; i < summaries.size(); ++i) {
      const CellSummary& s = summaries[i];
      const CellResults& c = *s.cell;
      if (c.key.env != env || !c.key.grid.empty() || s.excluded) continue;
      for (const char* batch : {"train", "heldout"}) {
        TrustRegionCell tc;
        tc.summary = i;
        tc.batch = batch;
        tc.ratio_bound = ratio_bound;
        tc.kl_bound = own_kl_bound(c).value_or(kl_bound);
        std::vector<double> ratio, kl, third[3], up, mid_first, mid_last;
        for (const AgentRun& run : c.finished) {
          const auto& pts = tc.batch == "train" ? run.train_diagnostics : run.heldout_diagnostics;
          if (pts.empty()) continue;
          const TrustRegionAgent a = trust_region_agent(
              pts, static_cast<int>(run.mean_returns.size()), ratio_bound, kl_bound);
          ++tc.agents;
          tc.points += a.points;
          tc.above_ratio += a.above_ratio;
          tc.within_kl += a.within_kl;
          tc.max_mean_kl = std::max(tc.max_mean_kl, a.max_mean_kl);
          ratio.push_back(a.ratio_share);
          kl.push_back(a.kl_share);
          for (int t = 0; t < 3; ++t) third[t].push_back(a.kl_thirds[t]);
          up.push_back(a.kl_thirds[2] - a.kl_thirds[0]);
          mid_first.push_back(a.kl_thirds[1] - a.kl_thirds[0]);
          mid_last.push_back(a.kl_thirds[1] - a.kl_thirds[2]);
        }
        if (tc.agents == 0) continue;
        const std::string stream = "trust-region/" + cell_string(c.key) + "/" + tc.batch + "/";
        tc.ratio_share = share_mean(ratio, params.confidence);
        tc.kl_share = share_mean(kl, params.confidence);
        for (int t = 0; t < 3; ++t) {
          tc.kl_third[t] = agent_mean(third[t], params, stream + "kl-third-" + std::to_string(t));
        }
        tc.kl_last_minus_first = agent_mean(up, params, stream + "kl-last-minus-first");
        tc.kl_middle_minus_first = agent_mean(mid_first, params, stream + "kl-middle-minus-first");
        tc.kl_middle_minus_last = agent_mean(mid_last, params, stream + "kl-middle-minus-last");
        out.cells.push_back(tc);
      }
    }
    const std::span<const TrustRegionCell> cells(out.cells.data() + first_cell,
                                                 out.cells.size() - first_cell);
    std::vector<TrustRegionClaim> train =
        env_claims(summaries, cells, env, ratio_bound, kl_bound, "train");
    const std::vector<TrustRegionClaim> heldout =
        env_claims(summaries, cells, env, ratio_bound, kl_bound, "heldout");
    if (!train.empty() && !heldout.empty()) {
      train.push_back(heldout_agreement(env, train, heldout));
    }
    out.claims.insert(out.claims.end(), train.begin(), train.end());
  }
  return out;
}

}  // namespace codelevel::report
