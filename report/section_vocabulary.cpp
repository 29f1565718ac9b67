#include "report/section_vocabulary.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "report/text_format.h"
#include "report/vocabulary.h"

namespace codelevel::report {

std::string section_heading_text(SectionHeading heading) {
  switch (heading) {
    case SectionHeading::results:
      return "Results";
    case SectionHeading::claims:
      return "Claims of the paper";
    case SectionHeading::hypotheses:
      return "Registered hypotheses (tested on held-out agents)";
    case SectionHeading::differences:
      return "Differences from the paper and what was tested";
    case SectionHeading::foreign_standing:
      return "Foreign agents among ours";
    case SectionHeading::provenance:
      return "Configuration and numerics version of every cell";
    case SectionHeading::missing:
      return "Missing cells";
    case SectionHeading::excluded:
      return "Excluded cells (a run with a non-finite metric)";
    case SectionHeading::failed:
      return "Failed runs";
    case SectionHeading::aggregates:
      return "Aggregates across tasks (rliable)";
    case SectionHeading::score_definitions:
      return "Score definitions";
    case SectionHeading::score_spread:
      return "Spread between agents";
    case SectionHeading::trust_region:
      return "Trust regions (paper Figure 2)";
    case SectionHeading::standing:
      return "Standing still (a local optimum)";
    case SectionHeading::published:
      return "Other implementations' published numbers";
    case SectionHeading::attribution:
      return "Attribution: fractional-factorial effects";
    case SectionHeading::check_paper:
      return "Regression check against the paper";
    case SectionHeading::check_reference:
      return "Regression check against the reference store";
    case SectionHeading::ablation_claims:
      return "Figure 1's registered claims";
    case SectionHeading::figures:
      return "Figures";
  }
  return "";
}

std::string foreign_standing_intro() {
  return "Each agent of a foreign cell with fewer than 2 agents, ranked among the reference's "
         "agents of the same cell. A rank, not a test: one agent does not estimate its "
         "implementation's mean.";
}

std::vector<std::string> foreign_standing_columns(stats::Score score) {
  return {"Cell", "agent", std::string(stats::score_name(score)), "percentile",
          "reference agents below / equal / above"};
}

std::string foreign_rank_counts_text(int below, int equal, int above, int agents) {
  return fmt::format("{} / {} / {} of {}", below, equal, above, agents);
}

std::vector<std::string> provenance_columns() {
  return {"cell",
          "finished",
          "failed",
          "pending/running",
          "seeds",
          "config hash",
          "numerics version",
          "mean wall time [s]",
          "mean CPU time [s]"};
}

std::string mean_cpu_time_text(std::optional<double> mean_cpu_seconds, std::size_t measured,
                               std::size_t agents) {
  if (!mean_cpu_seconds) return "-";
  return fmt::format("{:.1f}", *mean_cpu_seconds) +
         (measured < agents ? fmt::format(" ({} of {} agents)", measured, agents) : "");
}

std::string seeds_summary_text(std::size_t count, std::int64_t first, std::int64_t last) {
  return fmt::format("{} seeds: {} ... {} (all in the store's runs)", count, first, last);
}

std::string configurations_omitted_text(std::size_t configurations) {
  return std::to_string(configurations) +
         " distinct configurations, too many to show here; each is in the store under its hash, "
         "and `codelevel export` writes them to configs/<hash>.toml.";
}

std::string configuration_summary_text(const std::string& cell, const std::string& config_hash,
                                       const std::string& numerics_version) {
  return cell + ": configuration " + config_hash + " (numerics version " + numerics_version + ")";
}

std::string missing_reason_text(bool in_store, int failed, int unfinished) {
  std::string s =
      !in_store && failed == 0 && unfinished == 0 ? "no runs in the store" : "no finished agent";
  if (failed > 0) s += fmt::format(", {} failed", failed);
  if (unfinished > 0) s += fmt::format(", {} pending or running", unfinished);
  return s;
}

std::string no_defined_score_text() { return "no agent with a defined score"; }

std::string untrained_task_text(const std::string& algo, const std::string& env, int cells) {
  return fmt::format("{}/{}: all {} cells, no runs in the store", algo, env, cells);
}

std::string never_run_cells_text(const std::string& point, const std::vector<std::string>& algos) {
  std::string s = point + ", no runs in the store: ";
  for (std::size_t i = 0; i < algos.size(); ++i) s += (i == 0 ? "" : ", ") + algos[i];
  return s;
}

std::string excluded_cell_text(const std::string& cell, const std::string& reason) {
  return cell + ": excluded: " + reason;
}

std::string failure_reason_text(const std::string& reason) {
  return reason.empty() ? "no reason recorded" : reason;
}

std::string failed_runs_text(const std::string& cell, int failed, const std::string& reasons) {
  return cell + ": " + std::to_string(failed) + " failed (" + reasons + ")";
}

std::string aggregates_normalisation_text() {
  return "Normalised score = (score - random) / (reference - random), per task:";
}

std::string aggregate_anchor_text(const std::string& env, double random,
                                  const std::string& random_source, double one,
                                  const std::string& one_source) {
  return fmt::format("{}: random {}, {}; reference {}, {}.", env, fmt_int(random), random_source,
                     fmt_int(one), one_source);
}

std::vector<std::string> aggregates_method_text(double gamma, double confidence, int resamples) {
  return {"Tasks weigh equally, whatever their agent counts.",
          "IQM: of all agents, each task's agents weighted 1/(tasks x agents).",
          "Mean and median: of the task means.",
          fmt::format("Optimality gap: the mean shortfall below {:g} (lower is better).", gamma),
          fmt::format("CIs: {:g}% stratified bootstrap (agents resampled within each task), {} "
                      "resamples.",
                      confidence * 100.0, resamples)};
}

std::vector<std::string> aggregates_columns() {
  return {"Algorithm", "agents", "IQM", "mean", "median", "optimality gap"};
}

std::string aggregate_not_computed_text(const std::string& reason) {
  return "not computed: " + reason;
}

std::string improvement_text(const ImprovementPair& p) {
  return "P(" + algo_display_name(p.x) + " > " + algo_display_name(p.y) +
         "), averaged over tasks: " +
         (p.poi ? fmt_ratio_ci(p.poi->value, p.poi->lo, p.poi->hi)
                : "not computed (" + aggregate_reason_text(p.reason) + ")");
}

std::string grid_contrast_heading_text(const std::string& key,
                                       const std::optional<std::string>& other_level,
                                       const std::string& baseline) {
  return fmt::format("{} = {} against {}", key, other_level.value_or("the other level"), baseline);
}

std::vector<std::string> grid_contrast_intro_text(const std::string& baseline, double confidence,
                                                  int tail_min_agents, int tail_baseline_min_agents,
                                                  double tail_coverage_low,
                                                  double tail_coverage_high) {
  return {
      fmt::format("Per algorithm and task: the other level minus the baseline ({}). Each "
                  "statistic has a {:g}% interval and a two-sided p, not corrected for the "
                  "number of tests.",
                  baseline, confidence * 100),
      "Mean: Welch's t interval; p from a permutation test of Welch's t. They are two methods: "
      "near p = 0.05 the interval can exclude 0 while p is above 0.05, or the reverse.",
      "Spread: the ratio of the sds; Bonett's log-scale interval and its inverted test (at least "
      "5 agents per arm).",
      fmt::format("Upper tail: the 90th percentile; a percentile bootstrap interval (each arm "
                  "resampled on its own) and a permutation test. \"Below its level\": the other "
                  "arm has fewer than {} agents or the baseline fewer than {}. Simulated from the "
                  "shipped agents, such intervals covered {:.2f}-{:.2f}.",
                  tail_min_agents, tail_baseline_min_agents, tail_coverage_low, tail_coverage_high),
      "Detectable: the smallest mean difference these agents detect with 80% power (Welch, "
      "alpha 0.05)."};
}

std::vector<std::string> grid_contrast_columns_text(const std::string& baseline) {
  return {"Step",      "Task",     fmt::format("agents ({} / other)", baseline),
          "mean diff", "mean p",   "sd ratio",
          "sd p",      "p90 diff", "p90 p",
          "detectable"};
}

namespace {

// The most common value of `key` over `cells` (the first such on a tie).
template <typename Key>
auto most_common(const std::vector<const GridContrast*>& cells, Key key) {
  auto best = key(*cells.front());
  int best_count = 0;
  for (const GridContrast* c : cells) {
    const auto value = key(*c);
    const int count = static_cast<int>(std::count_if(
        cells.begin(), cells.end(), [&](const GridContrast* d) { return key(*d) == value; }));
    if (count > best_count) best = value, best_count = count;
  }
  return best;
}

// "a-b" for the `n` replicates from `from`.
std::string replicate_range(int from, int n) { return fmt::format("{}-{}", from, from + n - 1); }

}  // namespace

std::vector<std::string> grid_contrast_not_compared_text(
    const std::string& baseline, const std::vector<const GridContrast*>& cells) {
  if (cells.empty()) return {};
  const auto agents = [](const GridContrast& c) {
    return fmt::format("{} / {}", c.baseline.scores.size(), c.other.scores.size());
  };
  std::vector<std::string> out = {
      fmt::format("Not compared (fewer than 2 agents on a side; agents {} / other):", baseline)};
  for (const auto& [env, group] : contrasts_by_task(cells)) {
    const bool same = std::all_of(group.begin(), group.end(), [&](const GridContrast* c) {
      return agents(*c) == agents(*group.front());
    });
    std::string names;
    for (const GridContrast* c : group) {
      names += (names.empty() ? "" : ", ") + algo_display_name(c->algo) +
               (same ? "" : " (" + agents(*c) + ")");
    }
    std::string line = fmt::format("{}: {}", env, names);
    if (same) line += " (" + agents(*group.front()) + (group.size() > 1 ? " each)" : ")");
    out.push_back(line + ".");
  }
  return out;
}

std::string grid_contrast_below_level_text() { return "below its level"; }

std::string contrast_test_intro_text(const std::string& registered, int tests, double alpha,
                                     int tested, int differ) {
  return fmt::format(
      "Registered verdicts ({}): {} tests, Holm-adjusted together at alpha {:g}, each on its "
      "cell's registered replicates. So far {} of them have their agents, and {} differ.",
      registered, tests, alpha, tested, differ);
}

std::vector<std::string> contrast_tests_legend_text(int permutations,
                                                    std::optional<double> family_confidence) {
  std::vector<std::string> lines = {
      "How the registered tests are computed:",
      fmt::format("Mean: a permutation test of Welch's t ({} permutations).", permutations),
      "Spread: Bonett's test of sd ratio 1."};
  if (family_confidence) {
    lines.push_back(fmt::format(
        "Family: Welch's {:g}% interval and t-test over the four arms (Welch-Satterthwaite df).",
        *family_confidence * 100));
  }
  lines.push_back(
      "Agents: only the registered replicates are tested; other agents are in the table above. A "
      "cell or test without all its registered agents enters with p = 1.");
  lines.push_back(
      "Detectable: the difference the tested agents detect with 80% power (alpha 0.05, "
      "unadjusted).");
  lines.push_back(
      "Verdicts: \"differs\" is a Holm-adjusted p below alpha; \"not shown\" is no difference "
      "detected, which is not evidence of none.");
  return lines;
}

std::string contrast_test_other_label_text(const std::string& label, const std::string& key,
                                           const std::optional<std::string>& other_level) {
  if (!label.empty()) return label;
  return fmt::format("at {} = {}", key, other_level.value_or("the other level"));
}

std::string contrast_test_verdict_text(const std::string& algo, const std::string& env,
                                       const RegisteredContrast& r,
                                       const std::string& other_label) {
  if (!r.tested) throw std::logic_error("contrast_test_verdict_text: an untested cell");
  std::string out =
      fmt::format("{} / {}, replicates {}-{} against the baseline's 0-{}.", algo_display_name(algo),
                  env, r.other_from, r.other_from + r.other_agents - 1, r.baseline_agents - 1);
  for (const RegisteredTest& t : r.tests) {
    const bool mean = t.statistic == ContrastStatistic::mean;
    out += mean ? " Mean: " : " Spread: ";
    if (!t.computed) {
      out += "not compared (an arm's scores are all equal), p = 1.";
      continue;
    }
    const std::string estimate =
        mean ? fmt_signed_int(t.estimate) : "sd ratio " + fmt_sig3(t.estimate);
    if (t.differs) {
      const char* direction =
          mean ? (t.estimate > 0 ? "higher" : "lower") : (t.estimate > 1 ? "wider" : "narrower");
      out += fmt::format("differs, {} {} ({}, p {}, Holm-adjusted p {}).", direction, other_label,
                         estimate, fmt_sig3(t.p), fmt_sig3(t.holm_p));
    } else if (mean) {
      out += fmt::format("not shown ({}, p {}, Holm-adjusted p {}; detectable {}).", estimate,
                         fmt_sig3(t.p), fmt_sig3(t.holm_p), fmt_int(r.min_detectable));
    } else {
      out += fmt::format("not shown ({}, p {}, Holm-adjusted p {}).", estimate, fmt_sig3(t.p),
                         fmt_sig3(t.holm_p));
    }
  }
  const RegisteredTest* m = r.find(ContrastStatistic::mean);
  const RegisteredTest* sd = r.find(ContrastStatistic::sd);
  if (m && sd && m->differs && sd->differs) {
    out += " The spread differs too, so the mean's verdict is not separable from the spread's.";
  }
  if (r.other_outside > 0 || r.baseline_outside > 0) {
    out += fmt::format(" Shown, not tested: {} agents of the other level, {} of the baseline.",
                       r.other_outside, r.baseline_outside);
  }
  return out;
}

std::string contrast_test_untested_text(const std::string& env,
                                        const std::vector<const GridContrast*>& cells,
                                        const std::string& other_label) {
  if (cells.empty()) return "";
  const auto other_agents = [](const GridContrast& c) { return c.registered->other_agents; };
  const auto other_from = [](const GridContrast& c) { return c.registered->other_from; };
  const auto baseline_agents = [](const GridContrast& c) { return c.registered->baseline_agents; };
  const int agents = most_common(cells, other_agents);
  const int from = most_common(cells, other_from);
  const int baseline = most_common(cells, baseline_agents);
  const bool none = std::all_of(cells.begin(), cells.end(), [](const GridContrast* c) {
    return c->registered->other_found == 0;
  });
  std::string found, exceptions, shown;
  for (const GridContrast* c : cells) {
    const RegisteredContrast& r = *c->registered;
    const std::string name = algo_display_name(c->algo);
    std::string item = name;
    if (!none) item += fmt::format(" {}", r.other_found);
    if (r.other_agents != agents) item += fmt::format(" of {}", r.other_agents);
    if (r.baseline_found < r.baseline_agents) {
      item += fmt::format(" (baseline {} of {})", r.baseline_found, r.baseline_agents);
    }
    found += (found.empty() ? "" : ", ") + item;
    if (r.other_from != from || r.other_agents != agents) {
      exceptions +=
          fmt::format("; {}'s replicates {}", name, replicate_range(r.other_from, r.other_agents));
    }
    if (r.baseline_agents != baseline) {
      exceptions += fmt::format("; {}'s baseline 0-{}", name, r.baseline_agents - 1);
    }
    if (r.other_outside > 0 || r.baseline_outside > 0) {
      shown += fmt::format("{}{}, {} agents of the other level, {} of the baseline",
                           shown.empty() ? "" : "; ", name, r.other_outside, r.baseline_outside);
    }
  }
  std::string out =
      none ? fmt::format("{}, not tested yet: none of the {} registered agents {} for {}.", env,
                         agents, other_label, found)
           : fmt::format("{}, not tested yet: {} of the {} registered agents {}.", env, found,
                         agents, other_label);
  out += fmt::format(" Registered: replicates {} against the baseline's 0-{}{}.",
                     replicate_range(from, agents), baseline - 1, exceptions);
  if (!shown.empty()) out += " Shown, not tested: " + shown + ".";
  return out + (cells.size() > 1 ? " Each enters" : " It enters") + " the family with p = 1.";
}

std::string contrast_family_intro_text(const ContrastFamily& family,
                                       const std::string& other_label) {
  return fmt::format(
      "Registered family: {} ({}): {} tests, Holm-adjusted together at alpha {:g}. Each takes a "
      "contrast a - b of two algorithms, {} minus at the baseline.",
      family.label, family.env, family.tests.size(), family.alpha, other_label);
}

std::string contrast_family_test_text(const FamilyTest& test, const std::string& other_label) {
  std::string out = algo_display_name(test.a) + " - " + algo_display_name(test.b) + ": ";
  if (!test.tested) {
    std::string other, base;
    for (const FamilyArm& arm : test.arms) {
      if (arm.found == arm.agents) continue;
      std::string& list = arm.other ? other : base;
      list += fmt::format("{}{} {} of {}{}", list.empty() ? "" : ", ", algo_display_name(arm.algo),
                          arm.found, arm.agents, list.empty() ? " agents" : "");
    }
    out += "not tested (";
    if (!other.empty()) out += other_label + ": " + other;
    if (!base.empty()) out += (other.empty() ? "" : "; ") + std::string("baseline: ") + base;
    out += "); it enters the family with p = 1.";
    if (test.planned_detectable > 0.0) {
      out += fmt::format(" Planned detectable: {} (the baselines' sds, {} agents per arm {}).",
                         fmt_int(test.planned_detectable), test.arms[0].agents, other_label);
    }
    return out;
  }
  const FourArmWelch& w = test.welch;
  out += fmt::format("{} [{}, {}] {} minus the baseline. p {}, Holm-adjusted p {}.",
                     fmt_signed_int(w.estimate), fmt_signed_int(w.lo), fmt_signed_int(w.hi),
                     other_label, fmt_sig3(test.p), fmt_sig3(test.holm_p));
  if (test.differs) {
    out += fmt::format(" Differs: the contrast is {} {}.", w.estimate > 0 ? "larger" : "smaller",
                       other_label);
  } else {
    out += " Not shown.";
  }
  out += fmt::format(" Detectable: {}.", fmt_int(w.min_detectable));
  return out;
}

std::string score_definitions_intro_text(double confidence, bool paper) {
  return std::string(
             "The paper does not state its per-agent score. The table has the same agents under "
             "each definition, as mean [") +
         fmt::format("{:g}", confidence * 100.0) + "% CI] (n)" +
         (paper ? " and the verdict against the paper's CI" : "") + ":";
}

std::string score_definition_line(stats::Score score) {
  switch (score) {
    case stats::Score::final5:
      return "final5: mean of the last 5 iterations' mean episode return";
    case stats::Score::max:
      return "max: the best iteration's mean episode return";
    case stats::Score::last100:
      return "last100: mean return of the last 100 episodes";
  }
  return "";
}

std::vector<std::string> score_definitions_columns_text(const std::vector<std::string>& head,
                                                        const std::vector<stats::Score>& scores,
                                                        bool paper) {
  std::vector<std::string> columns = head;
  columns.emplace_back("Task");
  for (const stats::Score score : scores) columns.emplace_back(stats::score_name(score));
  if (paper) columns.emplace_back("paper");
  return columns;
}

std::string score_definitions_counts_text(const std::vector<ScoreDefinition>& definitions) {
  std::ostringstream o;
  o << "CIs overlapping the paper's:";
  for (std::size_t i = 0; i < definitions.size(); ++i) {
    const ScoreDefinition& def = definitions[i];
    o << (i ? ";" : "") << " " << stats::score_name(def.score) << " " << def.consistent << "/"
      << def.compared;
  }
  o << ".";
  return o.str();
}

std::vector<std::string> published_intro_text(double confidence) {
  return {
      "Numbers that other implementations publish for these tasks "
      "(reference/published/other-implementations.toml), beside this report's agents. A row "
      "is context, not a test.",
      fmt::format("Ours: the score definition nearest to each source's metric, mean [{:g}% "
                  "CI] (n).",
                  confidence * 100.0),
      "Their protocols differ from ours and from the paper's (task versions, seeds, budget, "
      "evaluation, their own code-level choices).",
      "Their sd over a few seeds is no CI of their mean.",
      "The last column says only where their mean lies against our CI."};
}

std::vector<std::string> published_columns_text() {
  return {"Source",     "Implementation", "Cell",
          "their runs", "their metric",   "theirs: mean ± sd (seeds)",
          "ours",       "theirs - ours"};
}

std::string published_place_text(PublishedPlace place) {
  switch (place) {
    case PublishedPlace::inside:
      return "in our CI";
    case PublishedPlace::above:
      return "above our CI";
    case PublishedPlace::below:
      return "below our CI";
    case PublishedPlace::no_ci:
      return "no CI of ours";
  }
  return "";
}

std::string published_protocol_text(const std::string& env_version, int seeds, std::int64_t steps) {
  return fmt::format("{} tasks, {} seeds, {} env steps", env_version, seeds, steps);
}

std::string published_metric_text(const std::string& metric, stats::Score ours) {
  return fmt::format("{} (ours: {})", metric, stats::score_name(ours));
}

std::string published_counts_text(int inside, std::size_t rows, int above, int below) {
  return fmt::format(
      "Other implementations' published means against our CIs (nearest score definition): {} of "
      "{} in our CI, {} above, {} below.",
      inside, rows, above, below);
}

std::string published_sources_text() { return "Sources:"; }

std::vector<std::string> standing_intro_text(const std::vector<StandingBound>& bounds,
                                             stats::Score score, std::optional<int> paper_agents) {
  std::string bound;
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    bound +=
        fmt::format("{}{} {:g}", i > 0 ? ", " : "", bounds[i].env, bounds[i].max_reward_per_step);
  }
  std::vector<std::string> lines = {
      "An episode stands if it reaches the time limit while earning less per env step than the "
      "study's bound. The bound is " +
          bound + " reward per step; the healthy reward of Hopper and Walker2d is 1 per step.",
      fmt::format("Standing at the end: most episodes of the agent's last {} iterations stand.",
                  kStandingWindow),
      "Onset: the first iteration of the standing spell that lasts to the end.",
      fmt::format("Stood: agents with a spell of at least {} standing iterations at any time.",
                  kMinStandingSpell),
      fmt::format("Scores: the report's ({}).", stats::score_name(score)),
      "Count's sd: the spread of a cell mean that the binomial number of standing agents alone "
      "causes, at our n" +
          (paper_agents ? fmt::format(" and at the paper's {} agents.", *paper_agents)
                        : std::string(".")),
  };
  if (paper_agents) {
    lines.push_back(
        "Paper's mean as a fraction: the standing fraction at which our two groups' "
        "means would average to the paper's mean.");
  }
  return lines;
}

