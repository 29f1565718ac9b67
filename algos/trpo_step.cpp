#include "algos/trpo_step.h"

#include <cmath>
#include <limits>
#include <numeric>

#include "algos/advantage_normalization.h"
#include "algos/conjugate_gradient.h"
#include "algos/fisher_vector_product.h"

namespace codelevel {

Real trpo_candidate_improvement(Real surrogate_new, Real surrogate_old, Real mean_kl, Real max_kl) {
  if (surrogate_new <= surrogate_old || mean_kl > max_kl)
    return -std::numeric_limits<Real>::infinity();
  return surrogate_new - surrogate_old;
}

int backtracking_line_search(const std::function<Real(int i, Real scale)>& improvement_of,
                             Real expected_full, int num_tries, Real accept_ratio) {
  for (int i = 0; i < num_tries; ++i) {
    const Real scale = std::ldexp(Real(1), -i);
    const Real improve = improvement_of(i, scale);
    const Real expected = expected_full * scale;
    if (improve / expected > accept_ratio && improve > 0) return i;
  }
  return -1;
}

std::vector<int> sample_without_replacement(int n, int m, Rng& rng) {
  std::vector<int> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  for (int k = 0; k < m; ++k) {
    const int j = k + static_cast<int>(rng.below(static_cast<std::uint64_t>(n - k)));
    std::swap(idx[k], idx[j]);
  }
  idx.resize(m);
  return idx;
}

namespace {

// Mean of exp(logp - old) * adv over the batch.
Real surrogate(const Vector& log_probs, const Eigen::Ref<const Vector>& old_log_probs,
               const Vector& adv) {
  return ((log_probs - old_log_probs).array().exp() * adv.array()).mean();
}

}  // namespace

TrpoResult trpo_step(GaussianPolicy& policy, const Eigen::Ref<const Matrix>& obs,
                     const Eigen::Ref<const Matrix>& actions,
                     const Eigen::Ref<const Vector>& old_log_probs,
                     const Eigen::Ref<const Vector>& advantages, const TrpoConfig& config,
                     Rng& rng) {
  const int n = static_cast<int>(obs.cols());
  const int p = policy.num_params();
  TrpoResult res;

  Vector adv(n);
  normalize_advantages(advantages, adv);

  // 1. Surrogate and its gradient at theta0.
  const Vector theta0 = policy.params();
  GaussianPolicyWorkspace ws;
  policy.forward(obs, ws);
  const Matrix mean0 = ws.mean();
  const Vector log_std0 = policy.log_std();
  Vector log_probs(n);
  policy.log_prob(ws, actions, log_probs);
  const Real s0 = surrogate(log_probs, old_log_probs, adv);
  res.surrogate_before = s0;
  res.surrogate_after = s0;
  const Vector weights =
      ((log_probs - old_log_probs).array().exp() * adv.array() / static_cast<Real>(n)).matrix();
  Vector g(p);
  policy.weighted_log_prob_gradient(ws, actions, weights, Real(0), g);

  // 2. Fisher-vector product on a subsample.
  const int m = static_cast<int>(config.fisher_frac_samples * static_cast<Real>(n));
  const std::vector<int> sel = sample_without_replacement(n, m, rng);
  res.fisher_states = m;
  Matrix sub_obs(obs.rows(), m);
  for (int k = 0; k < m; ++k) sub_obs.col(k) = obs.col(sel[k]);
  FisherVectorProduct fvp(policy, sub_obs, config.damping);

  // 3. CG and step size.
  Vector s;
  conjugate_gradient([&fvp](const Vector& v, Vector& out) { fvp.apply(v, out); }, g,
                     config.cg_steps, s);
  Vector fs(p);
  fvp.apply(s, fs);
  res.shs = s.dot(fs);
  const Real beta = std::sqrt(Real(2) * config.max_kl / res.shs);
  res.step_coefficient = beta;
  const Vector full = beta * s;
  const Real expected_full = g.dot(full);
  res.expected_improvement_full = expected_full;
  res.expected_improvement = expected_full;
  if (!std::isfinite(beta) || !std::isfinite(expected_full)) return res;

  // 4. Backtracking line search on all N states.
  Vector kl(n);
  Real last_s = s0, last_kl = 0;
  auto candidate = [&](int, Real scale) {
    policy.params() = theta0 + scale * full;
    policy.forward(ws);
    policy.log_prob(ws, actions, log_probs);
    last_s = surrogate(log_probs, old_log_probs, adv);
    policy.kl(mean0, log_std0, ws, kl);
    last_kl = kl.mean();
    ++res.tries;
    return trpo_candidate_improvement(last_s, s0, last_kl, config.max_kl);
  };
  const int accepted =
      backtracking_line_search(candidate, expected_full, config.max_backtrack, config.accept_ratio);
  res.accepted_step = accepted;
  if (accepted < 0) {
    policy.params() = theta0;
    return res;
  }
  // The accepted candidate was the last one evaluated, so params, last_s, last_kl belong to it.
  const Real scale = std::ldexp(Real(1), -accepted);
  res.surrogate_after = last_s;
  res.improvement = last_s - s0;
  res.expected_improvement = expected_full * scale;
  res.kl = last_kl;
  return res;
}

}  // namespace codelevel
