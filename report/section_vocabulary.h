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
#include <string_view>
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
  ablation_claims,    // Figure 1's registered claims
  figures,            // the figures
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

// A cell's mean training CPU time [s] over its `measured` agents with one, "(k of n agents)"
// when fewer than its `agents` finished ones were measured; "-" for none.
std::string mean_cpu_time_text(std::optional<double> mean_cpu_seconds, std::size_t measured,
                               std::size_t agents);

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

// A task of a grid none of whose `cells` has runs: "ppo/Humanoid-v2: all 64 cells, no runs in the
// store".
std::string untrained_task_text(const std::string& algo, const std::string& env, int cells);

// Cells of several algorithms at one env and grid point (`point`, "Hopper-v2/key=value"), none
// with runs: "Hopper-v2/key=value, no runs in the store: ppo, ppo-m".
std::string never_run_cells_text(const std::string& point, const std::vector<std::string>& algos);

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
// threshold in normalised-score units, `confidence` in (0, 1)): a lead, then one line per column.
std::vector<std::string> aggregates_method_text(double gamma, double confidence, int resamples);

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

// What the contrast table shows and how (`confidence` in (0, 1)): a lead sentence, then one
// line per statistic (mean, spread, upper tail, detectable). A tail interval from an other arm of
// fewer than `tail_min_agents` agents, or a baseline of fewer than `tail_baseline_min_agents`, is
// marked below its level, where it covered `tail_coverage_low`-`tail_coverage_high` in simulation.
std::vector<std::string> grid_contrast_intro_text(const std::string& baseline, double confidence,
                                                  int tail_min_agents, int tail_baseline_min_agents,
                                                  double tail_coverage_low,
                                                  double tail_coverage_high);

// The contrast table's columns, the agents' column naming `baseline`.
std::vector<std::string> grid_contrast_columns_text(const std::string& baseline);

// The lines under the contrast table naming the cell pairs too small to compare (fewer than 2
// agents on a side): a lead "Not compared (fewer than 2 agents on a side; agents true / other):",
// then one line per task in order of first appearance, "Walker2d-v2: PPO, TRPO (80 / 0 each)."
// (none for no cell).
std::vector<std::string> grid_contrast_not_compared_text(
    const std::string& baseline, const std::vector<const GridContrast*>& cells);

// The mark of an interval measured below its level: "below its level".
std::string grid_contrast_below_level_text();

// The paragraph above the registered verdicts: the family (`registered` when and where, `tests`
// tests, Holm at `alpha`) and how many are `tested` and `differ` so far.
std::string contrast_test_intro_text(const std::string& registered, int tests, double alpha,
                                     int tested, int differ);

// The legend under the registered verdicts and families: a lead, then one line per test (the
// mean's `permutations`; the families' four-arm Welch at `family_confidence` if any family), the
// agents tested, what "detectable" means and the verdicts' words.
std::vector<std::string> contrast_tests_legend_text(int permutations,
                                                    std::optional<double> family_confidence);

// How verdicts name the other level: `label` if given, else "at <key> = <other level>".
std::string contrast_test_other_label_text(const std::string& label, const std::string& key,
                                           const std::optional<std::string>& other_level);

// One tested cell's registered verdicts, in sentences: "<algo> / <env>, replicates a-b against
// the baseline's 0-c." then each statistic's verdict ("differs", its direction `other_label`, or
// "not shown" with the detectable difference) with its p and Holm-adjusted p; whether the mean is
// separable from the spread; the later agents shown, not tested. `r.tested` must hold.
std::string contrast_test_verdict_text(const std::string& algo, const std::string& env,
                                       const RegisteredContrast& r, const std::string& other_label);

// The untested cells of one task (each `registered` set, not tested) in one line: "<env>, not
// tested yet: PPO 6, TRPO 5 of the 16 registered agents <other_label>. Registered: replicates 0-15
// against the baseline's 0-36; TRPO's replicates 8-23. Each enters the family with p = 1.", the
// cells that differ from the task's most common replicates named, and the agents shown, not
// tested.
std::string contrast_test_untested_text(const std::string& env,
                                        const std::vector<const GridContrast*>& cells,
                                        const std::string& other_label);

// The paragraph above a registered family of contrasts of contrasts (report/contrast_family.h):
// its label, task, tests and level, and the estimate, `other_label` minus at the baseline.
std::string contrast_family_intro_text(const ContrastFamily& family,
                                       const std::string& other_label);