std::vector<std::string> standing_columns_text(double confidence) {
  return {"Cell",
          "Task",
          "agents",
          fmt::format("standing at the end: fraction [{:g}% CI]", confidence * 100.0),
          "onset iterations",
          "stood",
          "score, standing",
          "score, others",
          "count's sd: ours / paper's",
          "paper's mean as a fraction"};
}

std::vector<std::string> trust_region_intro_text(double confidence, stats::CiMethod method) {
  return {
      "The stored trust-region diagnostics are measured every diagnostics_every iterations, "
      "on the train batch and on a heldout batch of the same policy. Per agent, the table has "
      "three measures (KL is KL(old || new)), and each cell is the mean over agents:",
      "the share of its measurements whose max ratio pi_new / pi_sample exceeds 1 + eps (eps: "
      "clip_eps of the task's PPO cells);",
      "the share whose mean KL stays within delta (a TRPO-step cell's own max_kl; "
      "for a PPO-step cell, max_kl of the task's TRPO cell);",
      "its mean KL over the first, middle and last third of its iterations;",
      fmt::format("the cell's {:g}% CI over agents: a Wilson score interval with the agents as "
                  "trials for the two shares, a {} bootstrap for the KL thirds.",
                  confidence * 100.0, stats::ci_method_name(method))};
}

