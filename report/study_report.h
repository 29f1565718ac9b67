// Everything a report shows, computed once and rendered by table_render, html_report and
// figures (which only format it): per-cell summaries and provenance, the comparison of every cell
// with the paper's value, AAI/ACLI with CIs, the paper's claims checked against our data (holds /
// reversed / not resolved), the rliable aggregates, notes on where and why we differ, and the
// powered regression checks against the paper and a reference store.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/ablation_claims.h"
#include "report/ablation_factorial.h"
#include "report/ablation_panels.h"
#include "report/attribution_section.h"
#include "report/cell_provenance.h"
#include "report/cell_summary.h"
#include "report/claim_registry.h"
#include "report/contrast_family.h"
#include "report/explained_differences.h"
#include "report/foreign_standing.h"
#include "report/grid_contrast.h"
#include "report/learning_curves.h"
#include "report/metric_comparison.h"
#include "report/paper_comparison.h"
#include "report/published_comparison.h"
#include "report/registered_hypotheses.h"
#include "report/regression_check.h"
#include "report/report_declaration.h"
#include "report/report_note.h"
#include "report/score_definitions.h"
#include "report/score_spread.h"
#include "report/standing_agents.h"
#include "report/stored_results.h"
#include "report/study_aggregates.h"
#include "report/trust_region_claims.h"
#include "report/verdict.h"
#include "stats/aai_acli.h"
#include "stats/bootstrap.h"
#include "stats/paper_reference.h"
#include "stats/scores.h"

