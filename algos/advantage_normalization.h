// Advantage normalisation inside [M] surrogate_reward (spec §2.10): (A - mean) / (std + 1e-8)
// with the unbiased (n-1) std, per PPO minibatch or over the full TRPO batch.
#pragma once

#include <cmath>
#include <stdexcept>

#include "algos/real.h"

namespace codelevel {

// Writes the normalised advantages of `adv` (n >= 2) to `out` (n); out may alias adv.
inline void normalize_advantages(const Eigen::Ref<const Vector>& adv, Eigen::Ref<Vector> out) {
  const Eigen::Index n = adv.size();
  if (n < 2) throw std::invalid_argument("normalize_advantages: need at least 2 samples");
  const Real mean = adv.mean();
  const Real var = (adv.array() - mean).square().sum() / static_cast<Real>(n - 1);
  const Real inv = Real(1) / (std::sqrt(var) + Real(1e-8));
  out = ((adv.array() - mean) * inv).matrix();
}

}  // namespace codelevel
