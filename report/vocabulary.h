// The report's English: the one place where the words of its notes, claim reasons and details,
// agreement lines and labels are written. The analysis (build_report and its parts) computes
// typed values; the section builders turn them into text with these functions. The other half
// of the vocabulary, the words of the sections themselves (headings, introductions, columns, list
// lines), is report/section_vocabulary.h.
#pragma once

#include <optional>
#include <string>

#include "report/document.h"
#include "report/inert_switches.h"
#include "report/metric_comparison.h"
#include "report/registered_hypotheses.h"
#include "report/report_note.h"
#include "report/study_report.h"
#include "report/trust_region_claims.h"

namespace codelevel::report {

// One note as one or more sentences, ending in a full stop.
std::string note_text(const Note& note);

// Why a claim has its verdict ("CIs disjoint", "missing cells", ...; "" for ClaimReason::none).
std::string claim_reason_text(ClaimReason reason);

// The numbers behind a claim's verdict, or the cells it lacks ("PPO 1 [0, 2] vs ...").
std::string claim_detail_text(const ClaimCheck& claim);

// The verdict's text ("CIs overlap", "ours higher", "ours lower", "not resolved").
std::string verdict_text(Verdict v);

// The verdict with its reason and the difference: "ours higher, +358 (+12.8%)", "not resolved
// (fewer than 2 agents), +287 (+11.4%)".
std::string comparison_text(const PaperComparison& c);

// The paper's printed cell: "mean [lo, hi]", or "mean" where it prints no CI.
std::string paper_cell_text(const stats::PaperCell& paper);

// A printed AAI/ACLI value ("-" if none), with the value recomputed from the paper's own means
// when the printed one disagrees with them: "421 (recomputed 423)".
std::string paper_metric_text(std::optional<double> printed, bool misprinted,
                              std::optional<double> recomputed);

// "0.98 [0.95, 1.00]" in `format` (a fmt spec such as "{:.2f}"), the value alone without a CI,
// "-" without agents.
std::string agent_mean_text(const AgentMean& mean, const char* format = "{:.2f}");

// A trust-region claim as printed ("PPO, PPO-M and TRPO keep no ratio trust region (...)").
std::string trust_region_claim_text(const TrustRegionClaimId& claim);

// The numbers behind a trust-region claim's verdict.
std::string trust_region_detail_text(const TrustRegionClaim& claim);

// Why a hypothesis is pending, not comparable or not testable, one clause without a full stop
// ("waiting for held-out agents (replicates 4-7): ppo/Hopper-v2 has 1 of 4"; "" for none).
std::string hypothesis_reason_text(const HypothesisResult& hypothesis);

// Why a hypothesis's declared family is not honoured, one sentence ("" if it is).
std::string family_note_text(const FamilyNote& note);

// The table's "vs paper" text of a metric: "consistent with the paper's, -140 (-57.9%)", "ours
// lower, -418 (-75.0%)"; the difference alone, or "-", when ours or the printed value is missing.
std::string metric_comparison_text(const MetricRow& m);

// "ACLI/Walker2d-v2: ours 139 [38, 442], paper 557 (printed without a CI): ours lower, -418
// (-75.0%)".
std::string metric_difference_text(const MetricDifference& d);

// The metric's definition with both contrasts, ours and the paper's: "ACLI = max{|PPO - PPO-M|,
// |TRPO+ - TRPO|}: ours max{139, 63}, the paper's max{557, 423} (from its printed means)".
std::string metric_contrasts_text(const MetricDifference& d);

// One cell of the contrast: "PPO: ours 3086 [2847, 3339] (n=48), paper 3292 [3157, 3426]: CIs
// overlap, -206 (-6.3%); enters PPO - PPO-M with +".
std::string contrast_part_text(const ContrastPart& p, const MetricDifference& d);

// The Welch test of the contrast: "PPO - PPO-M: ours +139, the paper's +557: -418 [-806, -30]
// (95% CI), Welch t-test p = 0.035 (the paper's standard errors from its CIs and 80 agents)".
std::string contrast_test_text(const MetricDifference& d, const stats::PaperTable& paper);

// The computed verdict, a short strong line naming the cells the difference comes from and their
// verdicts ("ACLI/E: comes from PPO (-8, ours lower) and PPO-M (-1, ours lower)."), with nested
// items: the arithmetic of the contrast, that neither cell's CI excludes the paper's (if so), that
// ours attains its value at the other contrast (if so), and whether our contrast differs from the
// paper's once its own uncertainty is counted, with the Bonferroni bound over the `compared`
// metrics (min(1, p x compared), valid whichever of them are tested).
doc::ListItem metric_difference_conclusion(const MetricDifference& d, int compared);

// The paragraph above the metrics' decompositions: which are decomposed.
std::string metric_differences_lead(double alpha);

// How the decompositions read, under them: a lead and one line per term.
std::vector<std::string> metric_differences_method(double alpha);

// The one-line agreement summary ("11/12 cells consistent with the paper ...").
std::string summary_line(const StudyReport& report);

// The metrics' agreement line ("AAI/ACLI: 5/6 consistent with the paper's at 95% ...") and one line
// per rule of its test; none without a metric compared with a printed value.
std::vector<std::string> metrics_lines(const StudyReport& report);

// The score / CI label every number carries ("score final5 (mean of the last 5 iterations' ...)
// per agent; each cell: mean over agents [95% percentile bootstrap CI, ...]").
std::string number_label(const StudyReport& report);

// One line of what `compute` spent ("96 finished agents; training CPU time 1.07 core-hours ...").
std::string compute_text(const ComputeSpent& compute);

// The header of the table's first column: "Step" for a study of plain algorithms, "Cell" for one
// with a grid or a design.
std::string row_header_label(const Study& study);

// The results table's first column when the grid keys have columns of their own: "Step".
std::string algorithm_column_label();

// The question a check against a reference store answers, as its output states it.
inline constexpr const char* kCheckQuestion =
    "is any cell, or are all cells together, shifted by more than the tolerance? (consistent "
    "needs 80% power against every cell shifted by the tolerance)";

// A check outcome's text ("consistent", "REGRESSION", "INCONCLUSIVE").
std::string check_outcome_text(CheckOutcome o);

// What a check compares with: "the paper (<source>)" or "reference store <label>".
std::string check_reference_text(const RegressionCheck& check);

// The reference as the per-cell lines name it: "paper" or "reference".
std::string check_reference_short_text(const RegressionCheck& check);

// Why a cell of `check` has its outcome, one phrase ("fewer than 2 agents with a score (1)",
// "not comparable: budget 204800 env steps per agent, the paper's 1000000", ...).
std::string check_reason_text(const RegressionCheck& check, const CheckWhy& why);

// Why a check's cells together have their outcome, one phrase ("underpowered: these agents cannot
// detect every cell shifted by the tolerance with 80% power").
std::string omnibus_reason_text(const OmnibusCheck& omnibus);

// A protocol difference of `check`: "budget 204800 env steps per agent, the reference's 102400".
std::string protocol_difference_text(const RegressionCheck& check, const ProtocolDifference& d);

// A protocol note of `check`: "task set: the reference also runs Humanoid-v2", ...
std::string protocol_note_text(const RegressionCheck& check, const ProtocolNote& note);

// The computed verdict of a differing cell (conclude_explained) in words: a short strong line
// ("<cell>: unexplained by the tested candidates.", "moved toward the paper's value", "no
// candidate tested yet", or that no difference is left to explain), with nested items grouping
// the candidates (toward the paper's value / tested without effect, with the range of differences
// their comparisons detect with 80% power / moved away / not tested / not yet run / cannot act on
// its configuration) and the other score definitions' verdicts.
doc::ListItem explained_conclusion(const ExplainedDifference& d);

// Issue 33: the words of paper comparisons, excluded cells, inert switches, foreign standings and
// aggregates.

// Why a comparison with the paper is not resolved ("fewer than 2 agents"; "" for none).
std::string unresolved_reason_text(UnresolvedReason reason);

// One line per foreign agent's standing, as the check prints them ("" for none): "  <cell>: their
// one agent <run> (final5 1234) stands at percentile 62.5 of the reference's 8 agents: ...".
std::string foreign_standing_text(const std::vector<ForeignStanding>& standings,
                                  stats::Score score);

// The candidate an inert switch tests: "the <its catalog name>" ("the reward-scaling return
// reset").
std::string inert_candidate_text(const InertSwitch& w);

// Why a switch cannot act on a cell: "it acts only with reward_scaling = \"returns\"; this cell
// runs \"none\"", or its explanation and the cell's setting ("the TRPO step never reads it, as the
// released code; this cell runs step = \"trpo\"").
std::string inert_reason_text(const InertSwitch& w);

// A non-finite value: "NaN", "+infinity" or "-infinity".
std::string non_finite_value_text(double value);

// Where a run's first non-finite value is: "mean_return = +infinity at iteration 8", "episode
// return = NaN in the 3th-last episode", "heldout max_ratio = NaN at iteration 20".
std::string non_finite_metric_text(const NonFiniteMetric& metric);

// Why a cell is left out: "run <id> (replicate 2) has <non_finite_metric_text>; run ...".
std::string cell_exclusion_text(const CellExclusion& exclusion);

// Why aggregates are absent: "ppo/Hopper-v2 has fewer than 2 agents (1)", "no random-policy
// score for Hopper-v2 in <file>" ("" for none).
std::string aggregate_reason_text(const AggregateWhy& why);

// Where a task's normalising score comes from: "the paper's PPO mean", or "the best algorithm
// mean of this study (TRPO+)".
std::string one_source_text(const OneAnchorSource& source);

// Where a task's random score comes from: "a uniform-random policy's mean episode return over 100
// episodes (seed 0, reference/random-policy-scores.toml)".
std::string random_source_text(const RandomAnchorSource& source);

// The summary as the tables print it: "mean [lo, hi] (n=N)", "mean (n=1, no CI)", "excluded" or
// "missing".
std::string cell_summary_text(const CellSummary& s);

// One statement of a check with the facts behind it. The report nests the facts under the
// statement; the --check output joins them after it on one line, each after "; ".
struct CheckItem {
  doc::Text statement;             // a short sentence (a cell's outcome in bold)
  std::vector<std::string> facts;  // its numbers, in reading order
};

// The head of a check: reference, tolerance, test, family-wise rule; protocol differences.
std::vector<CheckItem> check_header_items(const RegressionCheck& c);

// One cell of a check: its outcome and reason, then the difference with its CI, the p values,
// the smallest detectable difference with the power, and the agents that would detect it.
CheckItem check_cell_item(const RegressionCheck& check, const CellCheck& c);

// The check's item for all its cells together (its omnibus), or nullopt if it has none.
std::optional<CheckItem> check_omnibus_item(const RegressionCheck& c);

// The counts behind the --check output's last line.
struct CheckTally {
  int status = 0;                     // check_exit_status: 0 OK, 1, 4 or 5
  int cells = 0;                      // cell checks, over every reference
  std::size_t references = 1;         // regression checks (paper, reference store)
  int regressions = 0;                // cells inconsistent beyond the tolerance
  int inconclusive = 0;               // cells underpowered or not comparable
  int other_configuration = 0;        // cells that run another configuration than the reference
  bool omnibus_regression = false;    // all cells together inconsistent
  bool omnibus_underpowered = false;  // all cells together underpowered for the tolerance
};

// The --check output's last line: "check: OK|REGRESSION|INCONCLUSIVE|OTHER CONFIGURATION, ...".
std::string check_summary_text(const CheckTally& t);

// --- The LaTeX tables (report/table_render.h: render_latex) ---

// The words of the LaTeX tables; TeX markup stays in the renderer.
struct LatexTableWords {
  std::string reduced_tag;       // the comment line's "(REDUCED PROTOCOL)" words
  std::string reduced_sentence;  // the caption's bold "Reduced protocol."
  std::string task_header;       // the header over the env columns: "MuJoCo Task"
  std::string excluded;          // a cell left out for a non-finite metric
  std::string no_ci;             // beside a one-agent cell's count: "no CI"
  std::string paper;             // the paper table's column: "paper"
  std::string ours_minus_paper;  // its other column, TeX math: "ours $-$ paper"
  std::string overlap;           // a cell's verdict when the CIs overlap: "overlap"
  std::string in_our_ci;         // a metric's verdict when consistent: "in our CI"
  std::string step_header;       // the paper table's row header: "Step"
};

// The LaTeX tables' fixed words.
const LatexTableWords& latex_table_words();

// The caption's numbers after the description: " Per-agent score final5; 95% percentile
// bootstrap CIs, 1000 resamples, seed 0; AAI/ACLI: ...; 80 agents per estimate" (`agents` 0: in
// parentheses, -1: none known). Plain text, not yet TeX-escaped.
std::string latex_caption_numbers_text(stats::Score score, const stats::BootstrapParams& bootstrap,
                                       bool metrics, long long agents);

// The paper table's caption before its summary line: "Study X against the paper: the paper's
// value and ours minus the paper's. " (plain text).
std::string latex_paper_caption_text(const std::string& study);

// --- Differences from the paper and what was tested (report/explained_differences.h) ---

// How the section reads its numbers: which cells it shows, a list of what each linked cell shows,
// and how a cell that shares runs with the table's cell is tested.
std::vector<doc::Block> explained_differences_method(double alpha);

// The measured difference: "<cell>: ours <mean [CI] (n)>, paper <mean [CI]>: ours higher, +358
// (+12.8%)".
std::string difference_text(const ExplainedDifference& d);

// A linked study: "<name>, testing <candidate>" (and that the store does not register it), then,
// if it compares seeds only, a sentence on why it cannot act on the cell.
std::string explain_study_text(const ExplainStudy& s);

// A linked cell, in short sentences: its mean [CI] (n), its verdict against the paper's CI, its
// shared runs, and its difference to the table's cell with the Welch test and its 80%-power
// detectable difference; "not yet run" without a finished run.
std::string explain_cell_text(const ExplainCell& c);

}  // namespace codelevel::report