std::string trust_region_claims_rule_text() {
  return "The paper's claims (section 5 and Figure 2, on Humanoid-v2, with appendix plots for the "
         "other tasks) are checked on the train batch of every task with diagnostics. A share "
         "claim holds when its CI lies above 1/2 (\"most measurements\"). A trend holds when the "
         "CI of the difference of thirds lies above 0. A CI on the other side reverses the claim.";
}

const std::vector<std::string>& trust_region_columns_text() {
  static const std::vector<std::string> columns = {"Cell",
                                                   "Task",
                                                   "batch",
                                                   "agents",
                                                   "measurements",
                                                   "max ratio > 1 + eps: share",
                                                   "mean KL <= delta: share",
                                                   "mean KL: first / middle / last third"};
  return columns;
}

std::string ratio_share_text(const std::string& share, double ratio_bound) {
  return fmt::format("{} (1 + eps = {:g})", share, ratio_bound);
}

std::string kl_share_text(const std::string& share, double kl_bound) {
  if (std::isnan(kl_bound)) return "- (no TRPO cell)";
  return fmt::format("{} (delta = {:g})", share, kl_bound);
}

std::string claim_on_env_text(const std::string& claim, const std::string& env) {
  return claim + " on " + env + ": ";
}

std::string spread_verdict_text(Verdict verdict) {
  switch (verdict) {
    case Verdict::higher:
      return "above";
    case Verdict::lower:
      return "below";
    case Verdict::overlap:
      return "bound in our CI";
    case Verdict::not_resolved:
      break;
  }
  return "not resolved";
}

