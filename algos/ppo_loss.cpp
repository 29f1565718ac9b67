#include "algos/ppo_loss.h"

#include <algorithm>
#include <cmath>

#include "algos/advantage_normalization.h"

namespace codelevel {

void PpoLoss::resize(const GaussianPolicy& policy, int batch) {
  ws_.resize(policy, batch);
  actions_.resize(policy.act_dim(), batch);
  old_log_probs_.resize(batch);
  advantages_.resize(batch);
  log_probs_.resize(batch);
  weights_.resize(batch);
}

PpoLossResult PpoLoss::evaluate(const GaussianPolicy& policy, const Eigen::Ref<const Matrix>& obs,
                                const Eigen::Ref<const Matrix>& actions,
                                const Eigen::Ref<const Vector>& old_log_probs,
                                const Eigen::Ref<const Vector>& advantages,
                                Eigen::Ref<Vector> grad) {
  resize(policy, static_cast<int>(obs.cols()));
  ws_.mlp.input() = obs;
  actions_ = actions;
  old_log_probs_ = old_log_probs;
  advantages_ = advantages;
  return compute(policy, grad);
}

PpoLossResult PpoLoss::evaluate(const GaussianPolicy& policy, const Eigen::Ref<const Matrix>& obs,
                                const Eigen::Ref<const Matrix>& actions,
                                const Eigen::Ref<const Vector>& old_log_probs,
                                const Eigen::Ref<const Vector>& advantages,
                                std::span<const int> indices, Eigen::Ref<Vector> grad) {
  const int b = static_cast<int>(indices.size());
  resize(policy, b);
  // The networks read the minibatch's observation columns in place (no gathered copy).
  ws_.mlp.set_input_columns(obs, indices);
  for (int i = 0; i < b; ++i) {
    const int k = indices[i];
    actions_.col(i) = actions.col(k);
    old_log_probs_(i) = old_log_probs(k);
    advantages_(i) = advantages(k);
  }
  return compute(policy, grad);
}

PpoLossResult PpoLoss::compute(const GaussianPolicy& policy, Eigen::Ref<Vector> grad) {
  const Eigen::Index b = advantages_.size();
  normalize_advantages(advantages_, advantages_);
  policy.forward(ws_);
  policy.log_prob(ws_, actions_, log_probs_);
  const Real lo = Real(1) - config_.clip_eps, hi = Real(1) + config_.clip_eps;
  const Real inv_b = Real(1) / static_cast<Real>(b);
  PpoLossResult res;
  Real surrogate = 0, clipped = 0, max_ratio = 0;
  for (Eigen::Index i = 0; i < b; ++i) {
    const Real r = std::exp(log_probs_(i) - old_log_probs_(i));
    const Real a = advantages_(i);
    const Real rc = std::clamp(r, lo, hi);
    const Real unclipped_term = r * a, clipped_term = rc * a;
    // d/dlogp of the min: the unclipped branch contributes r*A; the clipped branch only differs
    // from it when r is outside [lo, hi], where clamp has zero derivative. Ties split evenly in
    // torch.min and give r*A in total.
    weights_(i) = unclipped_term <= clipped_term ? -unclipped_term * inv_b : Real(0);
    surrogate += std::min(unclipped_term, clipped_term);
    if (r < lo || r > hi) clipped += 1;
    max_ratio = std::max(max_ratio, r);
  }
  res.surrogate = surrogate * inv_b;
  res.entropy = policy.entropy();
  res.loss = -res.surrogate - config_.entropy_coeff * res.entropy;
  res.clip_fraction = clipped * inv_b;
  res.max_ratio = max_ratio;
  policy.weighted_log_prob_gradient(ws_, actions_, weights_, -config_.entropy_coeff, grad);
  return res;
}

}  // namespace codelevel
