#include "report/section_vocabulary.h"

#include <fmt/format.h>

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

}  // namespace codelevel::report
