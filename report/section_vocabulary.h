// The English of the report's sections: headings, introductions, table columns, list lines and
// the phrases the section builders (report/*_section.cpp) set in their blocks. The other half of
// the report's vocabulary, beside report/vocabulary.h (the words of the analysis' notes,
// reasons, verdicts and labels). Each function takes numbers, enums and ids and returns text;
// the builders keep only the structure (which blocks, lists and tables, in which order).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "report/study_report.h"
#include "stats/scores.h"

namespace codelevel::report {

// A section whose heading is fixed text.
enum class SectionHeading {
  results,            // the results table
  claims,             // the paper's claims
  hypotheses,         // registered hypotheses
  differences,        // differences from the paper and what was tested
  foreign_standing,   // foreign agents ranked among ours
  provenance,         // configuration and numerics version of every cell
  missing,            // cells without a finished agent
  excluded,           // cells excluded for a non-finite metric
  failed,             // failed runs
  aggregates,         // rliable aggregates
  score_definitions,  // the per-agent score definitions
  score_spread,       // the spread between agents
  trust_region,       // trust regions (Figure 2)
  standing,           // agents standing still
  published,          // other implementations' published numbers
  attribution,        // fractional-factorial attribution
  check_paper,        // regression check against the paper
  check_reference,    // regression check against a reference store
};

// The heading text of `heading` ("Results", "Claims of the paper", ...).
std::string section_heading_text(SectionHeading heading);

// --- Foreign agents among ours ---

// What the foreign-standing table shows, one paragraph.
std::string foreign_standing_intro();

// The foreign-standing table's columns, the score column named for `score`.
std::vector<std::string> foreign_standing_columns(stats::Score score);

// The reference agents around a foreign agent: "3 / 1 / 4 of 8".
std::string foreign_rank_counts_text(int below, int equal, int above, int agents);

// --- Configuration and numerics version of every cell ---

// The provenance table's columns.
std::vector<std::string> provenance_columns();

// A cell's seeds when too many to list: "12 seeds: 0 ... 11 (all in the store's runs)".
std::string seeds_summary_text(std::size_t count, std::int64_t first, std::int64_t last);

// Why the configurations are not shown, one paragraph ("40 distinct configurations, too many
// ...").
std::string configurations_omitted_text(std::size_t configurations);

// The one line of a collapsed configuration: "<cell>: configuration <hash> (numerics version
// <v>)".
std::string configuration_summary_text(const std::string& cell, const std::string& config_hash,
                                       const std::string& numerics_version);

// --- Missing, excluded and failed cells ---

// Why a cell has no finished agent: "no runs in the store" (`in_store` false, none failed or
// pending) or "no finished agent", then ", 2 failed" and ", 1 pending or running" if any.
std::string missing_reason_text(bool in_store, int failed, int unfinished);

// Why a cell with finished agents has no mean: "no agent with a defined score".
std::string no_defined_score_text();

// An excluded cell's line: "<cell>: excluded: <reason>".
std::string excluded_cell_text(const std::string& cell, const std::string& reason);

// A failure reason as listed ("no reason recorded" for an empty one).
std::string failure_reason_text(const std::string& reason);

// A cell's failed runs: "<cell>: 2 failed (<reasons>)", the reasons already joined.
std::string failed_runs_text(const std::string& cell, int failed, const std::string& reasons);

// --- Aggregates across tasks ---

// The normalisation's definition, the line above the anchors.
std::string aggregates_normalisation_text();

// One task's anchors: "Hopper-v2: random 18, <source>; reference 3000, <source>.".
std::string aggregate_anchor_text(const std::string& env, double random,
                                  const std::string& random_source, double one,
                                  const std::string& one_source);

// How the aggregates weigh tasks and agents and make their CIs (`gamma` the optimality-gap
// threshold in normalised-score units, `confidence` in (0, 1)).
std::string aggregates_method_text(double gamma, double confidence, int resamples);

// The aggregates table's columns.
std::vector<std::string> aggregates_columns();

// An algorithm's aggregates that are absent: "not computed: <reason>".
std::string aggregate_not_computed_text(const std::string& reason);

// A probability of improvement: "P(PPO > TRPO), averaged over tasks: 0.62 [0.59, 0.66]", or
// "... not computed (<reason>)" without one.
std::string improvement_text(const ImprovementPair& pair);

// --- Grid contrast ---

// The contrast section's heading: "<key> = <other level> against <baseline>", "the other level"
// when no contrast names it.
std::string grid_contrast_heading_text(const std::string& key,
                                       const std::optional<std::string>& other_level,
                                       const std::string& baseline);

// What the contrast table shows and how (`confidence` in (0, 1)).
std::string grid_contrast_intro_text(const std::string& baseline, double confidence);

// The contrast table's columns, the agents' column naming `baseline`.
std::vector<std::string> grid_contrast_columns_text(const std::string& baseline);

// The contrast row of a cell pair too small to compare: "fewer than 2 agents".
std::string grid_contrast_not_compared_text();

// --- Score definitions ---

// The line above the definitions (`confidence` in (0, 1); `paper`: the table has the paper's
// verdicts).
std::string score_definitions_intro_text(double confidence, bool paper);

// One score's definition: "final5: mean of the last 5 iterations' mean episode return".
std::string score_definition_line(stats::Score score);

// The score-definitions table's columns: `row_header`, "Task", one per score, "paper" if
// `paper`.
std::vector<std::string> score_definitions_columns_text(const std::string& row_header,
                                                        const std::vector<stats::Score>& scores,
                                                        bool paper);

// How many cells of each definition overlap the paper's: "CIs overlapping the paper's: final5
// 11/12; max 0/12.".
std::string score_definitions_counts_text(const std::vector<ScoreDefinition>& definitions);

}  // namespace codelevel::report