namespace codelevel::report {

// How the report computes its numbers and labels itself.
struct ReportOptions {
  stats::Score score = stats::Score::final5;  // per-agent score
  stats::BootstrapParams bootstrap;           // CI of every cell mean and metric
  std::string store_label;                    // how the store is named in the report
  std::string generator_version;              // codelevel version that wrote the report
  std::optional<double> tolerance;            // relative minimum effect for the checks; absent:
                                              // the study's [tolerance] relative
  const StudyResults* reference = nullptr;    // reference store's results to check against
  std::string reference_label;                // how the reference store is named
  FamilyWise family_wise = FamilyWise::holm;  // how each check's cells are tested together
  int max_curve_points = 100;                 // learning curves are thinned to about this many
                                              // points (iterations)
};

// One table row: an algorithm (and grid point), one summary index per env column.
struct TableRow {
  std::string label;         // printed row label, e.g. "PPO" or "PPO (policy_lr=1e-05)"
  std::string algo;          // algorithm id
  std::vector<int> columns;  // per env in study order: index into StudyReport::summaries
  std::vector<std::pair<std::string, std::string>> grid;  // the row's grid point (key, value),
                                                          // in the cell's order; empty if none
};

// A cell of the results table in table order: its row, its env column and its summary.
struct TableCell {
  const TableRow* row = nullptr;  // the row (owned by the StudyReport)
  std::size_t env = 0;            // index into the study's envs
  std::size_t summary = 0;        // index into StudyReport::summaries
};

// Why a claim has its verdict.
enum class ClaimReason {
  none,                   // no reason (a claim without the inputs it names)
  cis_disjoint,           // the CIs do not overlap, the claimed way
  cis_disjoint_reversed,  // the CIs do not overlap, the other way
  cis_overlap,            // the CIs overlap
  missing_cells,          // a cell has no mean (absent, or excluded)
  too_few_agents,         // a cell has a mean but fewer than 2 agents (no CI)
};

// A cell a claim needs but cannot use.
struct ClaimInput {
  std::string cell;        // "algo/env"
  bool excluded = false;   // missing: its cell is excluded (a diverged run)
  std::size_t agents = 0;  // too few: its agents with a score
};

// An estimate a claim compares: a value and its CI [score units or AAI/ACLI units].
struct ClaimEstimate {
  double value = 0.0;  // mean (or metric value)
  double lo = 0.0;     // CI lower end
  double hi = 0.0;     // CI upper end
};

// One claim checked on one env.
struct ClaimCheck {
  const ClaimSpec* spec = nullptr;  // the claim (registry entry)
  std::string env;                  // env id
  Resolution status = Resolution::not_resolved;
  ClaimReason reason = ClaimReason::none;
  // Resolved by the CIs: the claimed-higher and claimed-lower estimates (ci_above: algorithms
  // spec->a and spec->b; acli_above_aai: ACLI and AAI).
  ClaimEstimate higher, lower;
  std::optional<double> welch_p;       // ci_above: Welch t-test p value of the two cells
  double interval_confidence = 0.0;    // acli_above_aai: each interval's level, in (0, 1)
  double joint_confidence = 0.0;       // acli_above_aai: both hold together, in (0, 1)
  std::optional<double> paper_higher;  // acli_above_aai: the paper's printed ACLI
  std::optional<double> paper_lower;   // acli_above_aai: the paper's printed AAI
  std::vector<ClaimInput> missing;     // cells without a mean
  std::vector<ClaimInput> few;         // cells with a mean and no CI
};

// The training compute of a study's finished agents (runs.cpu_seconds and runs.seconds).
struct ComputeSpent {
  int runs = 0;                        // finished agents
  int runs_with_cpu = 0;               // of those, with a recorded CPU time
  double cpu_hours = 0.0;              // training thread CPU time of runs_with_cpu [core-hours]
  double wall_hours = 0.0;             // training wall time of all finished agents [h]
  double unmeasured_wall_hours = 0.0;  // wall time of the agents without a CPU time [h]
  int foreign_runs = 0;  // finished agents of another implementation (no training time of ours)
};

// The training compute of every finished agent of `results`.
ComputeSpent compute_spent(const StudyResults& results);

// A whole report.
struct StudyReport {
  const StudyResults* results = nullptr;  // the data (owned by the caller)
  ReportOptions options;                  // as built
  std::vector<CellSummary> summaries;     // one per results->cells entry, same order
  ReportDeclaration declaration;          // what the study reports (its [report], or the default)
  std::vector<std::optional<PaperComparison>> comparisons;   // per summary (absent: no paper cell)
  std::vector<std::optional<stats::PaperCell>> paper_cells;  // per summary: the paper's value
                                                             // (absent: not in the paper table)
  std::optional<stats::PaperTable> paper;                    // the paper table compared with
  std::vector<TableRow> rows;                                // table layout
  std::vector<CellProvenance> provenance;                    // per summary: its agents' origin
  std::vector<std::string> numerics_versions;                // of every finished agent, sorted
  std::vector<std::size_t> agents_per_estimate;              // distinct agent counts of CI cells
  ComputeSpent compute;                                      // of every finished agent
  std::vector<std::string> metric_names;  // declared "aai"/"acli", in order: the metric rows
  std::vector<MetricRow> metrics;         // per env, one row per metric_names entry
  // The metrics whose printed value lies outside our CI, decomposed into their cells.
  std::vector<MetricDifference> metric_differences;
  std::vector<ScoreDefinition> score_definitions;  // declared "scores": per definition
  std::vector<SpreadCell> spreads;      // declared "scores" and a paper: per cell with a paper CI
  std::vector<PublishedRow> published;  // declared "published": per source and cell it reports
  TrustRegionSummary trust_region;      // declared trust_region figure: the paper's Figure 2 claims
  std::vector<StandingCell> standing;   // declared "standing": per cell of its tasks
  std::vector<ClaimCheck> claims;       // the declared claims, per claim per env
  std::vector<HypothesisResult> hypotheses;    // the registered hypotheses, tested (declared order)
  std::vector<AblationPanels> ablations;       // per declared ablation figure, algorithm and env
  std::vector<AblationClaim> ablation_claims;  // paper Figure 1's registered claims (first
                                               // declared ablation figure), every task
  // Figure 1's factorial view (same figure), per task whose every cell has >= 2 agents.
  std::vector<AblationFactorial> ablation_factorials;
  std::vector<GridContrast> contrasts;            // declared [report] contrast: per algo and task
  std::vector<ContrastFamily> contrast_families;  // the contrast test's families, declared order
  std::vector<EnvCurves> learning_curves;  // per env, if declared and the table has <= 10 rows
  std::optional<AttributionAnalysis> attribution;  // effects of a study with a [design]
  std::vector<Note> notes;  // where the protocol or data differ from the paper's, in order
  int compared = 0;         // cells with data (a mean, or excluded) and a paper value
  int consistent = 0;       // of those, CIs overlap
  int higher = 0;           // of those, ours higher
  int lower = 0;            // of those, ours lower
  int unresolved = 0;       // of those, not resolved (fewer than 2 agents, or excluded)
  // The cells whose CI excludes the paper's and what their linked studies tested.
  ExplainedDifferences explained;
  bool reduced =
      false;  // the study is reduced, or was run with fewer agents/steps/cells than its file
  std::optional<double> tolerance;  // relative tolerance of the checks (--tolerance or study)
  StudyAggregates aggregates;       // rliable aggregates across tasks (if declared)
  std::optional<RegressionCheck> paper_check;      // against the paper (study with tolerance+paper)
  std::vector<CellSummary> reference_summaries;    // the reference store's cells, if given
  std::optional<RegressionCheck> reference_check;  // against the reference store, if given
  std::vector<ForeignStanding> foreign_standings;  // with a reference store: the rank of each
                                                   // agent of a foreign cell of < 2 agents
  std::vector<int> paper_check_cells;              // per summary: index into paper_check->cells
                                                   // of its cell's check (-1: none)

  // Every cell of the table with a summary, row by row and env by env within a row.
  std::vector<TableCell> table_cells() const;
  // The regression checks computed (paper, then reference store), for check_exit_status.
  std::vector<const RegressionCheck*> checks() const;
  // The metric row of `metric` on `env`, or nullptr.
  const MetricRow* metric(const std::string& metric, const std::string& env) const;
  // The paper check of summaries[summary]'s cell (paper_check_cells), or nullptr.
  const CellCheck* paper_check_of(std::size_t summary) const;
};

// Builds the report of `results` (which must outlive it, as must options.reference) as the
// study file declares it (results.file_study's [report], report/report_declaration.h). Loads the
// study's paper table from data_path("reference/paper/<paper_table>.toml") if the study names
// one. The paper check is computed when the study has a paper table and a tolerance (options or
// study); the reference check when options.reference is set and there is a tolerance.
StudyReport build_report(const StudyResults& results, const ReportOptions& options);

}  // namespace codelevel::report
