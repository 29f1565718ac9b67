#include "algos/trust_region.h"

namespace codelevel {

Real max_probability_ratio(const Eigen::Ref<const Vector>& new_log_probs,
                           const Eigen::Ref<const Vector>& sample_log_probs) {
  return std::exp((new_log_probs - sample_log_probs).maxCoeff());
}

TrustRegionStats trust_region_stats(const GaussianPolicy& new_policy,
                                    const Eigen::Ref<const Matrix>& obs,
                                    const Eigen::Ref<const Matrix>& actions,
                                    const Eigen::Ref<const Vector>& sample_log_probs,
                                    const Eigen::Ref<const Matrix>& old_mean,
                                    const Eigen::Ref<const Vector>& old_log_std) {
  GaussianPolicyWorkspace ws;
  new_policy.forward(obs, ws);
  Vector lp(obs.cols());
  new_policy.log_prob(ws, actions, lp);
  TrustRegionStats s;
  Vector kl(obs.cols());
  new_policy.kl(old_mean, old_log_std, ws, kl);  // the KL the policy's own math defines
  s.mean_kl = kl.mean();
  s.max_kl = kl.maxCoeff();
  s.max_ratio = max_probability_ratio(lp, sample_log_probs);
  return s;
}

}  // namespace codelevel