// One test of a family: "PPO - PPO-M: +120 [-500, +740] <other_label> minus the baseline. p
// 0.7, Holm-adjusted p 1. Not shown; detectable 910." or "... Differs: the contrast is larger
// <other_label>.", or "not tested (<other_label>: PPO 0 of 16 agents, ...)" with p = 1 and the
// planned detectable difference.
std::string contrast_family_test_text(const FamilyTest& test, const std::string& other_label);

// --- Score definitions ---

// The line above the definitions (`confidence` in (0, 1); `paper`: the table has the paper's
// verdicts).
std::string score_definitions_intro_text(double confidence, bool paper);

// One score's definition: "final5: mean of the last 5 iterations' mean episode return".
std::string score_definition_line(stats::Score score);

// The score-definitions table's columns: `head` (the row's columns, report/row_head.h), "Task",
// one per score, "paper" if `paper`.
std::vector<std::string> score_definitions_columns_text(const std::vector<std::string>& head,
                                                        const std::vector<stats::Score>& scores,
                                                        bool paper);

// How many cells of each definition overlap the paper's: "CIs overlapping the paper's: final5
// 11/12; max 0/12.".
std::string score_definitions_counts_text(const std::vector<ScoreDefinition>& definitions);

// --- Other implementations' published numbers ---

// What the published table shows and why it is no test, a lead and one line per rule
// (`confidence` in (0, 1)).
std::vector<std::string> published_intro_text(double confidence);

// The published table's columns.
std::vector<std::string> published_columns_text();

// Where a published mean lies against our CI ("in our CI", "above our CI", ...).
std::string published_place_text(PublishedPlace place);

// A source's protocol: "v2 tasks, 5 seeds, 1000000 env steps".
std::string published_protocol_text(const std::string& env_version, int seeds, std::int64_t steps);

// A source's metric beside ours: "<metric> (ours: final5)".
std::string published_metric_text(const std::string& metric, stats::Score ours);

// The published means against our CIs: "... 3 of 5 in our CI, 1 above, 1 below.".
std::string published_counts_text(int inside, std::size_t rows, int above, int below);

// The line above the sources' citations: "Sources:".
std::string published_sources_text();

// --- Standing still ---

// One task's standing bound: its env and the reward per step below which an episode stands.
struct StandingBound {
  std::string env;                   // env id
  double max_reward_per_step = 0.0;  // the bound, reward units per env step
};

// What standing means and what the table shows: the bounds per task, the window
// (kStandingWindow iterations) and spell (kMinStandingSpell iterations), the score, and with
// `paper_agents` (none without a paper) the paper's column: a lead, then one line per column.
std::vector<std::string> standing_intro_text(const std::vector<StandingBound>& bounds,
                                             stats::Score score, std::optional<int> paper_agents);

// The standing table's columns (`confidence` in (0, 1)).
std::vector<std::string> standing_columns_text(double confidence);

// --- Trust regions ---

// What the trust-region table measures (`confidence` in (0, 1); `method` the KL thirds' bootstrap
// CI method): a lead with what its cells show, then one line per measure.
std::vector<std::string> trust_region_intro_text(double confidence, stats::CiMethod method);

// How the paper's trust-region claims are decided, one paragraph.
std::string trust_region_claims_rule_text();

// The trust-region table's columns.
const std::vector<std::string>& trust_region_columns_text();

// The ratio share's cell: "<share> (1 + eps = 1.2)".
std::string ratio_share_text(const std::string& share, double ratio_bound);

// The KL share's cell: "<share> (delta = 0.01)", or "- (no TRPO cell)" without a bound (NaN).
std::string kl_share_text(const std::string& share, double kl_bound);

// The opening of a claim's line: "<claim> on <env>: ".
std::string claim_on_env_text(const std::string& claim, const std::string& env);

// --- Spread between agents ---

// The verdict of our sd against the paper's bound ("above", "below", "bound in our CI", "not
// resolved").
std::string spread_verdict_text(Verdict verdict);

// How the spread table reads, a lead sentence then one line per verdict and one on the CI:
// `paper_agents` the paper's agents per estimate as it states them, `paper_confidence` and
// `confidence` in (0, 1), `agents` the paper's lower bound on agents and `score` the report's
// score.
std::vector<std::string> score_spread_intro_text(const std::string& paper_agents,
                                                 double paper_confidence, int agents,
                                                 double confidence, stats::Score score);

