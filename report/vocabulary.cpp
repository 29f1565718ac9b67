#include "report/vocabulary.h"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "report/metric_comparison.h"
#include "report/text_format.h"
#include "stats/paper_reference.h"

namespace codelevel::report {

namespace {

// `items` joined with `sep`.
std::string joined(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : sep) + s;
  return out;
}

// What a per-agent score measures.
std::string score_description(stats::Score s) {
  switch (s) {
    case stats::Score::final5:
      return "mean of the last 5 iterations' mean episode return";
    case stats::Score::max:
      return "max over iterations of the mean episode return";
    case stats::Score::last100:
      return "mean return of the last 100 completed episodes";
  }
  return "";
}

// At most this many single-agent cells are named in their note; more are counted.
constexpr std::size_t kMaxNamedSingleCells = 3;

std::string text(const UnparsedStudyNote& n) {
  return fmt::format(
      "The store's definition of study {} does not parse ({}), so it is not read for a "
      "[report] explains.",
      n.study, n.error);
}

std::string text(const ExplainsMissingCellNote& n) {
  return fmt::format(
      "Study {} declares that it explains cell {} of this study, which has no such cell.", n.study,
      n.cell);
}

std::string text(const MisprintedMetricNote& n) {
  return fmt::format(
      "The paper's printed {} {} {} cannot be reproduced from its own table: its printed "
      "(rounded) means give {}, and since each mean is rounded to an integer the value "
      "from unrounded means lies in ({}, {}); the printed cell is a typo or was computed "
      "from other data. We compare with the printed value and show the recomputed one.",
      n.env, metric_display_name(n.metric), fmt_int(n.printed), fmt_int(n.recomputed),
      fmt_int(n.recomputed - 1.0), fmt_int(n.recomputed + 1.0));
}

std::string text(const ReducedOverridesNote& n) {
  std::string what;
  if (n.agents > 0) what += fmt::format(", {} agents per cell (file: {})", n.agents, n.file_agents);
  if (n.steps > 0) what += fmt::format(", {} env steps (file: {})", n.steps, n.file_steps);
  if (n.fewer_envs) what += ", fewer tasks than the file";
  if (n.fewer_algos) what += ", fewer algorithms than the file";
  return "Reduced protocol: the store's study was run with overrides of " + n.source +
         what.substr(1) + ".";
}

std::string text(const ReducedStudyNote&) {
  return "Reduced protocol: this study runs fewer agents and/or env steps than the paper; its "
         "numbers are not a reproduction of the paper's tables.";
}

std::string text(const ScoreUnstatedNote& n) {
  return fmt::format("The paper does not state which per-agent score its tables use; ours use {}.",
                     stats::score_name(n.score));
}

std::string text(const ScoreAgreementNote& n) {
  std::string by_score;
  for (const ScoreAgreement& a : n.scores) {
    by_score += fmt::format("{}{} {}/{}", by_score.empty() ? "" : ", ", stats::score_name(a.score),
                            a.consistent, a.compared);
  }
  return fmt::format(
      "Cells whose CI overlaps the paper's, by score definition (same agents): {}{}.", by_score,
      n.differ ? "; the definitions disagree, so the choice of score alone moves the verdicts"
               : "; every definition gives the same count");
}

std::string text(const FewerAgentsNote& n) {
  return fmt::format(
      "Some cells have {} agents, fewer than the paper's {} per estimate, so their CIs are wider.",
      n.agents, n.paper_agents);
}

std::string text(const SingleAgentCellsNote& n) {
  if (n.cells.size() <= kMaxNamedSingleCells) {
    return "Cells with 1 agent have a mean but no CI. They are neither compared nor counted as "
           "consistent: " +
           joined(n.cells, ", ") + ".";
  }
  return fmt::format(
      "{} cells have 1 agent: a mean but no CI. They are neither compared nor counted as "
      "consistent. The last section gives every cell's agents.",
      n.cells.size());
}

std::string text(const ExcludedCellNote& n) {
  return "Cell " + n.cell + " is left out: " + cell_exclusion_text(n.exclusion) +
         ". The harness stores such runs as failed; this store holds it as finished.";
}

std::string text(const NoAggregatesNote& n) {
  return "No aggregates across tasks: " + aggregate_reason_text(n.reason) + ".";
}

std::string text(const CiMethodNote& n) {
  return "CIs use the " + std::string(stats::ci_method_name(n.method)) +
         " method; the paper states only a 1000-sample bootstrap.";
}

std::string text(const ForeignRunsNote& n) {
  std::set<std::string> runs;
  for (const ForeignRun& f : n.runs) {
    runs.insert(fmt::format("{} on {} ({}, {} env steps)", f.algo, f.env, f.version, f.env_steps));
  }
  return fmt::format(
      "Cell {} holds foreign runs, not trained by codelevel: {}. They are compared as this "
      "cell's counterpart; their algorithm, task and budget are their own, and where this "
      "report says \"ours\" of this cell it means these runs.",
      n.cell, joined({runs.begin(), runs.end()}, "; "));
}

std::string text(const MixedConfigsNote& n) {
  return fmt::format("Cell {} mixes {} configurations (config hashes differ).", n.cell, n.configs);
}

std::string text(const MixedNumericsNote& n) {
  return fmt::format(
      "Cell {} mixes agents of {} numerics versions ({}): code that may compute other numbers.",
      n.cell, n.versions.size(), joined(n.versions, ", "));
}

std::string text(const UnscoredAgentsNote& n) {
  return fmt::format(
      "Cell {}: {} finished agents have no {} score (no episode finished) and are left out.",
      n.cell, n.agents, stats::score_name(n.score));
}

std::string text(const ExtraCellsNote& n) {
  return "The store has runs of this study in cells the definition does not list (ignored): " +
         joined(n.cells, ", ") + ".";
}

// The cells a claim lacks: "a, b (excluded: a diverged run)" and "c (n=1)".
std::string missing_text(const ClaimCheck& c) {
  std::vector<std::string> missing, few;
  for (const ClaimInput& m : c.missing) {
    missing.push_back(m.cell + (m.excluded ? " (excluded: a diverged run)" : ""));
  }
  for (const ClaimInput& f : c.few) few.push_back(f.cell + fmt::format(" (n={})", f.agents));
  if (!missing.empty()) {
    return joined(missing, ", ") +
           (few.empty() ? "" : "; fewer than 2 agents: " + joined(few, ", "));
  }
  if (!few.empty()) return "fewer than 2 agents: " + joined(few, ", ");
  return "";
}

// "PPO, PPO-M and TRPO" of algorithm ids.
std::string algo_list(const std::vector<std::string>& algos) {
  std::string out;
  for (std::size_t k = 0; k < algos.size(); ++k) {
    out += (k == 0 ? "" : k + 1 == algos.size() ? " and " : ", ") + algo_display_name(algos[k]);
  }
  return out;
}

// "keeps" after one name, "keep" after several.
std::string keep_verb(const TrustRegionClaimId& c) {
  return c.algos.size() == 1 ? " keeps" : " keep";
}

// A share claim's detail: each named cell's share and counts (`what`: "above 1.2").
std::string shares_text(const TrustRegionClaim& c, const std::string& what) {
  std::string detail;
  for (const TrustRegionShare& s : c.shares) {
    detail += fmt::format("{}{} {} ({} agents, {} of {} measurements {})",
                          detail.empty() ? "" : "; ", algo_display_name(s.algo),
                          agent_mean_text(s.share), s.agents, s.count, s.points, what);
  }
  return "share of each agent's measurements: " + detail;
}

// "mean KL by third a / b / c".
std::string thirds_text(const TrustRegionClaim& c) {
  return fmt::format("mean KL by third {} / {} / {}", agent_mean_text(c.kl_third[0], "{:.3g}"),
                     agent_mean_text(c.kl_third[1], "{:.3g}"),
                     agent_mean_text(c.kl_third[2], "{:.3g}"));
}

// "PPO - PPO-M" of the contrast (a, b).
std::string contrast_label(const std::string& a, const std::string& b) {
  return algo_display_name(a) + " - " + algo_display_name(b);
}

// The signed difference and its percentage: "-418 (-75.0%)", or the difference alone.
std::string diff_text(const MetricRow& m) {
  std::string s = fmt_signed_int(*m.diff);
  if (m.rel_diff) s += " (" + fmt_percent(*m.rel_diff) + ")";
  return s;
}

}  // namespace

