// Paper Figure 1's claims as registered in reference/studies/ablation.toml, before any of the
// study's agents were trained: per task and per optimization (a two-valued grid axis, "toggle"),
// the best-lr agents with the optimization on against those with it off.
//
// - Best-lr agents: in each combination of the toggles, the value of the lr axis whose agents have
//   the highest mean score (ties: the lower lr index); its agents are the combination's.
// - Effect of toggle o: mean of the best-lr agents with o's first grid value (the optimization
//   on) minus the mean of those with its second (off).
// - Interval: stratified percentile bootstrap, every cell (combination x lr) resampled on its
//   own and the best lr chosen again in each resample, so the interval includes the choice; seed
//   derive_seed(report seed, "ablation-claim/<env>/<toggle>").
// - Test: two-sided Welch t-test of the on agents against the off agents; Holm over the family of
//   every declared toggle on every task of the study, fixed at registration: a claim that cannot
//   be tested (a cell of its task without 2 agents) stays in the family with p = 1, so an
//   untrained task cannot make the others easier to pass.
// - A claim holds when its Holm-adjusted p < alpha (0.05 as registered).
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
  stats::Interval ci;              // bootstrap interval of `effect` (NaN if not tested)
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
// family at level `alpha`; `params` gives the bootstrap's resamples, confidence and report seed.
std::vector<AblationClaim> ablation_claims(const std::vector<AblationTask>& tasks,
                                           const std::vector<AblationToggle>& toggles,
                                           const stats::BootstrapParams& params,
                                           double alpha = kAblationClaimAlpha);

}  // namespace codelevel::report
