// AAI and ACLI (paper §5, "average algorithmic improvement" and "average code-level
// improvement"), from the four cells of the step-algorithm x code-level-optimisation ablation:
//   AAI  = max{|PPO - TRPO+|, |PPO-M - TRPO|}   (switch the step, optimisations held fixed)
//   ACLI = max{|PPO - PPO-M|, |TRPO+ - TRPO|}   (add the optimisations, step held fixed)
// where each name stands for the mean per-agent score of that algorithm on one task. The paper
// gives point values only; aai_acli_ci adds bootstrap CIs that resample agents within each cell.
#pragma once

#include <span>

#include "stats/bootstrap.h"

namespace codelevel::stats {

// Mean score of each of the four cells on one task (score units, e.g. episode return).
struct CellMeans {
  double ppo = 0.0;        // PPO: PPO step, code-level optimisations on
  double ppo_m = 0.0;      // PPO-M: PPO step, optimisations off
  double trpo = 0.0;       // TRPO: TRPO step, optimisations off
  double trpo_plus = 0.0;  // TRPO+: TRPO step, optimisations on
};

// Per-agent scores of each of the four cells on one task (one value per agent).
struct CellSamples {
  std::span<const double> ppo;        // PPO agents' scores
  std::span<const double> ppo_m;      // PPO-M agents' scores
  std::span<const double> trpo;       // TRPO agents' scores
  std::span<const double> trpo_plus;  // TRPO+ agents' scores
};

// AAI = max{|PPO - TRPO+|, |PPO-M - TRPO|} from cell means.
double aai(const CellMeans& m);

// ACLI = max{|PPO - PPO-M|, |TRPO+ - TRPO|} from cell means.
double acli(const CellMeans& m);

// The mean of each cell's sample.
CellMeans cell_means(const CellSamples& s);

// AAI and ACLI of one task, each with its CI.
struct AaiAcliCi {
  StatCi aai;   // average algorithmic improvement, score units
  StatCi acli;  // average code-level improvement, score units
};

// Point AAI/ACLI from the cell means, and bootstrap CIs: each replicate resamples every cell's
// agents with replacement independently (stratified_bootstrap_ci with strata PPO, PPO-M, TRPO,
// TRPO+ in that order; AAI and ACLI use the same resampled data sets) and recomputes the metric
// from the replicate means. BCa uses the stratified jackknife (leave one agent out of one cell).
// Throws codelevel::InputError if a cell is empty or holds a non-finite value, or if `params` is
// invalid. Note: a
// max of absolute differences is biased upward for small effects; the CI describes that statistic,
// it is not a test of "no difference".
AaiAcliCi aai_acli_ci(const CellSamples& samples, const BootstrapParams& params = {});

}  // namespace codelevel::stats
