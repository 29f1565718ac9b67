#include "algos/reward_scaling.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace codelevel {

RewardScalingMode parse_reward_scaling_mode(std::string_view name) {
  return parse_option<RewardScalingMode>("reward_scaling", name);
}

RewardScaler::RewardScaler(RewardScalingMode mode, StatReal gamma, StatReal reward_clip,
                           bool never_reset_return, bool first_sample_quirk)
    : mode_(mode),
      gamma_(gamma),
      reward_clip_(reward_clip),
      never_reset_(never_reset_return),
      stat_(1, first_sample_quirk) {}

StatReal RewardScaler::scale(StatReal r) {
  StatReal out = r;
  switch (mode_) {
    case RewardScalingMode::kNone:
      return r;
    case RewardScalingMode::kReturns:
      ret_ = gamma_ * ret_ + r;
      stat_.push(ret_);
      out = r / (stat_.std(0) + StatReal(1e-8));
      break;
    case RewardScalingMode::kRewards: {
      stat_.push(r);
      const StatReal mean = stat_.mean()(0);
      out = (r - mean) / (stat_.std(0) + StatReal(1e-8)) + mean;
      break;
    }
  }
  if (reward_clip_ > 0) out = std::clamp(out, -reward_clip_, reward_clip_);
  return out;
}

void RewardScaler::reset() {
  if (!never_reset_) ret_ = 0;
}

}  // namespace codelevel
