#include "report/section_vocabulary.h"

#include <sstream>

#include <fmt/format.h>

#include "report/text_format.h"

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
  return {"cell",  "finished",    "failed",           "pending/running",
          "seeds", "config hash", "numerics version", "mean wall time [s]"};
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

std::string aggregates_method_text(double gamma, double confidence, int resamples) {
  return fmt::format(
      "Tasks weigh equally, whatever their agent counts. IQM: of all agents, each task's agents "
      "weighted 1/(tasks x agents). Mean and median: of the task means. Optimality gap: the mean "
      "shortfall below {:g} (lower is better). CIs: {:g}% stratified bootstrap (agents resampled "
      "within each task), {} resamples.",
      gamma, confidence * 100.0, resamples);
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
                : "not computed (" + p.reason + ")");
}

std::string grid_contrast_heading_text(const std::string& key,
                                       const std::optional<std::string>& other_level,
                                       const std::string& baseline) {
  return fmt::format("{} = {} against {}", key, other_level.value_or("the other level"), baseline);
}

std::string grid_contrast_intro_text(const std::string& baseline, double confidence) {
  return fmt::format(
      "Per algorithm and task: the other level minus the baseline ({}). Intervals: {:g}% "
      "percentile bootstrap, each arm resampled on its own. Spread: the ratio of the sds. Upper "
      "tail: the 90th percentile. Detectable: the smallest mean difference these agents detect "
      "with 80% power (Welch, alpha 0.05).",
      baseline, confidence * 100);
}

std::vector<std::string> grid_contrast_columns_text(const std::string& baseline) {
  return {"Step",      "Task",      fmt::format("agents ({} / other)", baseline),
          "mean diff", "sd ratio",  "p90 diff",
          "Welch p",   "detectable"};
}

std::string grid_contrast_not_compared_text() { return "fewer than 2 agents"; }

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

std::vector<std::string> score_definitions_columns_text(const std::string& row_header,
                                                        const std::vector<stats::Score>& scores,
                                                        bool paper) {
  std::vector<std::string> columns = {row_header, "Task"};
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

}  // namespace codelevel::report
