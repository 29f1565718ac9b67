// Trust-region diagnostics of [M] paper_constraints_logging (spec §7): per-state
// KL(pi_old(.|s_i) || pi_new(.|s_i)) (mean, plus the max the paper's appendix plots) and the
// maximum probability ratio max_i exp(log pi_new(a_i|s_i) - log pi_sample(a_i|s_i)).
#pragma once

#include "algos/gaussian_policy.h"
#include "algos/real.h"

namespace codelevel {

// Summary of how far a policy update moved.
struct TrustRegionStats {
  Real mean_kl = 0;    // mean_i KL(old || new)
  Real max_kl = 0;     // max_i KL(old || new)
  Real max_ratio = 0;  // max_i exp(logp_new - logp_sample)
};

// max_i exp(new_log_probs_i - sample_log_probs_i).
Real max_probability_ratio(const Eigen::Ref<const Vector>& new_log_probs,
                           const Eigen::Ref<const Vector>& sample_log_probs);

// All three statistics for `new_policy` on a batch: obs (obs_dim x n), actions (act_dim x n),
// sampling-time log-probs (n), and the pre-update policy's means (act_dim x n) and log_std.
TrustRegionStats trust_region_stats(const GaussianPolicy& new_policy,
                                    const Eigen::Ref<const Matrix>& obs,
                                    const Eigen::Ref<const Matrix>& actions,
                                    const Eigen::Ref<const Vector>& sample_log_probs,
                                    const Eigen::Ref<const Matrix>& old_mean,
                                    const Eigen::Ref<const Vector>& old_log_std);

}  // namespace codelevel
