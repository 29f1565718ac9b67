// A confidence interval for the mean over agents of per-agent shares (each in [0, 1], e.g. the
// share of an agent's measurements whose max ratio exceeds 1 + eps), each agent one unit.
//
// A percentile bootstrap of such a mean collapses to [1, 1] when every agent sits at 1 (or at 0),
// and covers a true mean of 0.999 in 0.618 of data sets (bench/interval_coverage/RESULTS.md).
// This interval is Wilson's score interval with the n agents as trials and the mean share m as
// the observed proportion: the set of mu with (m - mu)^2 <= z^2 mu (1 - mu) / n, z the normal
// quantile at (1 + confidence) / 2. A value X in [0, 1] has X^2 <= X, so Var(X) <= mu (1 - mu):
// the bound is the variance of a 0/1 agent, the largest any share can have, and the interval is
// conservative for shares strictly inside (0, 1). At m = 1 its lower end is n / (n + z^2).
#pragma once

#include <span>

#include "stats/proportion_ci.h"

namespace codelevel::stats {

// The Wilson score interval of the mean of `shares` (n >= 1 values in [0, 1]) at two-sided
// `confidence`, with n trials (header formula). Throws codelevel::InputError for an empty
// sample, a value outside [0, 1] or non-finite, or confidence outside (0, 1).
ProportionCi share_mean_ci(std::span<const double> shares, double confidence);

}  // namespace codelevel::stats
