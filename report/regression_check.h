// `report --check` as a regression check of every cell against a reference: the paper's
// published mean and CI, or the same cell of a reference store (per-agent scores on both sides).
// The tolerance delta = relative tolerance x |reference mean| is the smallest difference that
// counts: a difference detected but shown to lie inside (-delta, delta) is not a regression.
// Its reasons, protocol differences and notes are typed values (CheckWhy, OmnibusReason,
// ProtocolDifference, ProtocolNote); report/vocabulary.h writes their English.
//
// Against a reference store, the question is one line (kCheckQuestion in report/vocabulary.h):
// is any cell, or are all cells together, shifted by more than the tolerance? The test is built for
// 2 to 8 agents of ours against a reference of about 30:
//   - The reference arm of a cell leaves out every reference run with the run id of one of ours,
//     or with our run's configuration hash and seed (the seed derives from the configuration and
//     the replicate, so this is our replicate): the same seed is the same run on the same
//     numerics, and a subset of the reference checked against the whole of it would be compared
//     with itself.
//   - Per cell, a two-sided permutation test of the difference in means (stats/permutation_test.h,
//     kCheckPermutations Monte-Carlo permutations from the stream cell_seed(report seed, "check/"
//     + cell)). It holds its level at any number of agents whatever the scores' distribution
//     (H0: ours and the reference's agents come from one distribution). Measured on the shipped
//     quick reference by subset resampling (scripts/check-calibration.sh, 1000 subsets per n),
//     the rule this check used before (Welch's test per cell, Holm at alpha) raised a false
//     REGRESSION in 47% of 2-agent, 24% of 3-agent and 13% of 4-agent checks; this check in
//     3.8%, 4.7%, 3.7% and 2.8% at 2, 3, 4 and 8 agents. A t-test with the reference's sd for
//     both arms (exact only for normal scores) gave 5.2-6.8% at 2 to 8 agents in a one-off
//     measurement (Holm at alpha, 2000 subsets), so it was not chosen.
//   - All cells together (the omnibus): a permutation test of S = the sum of the cells'
//     standardised differences (stats/combined_permutation_test.h), and the common shift it
//     estimates, r = S / sum_k w_k |reference mean_k| (a fraction of the reference means), with
//     the CI r +- c(alpha) / sum_k w_k |reference mean_k| from S's permutation distribution.
//   - Levels: the cells (Holm over the m cells with both arms) and the omnibus each get alpha/2,
//     alpha = 1 - confidence, so the chance of any false REGRESSION in the check is <= alpha.
//     CIs, power and smallest detectable differences come from the permutation distributions
//     under the shift model (stats/permutation_shift.h): a cell's at the Bonferroni level
//     alpha/2/m, the omnibus's at alpha/2.
//   - REGRESSION   a cell or the omnibus whose difference is detected (Holm-adjusted p < alpha/2;
//                  the omnibus: p < alpha/2) and whose (1 - alpha) CI is not inside the tolerance;
//                  also a cell of ours with a diverged run (a finished run with a non-finite
//                  metric, or a failed run whose failure reason is a divergence,
//                  report/diverged_run.h), or whose runs all failed.
//   - consistent   a cell with both arms and no regression. Its smallest detectable difference
//                  with 80% power is printed, not required: against a 32-agent reference most
//                  cells cannot be powered for the tolerance alone at alpha/2/m.
//   - INCONCLUSIVE a cell that cannot be compared (fewer than 2 agents, no reference cell or
//                  fewer than 2 reference agents besides our seeds, no finished agent, a
//                  different configuration, a protocol difference such as the budget), or the
//                  omnibus without 80% power against every cell shifted by the tolerance in one
//                  direction (the worse of the two).
// So exit 0 says: nothing is detected, every cell is compared, and a shift of every cell by the
// tolerance would have been detected with probability >= 80% (the omnibus's power; min(power,
// 1 - alpha/2) once the CI rule is counted, as below). On the shipped quick reference the stated
// power matched the measured rate of detecting a synthetic 15% shift of every cell: 0.73 stated
// vs 0.72 measured at 2 agents, 0.88 vs 0.91 at 3, 0.95 vs 0.95 at 4, 1.00 vs 1.00 at 8.
//
// Against the paper (only a mean and CI, no agents): Welch's comparison of our mean with the
// paper's (stats/power.h) at level alpha, per cell:
//   - REGRESSION   the (1 - alpha) CI of the difference excludes 0 and does not lie inside
//                  (-delta, delta); or a diverged run, or all runs failed, as above.
//   - consistent   not a regression, and the smallest difference these agents detect with 80%
//                  power is <= delta. Then a true difference of delta is flagged with
//                  probability >= 80%: the rule flags |diff| > max(c se, delta - c se), which a
//                  difference of delta exceeds with probability >= min(power(delta), 1 - alpha/2).
//   - INCONCLUSIVE not a regression, but underpowered (smallest detectable difference > delta),
//                  or not comparable, as above.
// Its cells are one family (default, FamilyWise::holm): "a difference is detected" means the
// Holm-adjusted p of the cell (over the m cells with both arms) is < alpha, so that the chance of
// any false REGRESSION in the check stays <= alpha however many cells it has; the power a cell
// needs to be consistent is then required at the Bonferroni level alpha/m (a lower bound on its
// power under Holm), and the tolerance is still judged by the cell's own (1 - alpha) CI.
// FamilyWise::none tests every cell alone at alpha (the per-cell rule above; against a reference
// store, every cell and the omnibus at alpha). With few agents of ours Welch's test is
// anti-conservative (above); the paper check keeps it, having no agents to permute, and the
// shipped tables compare 37 to 80 agents per cell with it. The paper arm: se = CI width / (2
// z_{0.975}), df = the stated agent count - 1 (">= 80": 79). Exit status of the check: 1 if any
// cell or omnibus is a regression, else 4 if any is inconclusive, else 0.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <cstdint>

