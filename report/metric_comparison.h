// AAI and ACLI (stats/aai_acli.h) against the paper's. The paper prints a point value for each,
// no CI, but its cells' CIs give the sampling error of its value. The verdict tests our metric
// minus the paper's (metric_vs_paper): both sides' errors count, so a paper drawn from our own
// distribution is called different in at most 1 - confidence of data sets (the printed value
// against our CI alone was wrong in 6.4-6.6% on Humanoid-v2 at 95%; bench/interval_coverage).
//
// The test. Each metric is M = max(|c1|, |c2|) of two contrasts of cell means (AAI, ACLI; see
// metric_contrasts). With c ours and d the paper's, exactly
//   M_ours - M_paper = max_i |c_i| - max_j |d_j| = max_i min_j (|c_i| - |d_j|),
// and the map is monotone in each of the four pair differences theta_ij = |c_i| - |d_j|. Each
// pair gets a Welch interval [L_ij, U_ij] (four arms: ours a_i, b_i and the paper's a_j, b_j),
// and the projection [max_i min_j L_ij, max_i min_j U_ij] holds the true difference Delta when
// the pair bounds below hold. Only four one-sided bounds matter, with j* the paper's true
// maximum contrast and i* ours:
//   - lower end <= Delta needs L_ij* <= theta_ij* for i = 1, 2 (min_j theta_ij = theta_ij*);
//   - upper end >= Delta needs U_i*j >= theta_i*j for j = 1, 2 (Delta = min_j theta_i*j).
// So each pair interval is at 1 - (1 - confidence) / 2 (97.5% at 95%: each one-sided bound at
// alpha / 4, Bonferroni over the four), and each end of the projection errs in at most alpha / 2.
// The absolute values: |c| - |d| +- t se bounds |gamma| - |delta| with its nominal one-sided
// error when the true contrasts are clear of 0; at a true contrast of 0 the folded estimate can
// double it (every contrast 0 against an exact paper: 1 - 0.975^2 = 0.049 at 95%).
// Measured on the shipped Table 2 cells (bench/interval_coverage, verdict_error_rates.h; 2000
// data sets, nominal 95%): false "differs" 0.002-0.028, power at a true gap of 432 0.43-1.00.
// The rule before it projected one interval per contrast, [min_i lo_i, max_i hi_i], each at
// sqrt(confidence), oriented by the paper's sign: false 0.000-0.002, power 0.000-0.026; it
// called Table 2's ACLI Walker2d-v2 (ours 125, the paper's 557) consistent.
//
// A metric called different is decomposed into the cells it is made of: each
// metric is the larger of two absolute contrasts (ACLI: |PPO - PPO-M| and |TRPO+ - TRPO|), so the
// paper's value is one contrast a - b of its printed means, and the same contrast of ours differs
// from it by a's difference to the paper minus b's. Each cell's own verdict against the paper's CI
// says whether the metric's difference comes from one differing cell or from cells that each agree
// with the paper; a two-sided Welch test of our contrast against the paper's (its standard errors
// from its CIs and stated agent count, stats::paper_cell_arm) counts the paper's own uncertainty,
// which the point comparison leaves out.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "report/cell_summary.h"
#include "report/document.h"
#include "report/paper_comparison.h"
#include "stats/bootstrap.h"
#include "stats/max_abs_contrast_ci.h"
#include "stats/paper_reference.h"
#include "stats/power.h"

namespace codelevel::report {

// One pair (i, j) of a metric's test: our contrast i's size minus the paper's contrast j's.
struct PairVsPaper {
  double ours = 0.0;   // |c_i|: our |a_i - b_i|, score units
  double paper = 0.0;  // |d_j|: the paper's |a_j - b_j| from its printed means, score units
  double diff = 0.0;   // ours - paper, score units
  double lo = 0.0;     // lower end of diff's Welch interval (four arms), score units
  double hi = 0.0;     // upper end, score units
  double se = 0.0;     // standard error of diff, score units
  double df = 0.0;     // Welch-Satterthwaite degrees of freedom (dimensionless)
};

// Our metric minus the paper's: the projection of the four pair intervals (header).
struct MetricVsPaper {
  // pairs[i][j]: our contrast i against the paper's contrast j, in metric_contrasts order.
  std::array<std::array<PairVsPaper, 2>, 2> pairs;
  double diff = 0.0;             // M_ours - M_paper = max_i min_j pairs[i][j].diff, score units
  double lo = 0.0;               // max_i min_j pairs[i][j].lo, score units
  double hi = 0.0;               // max_i min_j pairs[i][j].hi, score units
  double confidence = 0.0;       // level of [lo, hi] (each end errs in at most half the rest)
  double pair_confidence = 0.0;  // level of each pair interval, metric_pair_confidence
};

// The level of each pair interval of metric_vs_paper for a test at `confidence`:
// 1 - (1 - confidence) / 2 (0.975 at 0.95).
double metric_pair_confidence(double confidence);

// The four cells of a metric as Welch arms (stats/power.h), ours or the paper's.
struct MetricArms {
  stats::ArmSummary ppo, ppo_m, trpo, trpo_plus;

