#include "bench/fixtures.h"

#include <numeric>

#include "algos/initialization.h"

namespace codelevel::bench {

GaussianPolicy make_policy(int obs_dim, int act_dim, std::uint64_t seed) {
  GaussianPolicy policy(obs_dim, act_dim);
  Rng rng(seed);
  policy.initialize(InitScheme::kOrthogonal, rng);
  return policy;
}

ValueFunction make_value_function(int obs_dim, std::uint64_t seed) {
  ValueFunction vf(obs_dim);
  Rng rng(seed);
  vf.initialize(InitScheme::kOrthogonal, rng);
  return vf;
}

SyntheticRollout make_rollout(GaussianPolicy& policy, const ValueFunction& vf, int steps,
                              std::uint64_t seed) {
  Rng rng(seed);
  SyntheticRollout r;
  const int obs_dim = policy.obs_dim(), act_dim = policy.act_dim();
  r.obs.resize(obs_dim, steps);
  r.actions.resize(act_dim, steps);
  r.log_probs.resize(steps);
  r.advantages.resize(steps);
  r.rewards.resize(steps);
  r.not_done.resize(steps);
  for (int t = 0; t < steps; ++t) {
    for (int i = 0; i < obs_dim; ++i) r.obs(i, t) = rng.normal();
  }
  Vector action(act_dim);
  for (int t = 0; t < steps; ++t) {
    r.log_probs(t) = policy.sample(r.obs.col(t), rng, action);
    r.actions.col(t) = action;
    r.advantages(t) = rng.normal();
    r.rewards(t) = rng.normal();
    r.not_done(t) = (t % 97 == 96) ? 0.0 : 1.0;
  }
  vf.predict(r.obs, r.values);
  r.targets = r.values + r.advantages;
  return r;
}

std::vector<std::vector<int>> make_minibatches(int steps, int k, std::uint64_t seed) {
  std::vector<int> order(steps);
  std::iota(order.begin(), order.end(), 0);
  Rng rng(seed);
  rng.shuffle(order);
  std::vector<std::vector<int>> parts(k);
  const int base = steps / k, extra = steps % k;
  int off = 0;
  for (int i = 0; i < k; ++i) {
    const int len = base + (i < extra ? 1 : 0);
    parts[i].assign(order.begin() + off, order.begin() + off + len);
    off += len;
  }
  return parts;
}

}  // namespace codelevel::bench