#include "report/cell_summary.h"
#include "report/stored_results.h"
#include "stats/combined_permutation_test.h"
#include "stats/paper_reference.h"
#include "stats/permutation_test.h"
#include "stats/power.h"

namespace codelevel::report {

// Monte-Carlo permutations per cell of a check against a reference store.
inline constexpr int kCheckPermutations = 9999;

// What a check compares with.
enum class CheckReference {
  paper,  // the paper table's published means and CIs
  store,  // a reference store's agents
};

// How the cells of one check are tested together.
enum class FamilyWise {
  none,  // every cell alone at level alpha
  holm,  // Holm's step-down over the cells with both arms, family-wise level alpha
};

// The mode's id ("none", "holm").
std::string family_wise_id(FamilyWise f);

// The mode named `id`; throws codelevel::InputError naming it if unknown.
FamilyWise parse_family_wise(const std::string& id);

// Outcome of checking one cell against one reference.
enum class CheckOutcome { consistent, regression, inconclusive };

// The outcome's id for CSV ("consistent", "regression", "inconclusive").
std::string check_outcome_id(CheckOutcome o);

// Why a cell of a check has its outcome.
enum class CheckReason {
  none,                   // no reason (a cell not yet decided)
  diverged,               // a finished run of ours diverged (CellSummary::excluded)
  diverged_failed,        // failed runs of ours whose failure reason is a divergence
  all_failed,             // no finished agent of ours, and some failed
  none_finished,          // no finished agent of ours yet, some pending or running
  no_runs,                // no run of ours in the store
  too_few_scores,         // fewer than 2 agents of ours with a score
  no_paper_value,         // the paper has no value for this cell
  protocol_differs,       // the check's protocol differences (RegressionCheck) block it
  no_reference_agents,    // the reference store has no finished agent in this cell
  reference_excluded,     // the reference cell is excluded (a diverged run)
  configuration_differs,  // our configuration hashes are not the reference's
  too_few_reference,      // fewer than 2 reference agents independent of ours
  beyond_tolerance,       // a difference detected whose CI is not within the tolerance
  within_tolerance,       // against the paper: nothing beyond the tolerance, adequately powered
  underpowered,           // against the paper: the agents cannot detect the tolerance
  none_detected,          // against a store: no difference beyond the tolerance detected
};

// The numbers behind a CheckReason.
struct CheckWhy {
  CheckReason kind = CheckReason::none;
  CellExclusion excluded;  // diverged, reference_excluded: the cell's CellSummary::excluded
  // diverged_failed, all_failed: runs failed; none_finished: runs pending or running;
  // too_few_scores: agents with a score; too_few_reference: independent reference agents
  int agents = 0;
  int left_out = 0;                           // too_few_reference: reference agents left out
  std::vector<int> replicates;                // diverged_failed: the failed runs' replicates
  std::vector<std::string> failures;          // diverged_failed: the divergence reasons;
                                              // all_failed: every stored reason ("": none)
  std::vector<std::string> ours_hashes;       // configuration_differs: ours, sorted, distinct
  std::vector<std::string> reference_hashes;  // configuration_differs: the reference's
  bool lower = false;                         // beyond_tolerance: ours below the reference
};

// Why the omnibus of a check has its outcome.
enum class OmnibusReason {
  no_spread,         // no cell has a spread of scores to test
  beyond_tolerance,  // the common shift is detected and its CI is not within the tolerance
  within_tolerance,  // no common shift beyond the tolerance, adequately powered
  underpowered,      // without 80% power against every cell shifted by the tolerance
};

// A difference of protocol that makes every cell not comparable: the env-step budget.
struct ProtocolDifference {
  std::int64_t steps = 0;            // env steps per agent, this study
  std::int64_t reference_steps = 0;  // env steps per agent, the reference
};

// A named difference of protocol that does not block the comparison.
enum class ProtocolNoteKind {
  budget_unstated,  // the paper table states no budget
  envs_missing,     // the reference lacks some of this study's tasks
  envs_extra,       // the reference has tasks this study does not run
  score_unstated,   // the paper does not state its per-agent score
  score_differs,    // the reference study's default score is another
  foreign_runs,     // a cell of ours holds runs of another implementation
};

// One protocol note of a check.
struct ProtocolNote {
  ProtocolNoteKind kind = ProtocolNoteKind::score_unstated;
  std::vector<std::string> envs;  // envs_missing, envs_extra: the tasks, in study order
  std::string score;              // score_differs: this study's default score
  std::string reference_score;    // score_differs: the reference study's
  std::string cell;               // foreign_runs: the cell
};

// A cell's permutation test against a reference store's agents.
struct PermutationCell {
  stats::PermutationTest test;  // ours (arm a) against the reference arm (arm b)
  double ci_lo = 0.0;           // (1 - alpha) CI of the difference, shift model, score units
  double ci_hi = 0.0;
  int reference_left_out = 0;  // reference agents left out: one of our runs, or its seed
};

// The test of all cells of a check against a reference store together.
struct OmnibusCheck {
  CheckOutcome outcome = CheckOutcome::inconclusive;
  OmnibusReason reason = OmnibusReason::no_spread;  // why
  bool lower = false;                   // beyond_tolerance: the common shift is negative
  stats::CombinedPermutationTest test;  // S over the cells with both arms
  double alpha = 0.0;                   // its level (alpha/2 under Holm)
  double shift = 0.0;                   // common shift r, a fraction of the reference means
  double ci_lo = 0.0;                   // (1 - alpha) CI of r
  double ci_hi = 0.0;
  double power = 0.0;  // power against every cell shifted by the tolerance, the worse direction
};

// One cell checked against one reference.
struct CellCheck {
  std::string cell;  // cell string
  CheckOutcome outcome = CheckOutcome::inconclusive;
  CheckWhy reason;                        // why
  std::optional<stats::WelchPower> test;  // the comparison, when both arms exist
  double ours_mean = 0.0;                 // our mean, score units (NaN if none)
  double reference_mean = 0.0;            // the reference's mean, score units (NaN if none)
  double tolerance = 0.0;                 // delta, score units (NaN if no reference mean)
  double power_at_tolerance = 0.0;        // power at delta, at the decision's power level
                                          // (alpha, or alpha/m under Holm; NaN if no test)
  double adjusted_p = 0.0;          // Holm-adjusted p over the check's family (the test's own p
                                    // without family-wise control; NaN if no test)
  double min_detectable = 0.0;      // smallest difference detected with 80% power at the decision's
                                    // power level, score units (NaN if no test)
  double ours_sd = 0.0;             // sd of our agents' scores, score units (NaN if no test)
  stats::ArmSummary reference_arm;  // the reference's arm (when there is a test)
  std::optional<PermutationCell> permutation;  // the test against a reference store
  // Inconclusive for want of power: how many agents of ours, at our spread, would detect the
  // tolerance at the decision's power level against this reference arm (0: no number would, the
  // reference's own standard error is too large; -1: not computed).
  int agents_needed = -1;
  bool configuration_differs = false;  // not compared: our configuration is not the reference's
};

// Every cell of a study checked against one reference.
struct RegressionCheck {
  CheckReference against = CheckReference::paper;  // what the cells are compared with
  std::string reference_name;       // the paper table's source, or the reference store's label
  double relative_tolerance = 0.0;  // the study's [tolerance] relative
  double alpha = 0.05;              // test level, 1 - confidence
  double power = 0.8;               // required power at the tolerance
  FamilyWise family_wise = FamilyWise::holm;  // how the cells are tested together
  int family = 0;                             // m: cells with both arms, tested together
  double power_alpha = 0.05;  // level the required power holds at: alpha, or alpha/m
  std::vector<ProtocolDifference> protocol_differences;  // make every cell not comparable
  std::vector<ProtocolNote> protocol_notes;              // named differences that do not block
  std::vector<CellCheck> cells;                          // one per cell of ours, in cell order
  bool permutation = false;             // a reference store's check (permutation tests)
  double cell_alpha = 0.05;             // level of the cells' tests (alpha/2 with an omnibus)
  std::optional<OmnibusCheck> omnibus;  // all cells together (reference store, cells compared)

