// Analytic Fisher-vector product of the Gaussian policy, equal to [M]'s double-backprop Hessian
// of mean_i KL(stopgrad(pi_theta)(.|s_i) || pi_theta(.|s_i)) at the current theta, plus damping:
//   F v = (1/m) sum_i J_i^T diag(1/sigma^2) J_i v_mean   (J_i = d mu(s_i) / d theta_mean)
//       ++ 2 v_log_std                                   (Fisher of log sigma is 2 I per state)
//       + damping * v.
// J_i v is a forward-mode JVP through the mean net, J_i^T (.) a backward pass (VJP).
// With the policy's paper-era math (sigma_as_variance, v = exp(log_std) read as the variance) the
// same Hessian is diag(1/v) in the mean block and 1/2 I for log_std.
#pragma once

#include "algos/gaussian_policy.h"
#include "algos/real.h"

namespace codelevel {

class FisherVectorProduct {
 public:
  // Caches the mean-net forward pass of `policy` (current params) on obs (obs_dim x m states).
  // The policy's parameters must not change while this object is used.
  FisherVectorProduct(const GaussianPolicy& policy, const Eigen::Ref<const Matrix>& obs,
                      Real damping);

  // Writes F v + damping v to out (both policy.num_params()).
  void apply(const Eigen::Ref<const Vector>& v, Eigen::Ref<Vector> out);
  // Number of states m in the average.
  int num_states() const { return ws_.batch(); }
  // Damping coefficient.
  Real damping() const { return damping_; }

 private:
  const GaussianPolicy& policy_;
  GaussianPolicyWorkspace ws_;
  Vector inv_var_scaled_;  // 1 / (m sigma^2), act_dim (1 / (m v) with [P]'s math)
  Real log_std_fisher_;    // Fisher of log_std per state: 2 ([M]) or 1/2 ([P])
  Real damping_;
};

}  // namespace codelevel
