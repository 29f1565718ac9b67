// Effects of a two-level fractional-factorial experiment (stats/fractional_factorial.h).
//
// The response of run r is the mean y_r of its replicates (agents). The estimate of a contrast
// column x (a main effect, or an interaction on the product of the columns) is
// mean(y_r : x_r = +1) - mean(y_r : x_r = -1) = (2/N) sum_r x_r y_r over the N runs, in the
// response's units. Every contrast has the same standard error, estimated one of three ways:
//   - replicates (every run has >= 2 values): pooled within-run variance s^2 with
//     df = sum_r (n_r - 1); SE = (2/N) sqrt(sum_r s^2 / n_r).
//   - higher-order contrasts (one value in some run, and >= kMinPooledContrasts columns that hold
//   no
//     main effect or two-factor interaction): SE^2 = mean of those contrasts' squared estimates,
//     df = their number (they estimate zero if three-factor and higher interactions are
//     negligible).
//   - Lenth's pseudo standard error (otherwise; Lenth 1989): s0 = 1.5 median |c_j| over all N - 1
//     contrasts, PSE = 1.5 median{|c_j| : |c_j| < 2.5 s0}, df = (N - 1) / 3.
// The CI of each effect is estimate +- t_{(1+confidence)/2, df} SE ("margin"); an effect is
// distinguishable from zero if its CI excludes 0. The simultaneous margin uses
// t_{(1+confidence^(1/m))/2, df} with m the number of effects reported (Sidak; Lenth's SME), so
// all m CIs cover together with probability >= confidence.
#pragma once

#include <string_view>
#include <vector>

#include "stats/fractional_factorial.h"

namespace codelevel::stats {

// Fewest pure higher-order contrasts that are pooled as the error estimate instead of Lenth's PSE.
inline constexpr int kMinPooledContrasts = 10;

// How the standard error of the effects was estimated.
enum class EffectErrorMethod {
  replicates,              // pooled variance of the agents within each run
  higher_order_contrasts,  // pooled contrasts holding only three-factor and higher interactions
  lenth_pse,               // Lenth's pseudo standard error of all contrasts
};

// The method's id ("replicates", "higher-order-contrasts", "lenth-pse").
std::string_view effect_error_method_name(EffectErrorMethod method);

// One contrast column's estimate.
struct EffectEstimate {
  AliasSet alias;                // the contrast and its main effects / 2FIs (empty: higher order)
  double estimate = 0.0;         // mean(high) - mean(low), response units
  double lo = 0.0;               // CI lower end, response units
  double hi = 0.0;               // CI upper end, response units
  bool distinguishable = false;  // the CI excludes 0
  bool simultaneous = false;     // |estimate| > the simultaneous margin
};

// Every effect of a design and how its uncertainty was estimated.
struct FactorialEffects {
  EffectErrorMethod method = EffectErrorMethod::lenth_pse;  // error estimate used
  double confidence = 0.95;                                 // two-sided coverage of each CI
  double standard_error = 0.0;                              // SE of every contrast, response units
  double df = 0.0;                                          // degrees of freedom of the t quantile
  double margin = 0.0;                                      // CI half-width t * SE, response units
  double simultaneous_margin = 0.0;  // Sidak-adjusted half-width over the reported effects
  int error_contrasts = 0;           // contrasts behind the error (pooled or Lenth), else 0
  double lenth_pse = 0.0;  // Lenth's pseudo standard error of all N - 1 contrasts, whatever the
                           // method (a check of the pooled error: it assumes nothing about
                           // higher-order interactions), response units
  int replicates_min = 0;  // fewest values in a run
  int replicates_max = 0;  // most values in a run
  std::vector<EffectEstimate> effects;  // columns with a main effect or 2FI, by |estimate| desc
  std::vector<EffectEstimate> higher;   // columns with only longer interactions, by |estimate| desc
};

// Estimates every contrast of `design` from `responses` (per run in standard order, the values of
// its replicates). Throws InputError if the count of runs differs from design.runs(), a run has no
// value or a value is not finite, or confidence is not in (0, 1).
FactorialEffects estimate_effects(const FractionalFactorial& design,
                                  const std::vector<std::vector<double>>& responses,
                                  double confidence = 0.95);

// Lenth's pseudo standard error of contrasts with absolute values `abs_contrasts`: s0 = 1.5
// median, then 1.5 median of those below 2.5 s0 (0 if none or empty).
double lenth_pseudo_standard_error(const std::vector<double>& abs_contrasts);

// The half-normal plotting position of the i-th smallest (0-based) of m absolute contrasts:
// Phi^-1(0.5 + 0.5 (i + 0.5) / m).
double half_normal_quantile(int i, int m);

}  // namespace codelevel::stats