// The spread table's columns: `head` (the row's columns, report/row_head.h), "Task", the paper's
// sd bound, one per score, the paper's agents at our sd.
std::vector<std::string> score_spread_columns_text(const std::vector<std::string>& head,
                                                   const std::vector<stats::Score>& scores,
                                                   stats::Score score);

// One estimate's cell: "884 [805, 995] (n=80), above", with "; kurtosis 20.9: CI below its level"
// when `heavy_tailed`.
std::string spread_estimate_text(const SpreadEstimate& estimate, bool heavy_tailed);

// One score definition's count of resolved cells above and below the paper's bound.
struct SpreadCount {
  stats::Score score = stats::Score::final5;  // the definition
  int above = 0;                              // cells whose CI lies above the bound
  int below = 0;                              // cells whose CI lies below it
  int resolved = 0;                           // cells with a verdict
};

// The agents the paper's CIs would need at our spread, over cells.
struct AgentsNeeded {
  double lo = 0.0;      // fewest, agents
  double hi = 0.0;      // most, agents
  double median = 0.0;  // median, agents
  std::string stated;   // the paper's stated agents per estimate (">= 80")
};

// The counts paragraph: "Our per-agent sd against the lower bound of the paper's: final5 above in
// 7/12 cells, below in 0; ... At our final5 sd the paper's CIs would come from 53 to 287 agents
// (median 145) against its stated >= 80."
std::string score_spread_counts_text(const std::vector<SpreadCount>& counts, stats::Score score,
                                     const std::optional<AgentsNeeded>& needed);

// What "CI below its level" means, with the kurtosis threshold and the coverage measured there.
std::string spread_heavy_tail_text(double kurtosis, double coverage_low, double coverage_high);

// --- Figure 1's registered claims ---

// What the claims compare: the paragraph above them.
std::string ablation_claims_intro_text();

// How the claims are tested, a lead and one line per rule: the test, its family of `claims` at
// `alpha`, the interval.
std::vector<std::string> ablation_claims_legend_text(std::size_t claims, double alpha);

// One claim: "<toggle> on <env>: <verdict, strong>. <numbers>. The best combination has ...";
// an untested one as ablation_untested_claims_text of it alone.
doc::Text ablation_claim_text(const AblationClaim& claim);

// The untested claims of one task (non-empty, same env and cell counts) in one line: "<toggle>,
// <toggle> on <env>: <not tested, strong>. k of n cells have 2 agents.".
doc::Text ablation_untested_claims_text(const std::vector<const AblationClaim*>& claims);

// --- Figures ---

// How to redraw figure `id` by hand from the .dat and .gp kept beside it.
doc::Text figure_sources_text(const std::string& id);

// --- Figure 1, factorial view ---

// The factorial view's heading: "Figure 1, factorial view (exploratory, not registered)".
std::string ablation_factorial_heading_text();

// What the factorial view shows and how far to trust it (`confidence` in (0, 1); the measured
// coverage of its intervals over every kind and agent count, `coverage_low` to `coverage_high`,
// simulated from the shipped cells at `coverage_agents` agents): a lead, then one line per term.
std::vector<std::string> ablation_factorial_intro_text(double confidence, double coverage_low,
                                                       double coverage_high, int coverage_agents);

// One task's line above its table: "Walker2d-v2: 64 cells, 178 agents; within-cell sd 412
// (df 114).".
std::string ablation_factorial_task_text(const AblationFactorial& factorial);

// The factorial table's columns: the optimization, its main effect, then one per toggle.
std::vector<std::string> ablation_factorial_columns_text(const std::vector<AblationToggle>& toggles,
                                                         double confidence);

// An estimate with its interval: "+66 [-264, +396]".
std::string factorial_estimate_text(const FactorialEstimate& estimate);

// The two simple effects in one cell: "<at on> / <at off>".
std::string simple_effects_text(const SimpleEffects& simple);

// The line above a task's interactions: how many of `pairs` exclude 0 (`confidence` in (0, 1)).
std::string factorial_interactions_intro_text(double confidence, std::size_t excluding,
                                              std::size_t pairs);

// One interaction: "value_clipping x reward_scaling: +3487 [+2987, +3987]".
std::string factorial_interaction_text(const std::string& a, const std::string& b,
                                       const FactorialEstimate& estimate);

// --- The front matter and the results table ---

// The report's title: "codelevel report: <study>", with " (reduced protocol)" if `reduced`.
std::string report_title_text(const std::string& study, bool reduced);