std::string verdict_text(Verdict v) {
  switch (v) {
    case Verdict::overlap:
      return "CIs overlap";
    case Verdict::higher:
      return "ours higher";
    case Verdict::lower:
      return "ours lower";
    case Verdict::not_resolved:
      return "not resolved";
  }
  return "";
}

std::string comparison_text(const PaperComparison& c) {
  const std::string reason = unresolved_reason_text(c.reason);
  std::string s = verdict_text(c.verdict) + (reason.empty() ? "" : " (" + reason + ")");
  if (std::isfinite(c.diff)) {
    s += ", " + fmt_signed_int(c.diff) + " (" + fmt_percent(c.rel_diff) + ")";
  }
  return s;
}

std::string paper_cell_text(const stats::PaperCell& paper) {
  if (paper.ci_lo && paper.ci_hi) return fmt_mean_ci(paper.mean, *paper.ci_lo, *paper.ci_hi);
  return fmt_int(paper.mean);
}

std::string paper_metric_text(std::optional<double> printed, bool misprinted,
                              std::optional<double> recomputed) {
  if (!printed) return "-";
  std::string s = fmt_int(*printed);
  if (misprinted && recomputed) s += " (recomputed " + fmt_int(*recomputed) + ")";
  return s;
}

std::string agent_mean_text(const AgentMean& m, const char* format) {
  if (!std::isfinite(m.value)) return "-";
  std::string s = fmt::format(fmt::runtime(format), m.value);
  if (m.ci) {
    s += " [" + fmt::format(fmt::runtime(format), m.ci->lo) + ", " +
         fmt::format(fmt::runtime(format), m.ci->hi) + "]";
  }
  return s;
}

std::string trust_region_claim_text(const TrustRegionClaimId& c) {
  switch (c.kind) {
    case TrustRegionClaimKind::no_ratio_region:
      return algo_list(c.algos) + keep_verb(c) +
             fmt::format(" no ratio trust region (max ratio > {:g} in most measurements)", c.bound);
    case TrustRegionClaimKind::trpo_kl_region:
      return fmt::format(
          "TRPO keeps its mean-KL trust region (mean KL <= {:g} in every measurement)", c.bound);
    case TrustRegionClaimKind::kl_within_trpo:
      return algo_list(c.algos) + keep_verb(c) +
             fmt::format(" the mean KL within TRPO's bound {:g} (in most measurements)", c.bound);
    case TrustRegionClaimKind::ppo_m_kl_trend:
      return "PPO-M's mean KL trends up over training (last third above the first)";
    case TrustRegionClaimKind::ppo_kl_peak:
      return "PPO's mean KL peaks mid-training, then falls (middle third above the first and the "
             "last)";
    case TrustRegionClaimKind::heldout_agreement:
      return "The heldout batch gives the same verdicts (the paper: little qualitative "
             "difference)";
  }
  return "";
}

std::string trust_region_detail_text(const TrustRegionClaim& c) {
  switch (c.id.kind) {
    case TrustRegionClaimKind::no_ratio_region:
      return shares_text(c, fmt::format("above {:g}", c.id.bound));
    case TrustRegionClaimKind::trpo_kl_region:
      return fmt::format(
          "{} of {} measurements of {} agents within {:g}; the largest mean KL {:.3g}", c.within,
          c.points, c.agents, c.id.bound, c.max_mean_kl);
    case TrustRegionClaimKind::kl_within_trpo:
      return shares_text(c, fmt::format("within {:g}", c.id.bound));
    case TrustRegionClaimKind::ppo_m_kl_trend:
      return thirds_text(c) + fmt::format("; last minus first {} ({} agents)",
                                          agent_mean_text(c.contrast, "{:+.3g}"),
                                          c.contrast.agents);
    case TrustRegionClaimKind::ppo_kl_peak:
      return thirds_text(c) +
             fmt::format("; middle minus first {}, middle minus last {} ({} agents)",
                         agent_mean_text(c.contrast, "{:+.3g}"),
                         agent_mean_text(c.second_contrast, "{:+.3g}"), c.contrast.agents);
    case TrustRegionClaimKind::heldout_agreement: {
      if (c.flips.empty()) {
        return fmt::format("{} of {} claims have the same verdict on both batches", c.compared,
                           c.compared);
      }
      std::string differ;
      for (const TrustRegionFlip& f : c.flips) {
        differ += fmt::format("{}{} (train {}, heldout {})", differ.empty() ? "" : "; ",
                              trust_region_claim_text(f.claim), resolution_text(f.train),
                              resolution_text(f.heldout));
      }
      return "differs: " + differ;
    }
  }
  return "";
}

std::string note_text(const Note& note) {
  return std::visit([](const auto& n) { return text(n); }, note);
}

std::string claim_reason_text(ClaimReason reason) {
  switch (reason) {
    case ClaimReason::none:
      return "";
    case ClaimReason::cis_disjoint:
      return "CIs disjoint";
    case ClaimReason::cis_disjoint_reversed:
      return "CIs disjoint, the other way";
    case ClaimReason::cis_overlap:
      return "CIs overlap";
    case ClaimReason::missing_cells:
      return "missing cells";
    case ClaimReason::too_few_agents:
      return "too few agents";
  }
  return "";
}

std::string claim_detail_text(const ClaimCheck& c) {
  const bool by_cis = c.missing.empty() && c.few.empty() && c.reason != ClaimReason::none;
  if (c.spec->computation == ClaimComputation::acli_above_aai) {
    if (!by_cis) {
      return "needs PPO, PPO-M, TRPO and TRPO+ with >= 2 agents each on " + c.env + "; " +
             missing_text(c);
    }
    std::string s = fmt::format(
        "ACLI {} vs AAI {} (each interval {:.1f}%, so that both hold together at {:g}%)",
        fmt_mean_ci(c.higher.value, c.higher.lo, c.higher.hi),
        fmt_mean_ci(c.lower.value, c.lower.lo, c.lower.hi), c.interval_confidence * 100.0,
        c.joint_confidence * 100.0);
    if (c.paper_higher && c.paper_lower) {
      s += "; paper: ACLI " + fmt_int(*c.paper_higher) + ", AAI " + fmt_int(*c.paper_lower);
    }
    return s;
  }
  if (!by_cis) return missing_text(c);
  std::string s = algo_display_name(c.spec->a) + " " +
                  fmt_mean_ci(c.higher.value, c.higher.lo, c.higher.hi) + " vs " +
                  algo_display_name(c.spec->b) + " " +
                  fmt_mean_ci(c.lower.value, c.lower.lo, c.lower.hi) + ", difference " +
                  fmt_signed_int(c.higher.value - c.lower.value);
  if (c.welch_p) s += fmt::format("; Welch t-test p = {:.3g}", *c.welch_p);
  return s;
}