std::vector<std::string> score_spread_intro_text(const std::string& paper_agents,
                                                 double paper_confidence, int agents,
                                                 double confidence, stats::Score score) {
  return {
      fmt::format(
          "The paper trains {} agents per estimate (more, it says, for some high-variance cases) "
          "and prints {:g}% CIs; each CI bounds the per-agent standard deviation from below.",
          paper_agents, paper_confidence * 100.0),
      fmt::format("Paper's sd, at least: se x sqrt({0}), the sd itself with exactly {0} agents "
                  "(se = (hi - lo) / (2 z), the mean's standard error its CI gives).",
                  agents),
      fmt::format("Ours: sd (n - 1) [{:g}% Bonett CI] (n), from the same agents under each score "
                  "definition, against that bound.",
                  confidence * 100.0),
      fmt::format(
          "{}: the paper's cell came from more agents than {}, or its agents' scores spread less "
          "than ours (another score definition, or agents that behave more alike). The last "
          "column gives that number of agents at our {} sd, (sd / se)^2.",
          spread_verdict_text(Verdict::higher), agents, stats::score_name(score)),
      fmt::format("{}: our agents spread less than the paper's can.",
                  spread_verdict_text(Verdict::lower)),
      fmt::format("{}: our CI holds the paper's bound.", spread_verdict_text(Verdict::overlap)),
      "Bonett's (2006) CI widens with the agents' kurtosis; a bootstrap CI of an sd is too narrow "
      "on heavy-tailed cells."};
}

std::vector<std::string> score_spread_columns_text(const std::vector<std::string>& head,
                                                   const std::vector<stats::Score>& scores,
                                                   stats::Score score) {
  std::vector<std::string> columns = head;
  columns.insert(columns.end(), {"Task", "paper's sd, at least"});
  for (const stats::Score s : scores) columns.push_back(std::string(stats::score_name(s)) + " sd");
  columns.push_back(fmt::format("paper's agents at our {} sd", stats::score_name(score)));
  return columns;
}

std::string spread_estimate_text(const SpreadEstimate& e, bool heavy_tailed) {
  return fmt::format(
      "{} (n={}), {}{}", fmt_mean_ci(e.sd.value, e.sd.lo, e.sd.hi), e.n,
      spread_verdict_text(e.verdict),
      heavy_tailed ? fmt::format("; kurtosis {:.1f}: CI below its level", e.kurtosis) : "");
}

std::string score_spread_counts_text(const std::vector<SpreadCount>& counts, stats::Score score,
                                     const std::optional<AgentsNeeded>& needed) {
  std::ostringstream o;
  o << "Our per-agent sd against the lower bound of the paper's:";
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const SpreadCount& c = counts[k];
    o << (k ? ";" : "") << " " << stats::score_name(c.score) << " above in " << c.above << "/"
      << c.resolved << " cells, below in " << c.below;
  }
  if (needed) {
    o << ". At our " << stats::score_name(score) << " sd the paper's CIs would come from "
      << fmt_int(needed->lo) << " to " << fmt_int(needed->hi) << " agents (median "
      << fmt_int(needed->median) << ") against its stated " << needed->stated;
  }
  o << ".";
  return o.str();
}