// The warning of a reduced protocol, one line.
std::string reduced_protocol_text();

// The label line of the numbers: "Numbers: <label>.".
std::string numbers_label_text(const std::string& label);

// The study line: "Study: 80 agents per cell requested, 999424 env steps per agent; definition as
// run, from the store." (`source` the study file when not from the store).
std::string study_label_text(int agents, std::int64_t steps, bool from_store,
                             const std::string& source);

// The store line: "Store: <label>; runs of numerics version(s) <versions>; report by codelevel
// <generator>.".
std::string store_label_text(const std::string& store, const std::string& versions,
                             const std::string& generator);

// The compute line: "Compute: <compute>.".
std::string compute_label_text(const std::string& compute);

// The paper line: "Paper: <source>; >= 80 agents per estimate, 1000-sample bootstrap, 95% CIs."
// (`confidence` in (0, 1)).
std::string paper_label_text(const std::string& source, const std::string& agents,
                             int bootstrap_resamples, double confidence);

// The results table's column of the paper's cell: "paper".
std::string paper_column_text();

// The results table's column of the verdict against it: "vs paper".
std::string vs_paper_column_text();

// A metric of ours that cannot be computed: "missing".
std::string missing_metric_text();

// The row of the paper's baselines PPO: "PPO (baselines, paper only)".
std::string baselines_row_text();

// --- Registered hypotheses ---

// What a registered hypothesis is, the paragraph above the list of how they are tested.
std::string hypotheses_lead_text();

// How a cell is tested (`paper_confidence` the level of the paper's CIs, in (0, 1)).
std::string hypotheses_per_cell_text(double paper_confidence);

// How a hypothesis of several cells is tested by default (intersection-union).
std::string hypotheses_intersection_union_text();

// The nested exception: a hypothesis registered with Stouffer's combination.
std::string hypotheses_stouffer_exception_text();

// How a hypothesis of several cells is tested when every such one declares Stouffer's.
std::string hypotheses_stouffer_text();

// How a hypothesis about the difference of two cells is tested.
std::string hypotheses_difference_text();

// The level of the study's hypotheses: "level 0.05" for one level, "each at its registered
// level" for several (`level` none).
std::string hypotheses_level_text(std::optional<double> level);

// The one-hypothesis family line: "The study registers one hypothesis (level 0.05).".
std::string hypotheses_single_text(const std::string& level);

// That a study's hypotheses are one Holm family.
std::string hypotheses_family_text();

// The exception to one family: a declared family of its own, registered in time.
std::string hypotheses_family_exception_text();

// That a declaration failing the exception is not honoured.
std::string hypotheses_not_honoured_text();

// The study's families: "Here the 4 registered hypotheses are one family (Holm, level 0.05)." or
// "... form 2 families, each Holm-adjusted on its own (...)".
std::string hypotheses_families_text(std::size_t hypotheses, std::size_t families,
                                     const std::string& level);

// That each level is the registered one.
std::string hypotheses_level_rule_text();

// What each cell shows and which agents enter the test.
std::string hypotheses_cells_shown_text();

// The held-out replicates [from, to): "agent 4" or "agents 4-7".
std::string replicates_text(int from, int to);

// What a hypothesis tests: "Tested: ours above the paper's mean, score final5, on the held-out
// agents 4-7 of each cell." (`contrast` the difference's label, "" for a cells test).
std::string hypothesis_tested_text(const std::string& contrast, bool above, stats::Score score,
                                   int held_out_from, int held_out_agents);

// "Registered <when>.".
std::string hypothesis_registered_text(const std::string& registered);

// "Family <name>.".
std::string hypothesis_family_text(const std::string& family);

// "Declared family <name>, not honoured.".
std::string hypothesis_family_not_honoured_text(const std::string& family);

// A hypothesis table's columns, its CI at 1 - `alpha`.
std::vector<std::string> hypothesis_columns_text(double alpha);

// The contrast's row label: "<label> (the test)".
std::string hypothesis_contrast_row_text(const std::string& label);

// A contrast's group cell: "+120 (n=4 and 4), +3.0%" from the texts of its value and relative
// difference.
std::string contrast_group_text(const std::string& value, int n_a, int n_b,
                                const std::string& relative);

// The Holm line after the status: ": Holm-adjusted p = 0.56 (family of 4, >= 0.05)."
// (`family` hypotheses in the family).
std::string hypothesis_holm_text(double adjusted_p, int family, bool confirmed, double alpha);