std::string hypothesis_reason_text(const HypothesisResult& h) {
  const HypothesisWhy& w = h.reason;
  switch (w.kind) {
    case HypothesisReason::none:
      return "";
    case HypothesisReason::budget_differs:
      return fmt::format("the study's budget is {} env steps per agent, the paper's {}",
                         w.study_steps, w.paper_steps);
    case HypothesisReason::agents_lost: {
      std::vector<std::string> lost;
      for (const LostAgent& a : w.lost) {
        lost.push_back(fmt::format("{} replicate {} {}", a.cell, a.replicate,
                                   a.failed ? "failed" : "has no finite score"));
      }
      return fmt::format(
          "held-out agents lost: {}; the registration fixed replicates {}-{}, so the test cannot "
          "run as registered",
          joined(lost, ", "), w.from, w.to - 1);
    }
    case HypothesisReason::started_before:
      return fmt::format(
          "held-out agent {} of {} started at {}, before the registration ({}), so the test is "
          "not on agents trained after it",
          w.replicate, w.cell, w.started_at, w.registered_at);
    case HypothesisReason::waiting_for_agents: {
      std::vector<std::string> cells;
      for (const ShortCell& c : w.short_cells) {
        cells.push_back(fmt::format("{} has {} of {}", c.cell, c.has, c.needs));
      }
      return fmt::format("waiting for held-out agents (replicates {}-{}): {}", w.from, w.to - 1,
                         joined(cells, ", "));
    }
    case HypothesisReason::waiting_for_family:
      return "tested once every hypothesis of its family has its held-out agents";
  }
  return "";
}

std::string family_note_text(const FamilyNote& n) {
  const std::string lead = fmt::format("Its family {} is not honoured", n.family);
  const std::string tail = "; it is adjusted with the study's family.";
  switch (n.kind) {
    case FamilyNoteKind::none:
      return "";
    case FamilyNoteKind::no_registered_at:
      return lead +
             ", as it has no registered_at to show it preceded the held-out agents' training" +
             tail;
    case FamilyNoteKind::started_before:
      return fmt::format("{}: registered at {}, after held-out agent {} of {} started ({}){}", lead,
                         n.registered_at, n.replicate, n.cell, n.started_at, tail);
    case FamilyNoteKind::unknown_starts:
      return fmt::format(
          "{}: the store has no start time for {} trained held-out agent{} of it or of earlier "
          "hypotheses, so it cannot show that the registration ({}) came first{}",
          lead, n.unknown, n.unknown == 1 ? "" : "s", n.registered_at, tail);
  }
  return "";
}

std::string summary_line(const StudyReport& r) {
  if (!r.paper) return "No paper table to compare with.";
  const double ours = r.options.bootstrap.confidence * 100.0;
  const double theirs = r.paper->confidence * 100.0;
  std::string s = fmt::format(
      "{}/{} cells consistent with the paper ({})", r.consistent, r.compared,
      ours == theirs
          ? fmt::format("{:g}% CIs overlap", ours)
          : fmt::format("our {:g}% CIs and the paper's {:g}% CIs overlap", ours, theirs));
  s += fmt::format("; {} ours higher, {} ours lower", r.higher, r.lower);
  if (r.unresolved > 0) {
    s += fmt::format("; {} not resolved (fewer than 2 agents, or a diverged run)", r.unresolved);
  }
  const std::size_t missing = r.results->missing().size();
  if (missing > 0) s += fmt::format("; {} of {} cells missing", missing, r.results->cells.size());
  return s + ".";
}

std::vector<std::string> metrics_lines(const StudyReport& r) {
  const int compared = metrics_compared(r.metrics);
  if (compared == 0) return {};
  int inside = 0, above = 0, below = 0;
  for (const MetricRow& m : r.metrics) {
    inside += m.verdict == Verdict::overlap;
    above += m.verdict == Verdict::higher;
    below += m.verdict == Verdict::lower;
  }
  std::string names;
  for (const std::string& m : r.metric_names) {
    names += (names.empty() ? "" : "/") + metric_display_name(m);
  }
  return {
      fmt::format("{}: {}/{} consistent with the paper's at {:g}%; {} ours higher, {} ours "
                  "lower.",
                  names, inside, compared, r.options.bootstrap.confidence * 100.0, above, below),
      "Each verdict tests ours minus the paper's, counting both sides' sampling error.",
      fmt::format("It projects Welch intervals of the four differences between our "
                  "contrasts' sizes and the paper's (each at {:.1f}%; the paper's standard "
                  "errors from its cells' CIs).",
                  metric_pair_confidence(r.options.bootstrap.confidence) * 100.0),
      fmt::format("Each of our CIs projects Welch intervals of the metric's two contrasts, "
                  "each at {:.1f}%; a bootstrap of the maximum under-covers.",
                  std::sqrt(r.options.bootstrap.confidence) * 100.0)};
}

std::string number_label(const StudyReport& r) {
  const stats::BootstrapParams& b = r.options.bootstrap;
  return fmt::format(
      "score {} ({}) per agent; each cell: mean over agents [{:g}% {} bootstrap CI, {} "
      "resamples, seed derived from report seed {} and the cell name] and the number of agents "
      "(no CI below 2 agents)",
      stats::score_name(r.options.score), score_description(r.options.score), b.confidence * 100.0,
      stats::ci_method_name(b.method), b.resamples, b.seed);
}

std::string compute_text(const ComputeSpent& c) {
  const std::string foreign =
      c.foreign_runs == 0
          ? ""
          : fmt::format(
                "{} finished agents of another implementation (their training time is "
                "not on record)",
                c.foreign_runs);
  if (c.runs == 0) return foreign.empty() ? "no finished agent" : foreign;
  std::string s =
      fmt::format("{} finished agents; training CPU time {:.2f} core-hours", c.runs, c.cpu_hours);
  if (c.runs_with_cpu < c.runs) {
    s += fmt::format(
        " over the {} with a recorded CPU time ({} trained before it was recorded: "
        "{:.2f} h of wall time)",
        c.runs_with_cpu, c.runs - c.runs_with_cpu, c.unmeasured_wall_hours);
  }
  s += fmt::format("; wall time {:.2f} h summed over the agents", c.wall_hours);
  return foreign.empty() ? s : s + "; and " + foreign;
}

std::string row_header_label(const Study& study) {
  return study.grid.empty() && !study.design ? "Step" : "Cell";
}

std::string algorithm_column_label() { return "Step"; }

std::string metric_comparison_text(const MetricRow& m) {
  if (!m.diff) return "-";
  switch (m.verdict) {
    case Verdict::overlap:
      return "consistent with the paper's, " + diff_text(m);
    case Verdict::higher:
    case Verdict::lower:
      return verdict_text(m.verdict) + ", " + diff_text(m);
    case Verdict::not_resolved:
      break;
  }
  return diff_text(m);
}

