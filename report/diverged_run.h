// Telling a diverged run from other failures. The harness stores a run whose metrics turn
// non-finite as failed, with the failure reason "non-finite <field> (<value>) at iteration <i>"
// (harness/divergence_check.h); other failures (a checkpoint that cannot be resumed) say
// something else. A diverged run makes its cell a regression in --check.
#pragma once

#include <string>
#include <vector>

#include "report/stored_results.h"

namespace codelevel::report {

// Whether a stored failure reason is the harness's divergence ("non-finite ...").
bool is_divergence_reason(const std::string& failure_reason);

// The failure reasons of `cell` that are divergences, in stored order.
std::vector<std::string> divergence_reasons(const CellResults& cell);

}  // namespace codelevel::report