// The test's evidence: Welch of the contrast `contrast` (none: a cells test), one cell's p,
// Stouffer's Z or the intersection-union p.
std::string hypothesis_evidence_text(const std::optional<std::string>& contrast,
                                     const HypothesisEvidence& evidence);

// The pattern's relative differences to the paper (fractions), "" if neither: "The difference
// relative to the paper's: +5.0% among the agents that suggested it, +1.0% among the held-out
// agents." (`contrast` true), "Mean relative difference to the paper: ..." otherwise.
std::string hypothesis_pattern_text(bool contrast, std::optional<double> suggested,
                                    std::optional<double> held_out);

// --- Attribution: fractional-factorial effects ---

// What the low and high levels of a known factor mean, from its number in the paper's list and
// its meaning in the switch catalog ("" for a key without a description).
std::string factor_levels_text(const std::string& key, int paper_number, std::string_view meaning);

// An effect's distinguishability: "yes (also simultaneously)", "yes" or "no".
std::string effect_verdict_text(bool distinguishable, bool simultaneous);

// How the effects' CIs were made (`lead` opens its first sentence), then the standard error and
// margin, then the simultaneous margin, as printed: a lead and two list lines.
std::vector<std::string> effects_method_text(const stats::FactorialEffects& effects,
                                             const std::string& lead,
                                             const std::string& standard_error,
                                             const std::string& margin,
                                             const std::string& simultaneous_margin);

// The Lenth check of pooled higher-order contrasts: `contrasts` in all, Lenth's error as printed
// and its ratio to the pooled one.
std::string lenth_check_text(std::size_t contrasts, const std::string& lenth, double ratio);

// The factors table's columns.
std::vector<std::string> factors_columns_text();

// The main-effects table's columns.
std::vector<std::string> main_effects_columns_text();

// The effects table's columns.
std::vector<std::string> effects_columns_text();

// The interaction-means table's columns.
std::vector<std::string> interaction_means_columns_text();

// The clip-halves table's columns, the halves named by their levels ("clip_eps = 0.2").
std::vector<std::string> clip_halves_columns_text(const std::string& on, const std::string& off,
                                                  const std::string& clip_key);

// The design matrix's first column: "run".
std::string matrix_run_column_text();

// The mark of the clip factor in a table: " (PPO's ratio clip)".
std::string ratio_clip_mark_text();

// The clip's main effect and rank, its numbers as printed; `larger` the optimizations with a
// larger one ("" for none).
std::string clip_effect_text(const std::string& low, const std::string& high,
                             const std::string& estimate, const std::string& lo,
                             const std::string& hi, bool distinguishable, int rank,
                             std::size_t factors, const std::string& larger);

// The lead of the effects beyond the simultaneous margin (`effects` CIs at `confidence`).
std::string simultaneous_lead_text(std::size_t effects, double confidence);

// The lead of the effects distinguishable but not beyond the simultaneous margin.
std::string not_simultaneous_lead_text();

// Appended to an empty list's lead: " none.".
std::string none_suffix_text();

// That no effect is distinguishable from zero, of `effects`.
std::string no_effect_distinguishable_text(std::size_t effects);

// The lead of the distinguishable effects.
std::string distinguishable_lead_text();

// How many of `effects` null effects would be distinguishable by chance at `confidence`.
std::string chance_distinguishable_text(double confidence, std::size_t effects);

// The design's summary line (`generators` "" for a full factorial, `last_base` the last base
// factor's letter).
std::string design_summary_text(int factors, int added, int runs, const std::string& resolution,
                                bool from_table, const std::string& generators, char last_base);

// The defining relation with its word-length pattern: " Defining relation: I = ABCE (word-length
// pattern A4 = 1).".
std::string defining_relation_text(const std::string& words, const std::string& pattern);

// That there are no aliases up to two-factor interactions.
std::string no_aliases_text();

// The lead of the alias chains.
std::string aliases_lead_text();

// The line after the alias chains.
std::string aliases_rest_text();

// The lead of the failed points among the missing ones.
std::string failed_points_text(std::size_t failed);

// What to do about failed points.
std::string second_agent_text();

// The last item of a cut list: "and 3 more".
std::string more_items_text(std::size_t more);

// Why effects are not computed: `missing` of `runs` design points without a score.
std::string effects_not_computed_text(int missing, int runs);

// A point's agents that finished without an episode: "2 finished without an episode".
std::string finished_without_episode_text(int agents);