  // Cells with outcome `o`.
  int count(CheckOutcome o) const;
};

// The outcome of a cell with both arms tested alone: regression, consistent or inconclusive
// (underpowered).
CheckOutcome classify(const stats::WelchPower& test, double tolerance);

// The outcome of a cell with both arms in a family: a regression if `detected` and the test's CI
// is not inside (-tolerance, tolerance); else consistent if `min_detectable` <= tolerance, else
// inconclusive.
CheckOutcome classify(const stats::WelchPower& test, double tolerance, bool detected,
                      double min_detectable);

// Checks every cell of `ours` (the summaries of `study`) against the paper table; paper_cells[i]
// is the paper's value of ours[i] (absent: not in the paper, StudyReport::paper_cells).
RegressionCheck check_against_paper(const std::vector<CellSummary>& ours,
                                    const std::vector<std::optional<stats::PaperCell>>& paper_cells,
                                    const Study& study, const stats::PaperTable& paper,
                                    double relative_tolerance, double alpha,
                                    FamilyWise family_wise = FamilyWise::holm);

// Checks every cell of `ours` against the same cell (same algo, env and grid values) of a reference
// store's summaries `reference` of `reference_study`; `label` names the store; `seed` is the
// report seed the permutation streams derive from.
RegressionCheck check_against_reference(const std::vector<CellSummary>& ours, const Study& study,
                                        const std::vector<CellSummary>& reference,
                                        const Study& reference_study, const std::string& label,
                                        double relative_tolerance, double alpha,
                                        FamilyWise family_wise = FamilyWise::holm,
                                        std::uint64_t seed = 0);

// The reference agents' scores of `reference` that are independent of `ours`: all but those of a
// run with the run id of one of ours, or with our run's configuration hash and seed; `left_out`
// receives how many were left out.
std::vector<double> independent_reference_scores(const CellSummary& ours,
                                                 const CellSummary& reference, int* left_out);

// Exit status of a set of checks: 1 if any regression (a cell or an omnibus), else 5 if a cell
// runs another configuration than the reference (it is not compared), else 4 if anything is
// inconclusive, else 0.
int check_exit_status(const std::vector<const RegressionCheck*>& checks);

}  // namespace codelevel::report
