// What was tested about the cells of a paper table whose 95% CI excludes the paper's: for each such
// cell, the targeted studies that declare they explain it ([report] explains,
// report/explains_declaration.h) and, per cell of theirs, the mean [CI], the verdict against the
// paper's CI and a two-sided Welch t-test against the table's own cell with the smallest
// difference it detects with 80% power; then which candidates moved the score distinguishably,
// and, for those that did not, how large an effect their comparisons could have missed. The linked
// studies are found in the table's store (its registered studies) and in reference/studies/ (a
// study file no run of which is in the store is listed as not yet run). A registered study's
// declaration is its study file's (reference/studies/<name>.toml, as `codelevel report --study
// <name>` reads it), else the definition the store holds. A linked cell that shares runs (the same
// run ids) with the table's cell runs the table's own configuration: it is tested against the table
// cell's other agents only (independent samples) and never counts as a candidate's effect.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/cell_summary.h"
#include "report/document.h"
#include "report/explains_declaration.h"
#include "report/inert_switches.h"
#include "report/paper_comparison.h"
#include "report/report_note.h"
#include "report/score_definitions.h"
#include "report/stored_results.h"
#include "stats/bootstrap.h"
#include "stats/hypothesis_tests.h"
#include "stats/power.h"
#include "stats/scores.h"