std::string spread_heavy_tail_text(double kurtosis, double coverage_low, double coverage_high) {
  return fmt::format(
      "A cell marked \"CI below its level\" has a kurtosis estimate of at least {:g}. On the "
      "shipped cells with such kurtosis Bonett's CI covered {:.2f}-{:.2f} at nominal 0.95 "
      "(BENCHMARKS.md, interval coverage). Its verdict is not at the stated level.",
      kurtosis, coverage_low, coverage_high);
}

namespace {

// A claim's outcome: "holds", "not shown", "not tested".
std::string ablation_outcome_text(AblationOutcome o) {
  switch (o) {
    case AblationOutcome::holds:
      return "holds";
    case AblationOutcome::not_shown:
      return "not shown";
    case AblationOutcome::not_tested:
      return "not tested";
  }
  return "";
}

}  // namespace

std::string ablation_claims_intro_text() {
  return "Registered in the study file before its agents were trained. Per task and "
         "optimization: the best-lr agents with it on minus those with it off.";
}

std::vector<std::string> ablation_claims_legend_text(std::size_t claims, double alpha) {
  return {"How the registered claims are tested:",
          fmt::format("Test: Welch's, two-sided, Holm over all {} claims at {:g}.", claims, alpha),
          "Interval: Welch's at the level of its claim's Holm step, so it excludes 0 exactly when "
          "the claim holds.",
          "Not a bootstrap: within cells of 2-3 agents its 95% intervals were too narrow, "
          "covering 0.76-0.92 in simulation."};
}

doc::Text ablation_claim_text(const AblationClaim& c) {
  if (c.outcome == AblationOutcome::not_tested) return ablation_untested_claims_text({&c});
  doc::Text line = doc::Text(fmt::format("{} on {}: ", c.toggle.key, c.env)) +
                   doc::strong(ablation_outcome_text(c.outcome));
  line += ". ";
  line += fmt::format("On minus off: {} [{}, {}] at {:.1f}% ({} vs {} agents), Holm p = {:.3g}. ",
                      fmt_signed_int(c.effect), fmt_signed_int(c.ci.lo), fmt_signed_int(c.ci.hi),
                      100.0 * c.ci_confidence, c.n_on, c.n_off, c.holm_p);
  line += fmt::format("The best combination has {} = {}.", c.toggle.key,
                      c.best_has_on ? c.toggle.on : c.toggle.off);
  return line;
}

doc::Text ablation_untested_claims_text(const std::vector<const AblationClaim*>& claims) {
  std::string keys;
  for (const AblationClaim* c : claims) keys += (keys.empty() ? "" : ", ") + c->toggle.key;
  const AblationClaim& first = *claims.front();
  return doc::Text(fmt::format("{} on {}: ", keys, first.env)) +
         doc::strong(ablation_outcome_text(AblationOutcome::not_tested)) +
         fmt::format(". {} of {} cells have 2 agents.", first.cells_ready, first.cells_expected);
}

doc::Text figure_sources_text(const std::string& id) {
  return doc::Text("Beside each figure in ") + doc::code("figures/") +
         " are its numbers (.dat) and its gnuplot script (.gp). For example, " +
         doc::code("cd figures && gnuplot " + id + ".gp") + " redraws " + doc::code(id + ".svg") +
         ". The PDF is the same script with the pdfcairo terminal.";
}

std::string ablation_factorial_heading_text() {
  return "Figure 1, factorial view (exploratory, not registered)";
}

std::vector<std::string> ablation_factorial_intro_text(double confidence, double coverage_low,
                                                       double coverage_high, int coverage_agents) {
  return {
      "Exploratory: nothing here was registered, and it decides no claim. Per task, each "
      "combination's best-lr mean weighs the same, unlike the claims' agent-weighted effects.",
      "Main effect: the mean with the optimization on minus the mean with it off.",
      "Later columns: that effect within one level of another optimization, then within its "
      "other level.",
      "Interaction: the first of these two minus the second.",
      fmt::format("Intervals: fixed-effects t at {:g}%, unadjusted for the many comparisons; "
                  "the standard error pools the within-cell sd over every cell of the task. In "
                  "simulation from the shipped cells at {} agents they covered {:.3f}-{:.3f} "
                  "(nominal {:g}).",
                  100.0 * confidence, coverage_agents, coverage_low, coverage_high, confidence)};
}

std::string ablation_factorial_task_text(const AblationFactorial& f) {
  return fmt::format("{}: {} cells, {} agents; within-cell sd {} (df {:g}).", f.env, f.cells,
                     f.agents, fmt_int(f.pooled_sd), f.df);
}

std::vector<std::string> ablation_factorial_columns_text(const std::vector<AblationToggle>& toggles,
                                                         double confidence) {
  std::vector<std::string> columns = {"optimization",
                                      fmt::format("main effect [{:g}% CI]", 100.0 * confidence)};
  for (const AblationToggle& q : toggles) {
    columns.push_back(fmt::format("at {} = {} / {}", q.key, q.on, q.off));
  }
  return columns;
}

std::string factorial_estimate_text(const FactorialEstimate& e) {
  return fmt::format("{} [{}, {}]", fmt_signed_int(e.value), fmt_signed_int(e.ci.lo),
                     fmt_signed_int(e.ci.hi));
}

std::string simple_effects_text(const SimpleEffects& s) {
  return factorial_estimate_text(s.at_on) + " / " + factorial_estimate_text(s.at_off);
}

std::string factorial_interactions_intro_text(double confidence, std::size_t excluding,
                                              std::size_t pairs) {
  const char* plural = pairs == 1 ? "" : "s";
  if (excluding == 0) {
    return fmt::format("No interaction's {:g}% interval excludes 0 ({} pair{}).",
                       100.0 * confidence, pairs, plural);
  }
  return fmt::format("Interactions whose {:g}% interval excludes 0 ({} of {} pair{}):",
                     100.0 * confidence, excluding, pairs, plural);
}

std::string factorial_interaction_text(const std::string& a, const std::string& b,
                                       const FactorialEstimate& e) {
  return fmt::format("{} x {}: {}", a, b, factorial_estimate_text(e));
}

std::string report_title_text(const std::string& study, bool reduced) {
  return "codelevel report: " + study + (reduced ? " (reduced protocol)" : "");
}

std::string reduced_protocol_text() {
  return "REDUCED PROTOCOL: fewer agents and/or env steps than the paper; not a reproduction of "
         "its numbers.";
}

std::string numbers_label_text(const std::string& label) { return "Numbers: " + label + "."; }

std::string study_label_text(int agents, std::int64_t steps, bool from_store,
                             const std::string& source) {
  return "Study: " + std::to_string(agents) + " agents per cell requested, " +
         std::to_string(steps) + " env steps per agent; definition " +
         (from_store ? "as run, from the store" : "from " + source) + ".";
}

std::string store_label_text(const std::string& store, const std::string& versions,
                             const std::string& generator) {
  return "Store: " + store + "; runs of numerics version(s) " + versions +
         "; report by codelevel " + generator + ".";
}