std::string metric_difference_text(const MetricDifference& d) {
  const MetricRow& m = d.row;
  return fmt::format("{}/{}: ours {}, paper {} (printed without a CI): {}",
                     metric_display_name(m.metric), m.env,
                     fmt_mean_ci(m.ours->value, m.ours->lo, m.ours->hi), fmt_int(*m.paper_printed),
                     metric_comparison_text(m));
}

std::string metric_contrasts_text(const MetricDifference& d) {
  const auto contrasts = metric_contrasts(d.row.metric);
  return fmt::format(
      "{} = max{{|{}|, |{}|}}: ours max{{{}, {}}}, the paper's max{{{}, {}}} (from "
      "its printed means)",
      metric_display_name(d.row.metric), contrast_label(contrasts[0].first, contrasts[0].second),
      contrast_label(contrasts[1].first, contrasts[1].second), fmt_int(d.ours_contrasts[0]),
      fmt_int(d.ours_contrasts[1]), fmt_int(d.paper_contrasts[0]), fmt_int(d.paper_contrasts[1]));
}

std::string contrast_part_text(const ContrastPart& p, const MetricDifference& d) {
  return fmt::format("{}: ours {}, paper {}: {}; enters {} with {}", algo_display_name(p.algo),
                     cell_summary_text(p.ours), paper_cell_text(p.vs_paper.paper),
                     comparison_text(p.vs_paper), contrast_label(d.parts[0].algo, d.parts[1].algo),
                     p.sign > 0 ? "+" : "-");
}

std::string contrast_test_text(const MetricDifference& d, const stats::PaperTable& paper) {
  const int agents = stats::stated_agents(paper);
  const std::string source =
      agents > 1 ? fmt::format("its CIs and {} agents", agents) : "its CIs (normal approximation)";
  const double ours = d.parts[0].ours.ci->mean - d.parts[1].ours.ci->mean;
  const double theirs = d.parts[0].vs_paper.paper.mean - d.parts[1].vs_paper.paper.mean;
  return fmt::format(
      "{}: ours {}, the paper's {}: {} [{}, {}] ({:g}% CI), Welch t-test p = {:.3g} (the paper's "
      "standard errors from {})",
      contrast_label(d.parts[0].algo, d.parts[1].algo), fmt_signed_int(ours),
      fmt_signed_int(theirs), fmt_signed_int(d.test.diff), fmt_signed_int(d.test.ci_lo),
      fmt_signed_int(d.test.ci_hi), (1.0 - d.test.alpha) * 100.0, d.test.p_value, source);
}

doc::ListItem metric_difference_conclusion(const MetricDifference& d, int compared) {
  const ContrastPart& a = d.parts[0];
  const ContrastPart& b = d.parts[1];
  const std::string contrast = contrast_label(a.algo, b.algo);
  doc::ListItem out{doc::strong(fmt::format(
      "{}/{}: comes from {} ({}, {}) and {} ({}, {}).", metric_display_name(d.row.metric),
      d.row.env, algo_display_name(a.algo), fmt_signed_int(a.vs_paper.diff),
      verdict_text(a.vs_paper.verdict), algo_display_name(b.algo), fmt_signed_int(b.vs_paper.diff),
      verdict_text(b.vs_paper.verdict)))};
  out.items.push_back({fmt::format(
      "Our {} differs from the paper's by {}'s difference minus {}'s: {} - ({}) = {}.", contrast,
      algo_display_name(a.algo), algo_display_name(b.algo), fmt_signed_int(a.vs_paper.diff),
      fmt_signed_int(b.vs_paper.diff), fmt_signed_int(d.test.diff))});
  if (a.vs_paper.verdict == Verdict::overlap && b.vs_paper.verdict == Verdict::overlap) {
    out.items.push_back({"Neither cell's CI excludes the paper's."});
  }
  if (d.ours_max != d.paper_max) {
    const auto other = metric_contrasts(d.row.metric)[d.ours_max];
    out.items.push_back({fmt::format(
        "Ours attains its value at |{}|, so the metric's difference is not this contrast's alone.",
        contrast_label(other.first, other.second))});
  }
  const bool separates = d.test.p_value < d.test.alpha;
  out.items.push_back({fmt::format(
      "Counting the paper's own uncertainty, our {} {} the paper's (Welch t-test p = {:.3g}{}).",
      contrast, separates ? "differs from" : "is consistent with", d.test.p_value,
      compared > 1
          ? fmt::format("; each of the {} metrics is tested at its own level, as each cell is",
                        compared)
          : "")});
  return out;
}

std::string metric_differences_lead(double alpha) {
  return fmt::format(
      "Each AAI or ACLI whose test against the paper's finds a difference at {:g}% is decomposed "
      "below (the paper prints these without a CI).",
      (1.0 - alpha) * 100.0);
}

std::vector<std::string> metric_differences_method(double alpha) {
  return {"How each is decomposed and tested:",
          "The metric: the larger of two absolute contrasts of cell means; the paper's value is "
          "one of them, a - b.",
          "Ours: the same contrast differs from the paper's by a's difference to the paper minus "
          "b's; each cell is shown against the paper's CI.",
          fmt::format("Test: two-sided Welch t-test of our contrast against the paper's, its "
                      "standard errors from the paper's CIs (p < {:g} counts as a difference).",
                      alpha)};
}

std::string check_outcome_text(CheckOutcome o) {
  switch (o) {
    case CheckOutcome::consistent:
      return "consistent";
    case CheckOutcome::regression:
      return "REGRESSION";
    case CheckOutcome::inconclusive:
      return "INCONCLUSIVE";
  }
  return "";
}

std::string check_reference_text(const RegressionCheck& check) {
  return check.against == CheckReference::paper ? "the paper (" + check.reference_name + ")"
                                                : "reference store " + check.reference_name;
}

std::string check_reference_short_text(const RegressionCheck& check) {
  return check.against == CheckReference::paper ? "paper" : "reference";
}

