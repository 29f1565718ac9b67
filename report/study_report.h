// Everything a report shows, computed once and rendered by table_render, html_report and
// figures: per-cell summaries, the comparison of every cell with the paper's value, AAI/ACLI
// with CIs, the paper's claims checked against our data, notes on where and why we differ, and
// the --check verdict.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/attribution_section.h"
#include "report/cell_summary.h"
#include "report/paper_comparison.h"
#include "report/study_results.h"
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
};

// One table row: an algorithm (and grid point), one summary index per env column.
struct TableRow {
  std::string label;         // printed row label, e.g. "PPO" or "PPO (policy_lr=1e-05)"
  std::string algo;          // algorithm id
  std::vector<int> columns;  // per env in study order: index into StudyReport::summaries
};

// AAI or ACLI of one env: ours with CI, the paper's printed and recomputed values.
struct MetricRow {
  std::string metric;                      // "aai" or "acli"
  std::string env;                         // env id
  std::optional<stats::StatCi> ours;       // absent if one of the four cells has no scores
  std::optional<double> paper_printed;     // as printed in the paper table
  std::optional<double> paper_recomputed;  // from the paper's printed (rounded) means
};

// Outcome of checking one claim of the paper on one env.
enum class ClaimStatus { holds, fails, not_checked };

// One claim checked.
struct ClaimCheck {
  std::string claim;  // e.g. "ACLI > AAI"
  std::string env;    // env id
  ClaimStatus status = ClaimStatus::not_checked;
  std::string detail;  // the numbers behind the verdict, or why it was not checked
};

// The claim status as text ("holds", "does not hold", "not checked").
std::string claim_status_text(ClaimStatus s);

// A whole report.
struct StudyReport {
  const StudyResults* results = nullptr;  // the data (owned by the caller)
  ReportOptions options;                  // as built
  std::vector<CellSummary> summaries;     // one per results->cells entry, same order
  std::vector<std::optional<PaperComparison>> comparisons;  // per summary (absent: no paper cell)
  std::optional<stats::PaperTable> paper;                   // the paper table compared with
  std::vector<TableRow> rows;                               // table layout
  std::vector<MetricRow> metrics;                           // AAI/ACLI rows (ablation studies)
  std::vector<ClaimCheck> claims;                           // the paper's claims
  std::optional<AttributionAnalysis> attribution;           // effects of a study with a [design]
  std::vector<std::string> notes;                           // honesty notes, one sentence each
  int compared = 0;                         // cells with both our CI and a paper value
  int consistent = 0;                       // of those, CIs overlap
  int higher = 0;                           // of those, ours higher
  int lower = 0;                            // of those, ours lower
  std::vector<std::string> check_failures;  // cells outside tolerance or missing, one line each
  bool reduced =
      false;  // the study is reduced, or was run with fewer agents/steps/cells than its file

  // The one-line agreement summary ("11/12 cells consistent with the paper ...").
  std::string summary_line() const;
  // The score / CI label every number carries ("final5 score; mean over agents [95% percentile
  // bootstrap CI, 1000 resamples, seed 0]").
  std::string number_label() const;
};

// Builds the report of `results` (which must outlive it). Loads the study's paper table from
// data_path("reference/paper/<paper_table>.toml") if the study names one.
StudyReport build_report(const StudyResults& results, const ReportOptions& options);

}  // namespace codelevel::report