std::string compute_label_text(const std::string& compute) { return "Compute: " + compute + "."; }

std::string paper_label_text(const std::string& source, const std::string& agents,
                             int bootstrap_resamples, double confidence) {
  std::ostringstream level;
  level << confidence * 100.0;
  return "Paper: " + source + "; " + agents + " agents per estimate, " +
         std::to_string(bootstrap_resamples) + "-sample bootstrap, " + level.str() + "% CIs.";
}

std::string paper_column_text() { return "paper"; }

std::string vs_paper_column_text() { return "vs paper"; }

std::string missing_metric_text() { return "missing"; }

std::string baselines_row_text() { return "PPO (baselines, paper only)"; }

namespace {

// Why Stouffer's combination is evidence of the cells together.
constexpr const char* kStoufferWhy =
    " (evidence of the cells together, which one strong cell can carry, not of each).";

}  // namespace

std::string hypotheses_lead_text() {
  return "Each hypothesis is a pattern noticed in earlier agents. It was registered in the study "
         "file before the agents that test it were trained (each says when), and is tested on "
         "those held-out agents only.";
}

std::string hypotheses_per_cell_text(double paper_confidence) {
  return fmt::format(
      "Per cell: the held-out agents' mean against the paper's mean, with a one-sided Welch test "
      "(the paper's standard error from its {:g}% CI and stated agent count).",
      paper_confidence * 100.0);
}

std::string hypotheses_intersection_union_text() {
  return "Per hypothesis of several cells: its statement holds only if it holds in each cell, so "
         "its p is the largest of its cells' p (an intersection-union test).";
}

std::string hypotheses_stouffer_exception_text() {
  return std::string(
             "For one whose registration declared it: Stouffer's combination of its cells' p "
             "instead") +
         kStoufferWhy;
}

std::string hypotheses_stouffer_text() {
  return std::string(
             "Per hypothesis of several cells, as its registration declared: Stouffer's "
             "combination of its cells' p") +
         kStoufferWhy;
}

std::string hypotheses_difference_text() {
  return "Per hypothesis about the difference of two cells: the one-sided Welch test of that "
         "difference in the held-out agents against the paper's difference of the same cells. Each "
         "cell's p is then in the direction it moves the difference.";
}

std::string hypotheses_level_text(std::optional<double> level) {
  return level ? fmt::format("level {:g}", *level) : std::string("each at its registered level");
}

std::string hypotheses_single_text(const std::string& level) {
  return fmt::format("The study registers one hypothesis ({}).", level);
}

std::string hypotheses_family_text() {
  return "A study's hypotheses are one family, Holm-adjusted together (valid whatever their "
         "dependence, such as shared held-out agents).";
}

std::string hypotheses_family_exception_text() {
  return "The exception is a hypothesis that declares a family of its own with a registered_at "
         "before the store's start of every held-out agent of it and of the hypotheses registered "
         "before it.";
}

std::string hypotheses_not_honoured_text() {
  return "A declaration that fails this is not honoured, and says why.";
}

std::string hypotheses_families_text(std::size_t hypotheses, std::size_t families,
                                     const std::string& level) {
  return families == 1
             ? fmt::format("Here the {} registered hypotheses are one family (Holm, {}).",
                           hypotheses, level)
             : fmt::format(
                   "Here the {} registered hypotheses form {} families, each Holm-adjusted "
                   "on its own ({}).",
                   hypotheses, families, level);
}

std::string hypotheses_level_rule_text() {
  return "Each level is the one its registration states (0.05 where it states none), whatever the "
         "report's --confidence.";
}

std::string hypotheses_cells_shown_text() {
  return "Each cell shows the agents that suggested the pattern, the held-out agents and any later "
         "agents (mean, n, and relative difference to the paper). Only the held-out agents enter "
         "the test.";
}

std::string replicates_text(int from, int to) {
  return from + 1 == to ? fmt::format("agent {}", from) : fmt::format("agents {}-{}", from, to - 1);
}

std::string hypothesis_tested_text(const std::string& contrast, bool above, stats::Score score,
                                   int held_out_from, int held_out_agents) {
  const std::string what =
      !contrast.empty()
          ? fmt::format("our {} {} the paper's difference", contrast, above ? "above" : "below")
          : fmt::format("ours {} the paper's mean", above ? "above" : "below");
  return fmt::format("Tested: {}, score {}, on the held-out {} of each cell.", what,
                     stats::score_name(score),
                     replicates_text(held_out_from, held_out_from + held_out_agents));
}

std::string hypothesis_registered_text(const std::string& registered) {
  return fmt::format("Registered {}.", registered);
}

std::string hypothesis_family_text(const std::string& family) {
  return fmt::format("Family {}.", family);
}

std::string hypothesis_family_not_honoured_text(const std::string& family) {
  return fmt::format("Declared family {}, not honoured.", family);
}

std::vector<std::string> hypothesis_columns_text(double alpha) {
  return {"Cell",
          "paper",
          "agents that suggested it",
          "held-out agents (the test)",
          fmt::format("difference [{:g}% CI]", (1.0 - alpha) * 100.0),
          "one-sided p",
          "later agents"};
}

std::string hypothesis_contrast_row_text(const std::string& label) { return label + " (the test)"; }

std::string contrast_group_text(const std::string& value, int n_a, int n_b,
                                const std::string& relative) {
  return fmt::format("{} (n={} and {}), {}", value, n_a, n_b, relative);
}

std::string hypothesis_holm_text(double adjusted_p, int family, bool confirmed, double alpha) {
  return fmt::format(": Holm-adjusted p = {:.2g} ({}{} {:g}).", adjusted_p,
                     family > 1 ? fmt::format("family of {}, ", family) : std::string(),
                     confirmed ? "<" : ">=", alpha);
}

std::string hypothesis_evidence_text(const std::optional<std::string>& contrast,
                                     const HypothesisEvidence& e) {
  if (contrast) {
    return fmt::format("One-sided Welch t-test of {} against the paper's, p = {:.2g}.", *contrast,
                       e.p);
  }
  if (e.k == 1) return fmt::format("One-sided p = {:.2g}.", e.p);
  if (e.combine == CellCombination::stouffer) {
    return fmt::format(
        "Stouffer Z = {:.2f} over {} cells, combined one-sided p = {:.2g} (as registered: the "
        "cells together, not each).",
        e.stouffer_z, e.k, e.p);
  }
  return fmt::format(
      "Every one of {} cells, intersection-union p = {:.2g} (the largest cell's one-sided p).", e.k,
      e.p);
}

std::string hypothesis_pattern_text(bool contrast, std::optional<double> suggested,
                                    std::optional<double> held_out) {
  std::string pattern;
  if (suggested) {
    pattern = fmt::format("{} among the agents that suggested it", fmt_percent(*suggested));
  }
  if (held_out) {
    pattern += fmt::format("{}{} among the held-out agents", pattern.empty() ? "" : ", ",
                           fmt_percent(*held_out));
  }
  if (pattern.empty()) return "";
  return fmt::format(
      "{}: {}.",
      contrast ? "The difference relative to the paper's" : "Mean relative difference to the paper",
      pattern);
}