namespace codelevel::report {

// The power at which a comparison's detectable difference is stated (dimensionless).
inline constexpr double kDetectionPower = 0.8;

// One cell of a linked study, against the paper's cell and the table's cell.
struct ExplainCell {
  CellSummary summary;                      // its agents (cell owned by ExplainStudy::results)
  std::optional<PaperComparison> vs_paper;  // against the paper's value of the table's cell
  std::size_t shared_runs = 0;              // its finished runs that are runs of the table's cell
  std::size_t baseline_agents = 0;  // table-cell agents tested against: all, or the unshared
  double baseline_mean = 0.0;       // their mean score, score units
  std::optional<stats::WelchResult> welch;  // vs those agents (absent: < 2 agents on a side)
  double diff = 0.0;                        // summary mean - baseline_mean, score units
  double rel_diff = 0.0;                    // diff / |baseline_mean|
  bool moved = false;  // welch p < alpha and no shared run: the candidate moved the score
  // Smallest true difference to those agents that the Welch test at alpha detects with 80%
  // power (stats::welch_power), score units; set with welch.
  double min_detectable = 0.0;
};

// One linked study and its cells.
struct ExplainStudy {
  ExplainsDeclaration declaration;              // what it explains and tests
  std::string name;                             // the study's name
  bool registered = false;                      // the store registers it (else: its file only)
  std::shared_ptr<const StudyResults> results;  // its runs (no runs: every cell empty)
  std::vector<ExplainCell> cells;               // every cell it defines, in study order
  // Why its cells cannot differ from the table's cell but in seeds (report/inert_switches.h):
  // their runs' configurations differ from the table cell's only in switches that cannot act on
  // either, so it is no test of its candidate. Absent otherwise.
  std::optional<std::string> seeds_only;
};

// One cell of the table whose CI excludes the paper's.
struct ExplainedDifference {
  CellSummary ours;                   // the table's cell
  PaperComparison vs_paper;           // its verdict (ours higher or lower) and difference
  std::vector<ExplainStudy> studies;  // the studies that explain it, by name
  std::vector<InertSwitch> inert;     // the switches that cannot act on its configuration
  double alpha = 0.05;                // Welch p below this moves the score
  // The same agents' verdict against the paper under the other score definitions (the report's
  // "scores" aggregate; empty if not declared), in score_definition_order().
  std::vector<std::pair<stats::Score, Verdict>> other_scores;
  // The Welch test of our agents against the paper's published mean and CI (the regression
  // check's; absent without one): it can separate the means while the two CIs still overlap.
  std::optional<stats::WelchPower> vs_paper_test;
  // That test's Holm-adjusted p over the regression check's family of `vs_paper_family` cells
  // (NaN, family 0, when the check tests each cell alone): it decides "separates them".
  double vs_paper_adjusted_p = std::numeric_limits<double>::quiet_NaN();
  int vs_paper_family = 0;
};

// Whether a verdict is a difference from the paper (ours higher or lower).
bool differs(Verdict v);

// Every differing cell of a table and every cell a study declares it explains, and notes on
// declarations naming a cell the table lacks.
struct ExplainedDifferences {
  std::vector<ExplainedDifference> cells;  // in the order of the table's summaries
  std::vector<Note> notes;                 // declarations it cannot read or match
};

// Fills each differing cell's other_scores from the report's score definitions (`definitions`,
// per cell as `summaries`), skipping the definition `score` the table uses.
void add_other_scores(ExplainedDifferences& explained, const std::vector<CellSummary>& summaries,
                      const std::vector<ScoreDefinition>& definitions, stats::Score score);

// The differing cells of `results` (`summaries` and `comparisons` as build_report computes them)
// and what their linked studies tested, scored with `score` and CIs from `params`; Welch p <
// `alpha` counts as moving the score. Reads results.store_path and reference/studies/.
ExplainedDifferences explain_differences(
    const StudyResults& results, const std::vector<CellSummary>& summaries,
    const std::vector<std::optional<PaperComparison>>& comparisons, stats::Score score,
    const stats::BootstrapParams& params, double alpha);

// A candidate that cannot act on a differing cell's configuration.
struct InertCandidate {
  std::string candidate;  // the candidate's name
  std::string study;      // its study that compares seeds only ("": no study, an inert switch)
  std::string why;        // ExplainStudy::seeds_only, or inert_reason_text of the switch
};

// What the candidates of a differing cell did, as explained_conclusion (report/vocabulary.h)
// words it. Candidates are named by ExplainsDeclaration::candidate, in study order.
struct ExplainedConclusion {
  std::string cell;                     // the table's cell
  std::vector<std::string> toward;      // moved the score toward the paper's value
  std::vector<std::string> away;        // moved it away
  std::vector<std::string> still;       // tested without moving it
  std::vector<std::string> not_run;     // no finished run yet
  std::vector<std::string> untestable;  // ran, but fewer than 2 agents or the table's config
  std::vector<InertCandidate> inert;    // cannot act on the cell's configuration
  // Smallest and largest 80%-power detectable difference over the comparisons of `still`,
  // score units (INFINITY and 0 without any).
  double detect_lo = std::numeric_limits<double>::infinity();
  double detect_hi = 0.0;
  double detection_power = 0.0;  // the power those differences are detected with (0.8)
  // Whether none of `still` is powered for the difference to the paper (detect_lo > |diff|).
  bool underpowered = false;
  // Pooled sd of the table's cell and the cells of `still`, score units (NaN unless
  // underpowered).
  double pooled_sd = std::numeric_limits<double>::quiet_NaN();
  std::size_t table_agents = 0;  // agents of the table's cell
  // Agents a candidate arm needs against the table's cell at pooled_sd (0: no number would;
  // -1: not computed: not underpowered, or fewer than 2 table agents).
  int agents_needed = -1;
  int equal_arms = 0;  // with agents_needed 0: agents each of two equal arms need (0: none would)
  bool holm = false;   // the Welch test against the paper is Holm-adjusted over its family
  // That test (Holm-adjusted when holm) separates ours from the paper's mean at alpha.
  bool separated = false;
};

// The candidates of `d` grouped by what their studies found, with the detectable differences of
// those without effect and, when none is powered for the difference to the paper, the pooled sd
// and the agents a candidate would need. A study that compares seeds only counts as no test; an
// inert switch without a study is named only if it is a paper candidate
// (InertSwitch::paper_candidate).
ExplainedConclusion conclude_explained(const ExplainedDifference& d);

}  // namespace codelevel::report
