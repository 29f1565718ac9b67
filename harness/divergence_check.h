// The harness's divergence check of one iteration's metrics: a run whose metrics hold a
// non-finite value (NaN, +inf or -inf) is stored as failed with a reason naming the field.
#pragma once

#include <string>

#include "algos/trainer.h"

namespace codelevel::harness {

// The failure reason if a metric of `m` is not finite ("non-finite <field> (<value>) at
// iteration <i>", e.g. "non-finite mean_return (inf) at iteration 3"), else "".
std::string divergence_reason(const IterationMetrics& m);

}  // namespace codelevel::harness
