// The nine code-level optimizations of the paper (§3), each one named field. This is the only
// place they are declared; the trainer reads each in exactly one spot (see the field comments).
#pragma once

#include "algos/config_options.h"

namespace codelevel {

// Switches of the paper's nine code-level optimizations, in the paper's order.
struct CodeLevelOptimizations {
  // 1. Value-function clipping: per-sample max((V - Vt)^2, (Vclip - Vt)^2) with Vclip =
  //    V_old + clamp(V - V_old, -value_clip_eps, value_clip_eps). Read by ValueLoss.
  bool value_clipping = true;
  // Clip width of value clipping (value units); the paper-era code used the policy's clip_eps.
  double value_clip_eps = 0.2;
  // 2. Reward scaling: "returns" (divide by the std of a discounted running return), "rewards"
  //    (z-score of raw rewards, mean added back) or "none". Read by RewardScaler.
  RewardScalingMode reward_scaling = RewardScalingMode::kReturns;
  // 3. Orthogonal initialization with layer scaling ("orthogonal") or "xavier" (uniform, gain 1).
  //    Read by GaussianPolicy::initialize / ValueFunction::initialize.
  InitScheme initialization = InitScheme::kOrthogonal;
  // 4. Adam learning-rate annealing: lr_i = lr_0 (1 - i / iterations) for both networks.
  //    Read by Trainer::learning_rate_factor.
  bool lr_annealing = true;
  // 5. Reward clipping after scaling to [-reward_clipping, reward_clipping]; <= 0 is off. Has no
  //    effect with reward_scaling = "none". Read by RewardScaler.
  double reward_clipping = 10.0;
  // 6. Observation normalization: running per-dimension z-score (update, then normalize).
  //    Read by ObservationNormalizer.
  bool observation_normalization = true;
  // 7. Observation clipping after normalization to [-c, c]; <= 0 is off. Read by
  //    ObservationNormalizer (applies only with observation_normalization on).
  double observation_clipping = 10.0;
  // 8. Hyperbolic tangent activations in both networks ("tanh") or "relu". Read by Mlp.
  Activation activation = Activation::kTanh;
  // 9. Global L2 gradient clipping of the policy gradient in each PPO minibatch step; <= 0 is
  //    off. TRPO ignores it (as the released code). Read by Trainer::ppo_policy_step.
  double gradient_clipping = -1.0;
};

}  // namespace codelevel