std::string check_reason_text(const RegressionCheck& check, const CheckWhy& w) {
  const std::string side = w.lower ? "ours lower" : "ours higher";
  switch (w.kind) {
    case CheckReason::none:
      return "";
    case CheckReason::diverged:
      return "diverged: " + cell_exclusion_text(w.excluded);
    case CheckReason::diverged_failed: {
      std::vector<std::string> replicates;
      for (int r : w.replicates) replicates.push_back(std::to_string(r));
      const char* plural = w.agents == 1 ? "" : "s";
      return fmt::format("diverged: {} failed run{} (replicate{} {}): {}", w.agents, plural, plural,
                         joined(replicates, ", "), joined(w.failures, ", "));
    }
    case CheckReason::all_failed: {
      std::vector<std::string> reasons;
      for (const std::string& r : w.failures) {
        reasons.push_back(r.empty() ? "no reason recorded" : r);
      }
      return fmt::format("no finished agent, {} failed ({})", w.agents, joined(reasons, "; "));
    }
    case CheckReason::none_finished:
      return fmt::format("no finished agent yet ({} pending or running)", w.agents);
    case CheckReason::no_runs:
      return "no runs in the store";
    case CheckReason::too_few_scores:
      return fmt::format("fewer than 2 agents with a score ({})", w.agents);
    case CheckReason::no_paper_value:
      return "the paper has no value for this cell";
    case CheckReason::protocol_differs: {
      std::vector<std::string> differences;
      for (const ProtocolDifference& d : check.protocol_differences) {
        differences.push_back(protocol_difference_text(check, d));
      }
      return "not comparable: " + joined(differences, ", ");
    }
    case CheckReason::no_reference_agents:
      return "the reference store has no agents in this cell";
    case CheckReason::reference_excluded:
      return "the reference cell is excluded: " + cell_exclusion_text(w.excluded);
    case CheckReason::configuration_differs:
      return fmt::format(
          "not comparable: the configuration differs (config hash {} here, {} in the reference)",
          joined(w.ours_hashes, ", "), joined(w.reference_hashes, ", "));
    case CheckReason::too_few_reference:
      return w.left_out > 0
                 ? fmt::format(
                       "the reference cell has fewer than 2 agents ({}) besides the {} "
                       "with our runs or their seeds",
                       w.agents, w.left_out)
                 : fmt::format("the reference cell has fewer than 2 agents ({})", w.agents);
    case CheckReason::beyond_tolerance:
      return side + ", and the CI of the difference is not within the tolerance";
    case CheckReason::within_tolerance:
      return "no difference beyond the tolerance, adequately powered";
    case CheckReason::underpowered:
      return "underpowered: these agents cannot detect the tolerance with 80% power";
    case CheckReason::none_detected:
      return "no difference beyond the tolerance detected";
  }
  return "";
}

std::string omnibus_reason_text(const OmnibusCheck& o) {
  switch (o.reason) {
    case OmnibusReason::no_spread:
      return "no cell has a spread of scores to test";
    case OmnibusReason::beyond_tolerance:
      return std::string(o.lower ? "ours lower" : "ours higher") +
             " in all cells together, and the CI of the common shift is not within the tolerance";
    case OmnibusReason::within_tolerance:
      return "no common shift beyond the tolerance, adequately powered";
    case OmnibusReason::underpowered:
      return "underpowered: these agents cannot detect every cell shifted by the tolerance with "
             "80% power";
  }
  return "";
}

std::string protocol_difference_text(const RegressionCheck& check, const ProtocolDifference& d) {
  return fmt::format("budget {} env steps per agent, the {}'s {}", d.steps,
                     check_reference_short_text(check), d.reference_steps);
}

std::string protocol_note_text(const RegressionCheck& check, const ProtocolNote& n) {
  const bool paper = check.against == CheckReference::paper;
  const std::string envs = joined(n.envs, ", ");
  switch (n.kind) {
    case ProtocolNoteKind::budget_unstated:
      return "the paper table states no budget, so it is not compared";
    case ProtocolNoteKind::envs_missing:
      return std::string("task set: ") + (paper ? "the paper table" : "the reference") +
             " has no " + envs;
    case ProtocolNoteKind::envs_extra:
      return paper ? "task set: the paper also reports " + envs + ", which this study does not run"
                   : "task set: the reference also runs " + envs;
    case ProtocolNoteKind::score_unstated:
      return "score: the paper does not state its per-agent score";
    case ProtocolNoteKind::score_differs:
      return "score: the reference study's default is " + n.reference_score + ", this study's " +
             n.score + "; both sides are scored alike from their stored curves";
    case ProtocolNoteKind::foreign_runs:
      return n.cell +
             ": runs of another implementation, compared with the reference's runs of this cell "
             "at the same budget; their configuration is their own, and \"ours\" below means "
             "these runs";
  }
  return "";
}

namespace {

// `text` with its first letter upper-case.
std::string capitalised(std::string text) {
  if (!text.empty() && text[0] >= 'a' && text[0] <= 'z') text[0] = static_cast<char>(text[0] - 32);
  return text;
}

// A list item `label` with one nested item per name.
doc::ListItem group(std::string label, const std::vector<std::string>& names) {
  doc::ListItem g{std::move(label)};
  for (const std::string& name : names) g.items.push_back({name});
  return g;
}

// An inert candidate as named in its group: "<candidate> (its study <s> compares seeds only:
// <why>)" or "<candidate> (not tested: <why>)".
std::string inert_text(const InertCandidate& c) {
  return c.study.empty()
             ? c.candidate + " (not tested: " + c.why + ")"
             : c.candidate + " (its study " + c.study + " compares seeds only: " + c.why + ")";
}

// How many agents a candidate arm would need to detect the difference to the paper, as
// sentences after a space; empty when not computed.
std::string agents_needed_text(const ExplainedConclusion& e) {
  if (e.agents_needed < 0) return "";
  if (e.agents_needed == 0) {
    return fmt::format(
        " At the pooled sd {} of the table's and the candidates' agents, no candidate arm would be "
        "powered for it against the table cell's {} agents alone (their standard error is too "
        "large). {}",
        fmt_int(e.pooled_sd), e.table_agents,
        e.equal_arms > 0
            ? fmt::format("The table's cell and a candidate would need about {} agents each.",
                          e.equal_arms)
            : std::string("No feasible number of agents would be powered for it."));
  }
  return fmt::format(
      " At the pooled sd {} of the table's and the candidates' agents, a candidate arm would need "
      "about {} agents against the table cell's {} to be powered for it.",
      fmt_int(e.pooled_sd), e.agents_needed, e.table_agents);
}

}  // namespace

