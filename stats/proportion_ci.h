// A confidence interval for a proportion k/n (how many of a cell's agents end in a given state):
// the Wilson score interval, which stays inside [0, 1] and is defined at k = 0 and k = n, where
// the normal-approximation interval collapses to a point.
#pragma once

namespace codelevel::stats {

// A proportion and its confidence interval.
struct ProportionCi {
  double value = 0.0;  // k / n
  double lo = 0.0;     // lower bound, in [0, value]
  double hi = 0.0;     // upper bound, in [value, 1]
};

// The Wilson score interval of `successes` out of `trials` at two-sided `confidence` (e.g. 0.95);
// throws InputError unless 0 <= successes <= trials, trials >= 1 and 0 < confidence < 1.
ProportionCi wilson_interval(int successes, int trials, double confidence);

// The Wilson score interval around an observed proportion `p` in [0, 1] of `trials` >= 1 at
// two-sided `confidence` (the formula behind wilson_interval; `p` need not be a count over
// trials, e.g. a mean of per-agent shares). Arguments are not checked: callers check them.
ProportionCi wilson_score(double p, double trials, double confidence);

}  // namespace codelevel::stats
