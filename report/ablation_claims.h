// Paper Figure 1's claims as registered in reference/studies/ablation.toml, before any of the
// study's agents were trained: per task and per optimization (a two-valued grid axis, "toggle"),
// the best-lr agents with the optimization on against those with it off.
//
// - Best-lr agents: in each combination of the toggles, the value of the lr axis whose agents have
//   the highest mean score (ties: the lower lr index); its agents are the combination's.
// - Effect of toggle o: mean of the best-lr agents with o's first grid value (the optimization
//   on) minus the mean of those with its second (off).
// - Test: two-sided Welch t-test of the on agents against the off agents; Holm over the family of
//   every declared toggle on every task of the study, fixed at registration: a claim that cannot
//   be tested (a cell of its task without 2 agents) stays in the family with p = 1, so an
//   untrained task cannot make the others easier to pass.
// - A claim holds when its Holm-adjusted p < alpha (0.05 as registered).
// - Interval: Welch's t interval of the effect (the test inverted) at the confidence of the
//   claim's Holm step, so it excludes 0 exactly when the claim holds. With the m claims sorted
//   by p (stable) and r of them holding: the claim at 0-based rank k < r is at 1 - alpha/(m - k)
//   (the level its step tests at); every other at 1 - alpha/(m - r) (the step where Holm stops).
//   A tested claim with zero standard error gets the whole line (its p is 1).
// - Why this interval (bench/interval_coverage/ablation_coverage.h; the shipped Walker2d-v2
//   cells as the truth, 2, 3 and 5 agents per cell, two residual pools, 1000 data sets a row):
//   - the stratified percentile bootstrap printed before (best lr chosen again per resample)
//     covered 0.76-0.88 at 2 agents, 0.86-0.92 at 3 and 0.89-0.95 at 5 (nominal 0.95). It
//     excluded 0 where the claim did not hold: LR annealing agreed with its verdict in 0.02-0.19;
//   - this interval covered 1.000 in every row (levels 0.992-0.994) and always agreed with the
//     verdict; under each toggle's null the registered rule made no false claim (0.000);
//   - it is conservative: Welch counts the spread between combinations (the other toggles'
//     effects) as noise, so it is 1650-3430 wide. A fixed-effects t interval (within-cell sd
//     pooled over the 64 cells) covered 0.96-0.98 at 0.95, 370-600 wide, with false claims at
//     most 0.006. It is not the registered test, so it decides nothing here;
//   - a paired t over the 8 combination pairs has no power for value clipping or reward
//     scaling (0.000-0.006 at the shipped means): their effects interact.
// - Descriptive, no test: whether the best of all combinations has o on.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "stats/bootstrap.h"

namespace codelevel::report {

// The registered test level of Figure 1's claims (reference/studies/ablation.toml).
inline constexpr double kAblationClaimAlpha = 0.05;

// One cell of an ablation grid on one task.
struct AblationCell {
  std::map<std::string, std::string> toggles;  // toggle key -> its value (grid text)
  std::size_t lr_index = 0;                    // position of the cell's lr in the lr axis
  std::vector<double> scores;                  // one per agent, score units
};

// A toggle with its two values in grid order: `on` (the optimization applied) first.
struct AblationToggle {
  std::string key;  // grid key
  std::string on;   // first grid value
  std::string off;  // second grid value
};

// One task of the grid: every cell that exists of it, trained or not.
struct AblationTask {
  std::string env;                  // env id
  std::vector<AblationCell> cells;  // every combination x lr, in any order
  std::size_t expected_cells = 0;   // combinations x lrs of the study's grid
};

// Why a claim has its outcome.
enum class AblationOutcome {
  holds,       // Holm-adjusted p < alpha
  not_shown,   // tested; Holm-adjusted p >= alpha
  not_tested,  // a cell of the task is missing or has fewer than 2 agents
};

// One claim: one toggle on one task.
struct AblationClaim {
  std::string env;                 // env id
  AblationToggle toggle;           // the optimization
  std::size_t cells_ready = 0;     // cells of the task with >= 2 agents
  std::size_t cells_expected = 0;  // cells of the task in the study's grid
  std::size_t n_on = 0;            // best-lr agents with the toggle on
  std::size_t n_off = 0;           // best-lr agents with it off
  double effect = 0.0;             // mean on - mean off, score units (NaN if not tested)
  stats::Interval ci;              // Welch interval of `effect`, score units (NaN if not tested)
  double ci_confidence = 0.0;      // two-sided level of `ci`, its Holm step's (0 if not tested)
  double p = 1.0;                  // Welch two-sided p (1 if not tested)
  double holm_p = 1.0;             // Holm-adjusted over the whole family
  AblationOutcome outcome = AblationOutcome::not_tested;
  bool best_has_on = false;  // the best combination has the toggle on (if tested)
};

// The best-lr agents of `cells`: per combination of `toggles`, the cell with the highest mean
// (ties: the lower lr_index), its index into `cells`; cells without a score are skipped.
std::vector<std::size_t> best_lr_cells(const std::vector<AblationCell>& cells,
                                       const std::vector<AblationToggle>& toggles);

// The claims of every toggle on every task, in task order then toggle order, tested as one Holm
// family at level `alpha`, each with its interval at its Holm step's level.
std::vector<AblationClaim> ablation_claims(const std::vector<AblationTask>& tasks,
                                           const std::vector<AblationToggle>& toggles,
                                           double alpha = kAblationClaimAlpha);

}  // namespace codelevel::report