doc::ListItem explained_conclusion(const ExplainedDifference& d) {
  const ExplainedConclusion e = conclude_explained(d);
  std::vector<std::string> inert;
  for (const InertCandidate& c : e.inert) inert.push_back(inert_text(c));
  const std::string p = fmt::format("Welch p < {:g}", d.alpha);
  // "p = 0.024", and under Holm ", Holm-adjusted over the 12 cells checked p = 0.29".
  const auto p_text = [&d, &e] {
    std::string t = fmt::format("p = {:.2g}", d.vs_paper_test->p_value);
    if (e.holm) {
      t += fmt::format(", Holm-adjusted over the {} cells checked p = {:.2g}", d.vs_paper_family,
                       d.vs_paper_adjusted_p);
    }
    return t;
  };
  doc::ListItem out;
  std::vector<doc::ListItem>& items = out.items;
  if (!differs(d.vs_paper.verdict) && !e.separated) {
    // No difference is left to explain: say so, and what the studies found.
    out.text =
        doc::strong(fmt::format("{}: {} now ({}), so no difference is left to explain.", e.cell,
                                verdict_text(d.vs_paper.verdict), fmt_signed_int(d.vs_paper.diff)));
    if (d.vs_paper_test && d.vs_paper_test->p_value < d.alpha) {
      items.push_back({fmt::format(
          "A Welch test against the paper's mean and CI separates them only before the "
          "correction for the {} cells checked ({}).",
          d.vs_paper_family, p_text())});
    } else if (d.vs_paper_test) {
      items.push_back({fmt::format(
          "A Welch test against the paper's mean and CI does not separate them ({}).", p_text())});
    }
    std::vector<std::string> tested = e.still;
    tested.insert(tested.end(), e.away.begin(), e.away.end());
    std::vector<std::string> rest = e.untestable;
    rest.insert(rest.end(), e.not_run.begin(), e.not_run.end());
    if (!e.toward.empty()) {
      items.push_back(group("Toward the paper's value (" + p + "):", e.toward));
    }
    if (!tested.empty()) {
      items.push_back(group("Tested without moving the score toward it (no " + p + "):", tested));
    }
    if (!rest.empty()) items.push_back(group("Not tested:", rest));
    if (!inert.empty()) items.push_back(group("Cannot act on this cell's configuration:", inert));
    return out;
  }
  const std::string status = !e.toward.empty() ? "moved toward the paper's value (" + p + ")"
                             : !e.still.empty() || !e.away.empty()
                                 ? "unexplained by the tested candidates"
                                 : "no candidate tested yet";
  out.text = doc::strong(e.cell + ": " + status + ".");
  if (e.separated) {
    // The CIs overlap but the means still differ: the difference stays open.
    const stats::WelchPower& w = *d.vs_paper_test;
    items.push_back({fmt::format(
        "{} now, but a Welch test against the paper's mean and CI still separates them ({} [{}, "
        "{}], {}).",
        capitalised(verdict_text(d.vs_paper.verdict)), fmt_signed_int(w.diff),
        fmt_signed_int(w.ci_lo), fmt_signed_int(w.ci_hi), p_text())});
  }
  if (!e.toward.empty()) items.push_back(group("Moved toward it by changing:", e.toward));
  if (!e.still.empty()) {
    doc::ListItem without = group("Tested without effect (no " + p + "):", e.still);
    const std::string range =
        fmt_int(e.detect_lo) == fmt_int(e.detect_hi)
            ? fmt_int(e.detect_lo)
            : fmt_int(e.detect_lo) + " (to " + fmt_int(e.detect_hi) + ", by candidate)";
    std::string size = fmt::format(
        "With {:g}% power {} detect differences of at least {}.", e.detection_power * 100.0,
        e.still.size() == 1 ? "its comparisons" : "their comparisons", range);
    if (e.underpowered) {
      size += fmt::format(
          " None is powered for an effect the size of the difference to the paper ({}).",
          fmt_signed_int(d.vs_paper.diff));
      size += agents_needed_text(e);
    } else {
      size += fmt::format(" The difference to the paper is {}.", fmt_signed_int(d.vs_paper.diff));
    }
    without.paragraphs.push_back({size});
    items.push_back(std::move(without));
  }
  if (!e.away.empty()) {
    items.push_back(group("Moved away from the paper's value (" + p + ") by changing:", e.away));
  }
  if (!e.untestable.empty()) {
    items.push_back(
        group("Not tested (fewer than 2 agents, or no cell but the table's configuration):",
              e.untestable));
  }
  if (!e.not_run.empty()) items.push_back(group("Not yet run:", e.not_run));
  if (!inert.empty()) items.push_back(group("Cannot act on this cell's configuration:", inert));
  if (!d.other_scores.empty()) {
    std::vector<std::string> verdicts;
    for (const auto& [score, verdict] : d.other_scores) {
      verdicts.push_back(std::string(stats::score_name(score)) + " " + verdict_text(verdict));
    }
    items.push_back(
        {"The same agents under the other score definitions: " + joined(verdicts, ", ") + "."});
  }
  return out;
}

// Issue 33: the words of paper comparisons, excluded cells, inert switches, foreign standings and
// aggregates (report/paper_comparison.h, cell_summary.h, inert_switches.h, foreign_standing.h,
// study_aggregates.h).

std::string unresolved_reason_text(UnresolvedReason reason) {
  switch (reason) {
    case UnresolvedReason::none:
      return "";
    case UnresolvedReason::non_finite:
      return "a non-finite value";
    case UnresolvedReason::excluded:
      return "excluded: a diverged run";
    case UnresolvedReason::few_agents:
      return "fewer than 2 agents";
  }
  return "";
}

std::string foreign_standing_text(const std::vector<ForeignStanding>& standings,
                                  stats::Score score) {
  std::string o;
  for (const ForeignStanding& s : standings) {
    o += fmt::format(
        "  {}: their one agent {} ({} {:.0f}) stands at percentile {:.1f} of the reference's {} "
        "agents: {} of {} ({:.1f}%) below it, {} above{}; a rank, not a test (one agent does not "
        "estimate their mean)\n",
        s.cell, s.run_id, stats::score_name(score), s.score, s.percentile, s.reference_agents,
        s.below, s.reference_agents, 100.0 * s.below / s.reference_agents,
        s.reference_agents - s.below - s.equal,
        s.equal > 0 ? fmt::format(", {} equal", s.equal) : std::string());
  }
  return o;
}

namespace {

// The level `level` of decider `d` as a configuration prints it: quoted for an option's name.
std::string printed_level(harness::Decider d, std::string_view level) {
  return harness::decider_is_boolean(d) ? std::string(level) : fmt::format("\"{}\"", level);
}

}  // namespace

std::string inert_candidate_text(const InertSwitch& w) {
  return fmt::format("the {}", w.entry->name);
}

std::string inert_reason_text(const InertSwitch& w) {
  const harness::Decider d = w.entry->acts_only_with.decider;
  const std::string runs = printed_level(d, w.runs);
  const std::string_view key = harness::decider_key(d);
  switch (w.explanation) {
    case InertExplanation::clips_scaled_rewards:
      return fmt::format(
          "it clips scaled rewards only, so it acts only with reward scaling; this cell runs {} = "
          "{}",
          key, runs);
    case InertExplanation::trpo_never_reads:
      return fmt::format(
          "the TRPO step never reads it, as the released code; this cell runs {} = {}", key, runs);
    case InertExplanation::rule:
      break;
  }
  std::vector<std::string> needs;
  for (const std::string_view level : w.entry->acts_only_with.levels) {
    if (level.empty()) break;
    needs.push_back(printed_level(d, level));
  }
  return fmt::format("it acts only with {} = {}; this cell runs {}", key, joined(needs, " or "),
                     runs);
}

std::string non_finite_value_text(double value) {
  if (std::isnan(value)) return "NaN";
  return value > 0 ? "+infinity" : "-infinity";
}

std::string non_finite_metric_text(const NonFiniteMetric& m) {
  const std::string v = non_finite_value_text(m.value);
  switch (m.series) {
    case NonFiniteSeries::mean_return:
      return fmt::format("mean_return = {} at iteration {}", v, m.position);
    case NonFiniteSeries::episode_return:
      return fmt::format("episode return = {} in the {}th-last episode", v, m.position);
    case NonFiniteSeries::train_diagnostic:
      return fmt::format("train {} = {} at iteration {}", m.metric, v, m.position);
    case NonFiniteSeries::heldout_diagnostic:
      return fmt::format("heldout {} = {} at iteration {}", m.metric, v, m.position);
  }
  return "";
}

std::string cell_exclusion_text(const CellExclusion& e) {
  std::vector<std::string> runs;
  for (const ExcludedRun& r : e.runs) {
    runs.push_back(fmt::format("run {} (replicate {}) has {}", r.run_id, r.replicate,
                               non_finite_metric_text(r.metric)));
  }
  return joined(runs, "; ");
}

