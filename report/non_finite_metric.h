// Finding a non-finite stored metric in a finished run. The harness stores such a run as failed
// (harness/divergence_check.h), so meeting one means the store was written by an older version
// or by hand; the report treats it as divergence: it names the run and leaves its cell out.
#pragma once

#include <optional>
#include <string>

#include "report/stored_results.h"

namespace codelevel::report {

// The first non-finite value the report reads from `run` -- its per-iteration mean returns, last
// episode returns and trust-region diagnostics -- described as "<metric> = <value> at <where>"
// ("mean_return = +infinity at iteration 8"), or nothing if every value is finite.
std::optional<std::string> non_finite_metric(const AgentRun& run);

// A non-finite value as text: "NaN", "+infinity" or "-infinity".
std::string non_finite_text(double value);

}  // namespace codelevel::report
