// Reward scaling and reward clipping, in double (paper optimisations 2 and 5; [M] RewardFilter /
// ZFilter, spec §2.2 and §2.5), applied to every raw env reward r:
//   kReturns: ret <- gamma * ret + r; push ret into a scalar RunningStat;
//             r' = r / (std(ret) + 1e-8)  (no mean subtraction)
//   kRewards: push r into a scalar RunningStat; r' = (r - mean) / (std + 1e-8) + mean
//   kNone:    r' = r, and NO clipping.
// then, for kReturns / kRewards, if reward_clip > 0: r' = clip(r', -reward_clip, reward_clip).
// reset() sets ret = 0; the trainer must call it at every env reset (episode end and iteration
// start, [M]). With never_reset_return = true ([P] behaviour) reset() is a no-op. The RunningStat
// itself is never reset.
#pragma once

#include <string_view>

#include "algos/config_options.h"
#include "algos/real.h"
#include "algos/running_stat.h"

namespace codelevel {

// Parses "returns" / "rewards" / "none"; throws InputError naming the value otherwise.
RewardScalingMode parse_reward_scaling_mode(std::string_view name);

class RewardScaler {
 public:
  // gamma: discount of the running return (config gamma, 0.99). reward_clip <= 0: no clipping.
  explicit RewardScaler(RewardScalingMode mode = RewardScalingMode::kReturns, StatReal gamma = 0.99,
                        StatReal reward_clip = 10.0, bool never_reset_return = false,
                        bool first_sample_quirk = true);

  // Scales (updating the statistics) and clips one raw reward; returns the training reward.
  StatReal scale(StatReal raw_reward);
  // Sets the running return to 0 (no-op with never_reset_return).
  void reset();

  // Mode.
  RewardScalingMode mode() const { return mode_; }
  // Clip bound applied after scaling (<= 0: off).
  StatReal reward_clip() const { return reward_clip_; }
  // Discounted running return ret (kReturns).
  StatReal running_return() const { return ret_; }
  // Restores ret (checkpoints).
  void set_running_return(StatReal r) { ret_ = r; }
  // Running statistics of ret (kReturns) or of raw rewards (kRewards).
  const RunningStat& stat() const { return stat_; }
  RunningStat& mutable_stat() { return stat_; }

 private:
  RewardScalingMode mode_;
  StatReal gamma_;
  StatReal reward_clip_;
  bool never_reset_;
  StatReal ret_ = 0;
  RunningStat stat_;
};

}  // namespace codelevel
