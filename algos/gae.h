// Generalised advantage estimation exactly as [M] (spec §4.1 step 2), on one rollout of T steps:
//   delta_t = r_t + gamma * V(s_{t+1}) * nd_t - V(s_t),  with V(s_T) := V(s_{T-1}) (the true
//   next state of the last step is never evaluated; it only matters when nd_{T-1} = 1),
//   A_t = delta_t + gamma * lambda * nd_t * A_{t+1}  (sums restart at every done),
//   value target_t = V(s_t) + A_t (raw, unnormalised advantages).
#pragma once

#include "algos/real.h"

namespace codelevel {

// Inputs (length T): rewards (scaled and clipped), values V_old(s_t), not_done (1 if the step did
// not end the episode, else 0). Outputs (resized to T): advantages and value targets.
void compute_gae(const Eigen::Ref<const Vector>& rewards, const Eigen::Ref<const Vector>& values,
                 const Eigen::Ref<const Vector>& not_done, Real gamma, Real lambda,
                 Vector& advantages, Vector& value_targets);

// Discounted reward-to-go within done-segments, R_t = r_t + gamma * nd_t * R_{t+1}, R_T = 0
// ([M] `returns`; only used by value_calc = time and the value diagnostics).
void discounted_returns(const Eigen::Ref<const Vector>& rewards,
                        const Eigen::Ref<const Vector>& not_done, Real gamma, Vector& returns);

}  // namespace codelevel