std::string factor_levels_text(const std::string& key, int paper_number, std::string_view meaning) {
  static const std::map<std::string, std::string> kLevels = {
      {"clip_eps",
       "{meaning}: off = no clipping (1e32, PPO-NoClip's value, but at PPO's learning rates and "
       "settings, not PPO-NoClip's grid-searched ones), on = PPO's 0.2"},
      {"value_clipping", "{n}. {meaning}: off as PPO-M, on as PPO's base config"},
      {"reward_scaling", "{n}. {meaning}: none (PPO-M) or by the running return's std (PPO)"},
      {"initialization", "{n}. xavier (PPO-M) or orthogonal with layer scaling (PPO)"},
      {"lr_annealing", "{n}. {meaning}: off (PPO-M), on (PPO)"},
      {"reward_clipping",
       "{n}. {meaning}: off (PPO-M), on (PPO); acts only with reward scaling, and then only on a "
       "scaled reward beyond the bound"},
      {"observation_normalization", "{n}. {meaning}: off (neither PPO nor PPO-M), on (both)"},
      {"observation_clipping",
       "{n}. {meaning}: off (PPO-M), on (PPO); acts only with normalization on"},
      {"activation", "{n}. ReLU (neither PPO nor PPO-M) or tanh (both)"},
      {"gradient_clipping", "{n}. {meaning}: off (PPO and PPO-M), on at baselines' 0.5"},
  };
  const auto it = kLevels.find(key);
  if (it == kLevels.end()) return "";
  return fmt::format(fmt::runtime(it->second), fmt::arg("n", paper_number),
                     fmt::arg("meaning", meaning));
}

std::string effect_verdict_text(bool distinguishable, bool simultaneous) {
  if (simultaneous) return "yes (also simultaneously)";
  return distinguishable ? "yes" : "no";
}

std::vector<std::string> effects_method_text(const stats::FactorialEffects& fx,
                                             const std::string& lead,
                                             const std::string& standard_error,
                                             const std::string& margin,
                                             const std::string& simultaneous_margin) {
  const double level = fx.confidence * 100.0;
  std::string how;
  switch (fx.method) {
    case stats::EffectErrorMethod::replicates:
      how = fmt::format(
          "{}{:g}% CIs from the agents' variance within each design point ({} to {} agents per "
          "point; pooled, {:g} df).",
          lead, level, fx.replicates_min, fx.replicates_max, fx.df);
      break;
    case stats::EffectErrorMethod::higher_order_contrasts:
      how = fmt::format(
          "{}{:g}% CIs from the {} contrasts that hold only interactions of three or more "
          "factors. There is one agent per point, so no replicate variance. The contrasts are "
          "pooled as error with {:g} df, which assumes those interactions are negligible.",
          lead, level, fx.error_contrasts, fx.df);
      break;
    case stats::EffectErrorMethod::lenth_pse:
      how = fmt::format(
          "{}{:g}% CIs from Lenth's pseudo standard error of all {} contrasts. There is one agent "
          "per point and too few pure higher-order contrasts to pool. The CIs use t with {:.3g} "
          "df; Lenth's error is robust to a few active effects.",
          lead, level, fx.error_contrasts, fx.df);
      break;
  }
  return {how,
          fmt::format("Standard error per effect: {}; CI half-width (margin): {}.", standard_error,
                      margin),
          fmt::format("Simultaneous margin over all {} effects (Sidak): {}.", fx.effects.size(),
                      simultaneous_margin)};
}

std::string lenth_check_text(std::size_t contrasts, const std::string& lenth, double ratio) {
  return fmt::format(
      "As a check of that assumption, Lenth's pseudo standard error of all {} contrasts is {} "
      "({:.2f} times the pooled one). Lenth's error does not make the assumption. A ratio well "
      "below 1 would mean that some higher-order interactions are active and inflate the pooled "
      "error, so that the CIs are conservative.",
      contrasts, lenth, ratio);
}

std::vector<std::string> factors_columns_text() {
  return {"letter", "factor", "low (-)", "high (+)", "meaning"};
}

std::vector<std::string> main_effects_columns_text() {
  return {"rank", "factor", "low -> high", "main effect [95% CI]", "distinguishable"};
}

std::vector<std::string> effects_columns_text() {
  return {
      "rank", "effect", "letters", "estimate [95% CI]", "distinguishable", "aliases (up to 2FI)"};
}

std::vector<std::string> interaction_means_columns_text() {
  return {"effect",           "estimate [95% CI]", "points",   "both low",
          "second high only", "first high only",   "both high"};
}

std::vector<std::string> clip_halves_columns_text(const std::string& on, const std::string& off,
                                                  const std::string& clip_key) {
  return {"rank",
          "factor",
          on + ": main effect [95% CI]",
          "distinguishable",
          off + ": main effect [95% CI]",
          "distinguishable",
          clip_key + " × factor, full design [95% CI]"};
}

std::string matrix_run_column_text() { return "run"; }

std::string ratio_clip_mark_text() { return " (PPO's ratio clip)"; }

std::string clip_effect_text(const std::string& low, const std::string& high,
                             const std::string& estimate, const std::string& lo,
                             const std::string& hi, bool distinguishable, int rank,
                             std::size_t factors, const std::string& larger) {
  return fmt::format(
      "PPO's ratio clip (clip_eps {} -> {}) has main effect {} [{}, {}] ({}); it ranks {} of {} "
      "main effects by magnitude.{}",
      low, high, estimate, lo, hi,
      distinguishable ? "distinguishable from zero" : "not distinguishable from zero", rank,
      factors, larger.empty() ? "" : " Optimizations with a larger one: " + larger + ".");
}

std::string simultaneous_lead_text(std::size_t effects, double confidence) {
  return fmt::format("Beyond the simultaneous margin (all {} CIs together at {:g}%):", effects,
                     confidence * 100.0);
}

std::string not_simultaneous_lead_text() { return "Not beyond the simultaneous margin:"; }

std::string none_suffix_text() { return " none."; }

std::string no_effect_distinguishable_text(std::size_t effects) {
  return fmt::format("No effect is distinguishable from zero: every one of the {} CIs contains 0.",
                     effects);
}

std::string distinguishable_lead_text() { return "Distinguishable from zero (CI excludes 0):"; }

std::string chance_distinguishable_text(double confidence, std::size_t effects) {
  return fmt::format(
      "At {:g}% per CI, about {:.1f} of {} null effects would be distinguishable by chance.",
      confidence * 100.0, (1.0 - confidence) * static_cast<double>(effects), effects);
}

std::string design_summary_text(int factors, int added, int runs, const std::string& resolution,
                                bool from_table, const std::string& generators, char last_base) {
  return fmt::format(
      "Design: 2^({}-{}) two-level fractional factorial, {} runs (design points), resolution {}{}; "
      "generators {}; base factors A..{} in standard order.",
      factors, added, runs, resolution, from_table ? " (minimum aberration, built-in table)" : "",
      generators.empty() ? "none (full factorial)" : generators, last_base);
}

std::string defining_relation_text(const std::string& words, const std::string& pattern) {
  return " Defining relation: " + words + " (word-length pattern " + pattern + ").";
}

std::string no_aliases_text() {
  return "Aliases up to two-factor interactions: none. Every main effect and two-factor "
         "interaction has a column of its own, aliased only with interactions of three or more "
         "factors.";
}

