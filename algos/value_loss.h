// Value loss of [M] value_loss_gae (paper optimisation 1, spec §2.1), per sample:
//   clipping on:  max((V - V_targ)^2, (V_clip - V_targ)^2),
//                 V_clip = V_old + clamp(V - V_old, -clip_eps, clip_eps)
//   clipping off: (V - V_targ)^2
//   [P] (signed_max): max(V - V_targ, V_clip - V_targ)^2
// averaged over samples with not_done = 1 only (done transitions are dropped). No 0.5 factor.
// V_targ = V_old + raw GAE advantage; V_old = the value net's prediction before the value step.
#pragma once

#include <span>

#include "algos/mlp.h"
#include "algos/real.h"
#include "algos/value_function.h"

namespace codelevel {

// Hyperparameters of the value loss.
struct ValueLossConfig {
  bool clip = true;     // value clipping on/off
  Real clip_eps = 0.2;  // epsilon_v ([M] clip_val_eps; [P] used the policy clip_eps instead)
  // [P]'s bug: keep the larger SIGNED residual max(V - V_targ, V_clip - V_targ), then square it,
  // instead of the larger squared residual ([M]). Only acts with clip on.
  bool signed_max = false;
};

// Value and diagnostics of one evaluation.
struct ValueLossResult {
  Real loss = 0;     // mean over kept samples (0 when none is kept)
  int num_kept = 0;  // number of samples with not_done = 1
};

class ValueLoss {
 public:
  explicit ValueLoss(ValueLossConfig config = {}) : config_(config) {}

  // Loss and gradient (grad: vf.num_params()) on a minibatch: obs (obs_dim x B), targets,
  // old_values, not_done (B). If no sample is kept the loss and gradient are 0 ([M] yields a NaN
  // loss with zero gradients there).
  ValueLossResult evaluate(const ValueFunction& vf, const Eigen::Ref<const Matrix>& obs,
                           const Eigen::Ref<const Vector>& targets,
                           const Eigen::Ref<const Vector>& old_values,
                           const Eigen::Ref<const Vector>& not_done, Eigen::Ref<Vector> grad);

  // Same on the columns `indices` of full-rollout arrays (gathered into internal buffers).
  ValueLossResult evaluate(const ValueFunction& vf, const Eigen::Ref<const Matrix>& obs,
                           const Eigen::Ref<const Vector>& targets,
                           const Eigen::Ref<const Vector>& old_values,
                           const Eigen::Ref<const Vector>& not_done, std::span<const int> indices,
                           Eigen::Ref<Vector> grad);

  // Loss only (no gradient), e.g. for diagnostics on a whole batch.
  ValueLossResult loss_only(const ValueFunction& vf, const Eigen::Ref<const Matrix>& obs,
                            const Eigen::Ref<const Vector>& targets,
                            const Eigen::Ref<const Vector>& old_values,
                            const Eigen::Ref<const Vector>& not_done);

  // Hyperparameters.
  const ValueLossConfig& config() const { return config_; }

 private:
  void resize(const ValueFunction& vf, int batch);
  ValueLossResult compute(const ValueFunction& vf, Real* grad);

  ValueLossConfig config_;
  MlpWorkspace ws_;
  Vector targets_, old_values_, not_done_;  // B
  Matrix d_values_;                         // 1 x B
};

}  // namespace codelevel