// The halves of the design at each level of the clip: their size, design and defining relation
// (`words` "I" for full factorials).
std::string clip_halves_design_text(int runs, const std::string& on, int factors, int added,
                                    const std::string& resolution, const std::string& off,
                                    const std::string& words);

// How the halves' main effects are read (`clear`: resolution IV or more).
std::string clip_halves_reading_text(bool clear);

// The lead of a half's distinguishable main effects: "With clip_eps = 0.2, the factors ...:".
std::string clip_half_lead_text(const std::string& level);

// Appended when a half has none: " none (every CI contains 0).".
std::string clip_half_none_text();

// The points of an interaction-means row: "16 (4 per cell), clip_eps = 0.2" (`where` "" or ",
// <level>").
std::string interaction_points_text(int points, int per_cell, const std::string& where);

// How the interaction-means table reads, a lead and one line per term; with a clip factor
// (`clip_key` non-empty) the second row's meaning.
std::vector<std::string> interaction_means_text(const std::string& clip_key,
                                                const std::string& clip_high);

// What an effect is, for `score`.
std::string attribution_intro_text(stats::Score score);

// A task's heading: "<algorithm> on <env>".
std::string attribution_task_heading_text(const std::string& algo, const std::string& env);

// The lead of the main-effects table.
std::string main_effects_lead_text();

// The lead of the effects table.
std::string all_effects_lead_text();

// The opening of a half's method: "In the <level> half, ".
std::string half_method_lead_text(const std::string& level);

// The figures line: its lead, the two links' words and its end.
std::string figures_lead_text();
// The half-normal plot's link words.
std::string halfnormal_link_text();
// The Pareto chart's link words.
std::string pareto_link_text();
// The figures line's end.
std::string figures_end_text();

// The design matrix's summary line.
std::string design_matrix_summary_text();

// That a factor cannot act at another's level: "With X = low, Y cannot act. So "Y only" runs the
// configuration of "both off" (at other design points).".
std::string inert_pair_text(const std::string& off_key, const std::string& off_low,
                            const std::string& on_key);

// One interaction sharing a column with the clip on: "u × v (its effect over these points +5)",
// after " and " unless `first`.
std::string clip_on_alias_text(bool first, const std::string& u, const std::string& v,
                               const std::string& effect);

// That the two groups differ by noise only: " Their difference, +3, is the noise and imbalance of
// these means.".
std::string inert_noise_text(const std::string& difference);

// That the groups differ in the levels of the interactions `aliases` shares a column with.
std::string inert_shared_column_text(const std::string& clip_key, const std::string& clip_high,
                                     const std::string& aliases, const std::string& difference,
                                     const std::string& on_key);

// What the difference of an interaction and an inert factor's main effect is.
enum class InertDifference {
  zero,           // not distinguishable from zero
  longer,         // the longer interactions their columns hold
  contradiction,  // shared with nothing: the scores contradict the inert rule
};

// An interaction an inert switch fixes, its numbers as printed.
struct InertInteraction {
  std::string interaction;    // the pair's effect name ("x × y")
  std::string letters;        // its letters
  std::string interval;       // its estimate [lo, hi]
  std::string inert_key;      // the factor that cannot act (y)
  std::string main_letters;   // y's letter
  std::string main_interval;  // y's main effect [lo, hi]
  std::string low_key;        // the factor at whose low level y cannot act (x)
  std::string low_level;      // x's low level
  std::string high_level;     // x's high level
  std::string difference;     // the estimates' difference
  std::string lo, hi;         // its interval
  InertDifference reading = InertDifference::zero;  // what the difference is
  std::string longer;  // longer: the interaction's three-factor aliases ("" none)
};

// The list item of an interaction an inert switch fixes.
std::string inert_interaction_text(const InertInteraction& i);

// The lead of those items: "Interactions an inert switch fixes:".
std::string inert_interactions_lead_text();

// A pair's mean scores with the clip on: "x × y (+e [lo, hi] in the full design): mean score a
// with both off, b with y only, c with x only, d with both.".
std::string clip_on_means_text(const std::string& interaction, const std::string& interval,
                               const std::string& both_off, const std::string& y_only,
                               const std::string& y, const std::string& x_only,
                               const std::string& x, const std::string& both);

// The lead of those items: "Interactions with clip_eps = 0.2:".
std::string clip_on_interactions_lead_text(const std::string& clip_key,
                                           const std::string& clip_high);

}  // namespace codelevel::report