std::string aggregate_reason_text(const AggregateWhy& w) {
  const std::string cell = w.algo + "/" + w.env;
  switch (w.kind) {
    case AggregateReason::none:
      return "";
    case AggregateReason::no_cell:
      return "no " + cell + " cell";
    case AggregateReason::excluded:
      return cell + " is excluded (a diverged run)";
    case AggregateReason::no_score:
      return cell + " has no agent with a score";
    case AggregateReason::few_agents:
      return fmt::format("{} has fewer than 2 agents ({})", cell, w.agents);
    case AggregateReason::no_random_score:
      return "no random-policy score for " + w.env + " in " + w.file;
    case AggregateReason::no_score_above_random:
      return "no score above the random policy's to normalise " + w.env + " by";
  }
  return "";
}

std::string one_source_text(const OneAnchorSource& s) {
  if (s.paper) return "the paper's PPO mean";
  return "the best algorithm mean of this study (" + algo_display_name(s.algo) + ")";
}

std::string random_source_text(const RandomAnchorSource& s) {
  return fmt::format(
      "a uniform-random policy's mean episode return over {} episodes (seed {:.0f}, {})",
      s.episodes, s.seed, s.file);
}

std::string cell_summary_text(const CellSummary& s) {
  if (s.excluded) return "excluded";
  if (!s.mean) return "missing";
  if (!s.ci) return fmt_int(*s.mean) + fmt::format(" (n={}, no CI)", s.scores.size());
  return fmt_mean_ci(s.ci->mean, s.ci->lo, s.ci->hi) + fmt::format(" (n={})", s.scores.size());
}

CheckItem check_cell_item(const RegressionCheck& check, const CellCheck& c) {
  CheckItem item{doc::Text(c.cell + ": ") + doc::strong(check_outcome_text(c.outcome)) +
                     doc::Text(": " + check_reason_text(check, c.reason)),
                 {}};
  const bool holm = check.family_wise == FamilyWise::holm && check.family > 1;
  const std::string ci = fmt::format("({:g}% CI)", (1.0 - check.alpha) * 100.0);
  if (c.permutation) {
    const PermutationCell& p = *c.permutation;
    item.facts.push_back(fmt::format(
        "ours {} vs {} {} ({} agents{}), difference {} [{}, {}] {}", fmt_int(c.ours_mean),
        check_reference_short_text(check), fmt_int(c.reference_mean), p.test.n_b,
        p.reference_left_out > 0
            ? fmt::format("; {} with our runs or their seeds left out", p.reference_left_out)
            : std::string(),
        fmt_signed_int(p.test.diff), fmt_signed_int(p.ci_lo), fmt_signed_int(p.ci_hi), ci));
    item.facts.push_back(
        fmt::format("permutation p = {:.3g}", p.test.p_value) +
        (holm ? fmt::format(", Holm-adjusted p = {:.3g}", c.adjusted_p) : std::string()));
    item.facts.push_back(fmt::format(
        "smallest detectable difference {} at level {:.2g} (tolerance {}), power {:.2f} at the "
        "tolerance",
        fmt_int(c.min_detectable), check.power_alpha, fmt_int(c.tolerance), c.power_at_tolerance));
    return item;
  }
  if (!c.test) return item;
  const stats::WelchPower& w = *c.test;
  item.facts.push_back(fmt::format("ours {} vs {} {}, difference {} [{}, {}] {}",
                                   fmt_int(c.ours_mean), check_reference_short_text(check),
                                   fmt_int(c.reference_mean), fmt_signed_int(w.diff),
                                   fmt_signed_int(w.ci_lo), fmt_signed_int(w.ci_hi), ci));
  item.facts.push_back(
      fmt::format("p = {:.3g}", w.p_value) +
      (holm ? fmt::format(", Holm-adjusted p = {:.3g}", c.adjusted_p) : std::string()));
  item.facts.push_back(fmt::format(
      "smallest detectable difference {}{} (tolerance {}), power {:.2f} at the tolerance",
      fmt_int(c.min_detectable),
      holm ? fmt::format(" at level {:.2g}", check.power_alpha) : std::string(),
      fmt_int(c.tolerance), c.power_at_tolerance));
  if (c.agents_needed > 0) {
    item.facts.push_back(
        fmt::format("about {} agents of ours at this spread (sd {}) would detect it",
                    c.agents_needed, fmt_int(c.ours_sd)));
  } else if (c.agents_needed == 0) {
    item.facts.push_back(fmt::format(
        "no number of our agents would detect it against the {}'s {} (its own standard error is "
        "too large)",
        check_reference_short_text(check),
        c.reference_arm.n > 0 ? fmt::format("{} agents", c.reference_arm.n) : std::string("arm")));
  }
  return item;
}

std::optional<CheckItem> check_omnibus_item(const RegressionCheck& c) {
  if (!c.omnibus) return std::nullopt;
  const OmnibusCheck& o = *c.omnibus;
  CheckItem item{doc::Text(fmt::format("all cells together ({} compared): ", o.test.tests)) +
                     doc::strong(check_outcome_text(o.outcome)) +
                     doc::Text(": " + omnibus_reason_text(o)),
                 {}};
  if (!std::isfinite(o.shift)) return item;
  item.facts.push_back(fmt::format("common shift {} [{}, {}] of the reference means ({:g}% CI)",
                                   fmt_percent(o.shift), fmt_percent(o.ci_lo), fmt_percent(o.ci_hi),
                                   (1.0 - c.alpha) * 100.0));
  item.facts.push_back(fmt::format("permutation p = {:.3g}", o.test.p_value));
  item.facts.push_back(
      fmt::format("power {:.2f} against every cell shifted by {:g}% at level {:g} ({:g}% required)",
                  o.power, c.relative_tolerance * 100.0, o.alpha, c.power * 100.0));
  return item;
}

std::vector<CheckItem> check_header_items(const RegressionCheck& c) {
  std::vector<CheckItem> out;
  const bool holm = c.family_wise == FamilyWise::holm;
  if (c.permutation) {
    out.push_back(
        {"check against " + check_reference_text(c),
         {std::string("question: ") + kCheckQuestion,
          fmt::format("tolerance {:g}% of the reference mean", c.relative_tolerance * 100.0)}});
    out.push_back(
        {fmt::format("test: per cell, a two-sided permutation test of the difference in means ({} "
                     "permutations, seeded from the cell name) against the reference's agents "
                     "without our runs' seeds",
                     kCheckPermutations),
         {"all cells together, a permutation test of the sum of the cells' standardised "
          "differences",
          "CIs and power from the permutation distributions (shift model)"}});
    if (holm && c.family > 0) {
      out.push_back(
          {fmt::format(
               "family-wise: the {} cells compared are one family (Holm's step-down) at {:g}",
               c.family, c.cell_alpha),
           {fmt::format("all cells together are tested at {:g}, so the chance of any false "
                        "REGRESSION is <= {:g}",
                        c.alpha / 2.0, c.alpha),
            fmt::format("a cell's power is given at the Bonferroni level {:g}/{} = {:.2g}",
                        c.cell_alpha, c.family, c.power_alpha)}});
    } else if (holm) {
      out.push_back({"family-wise: no cell compared", {}});
    } else {
      out.push_back({"family-wise: none (--family-wise none)",
                     {fmt::format("each of the {} cells compared, and all cells together, is "
                                  "tested alone at alpha {:g}, so a false REGRESSION somewhere is "
                                  "more likely than {:g}",
                                  c.family, c.alpha, c.alpha)}});
    }
  } else {
    out.push_back({"check against " + check_reference_text(c),
                   {fmt::format("tolerance {:g}% of the reference mean as the minimum effect to "
                                "detect",
                                c.relative_tolerance * 100.0),
                    fmt::format("two-sided Welch test at alpha {:g}, {:g}% power required", c.alpha,
                                c.power * 100.0)}});
    if (holm && c.family > 1) {
      out.push_back(
          {fmt::format("family-wise: the {} cells compared are one family (Holm's step-down)",
                       c.family),
           {fmt::format("a cell differs when its Holm-adjusted p < {:g}, so the chance of any "
                        "false REGRESSION is <= {:g}",
                        c.alpha, c.alpha),
            fmt::format("the power is required at the Bonferroni level {:g}/{} = {:.2g}, a lower "
                        "bound on Holm's",
                        c.alpha, c.family, c.power_alpha)}});
    } else if (c.family_wise == FamilyWise::none && c.family > 1) {
      out.push_back({"family-wise: none (--family-wise none)",
                     {fmt::format("each of the {} cells compared is tested alone at alpha {:g}, "
                                  "so a false REGRESSION somewhere is more likely than {:g}",
                                  c.family, c.alpha, c.alpha)}});
    }
  }
  for (const ProtocolDifference& p : c.protocol_differences) {
    out.push_back({"protocol difference: " + protocol_difference_text(c, p), {}});
  }
  for (const ProtocolNote& p : c.protocol_notes) {
    out.push_back({"protocol note: " + protocol_note_text(c, p), {}});
  }
  return out;
}