  // The arm of algorithm `algo` ("ppo", "ppo-m", "trpo", "trpo-plus"); throws
  // codelevel::InputError for another id.
  const stats::ArmSummary& of(const std::string& algo) const;
};

// Our metric `metric` ("aai"/"acli") minus the paper's: each pair |c_i| - |d_j| a Welch
// interval at metric_pair_confidence(confidence) with the four arms ours a_i, b_i and the
// paper's a_j, b_j (the paper's from its CIs, stats::paper_cell_arm), projected as in the
// header. Throws codelevel::InputError for another metric id, confidence outside (0, 1) or a
// non-finite arm.
MetricVsPaper metric_vs_paper(const std::string& metric, const MetricArms& ours,
                              const MetricArms& paper, double confidence);

// The rule before 2026-12-25, kept so that bench/interval_coverage measures both side by
// side: per contrast i, a Welch interval of o_i (ours - the paper's) at sqrt(confidence) (Sidak),
// o_i the sign of the paper's contrast, projected as [min_i lo_i, max_i hi_i] (score units).
// Same throws as metric_vs_paper.
stats::Interval metric_vs_paper_contrastwise(const std::string& metric, const MetricArms& ours,
                                             const MetricArms& paper, double confidence);

// The verdict of an interval [lo, hi] of ours minus the paper's: higher if lo > 0, lower if
// hi < 0, overlap otherwise; not_resolved if an end is not finite.
Verdict difference_verdict(double lo, double hi);

// The verdict of metric_vs_paper: difference_verdict of its [lo, hi].
Verdict metric_vs_paper_verdict(const MetricVsPaper& t);

// AAI or ACLI of one env: ours with CI, the paper's printed and recomputed values.
struct MetricRow {
  std::string metric;                 // "aai" or "acli"
  std::string env;                    // env id
  std::optional<stats::StatCi> ours;  // absent unless all four cells have a CI (>= 2 agents);
                                      // its interval is `projection`'s
  std::optional<stats::MaxAbsContrastCi> projection;  // ours through its two contrasts
  std::optional<double> paper_printed;                // as printed in the paper table
  std::optional<double> paper_recomputed;             // from the paper's printed (rounded) means
  bool paper_misprinted = false;                      // printed and recomputed differ by 1 or more
  std::optional<double> diff;                         // ours minus the paper's printed value
  std::optional<double> rel_diff;         // diff / |paper printed| (absent if printed is 0)
  std::optional<MetricVsPaper> vs_paper;  // our metric minus the paper's, from the four cells
  // metric_vs_paper_verdict of vs_paper: overlap (consistent), higher, lower; not_resolved
  // without ours, a printed value and the paper's four cells.
  Verdict verdict = Verdict::not_resolved;
};

// The metric's printed name: "AAI" for "aai", "ACLI" for "acli".
std::string metric_display_name(const std::string& metric);

// The four cells a metric combines on one env (each nullptr if the table lacks it).
struct MetricCells {
  const CellSummary* ppo = nullptr;
  const CellSummary* ppo_m = nullptr;
  const CellSummary* trpo = nullptr;
  const CellSummary* trpo_plus = nullptr;

  // The cell of algorithm `algo` ("ppo", "ppo-m", "trpo", "trpo-plus"), or nullptr.
  const CellSummary* of(const std::string& algo) const;
};

// The two contrasts of a metric, as (a, b) algorithm ids of a - b: AAI (ppo, trpo-plus) and
// (ppo-m, trpo); ACLI (ppo, ppo-m) and (trpo-plus, trpo). Throws codelevel::InputError for
// another metric id.
std::array<std::pair<std::string, std::string>, 2> metric_contrasts(const std::string& metric);

// A point value against a CI: overlap if inside it, higher if the CI lies above it, lower if
// below; not_resolved with a non-finite end (the spread section's sd against the paper's bound).
Verdict metric_verdict(const stats::StatCi& ours, double printed);

// The metrics compared with a printed value (verdict not not_resolved).
int metrics_compared(const std::vector<MetricRow>& metrics);

// One cell of the paper's contrast a - b against the paper's cell.
struct ContrastPart {
  std::string algo;          // algorithm id
  int sign = 1;              // +1 for a, -1 for b: how its difference enters the contrast's
  CellSummary ours;          // our cell (cell pointer owned by the StudyResults)
  PaperComparison vs_paper;  // against the paper's cell (its CI)
};

// A metric whose test against the paper's finds a difference, decomposed into its cells.
struct MetricDifference {
  MetricRow row;  // the metric (ours, printed value, verdict ours higher or lower)
  // The metric's two contrasts |a - b|, as metric_contrasts orders them: ours and the paper's
  // (from its printed means), score units.
  std::array<double, 2> ours_contrasts{};
  std::array<double, 2> paper_contrasts{};
  int paper_max = 0;  // which contrast attains the paper's value (0 or 1; the first on a tie)
  int ours_max = 0;   // which attains ours
  // The paper's contrast, oriented so that the paper's a - b >= 0: its cells a then b.
  std::array<ContrastPart, 2> parts;
  stats::WelchPower test;  // our a - b against the paper's, at alpha, paper arms from its CIs
};

// The decomposition of `row` (verdict ours higher or lower) over `cells` (all four with >= 2
// agents) and the paper's table; nothing if the verdict is not a difference, or a cell is missing
// (ours or the paper's). `alpha` is the test's level.
std::optional<MetricDifference> metric_difference(const MetricRow& row, const MetricCells& cells,
                                                  const stats::PaperTable& paper, double alpha);

}  // namespace codelevel::report
