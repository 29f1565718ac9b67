// PPO clipped-surrogate loss of [M] ppo_step on one minibatch (spec §3, §4.2):
//   A_n = (A - mean) / (std_unbiased + 1e-8)            (per minibatch)
//   r   = exp(log pi_theta(a|s) - log pi_old(a|s))       (old = sampling-time log-probs)
//   L   = -mean(min(r A_n, clip(r, 1-eps, 1+eps) A_n)) - c_ent * H(pi_theta)
// and its analytic gradient w.r.t. the policy's flat parameters (clip_eps = 1e32 gives NoClip).
#pragma once

#include <span>

#include "algos/gaussian_policy.h"
#include "algos/real.h"

namespace codelevel {

// Hyperparameters of the PPO loss.
struct PpoLossConfig {
  Real clip_eps = 0.2;       // ratio clip epsilon (1e32 = no clipping, PPO-NoClip)
  Real entropy_coeff = 0.0;  // c_ent; the loss contains -c_ent * H (negative values allowed)
};

// Value and diagnostics of one evaluation.
struct PpoLossResult {
  Real loss = 0;           // L (minimised)
  Real surrogate = 0;      // mean(min(r A_n, clip(r) A_n))
  Real entropy = 0;        // H(pi_theta) in nats
  Real clip_fraction = 0;  // share of samples whose ratio lies outside [1-eps, 1+eps]
  Real max_ratio = 0;      // max_i r_i
};

class PpoLoss {
 public:
  explicit PpoLoss(PpoLossConfig config = {}) : config_(config) {}

  // Loss and gradient (grad: policy.num_params()) on a whole minibatch: obs (obs_dim x B),
  // actions (act_dim x B), old_log_probs (B), raw advantages (B), B >= 2.
  PpoLossResult evaluate(const GaussianPolicy& policy, const Eigen::Ref<const Matrix>& obs,
                         const Eigen::Ref<const Matrix>& actions,
                         const Eigen::Ref<const Vector>& old_log_probs,
                         const Eigen::Ref<const Vector>& advantages, Eigen::Ref<Vector> grad);

  // Same on the columns `indices` of full-rollout arrays (gathered into internal buffers; no
  // allocation once the buffers have reached the minibatch size).
  PpoLossResult evaluate(const GaussianPolicy& policy, const Eigen::Ref<const Matrix>& obs,
                         const Eigen::Ref<const Matrix>& actions,
                         const Eigen::Ref<const Vector>& old_log_probs,
                         const Eigen::Ref<const Vector>& advantages, std::span<const int> indices,
                         Eigen::Ref<Vector> grad);

  // Hyperparameters.
  const PpoLossConfig& config() const { return config_; }

 private:
  void resize(const GaussianPolicy& policy, int batch);
  PpoLossResult compute(const GaussianPolicy& policy, Eigen::Ref<Vector> grad);

  PpoLossConfig config_;
  GaussianPolicyWorkspace ws_;
  Matrix actions_;                                           // act_dim x B
  Vector old_log_probs_, advantages_, log_probs_, weights_;  // B
};

}  // namespace codelevel