std::string check_summary_text(const CheckTally& t) {
  const std::string cells =
      t.references > 1 ? fmt::format("{} cell checks against {} references", t.cells, t.references)
                       : fmt::format("{} cells", t.cells);
  switch (t.status) {
    case 1:
      return fmt::format(
          "check: REGRESSION, {} of {} inconsistent beyond the tolerance{}, {} inconclusive\n",
          t.regressions, cells, t.omnibus_regression ? ", and all cells together" : "",
          t.inconclusive);
    case 5:
      return fmt::format(
          "check: OTHER CONFIGURATION, {} of {} run another configuration than the reference "
          "(not compared); nothing else inconsistent\n",
          t.other_configuration, cells);
    case 4:
      if (t.inconclusive == 0) {
        return fmt::format(
            "check: INCONCLUSIVE, {} consistent one by one, but all cells together underpowered "
            "for the tolerance\n",
            cells);
      }
      return fmt::format(
          "check: INCONCLUSIVE, nothing inconsistent but {} of {} inconclusive (underpowered or "
          "not comparable){}\n",
          t.inconclusive, cells,
          t.omnibus_underpowered ? "; all cells together underpowered for the tolerance" : "");
    default:
      return fmt::format("check: OK, {} consistent and adequately powered\n", cells);
  }
}

const LatexTableWords& latex_table_words() {
  static const LatexTableWords words{.reduced_tag = "REDUCED PROTOCOL",
                                     .reduced_sentence = "Reduced protocol.",
                                     .task_header = "MuJoCo Task",
                                     .excluded = "excluded",
                                     .no_ci = "no CI",
                                     .paper = "paper",
                                     .ours_minus_paper = "ours $-$ paper",
                                     .overlap = "overlap",
                                     .in_our_ci = "in our CI",
                                     .step_header = "Step"};
  return words;
}

std::string latex_caption_numbers_text(stats::Score score, const stats::BootstrapParams& bootstrap,
                                       bool metrics, long long agents) {
  std::string s =
      fmt::format(" Per-agent score {}; {:g}% {} bootstrap CIs, {} resamples, seed {}",
                  stats::score_name(score), bootstrap.confidence * 100.0,
                  stats::ci_method_name(bootstrap.method), bootstrap.resamples, bootstrap.seed);
  if (metrics) s += "; AAI/ACLI: projection of their two contrasts' Welch intervals";
  if (agents > 0) {
    s += fmt::format("; {} agents per estimate", agents);
  } else if (agents == 0) {
    s += "; agents per estimate in parentheses";
  }
  return s;
}

std::string latex_paper_caption_text(const std::string& study) {
  return fmt::format("Study {} against the paper: the paper's value and ours minus the paper's. ",
                     study);
}

std::vector<doc::Block> explained_differences_method(double alpha) {
  doc::List shown;
  shown.items.push_back({fmt::format("its mean [{:g}% CI] (n);", (1.0 - alpha) * 100.0)});
  shown.items.push_back({"its verdict against the paper's CI;"});
  shown.items.push_back({fmt::format(
      "its difference to this table's cell, with a two-sided Welch t-test (p < {:g} counts as "
      "moving the score, not corrected for the number of cells tested).",
      alpha)});
  return {doc::Paragraph{fmt::format(
              "Below is each cell whose {:g}% CI excludes the paper's, and each cell a study "
              "declares it explains ([report] explains) after its CI has come to overlap the "
              "paper's. Under each are those studies and each of their cells, with:",
              (1.0 - alpha) * 100.0)},
          std::move(shown),
          doc::Paragraph{"A cell that shares runs with the table's cell runs the table's own "
                         "configuration. It is tested against the table cell's other agents only "
                         "(independent samples) and does not count as a candidate's effect."}};
}

std::string difference_text(const ExplainedDifference& d) {
  return fmt::format("{}: ours {}, paper {}: {}", cell_string(d.ours.cell->key),
                     cell_summary_text(d.ours), paper_cell_text(d.vs_paper.paper),
                     comparison_text(d.vs_paper));
}

std::string explain_study_text(const ExplainStudy& s) {
  std::string t =
      s.name + (s.registered ? "" : " (not in the store)") + ", testing " + s.declaration.candidate;
  if (s.seeds_only) {
    t += ". It cannot act on this cell (" + *s.seeds_only +
         "), so its cells differ in seeds only and it is no test of the candidate.";
  }
  return t;
}

std::string explain_cell_text(const ExplainCell& c) {
  const CellResults& k = *c.summary.cell;
  std::string s = cell_string(k.key) + ": ";
  if (k.finished.empty()) {
    s += "not yet run";
    if (k.failed > 0) s += fmt::format(" ({} failed)", k.failed);
    return s + ".";
  }
  s += cell_summary_text(c.summary);
  if (c.summary.excluded) s += " (" + cell_exclusion_text(*c.summary.excluded) + ")";
  s += ".";
  if (c.vs_paper) s += " Against the paper's CI: " + comparison_text(*c.vs_paper) + ".";
  std::string against = "the table's cell";
  if (c.shared_runs > 0) {
    s += fmt::format(" Shares {} of its {} runs with the table's cell (its configuration).",
                     c.shared_runs, k.finished.size());
    against = "the table cell's other agents";
  }
  if (!c.welch) {
    return s + fmt::format(" Not tested against {} (n={}): fewer than 2 agents on a side.", against,
                           c.baseline_agents);
  }
  s += fmt::format(
      " Against {}, {} (n={}): {} ({}), Welch t-test p = {:.3g} (detects {} with {:g}% power)",
      against, fmt_int(c.baseline_mean), c.baseline_agents, fmt_signed_int(c.diff),
      fmt_percent(c.rel_diff), c.welch->p_value, fmt_int(c.min_detectable),
      kDetectionPower * 100.0);
  return s + (c.moved ? ": moved the score." : ".");
}

}  // namespace codelevel::report
