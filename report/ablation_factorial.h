// Paper Figure 1 read as a factorial experiment (exploratory, not registered): per task, the main
// effect of each toggle, each two-way interaction and the simple effects, on the best-lr cells of
// the registered claims (report/ablation_claims.h, best_lr_cells).
//
// - Response of a combination m of the k toggles: y_m, the mean score of its best-lr cell's
//   agents (n_m of them). Every combination weighs the same, so a main effect here can differ
//   from its claim's agent-weighted effect when cells have unequal agents.
// - Main effect of toggle o: mean of y_m over the 2^(k-1) combinations with o on minus the mean
//   over those with o off.
// - Simple effect of o at level l of toggle q: the same over the 2^(k-2) combinations with q = l.
// - Interaction o x q: the simple effect of o at q's first grid value (on) minus that at its
//   second (off). It is symmetric in o and q, and twice the Box-Hunter-Hunter interaction effect
//   (stats/factorial_effects.h's mean(high) - mean(low) of the product column).
// - Each is a contrast sum_m w_m y_m with standard error s sqrt(sum_m w_m^2 / n_m). s is the
//   within-cell sd pooled over every cell of the task (all lrs): s^2 = sum of squared deviations
//   from each cell's mean / df, df = agents - cells.
// - Interval: estimate +- t_{df, (1 + confidence)/2} se, unadjusted for multiplicity. The best lr
//   is chosen on the same agents; the interval ignores that choice. Measured coverage of these
//   intervals: bench/interval_coverage/ablation_coverage.h.
// - Computed only for a task whose every grid cell exists and has >= 2 agents.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "report/ablation_claims.h"
#include "stats/bootstrap.h"

namespace codelevel::report {

// The level of the factorial view's intervals: 95%, unadjusted.
inline constexpr double kAblationFactorialConfidence = 0.95;

// The lowest and highest coverage of these intervals at 95% measured by
// bench/interval_coverage/ablation_coverage on the shipped Walker2d-v2 cells at
// kAblationFactorialCoverageAgents agents: 276 rows (every main effect, simple effect and
// interaction at the shipped means, and the contrasts each toggle's null makes 0; 2, 3 and 5
// agents per cell; both residual pools; 1000 data sets a row, binomial se 0.007). 7 rows lie
// below 0.95, the lowest 0.940 (BENCHMARKS, command D, 2026-12-25, on the 320 shipped agents).
inline constexpr double kAblationFactorialCoverageLow = 0.940;
inline constexpr double kAblationFactorialCoverageHigh = 1.000;
inline constexpr int kAblationFactorialCoverageAgents = 320;  // agents in the simulated cells

// A contrast of combination means with its fixed-effects t interval.
struct FactorialEstimate {
  double value = 0.0;  // the contrast, score units
  double se = 0.0;     // its standard error, score units
  stats::Interval ci;  // value +- t se, score units
};

// The effect of one toggle within each level of another (the two simple effects).
struct SimpleEffects {
  std::size_t within = 0;    // index of the other toggle q into AblationFactorial::toggles
  FactorialEstimate at_on;   // the effect with q at its first grid value
  FactorialEstimate at_off;  // the effect with q at its second grid value
};

// One toggle's main effect and its simple effects within each other toggle.
struct ToggleEffects {
  AblationToggle toggle;              // the optimization
  FactorialEstimate main;             // main effect
  std::vector<SimpleEffects> simple;  // one per other toggle, in toggle order
};

// A two-way interaction: the effect of toggles[a] at toggles[b] on minus at toggles[b] off.
struct FactorialInteraction {
  std::size_t a = 0;           // index into AblationFactorial::toggles (a < b)
  std::size_t b = 0;           // index into AblationFactorial::toggles
  FactorialEstimate estimate;  // the interaction contrast
};

// One task's factorial view.
struct AblationFactorial {
  std::string env;                                   // task (as in AblationTask::env)
  std::size_t cells = 0;                             // grid cells behind the pooled sd
  std::size_t agents = 0;                            // agents behind the pooled sd
  double pooled_sd = 0.0;                            // within-cell sd s, score units
  double df = 0.0;                                   // agents - cells
  double confidence = kAblationFactorialConfidence;  // two-sided level of every interval
  std::vector<AblationToggle> toggles;               // in declared order
  std::vector<ToggleEffects> effects;                // one per toggle, in toggle order
  std::vector<FactorialInteraction> interactions;    // every pair a < b, in (a, b) order
};

// The factorial view of each task whose every cell exists and has >= 2 agents, in task order;
// tasks without such cells, or whose best-lr cells do not hold every combination of `toggles`
// exactly once, are left out. Intervals at `confidence`, in (0, 1).
std::vector<AblationFactorial> ablation_factorials(
    const std::vector<AblationTask>& tasks, const std::vector<AblationToggle>& toggles,
    double confidence = kAblationFactorialConfidence);

}  // namespace codelevel::report
