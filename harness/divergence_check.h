// The harness's divergence check of one iteration's metrics: a run whose metrics hold a NaN is
// stored as failed with a reason naming the field.
#pragma once

#include <string>

#include "algos/trainer.h"

namespace codelevel::harness {

// The failure reason if `m` shows divergence ("NaN in <field> at iteration <i>"), else "".
std::string divergence_reason(const IterationMetrics& m);

}  // namespace codelevel::harness
