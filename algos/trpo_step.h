// TRPO policy step of [M] trpo_step (spec §4.4) on the full rollout batch:
//  1. A_n = full-batch normalised advantages; S(theta) = mean(exp(logp_theta - logp_old) A_n);
//     S0 = S(theta0), g = grad S(theta0).
//  2. FVP on int(fisher_frac_samples * N) states drawn without replacement from `rng`
//     (partial Fisher-Yates), damping added.
//  3. s = CG(F, g) with exactly cg_steps iterations; beta = sqrt(2 delta / s^T F s);
//     full = beta s; expected = g . full.
//  4. For i = 0..max_backtrack-1: theta = theta0 + full 2^-i; reject if S_new <= S0 or
//     mean_i KL(pi_theta0 || pi_theta) over all N states > delta; otherwise accept if
//     (S_new - S0) / (expected 2^-i) > accept_ratio (0.1) and S_new - S0 > 0.
//     If nothing is accepted theta = theta0 (no update). TRPO never clips gradients.
#pragma once

#include <functional>
#include <vector>

#include "algos/gaussian_policy.h"
#include "algos/real.h"
#include "common/rng.h"

namespace codelevel {

// Hyperparameters of the TRPO step.
struct TrpoConfig {
  Real max_kl = 0.01;              // delta, bound on mean KL(old || new) (nats)
  Real damping = 0.1;              // added to the Fisher-vector product
  Real fisher_frac_samples = 0.1;  // share of states used for the FVP
  int cg_steps = 10;               // CG iterations (fixed)
  int max_backtrack = 10;          // line-search tries (halvings)
  Real accept_ratio = 0.1;         // minimum improvement / expected improvement
};

// Diagnostics of one TRPO step.
struct TrpoResult {
  int accepted_step = -1;              // i of the accepted step full * 2^-i, or -1 (no update)
  Real surrogate_before = 0;           // S0
  Real surrogate_after = 0;            // S at the final parameters (S0 if nothing accepted)
  Real improvement = 0;                // S_after - S0 (0 if nothing accepted)
  Real expected_improvement = 0;       // g . full * 2^-i of the accepted step (full step if none)
  Real expected_improvement_full = 0;  // g . full
  Real kl = 0;                         // mean KL(old || new) at the final parameters
  Real step_coefficient = 0;           // beta
  Real shs = 0;                        // s^T F s (damped)
  int fisher_states = 0;               // number of states in the FVP
  int tries = 0;                       // line-search candidates evaluated
};

// Line-search decision for one candidate: S_new - S0, or -infinity if the candidate is rejected
// (S_new <= S0 or mean KL > max_kl).
Real trpo_candidate_improvement(Real surrogate_new, Real surrogate_old, Real mean_kl, Real max_kl);

// Backtracking line search of [M]: for i = 0..num_tries-1, improve = improvement_of(i, 2^-i);
// returns the first i with improve / (expected_full 2^-i) > accept_ratio and improve > 0, or -1.
int backtracking_line_search(const std::function<Real(int i, Real scale)>& improvement_of,
                             Real expected_full, int num_tries, Real accept_ratio = 0.1);

// Indices of m = int(fraction * n) distinct states out of n, drawn with a partial Fisher-Yates
// shuffle (j = k + rng.below(n - k) for k = 0..m-1).
std::vector<int> sample_without_replacement(int n, int m, Rng& rng);

// One TRPO step: updates policy.params() in place. obs (obs_dim x N), actions (act_dim x N),
// old_log_probs = sampling-time log-probs (N), raw advantages (N).
TrpoResult trpo_step(GaussianPolicy& policy, const Eigen::Ref<const Matrix>& obs,
                     const Eigen::Ref<const Matrix>& actions,
                     const Eigen::Ref<const Vector>& old_log_probs,
                     const Eigen::Ref<const Vector>& advantages, const TrpoConfig& config,
                     Rng& rng);

}  // namespace codelevel
