// Finding a non-finite stored metric in a finished run. The harness stores such a run as failed
// (harness/divergence_check.h), so meeting one means the store was written by an older version
// or by hand; the report treats it as divergence: it names the run and leaves its cell out.
// report/vocabulary.h words what is found (non_finite_metric_text, cell_exclusion_text).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/stored_results.h"

namespace codelevel::report {

// The stored series a non-finite value was found in.
enum class NonFiniteSeries {
  mean_return,         // the per-iteration mean returns
  episode_return,      // the last episode returns
  train_diagnostic,    // a trust-region diagnostic measured on the train batch
  heldout_diagnostic,  // a trust-region diagnostic measured on the heldout batch
};

// The first non-finite value the report reads from a run.
struct NonFiniteMetric {
  NonFiniteSeries series = NonFiniteSeries::mean_return;
  std::string metric;  // diagnostics: the stored column ("mean_kl", "max_kl", "max_ratio"); else ""
  double value = 0.0;  // NaN, +infinity or -infinity
  // mean_return and diagnostics: the iteration; episode_return: its place counted from the end
  // (1: the last episode).
  int position = 0;
};

// The first non-finite value the report reads from `run` -- its per-iteration mean returns, last
// episode returns and trust-region diagnostics, in that order -- or nothing if every value is
// finite.
std::optional<NonFiniteMetric> non_finite_metric(const AgentRun& run);

// A finished run of a cell that holds a non-finite metric.
struct ExcludedRun {
  std::string run_id;      // the run
  int replicate = 0;       // its replicate
  NonFiniteMetric metric;  // its first non-finite value
};

// Why a cell is left out: every finished run with a non-finite metric, in the cell's order.
struct CellExclusion {
  std::vector<ExcludedRun> runs;
};

// The exclusion of a cell whose finished runs are `finished`: absent if every run is finite.
std::optional<CellExclusion> cell_exclusion(const std::vector<AgentRun>& finished);

}  // namespace codelevel::report
