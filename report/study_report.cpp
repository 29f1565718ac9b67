#include "report/study_report.h"

#include "common/algorithm_id.h"

#include "results/run_identity.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "common/data_path.h"
#include "report/ablation_tasks.h"
#include "report/text_format.h"
#include "stats/hypothesis_tests.h"
#include "stats/max_abs_contrast_ci.h"

namespace codelevel::report {

namespace {

// Learning curves are drawn for tables of at most this many rows (more lines are unreadable).
constexpr std::size_t kMaxLearningCurveRows = 10;

const CellSummary* find_summary(const StudyReport& r, const std::string& algo,
                                const std::string& env) {
  for (const CellSummary& s : r.summaries) {
    if (s.cell->key.algo == algo && s.cell->key.env == env && s.cell->key.grid.empty()) return &s;
  }
  return nullptr;
}

// A design point's row label: "PPO run 3 (+-+-...)", signs of the factors in letter order.
std::string design_row_label(const std::string& algo, const StudyDesign& design,
                             std::ptrdiff_t run) {
  std::string signs;
  for (std::size_t f = 0; f < design.factors.size(); ++f) {
    signs += design.design.level(static_cast<int>(run), static_cast<int>(f)) > 0 ? '+' : '-';
  }
  return algo_display_name(algo) + fmt::format(" run {} ({})", run + 1, signs);
}

// Records the cells of `cells` a claim cannot use (no mean; a mean without a CI) in `c`, and
// why; false if every cell has a CI.
bool claim_inputs_missing(ClaimCheck& c,
                          const std::vector<std::pair<std::string, const CellSummary*>>& cells) {
  for (const auto& [name, s] : cells) {
    if (s == nullptr || !s->mean) {
      c.missing.push_back({name, s != nullptr && s->excluded.has_value(), 0});
    } else if (!s->ci) {
      c.few.push_back({name, false, s->scores.size()});
    }
  }
  if (c.missing.empty() && c.few.empty()) return false;
  c.status = Resolution::not_resolved;
  c.reason = c.missing.empty() ? ClaimReason::too_few_agents : ClaimReason::missing_cells;
  return true;
}

// The reason of a resolution from two CIs.
ClaimReason ci_reason(Resolution r) {
  switch (r) {
    case Resolution::holds:
      return ClaimReason::cis_disjoint;
    case Resolution::reversed:
      return ClaimReason::cis_disjoint_reversed;
    case Resolution::not_resolved:
      return ClaimReason::cis_overlap;
  }
  return ClaimReason::none;
}

// "a > b" style claims between two algorithms' means on every env: holds if a's CI lies above
// b's, reversed if below, otherwise not resolved. (`allow_equal` claims read the same way: a
// CI overlap does not establish "a >= b".)
void check_pair_claim(StudyReport& r, const ClaimSpec& claim) {
  const std::string &a = claim.a, &b = claim.b;
  for (const std::string& env : r.results->study.envs) {
    ClaimCheck c{.spec = &claim, .env = env};
    const CellSummary* sa = find_summary(r, a, env);
    const CellSummary* sb = find_summary(r, b, env);
    if (claim_inputs_missing(c, {{a + "/" + env, sa}, {b + "/" + env, sb}})) {
      r.claims.push_back(c);
      continue;
    }
    c.status = order_of(sa->ci->lo, sa->ci->hi, sb->ci->lo, sb->ci->hi);
    c.reason = ci_reason(c.status);
    c.higher = {sa->ci->mean, sa->ci->lo, sa->ci->hi};
    c.lower = {sb->ci->mean, sb->ci->lo, sb->ci->hi};
    const stats::WelchResult w = stats::welch_t_test(sa->scores, sb->scores);
    if (!std::isnan(w.p_value)) c.welch_p = w.p_value;
    r.claims.push_back(c);
  }
}

// The four cells AAI and ACLI combine, on one env.
MetricCells metric_cells(const StudyReport& r, const std::string& env) {
  const auto of = [&](AlgorithmId a) { return find_summary(r, algorithm_id_text(a), env); };
  return {of(AlgorithmId::kPpo), of(AlgorithmId::kPpoM), of(AlgorithmId::kTrpo),
          of(AlgorithmId::kTrpoPlus)};
}

// True if the paper table prints all four cells AAI and ACLI combine on `env`.
bool paper_has_metric_cells(const stats::PaperTable& paper, const std::string& env) {
  for (AlgorithmId id : kTableOneAlgorithms) {
    const std::string algo = algorithm_id_text(id);
    if (!paper.results.count(algo) || !paper.results.at(algo).count(env)) return false;
  }
  return true;
}

// The AAI/ACLI rows of the declared metrics. Each metric's interval is the projection of Welch
// intervals of its two contrasts (stats/max_abs_contrast_ci.h: a bootstrap of the max of two
// absolute contrasts under-covers, 0.37 for Hopper-v2 AAI at 95%). Returns per env (absent: a
// cell without a CI) both metrics at the level that lets them be compared: all four contrast
// intervals together at the report's confidence, for the ACLI > AAI claim.
std::map<std::string, std::optional<stats::AaiAcliProjection>> build_metrics(StudyReport& r) {
  std::map<std::string, std::optional<stats::AaiAcliProjection>> out;
  for (const std::string& m : {std::string("aai"), std::string("acli")}) {
    if (r.declaration.has_aggregate(m)) r.metric_names.push_back(m);
  }
  if (r.metric_names.empty()) return out;
  const double confidence = r.options.bootstrap.confidence;
  for (const std::string& env : r.results->study.envs) {
    const MetricCells c = metric_cells(r, env);
    std::optional<stats::AaiAcliProjection> ci;
    const bool complete = c.ppo && c.ppo_m && c.trpo && c.trpo_plus && c.ppo->ci && c.ppo_m->ci &&
                          c.trpo->ci && c.trpo_plus->ci;
    if (complete) {
      const stats::CellSamples samples{c.ppo->scores, c.ppo_m->scores, c.trpo->scores,
                                       c.trpo_plus->scores};
      ci = stats::aai_acli_projection_ci(samples, {.confidence = confidence});
      out[env] = stats::aai_acli_projection_ci(samples, {.confidence = std::sqrt(confidence)});
    } else {
      out[env] = std::nullopt;
    }
    std::optional<stats::CellMeans> paper_means;
    if (r.paper && paper_has_metric_cells(*r.paper, env)) {
      paper_means = stats::paper_cell_means(*r.paper, env);
    }
    for (const std::string& metric : r.metric_names) {
      MetricRow row{.metric = metric, .env = env};
      if (ci) {
        const stats::MaxAbsContrastCi& m = metric == "aai" ? ci->aai : ci->acli;
        row.ours =
            stats::StatCi{m.value, m.lo, m.hi, 0, 0, stats::CiMethod::percentile, m.confidence};
        row.projection = m;
      }
      if (r.paper && r.paper->printed.count(metric) && r.paper->printed.at(metric).count(env)) {
        row.paper_printed = r.paper->printed_value(metric, env);
      }
      if (paper_means) {
        row.paper_recomputed =
            metric == "aai" ? stats::aai(*paper_means) : stats::acli(*paper_means);
      }
      row.paper_misprinted = row.paper_printed && row.paper_recomputed &&
                             std::abs(*row.paper_printed - *row.paper_recomputed) >= 1.0;
      if (row.ours && row.paper_printed) {
        row.diff = row.ours->value - *row.paper_printed;
        if (*row.paper_printed != 0.0) row.rel_diff = *row.diff / std::abs(*row.paper_printed);
        if (paper_means) {
          const auto arms = [&](auto arm) {
            const auto of = [&](AlgorithmId a) { return arm(algorithm_id_text(a)); };
            return MetricArms{of(AlgorithmId::kPpo), of(AlgorithmId::kPpoM), of(AlgorithmId::kTrpo),
                              of(AlgorithmId::kTrpoPlus)};
          };
          const MetricArms ours =
              arms([&](const std::string& a) { return stats::arm_from_sample(c.of(a)->scores); });
          const MetricArms paper = arms([&](const std::string& a) {
            return stats::paper_cell_arm(*r.paper, r.paper->cell(a, env));
          });
          row.vs_paper = metric_vs_paper(metric, ours, paper, confidence);
          row.verdict = metric_vs_paper_verdict(*row.vs_paper);
        }
        const double alpha = 1.0 - r.options.bootstrap.confidence;
        if (auto d = metric_difference(row, c, *r.paper, alpha)) {
          r.metric_differences.push_back(std::move(*d));
        }
      }
      if (row.paper_misprinted) {
        r.notes.push_back(
            MisprintedMetricNote{env, metric, *row.paper_printed, *row.paper_recomputed});
      }
      r.metrics.push_back(row);
    }
  }
  return out;
}

// The ACLI > AAI claim on every env: holds if ACLI's interval lies above AAI's, each the
// projection of its two contrasts' intervals with all four contrast intervals together at the
// report's confidence.
void check_acli_claim(StudyReport& r, const ClaimSpec& claim,
                      const std::map<std::string, std::optional<stats::AaiAcliProjection>>& cis) {
  for (const std::string& env : r.results->study.envs) {
    ClaimCheck c{.spec = &claim, .env = env};
    const auto it = cis.find(env);
    if (it != cis.end() && it->second) {
      const stats::AaiAcliProjection& ci = *it->second;
      c.status = order_of(ci.acli.lo, ci.acli.hi, ci.aai.lo, ci.aai.hi);
      c.reason = ci_reason(c.status);
      c.higher = {ci.acli.value, ci.acli.lo, ci.acli.hi};
      c.lower = {ci.aai.value, ci.aai.lo, ci.aai.hi};
      c.interval_confidence = ci.aai.confidence;
      c.joint_confidence = r.options.bootstrap.confidence;
      const MetricRow* aai = r.metric("aai", env);
      const MetricRow* acli = r.metric("acli", env);
      if (aai && acli && aai->paper_printed && acli->paper_printed) {
        c.paper_higher = *acli->paper_printed;
        c.paper_lower = *aai->paper_printed;
      }
    } else {
      const MetricCells m = metric_cells(r, env);
      const auto cell = [&](AlgorithmId a) { return algorithm_id_text(a) + "/" + env; };
      claim_inputs_missing(c, {{cell(AlgorithmId::kPpo), m.ppo},
                               {cell(AlgorithmId::kPpoM), m.ppo_m},
                               {cell(AlgorithmId::kTrpo), m.trpo},
                               {cell(AlgorithmId::kTrpoPlus), m.trpo_plus}});
    }
    r.claims.push_back(c);
  }
}

// The distinct numbers of agents behind the cells with a CI, ascending.
std::vector<std::size_t> agents_per_estimate(const std::vector<CellSummary>& summaries) {
  std::set<std::size_t> ns;
  for (const CellSummary& s : summaries) {
    if (s.ci) ns.insert(s.scores.size());
  }
  return {ns.begin(), ns.end()};
}

// Per summary, the index of its cell's check in `check` (the last with its cell string; -1: none).
std::vector<int> check_cells(const std::vector<CellSummary>& summaries,
                             const RegressionCheck& check) {
  std::vector<int> out;
  for (const CellSummary& s : summaries) {
    const std::string name = cell_string(s.cell->key);
    int idx = -1;
    for (std::size_t i = 0; i < check.cells.size(); ++i) {
      if (check.cells[i].cell == name) idx = static_cast<int>(i);
    }
    out.push_back(idx);
  }
  return out;
}

// The paper's value of each summary's cell (absent: a grid cell, or not in the paper table).
std::vector<std::optional<stats::PaperCell>> paper_cells(const StudyReport& r) {
  std::vector<std::optional<stats::PaperCell>> out;
  for (const CellSummary& s : r.summaries) {
    const Cell& k = s.cell->key;
    const bool in_paper = r.paper && k.grid.empty() && r.paper->results.count(k.algo) &&
                          r.paper->results.at(k.algo).count(k.env);
    out.push_back(in_paper ? std::optional(r.paper->cell(k.algo, k.env)) : std::nullopt);
  }
  return out;
}

}  // namespace

std::vector<TableCell> StudyReport::table_cells() const {
  std::vector<TableCell> out;
  const std::size_t envs = results->study.envs.size();
  for (const TableRow& row : rows) {
    for (std::size_t e = 0; e < row.columns.size() && e < envs; ++e) {
      if (row.columns[e] >= 0) out.push_back({&row, e, static_cast<std::size_t>(row.columns[e])});
    }
  }
  return out;
}

const MetricRow* StudyReport::metric(const std::string& name, const std::string& env) const {
  for (const MetricRow& m : metrics) {
    if (m.metric == name && m.env == env) return &m;
  }
  return nullptr;
}

const CellCheck* StudyReport::paper_check_of(std::size_t summary) const {
  if (!paper_check || summary >= paper_check_cells.size() || paper_check_cells[summary] < 0) {
    return nullptr;
  }
  return &paper_check->cells[static_cast<std::size_t>(paper_check_cells[summary])];
}

std::vector<const RegressionCheck*> StudyReport::checks() const {
  std::vector<const RegressionCheck*> out;
  if (paper_check) out.push_back(&*paper_check);
  if (reference_check) out.push_back(&*reference_check);
  return out;
}

StudyReport build_report(const StudyResults& results, const ReportOptions& options) {
  StudyReport r;
  r.results = &results;
  r.options = options;
  const Study& d = results.study;
  r.declaration = report_declaration(results.file_study);
  r.summaries = summarize_cells(results, options.score, options.bootstrap);
  for (const CellSummary& s : r.summaries) r.provenance.push_back(cell_provenance(*s.cell));
  r.numerics_versions = numerics_versions(r.provenance);
  r.compute = compute_spent(results);
  r.agents_per_estimate = agents_per_estimate(r.summaries);
  if (r.declaration.attribution) {
    r.attribution =
        build_attribution(results, r.summaries, options.score, options.bootstrap.confidence);
  }
  if (!d.paper_table.empty()) {
    r.paper = stats::load_paper_table(data_path("reference/paper/" + d.paper_table + ".toml"));
  }
  r.paper_cells = paper_cells(r);

  // Rows: per algorithm, per grid point (first axis outermost), columns = envs.
  for (const std::string& algo : d.algos) {
    std::vector<std::string> grids;
    for (const CellSummary& s : r.summaries) {
      if (s.cell->key.algo != algo) continue;
      const std::string g = grid_label(s.cell->key);
      if (std::find(grids.begin(), grids.end(), g) == grids.end()) grids.push_back(g);
    }
    for (const std::string& g : grids) {
      TableRow row{algo_display_name(algo) + (g.empty() ? "" : " (" + g + ")"), algo, {}};
      if (d.design) row.label = design_row_label(algo, *d.design, &g - grids.data());
      for (const std::string& env : d.envs) {
        int idx = -1;
        for (std::size_t i = 0; i < r.summaries.size(); ++i) {
          const Cell& k = r.summaries[i].cell->key;
          if (k.algo == algo && k.env == env && grid_label(k) == g) idx = static_cast<int>(i);
        }
        if (idx >= 0 && row.grid.empty()) row.grid = r.summaries[idx].cell->key.grid;
        row.columns.push_back(idx);
      }
      r.rows.push_back(std::move(row));
    }
  }

  if (r.declaration.has_figure(FigureKind::learning_curves) &&
      r.rows.size() <= kMaxLearningCurveRows) {
    r.learning_curves = build_learning_curves(r.summaries, r.rows, d.envs, options.bootstrap,
                                              options.max_curve_points);
  }

  // Paper comparison (descriptive: CIs overlap or not, or not resolved).
  for (std::size_t i = 0; i < r.summaries.size(); ++i) {
    const CellSummary& s = r.summaries[i];
    std::optional<PaperComparison> cmp;
    if (r.paper_cells[i]) cmp = compare_cell_with_paper(s, *r.paper_cells[i]);
    if (cmp) {
      ++r.compared;
      if (cmp->verdict == Verdict::overlap) ++r.consistent;
      if (cmp->verdict == Verdict::higher) ++r.higher;
      if (cmp->verdict == Verdict::lower) ++r.lower;
      if (cmp->verdict == Verdict::not_resolved) ++r.unresolved;
    }
    r.comparisons.push_back(cmp);
  }
  if (r.paper) {
    r.explained = explain_differences(results, r.summaries, r.comparisons, options.score,
                                      options.bootstrap, 1.0 - options.bootstrap.confidence);
    r.notes.insert(r.notes.end(), r.explained.notes.begin(), r.explained.notes.end());
  }
  if (r.declaration.has_aggregate("scores")) {
    r.score_definitions = score_definitions(results, r.paper_cells, options.bootstrap);
    add_other_scores(r.explained, r.summaries, r.score_definitions, options.score);
    if (r.paper) {
      r.spreads = score_spreads(r.score_definitions, r.paper_cells, stats::stated_agents(*r.paper),
                                r.paper->confidence, options.score, options.bootstrap);
    }
  }
  if (!r.declaration.published.empty()) {
    r.published = published_rows(results, r.declaration.published, options.bootstrap);
  }
  if (r.declaration.has_figure(FigureKind::trust_region)) {
    r.trust_region = trust_region_summary(r.summaries, d.envs, options.bootstrap);
  }
  if (!r.declaration.standing.empty()) {
    r.standing =
        standing_cells(results, r.summaries, r.declaration.standing, r.paper_cells, options.score,
                       r.paper ? stats::stated_agents(*r.paper) : 0, options.bootstrap.confidence);
  }
  const double alpha = 1.0 - options.bootstrap.confidence;
  if (r.paper && !r.declaration.hypotheses.empty()) {
    r.hypotheses =
        test_hypotheses(results, r.declaration.hypotheses, *r.paper, run_starts(results));
  }
  r.tolerance = options.tolerance ? options.tolerance : d.tolerance;
  if (r.paper && r.tolerance) {
    r.paper_check = check_against_paper(r.summaries, r.paper_cells, d, *r.paper, *r.tolerance,
                                        alpha, options.family_wise);
    r.paper_check_cells = check_cells(r.summaries, *r.paper_check);
    for (ExplainedDifference& e : r.explained.cells) {
      for (const CellCheck& c : r.paper_check->cells) {
        if (c.cell != cell_string(e.ours.cell->key)) continue;
        e.vs_paper_test = c.test;
        if (r.paper_check->family_wise == FamilyWise::holm && r.paper_check->family > 1) {
          e.vs_paper_adjusted_p = c.adjusted_p;
          e.vs_paper_family = r.paper_check->family;
        }
      }
    }
  }
  if (options.reference && r.tolerance) {
    r.reference_summaries = summarize_cells(*options.reference, options.score, options.bootstrap);
    r.reference_check = check_against_reference(
        r.summaries, d, r.reference_summaries, options.reference->study, options.reference_label,
        *r.tolerance, alpha, options.family_wise, options.bootstrap.seed);
  }
  if (options.reference) {
    r.foreign_standings = foreign_standings(results, *options.reference, options.score);
  }
  if (r.declaration.has_aggregate("rliable")) {
    r.aggregates = build_aggregates(r.summaries, d, r.paper, options.bootstrap);
  }
  const auto metric_cis = build_metrics(r);
  for (const ClaimSpec* claim : r.declaration.claims) {
    switch (claim->computation) {
      case ClaimComputation::ci_above:
        check_pair_claim(r, *claim);
        break;
      case ClaimComputation::acli_above_aai:
        check_acli_claim(r, *claim, metric_cis);
        break;
    }
  }
  for (std::size_t f = 0; f < r.declaration.figures.size(); ++f) {
    const FigureDeclaration& fig = r.declaration.figures[f];
    if (fig.kind != FigureKind::ablation) continue;
    for (const std::string& algo : d.algos) {
      for (const std::string& env : d.envs) {
        AblationPanels a = build_ablation_panels(r.summaries, d, fig, algo, env);
        a.figure = f;
        if (!a.best.empty()) r.ablations.push_back(std::move(a));
      }
    }
    if (r.ablation_claims.empty()) {
      const std::vector<AblationTask> tasks = ablation_tasks(r.summaries, d, fig);
      r.ablation_claims = ablation_claims(tasks, ablation_toggles(d, fig));
      r.ablation_factorials = ablation_factorials(tasks, ablation_toggles(d, fig));
    }
  }
  if (r.declaration.contrast) {
    r.contrasts = grid_contrasts(r.summaries, d, r.declaration.contrast->first,
                                 r.declaration.contrast->second, options.bootstrap);
    if (r.declaration.contrast_test) {
      apply_contrast_test(r.contrasts, *r.declaration.contrast_test, options.bootstrap);
      r.contrast_families = contrast_families(r.contrasts, *r.declaration.contrast_test,
                                              options.bootstrap.confidence);
    }
  }

  // Notes: say where the protocol differs from the paper's.
  r.reduced = d.reduced;
  if (results.definition_from_store) {
    const Study& f = results.file_study;
    ReducedOverridesNote n{.source = f.source};
    if (d.agents < f.agents) {
      n.agents = d.agents;
      n.file_agents = f.agents;
    }
    if (d.steps < f.steps) {
      n.steps = d.steps;
      n.file_steps = f.steps;
    }
    n.fewer_envs = d.envs.size() < f.envs.size();
    n.fewer_algos = d.algos.size() < f.algos.size();
    if (n.agents > 0 || n.steps > 0 || n.fewer_envs || n.fewer_algos) {
      r.reduced = true;
      r.notes.push_back(std::move(n));
    }
  }
  if (d.reduced) r.notes.push_back(ReducedStudyNote{});
  if (r.paper) {
    r.notes.push_back(ScoreUnstatedNote{options.score});
    ScoreAgreementNote by_score;
    for (const ScoreDefinition& def : r.score_definitions) {
      if (def.compared == 0) continue;
      by_score.scores.push_back({def.score, def.consistent, def.compared});
      by_score.differ = by_score.differ || def.consistent != r.score_definitions.front().consistent;
    }
    if (!by_score.scores.empty()) r.notes.push_back(std::move(by_score));
    if (!r.agents_per_estimate.empty() && r.agents_per_estimate.front() < 80) {
      r.notes.push_back(FewerAgentsNote{r.agents_per_estimate.front(), r.paper->agents});
    }
  }
  SingleAgentCellsNote singles;
  for (const CellSummary& s : r.summaries) {
    if (s.mean && !s.ci) singles.cells.push_back(cell_string(s.cell->key));
  }
  if (!singles.cells.empty()) r.notes.push_back(std::move(singles));
  for (const CellSummary& s : r.summaries) {
    if (s.excluded) r.notes.push_back(ExcludedCellNote{cell_string(s.cell->key), *s.excluded});
  }
  if (!r.aggregates.reason.empty()) r.notes.push_back(NoAggregatesNote{r.aggregates.reason});
  if (r.paper && options.bootstrap.method != stats::CiMethod::percentile) {
    r.notes.push_back(CiMethodNote{options.bootstrap.method});
  }
  for (std::size_t i = 0; i < r.summaries.size(); ++i) {
    const CellSummary& s = r.summaries[i];
    const CellProvenance& p = r.provenance[i];
    const std::string cell = cell_string(s.cell->key);
    ForeignRunsNote foreign{.cell = cell};
    for (const AgentRun& a : s.cell->finished) {
      if (results::is_foreign_version(a.numerics_version)) {
        foreign.runs.push_back(
            {a.algo, a.env, a.numerics_version, a.env_steps.empty() ? 0 : a.env_steps.back()});
      }
    }
    if (!foreign.runs.empty()) r.notes.push_back(std::move(foreign));
    if (p.config_hashes.size() > 1) {
      r.notes.push_back(MixedConfigsNote{cell, p.config_hashes.size()});
    }
    if (p.numerics_versions.size() > 1) {
      r.notes.push_back(MixedNumericsNote{cell, p.numerics_versions});
    }
    if (s.no_score > 0) r.notes.push_back(UnscoredAgentsNote{cell, s.no_score, options.score});
  }
  if (!results.extra_cells.empty()) r.notes.push_back(ExtraCellsNote{results.extra_cells});
  return r;
}

ComputeSpent compute_spent(const StudyResults& results) {
  ComputeSpent c;
  for (const CellResults& cell : results.cells) {
    for (const AgentRun& run : cell.finished) {
      if (results::is_foreign_version(run.numerics_version)) {
        ++c.foreign_runs;
        continue;
      }
      ++c.runs;
      c.wall_hours += run.seconds / 3600.0;
      if (run.cpu_seconds) {
        ++c.runs_with_cpu;
        c.cpu_hours += *run.cpu_seconds / 3600.0;
      } else {
        c.unmeasured_wall_hours += run.seconds / 3600.0;
      }
    }
  }
  return c;
}

}  // namespace codelevel::report
