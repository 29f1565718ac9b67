#include "algos/gae.h"

#include <stdexcept>

namespace codelevel {

void compute_gae(const Eigen::Ref<const Vector>& rewards, const Eigen::Ref<const Vector>& values,
                 const Eigen::Ref<const Vector>& not_done, Real gamma, Real lambda,
                 Vector& advantages, Vector& value_targets) {
  const Eigen::Index T = rewards.size();
  if (values.size() != T || not_done.size() != T)
    throw std::invalid_argument("compute_gae: length mismatch");
  advantages.resize(T);
  value_targets.resize(T);
  Real next_adv = 0;
  for (Eigen::Index t = T - 1; t >= 0; --t) {
    const Real next_value = t + 1 < T ? values(t + 1) : values(T - 1);
    const Real delta = rewards(t) + gamma * next_value * not_done(t) - values(t);
    next_adv = delta + gamma * lambda * not_done(t) * next_adv;
    advantages(t) = next_adv;
  }
  value_targets = values + advantages;
}

void discounted_returns(const Eigen::Ref<const Vector>& rewards,
                        const Eigen::Ref<const Vector>& not_done, Real gamma, Vector& returns) {
  const Eigen::Index T = rewards.size();
  returns.resize(T);
  Real next = 0;
  for (Eigen::Index t = T - 1; t >= 0; --t) {
    next = rewards(t) + gamma * not_done(t) * next;
    returns(t) = next;
  }
}

}  // namespace codelevel