std::string aliases_lead_text() {
  return "Aliases up to two-factor interactions (each chain is one estimate; longer interactions "
         "omitted):";
}

std::string aliases_rest_text() {
  return "Main effects not listed are aliased only with interactions of three or more factors.";
}

std::string failed_points_text(std::size_t failed) {
  return fmt::format(
      "{} of them will not score by resuming the sweep, since no agent of theirs is left to train "
      "(a rerun with the same seeds fails the same way):",
      failed);
}

std::string second_agent_text() {
  return "A second agent per point (--agents 2) lets such a point score from its other agent, or "
         "the design must be read without it.";
}

std::string more_items_text(std::size_t more) { return fmt::format("and {} more", more); }

std::string effects_not_computed_text(int missing, int runs) {
  return fmt::format(
      "Effects not computed: {} of {} design points have no score yet (the design needs all of "
      "them):",
      missing, runs);
}

std::string finished_without_episode_text(int agents) {
  return fmt::format("{} finished without an episode", agents);
}

std::string clip_halves_design_text(int runs, const std::string& on, int factors, int added,
                                    const std::string& resolution, const std::string& off,
                                    const std::string& words) {
  return fmt::format(
      "Within each level of PPO's ratio clip, the {} design points form a 2^({}-{}) fractional "
      "factorial of resolution {} over the other {} factors ({}; {}). {}",
      runs, factors, added, resolution, factors, on, off,
      words == "I" ? "Each is a full factorial."
                   : "Their defining relation, in the letters above, is " + words + ".");
}

std::string clip_halves_reading_text(bool clear) {
  return fmt::format(
      "Each main effect below is the mean score of one half's points at the factor's high level "
      "minus the mean at its low level. Its CI comes from that half's points alone, so a "
      "different spread of scores with and without the clip does not blur it. {} The two columns "
      "differ by twice the clip × factor interaction of the full design (last column).",
      clear ? "At this resolution each is aliased only with interactions of three or more factors."
            : "At this resolution main effects are aliased with two-factor interactions, so read "
              "each as the sum of its alias chain.");
}

std::string clip_half_lead_text(const std::string& level) {
  return "With " + level +
         ", the factors whose main effect is distinguishable from zero, by "
         "|effect|:";
}

std::string clip_half_none_text() { return " none (every CI contains 0)."; }

std::string interaction_points_text(int points, int per_cell, const std::string& where) {
  return fmt::format("{} ({} per cell){}", points, per_cell, where);
}

std::vector<std::string> interaction_means_text(const std::string& clip_key,
                                                const std::string& clip_high) {
  std::vector<std::string> lines = {
      "The table reads each two-factor interaction distinguishable from zero as mean scores:",
      "each is the mean score of the design points at one combination of its two factors' "
      "levels, each point's score the mean over its agents;",
      "the two factors are first and second in the letters' order;",
      fmt::format("an interaction is half the difference between the second factor's effect with "
                  "the first high and with it low{}",
                  clip_key.empty() ? "." : ";")};
  if (!clip_key.empty()) {
    lines.push_back(fmt::format(
        "for a pair without {0}, a second row gives the same means over the points with {0} = "
        "{1} only (PPO's clip on).",
        clip_key, clip_high));
  }
  return lines;
}

std::string attribution_intro_text(stats::Score score) {
  return fmt::format(
      "Each effect is the mean {} score of the design points at a factor's high level minus the "
      "mean at its low level. An interaction's effect is taken on the product of the factors' "
      "columns. Each point's score is the mean over its agents. Low = the optimization off, "
      "high = on (PPO's setting for all but gradient clipping, which PPO leaves off).",
      stats::score_name(score));
}

std::string attribution_task_heading_text(const std::string& algo, const std::string& env) {
  return algo + " on " + env;
}

std::string main_effects_lead_text() { return "Main effects:"; }

std::string all_effects_lead_text() {
  return "All main effects and two-factor interactions, by |effect|:";
}

std::string half_method_lead_text(const std::string& level) {
  return "In the " + level + " half, ";
}

std::string figures_lead_text() { return "Figures: "; }

std::string halfnormal_link_text() { return "half-normal plot"; }

std::string pareto_link_text() { return "Pareto chart"; }

std::string figures_end_text() { return " (written with --out)."; }

std::string design_matrix_summary_text() { return "Design matrix (standard order; - low, + high)"; }

std::string inert_pair_text(const std::string& off_key, const std::string& off_low,
                            const std::string& on_key) {
  return fmt::format(
      "With {} = {}, {} cannot act. So \"{} only\" runs the configuration of \"both off\" (at "
      "other design points).",
      off_key, off_low, on_key, on_key);
}

std::string clip_on_alias_text(bool first, const std::string& u, const std::string& v,
                               const std::string& effect) {
  return fmt::format("{}{} × {} (its effect over these points {})", first ? "" : " and ", u, v,
                     effect);
}

std::string inert_noise_text(const std::string& difference) {
  return fmt::format(" Their difference, {}, is the noise and imbalance of these means.",
                     difference);
}

std::string inert_shared_column_text(const std::string& clip_key, const std::string& clip_high,
                                     const std::string& aliases, const std::string& difference,
                                     const std::string& on_key) {
  return fmt::format(
      " With {} = {} this pair's interaction shares its column with {}. So the two groups hold "
      "different combinations of those factors' levels. Their difference, {}, is that "
      "interaction's and the noise of these means, not {}'s.",
      clip_key, clip_high, aliases, difference, on_key);
}

std::string inert_interaction_text(const InertInteraction& i) {
  std::string reading;
  switch (i.reading) {
    case InertDifference::zero:
      reading = "is not distinguishable from zero";
      break;
    case InertDifference::longer:
      reading = "belongs to the interactions of three or more factors that their columns hold" +
                (i.longer.empty() ? "" : " (the interaction's: " + i.longer + ")");
      break;
    case InertDifference::contradiction:
      reading = "is shared with no other effect in this design, so these scores contradict that " +
                i.inert_key + " cannot act there";
      break;
  }
  return fmt::format(
      "{} ({} {}) and {}'s main effect ({} {}) are one effect. With {} = {}, {} cannot act, which "
      "makes both half its effect with {} = {}. The difference of their estimates, {} [{}, {}], "
      "{}.",
      i.interaction, i.letters, i.interval, i.inert_key, i.main_letters, i.main_interval, i.low_key,
      i.low_level, i.inert_key, i.low_key, i.high_level, i.difference, i.lo, i.hi, reading);
}

std::string inert_interactions_lead_text() { return "Interactions an inert switch fixes:"; }

std::string clip_on_means_text(const std::string& interaction, const std::string& interval,
                               const std::string& both_off, const std::string& y_only,
                               const std::string& y, const std::string& x_only,
                               const std::string& x, const std::string& both) {
  return fmt::format(
      "{} ({} in the full design): mean score {} with both off, {} with {} only, {} with {} only, "
      "{} with both.",
      interaction, interval, both_off, y_only, y, x_only, x, both);
}

std::string clip_on_interactions_lead_text(const std::string& clip_key,
                                           const std::string& clip_high) {
  return "Interactions with " + clip_key + " = " + clip_high + ":";
}

}  // namespace codelevel::report
