// CtsPolicy of [M]: a mean MLP obs -> 64 -> 64 -> act (tanh) plus a state-independent log_std
// (init 0), packed in ONE flat parameter vector: [mean-net params..., log_std (act_dim)].
// Optimisers, gradient clipping, CG and TRPO all operate on that flat vector (params()).
// Its log-likelihood, entropy and KL are [M]'s (diag_gaussian.h) unless sigma_as_variance is set,
// which gives the paper-era code's (paper_era_gaussian.h); sampling is the same in both.
#pragma once

#include <vector>

#include "algos/diag_gaussian.h"
#include "algos/initialization.h"
#include "algos/mlp.h"
#include "algos/paper_era_gaussian.h"
#include "algos/real.h"
#include "common/rng.h"

namespace codelevel {

class GaussianPolicy;

// Per-batch buffers of a GaussianPolicy (sized once, reused every minibatch).
struct GaussianPolicyWorkspace {
  MlpWorkspace mlp;  // mean-network activations; mlp.output() is the mean (act_dim x batch)
  Matrix d_mean;     // scratch dLoss/dmean (act_dim x batch)
  Vector d_log_std;  // scratch dLoss/dlog_std (act_dim)
  // Sizes the buffers for `policy` and `batch` samples (no-op if unchanged).
  void resize(const GaussianPolicy& policy, int batch);
  // Number of samples.
  int batch() const { return mlp.batch(); }
  // Mean of the last forward pass (act_dim x batch).
  const Matrix& mean() const { return mlp.output(); }
};

class GaussianPolicy {
 public:
  GaussianPolicy() = default;
  // Policy for obs_dim-dimensional observations and act_dim-dimensional actions. Parameters
  // are zero until initialize() is called (log_std is 0 either way).
  GaussianPolicy(int obs_dim, int act_dim, std::vector<int> hidden = {64, 64},
                 Activation activation = Activation::kTanh);

  // Observation dimension.
  int obs_dim() const { return net_.in_dim(); }
  // Action dimension.
  int act_dim() const { return net_.out_dim(); }
  // Total parameters: mean-net params + act_dim.
  int num_params() const { return net_.num_params() + act_dim(); }
  // The mean network (its parameters are params()[0 : mean_net().num_params()).
  const Mlp& mean_net() const { return net_; }
  // Flat parameter vector [mean-net..., log_std].
  Vector& params() { return params_; }
  const Vector& params() const { return params_; }
  // View of log_std inside params() (act_dim).
  Eigen::Map<Vector> log_std() { return {params_.data() + net_.num_params(), act_dim()}; }
  Eigen::Map<const Vector> log_std() const {
    return {params_.data() + net_.num_params(), act_dim()};
  }

  // Selects the paper-era ([P]) math that treats exp(log_std) as the variance (true) or [M]'s.
  void set_sigma_as_variance(bool on) { sigma_as_variance_ = on; }
  // Whether the paper-era math is selected.
  bool sigma_as_variance() const { return sigma_as_variance_; }

  // Initialises the mean net (orthogonal: sqrt2 hidden, 0.01 head; xavier; normal) and sets
  // log_std = 0.
  void initialize(InitScheme scheme, Rng& rng);

  // Draws a = mu(s) + sigma ⊙ eps, eps ~ N(0, I) (act_dim normals from rng, in order); writes
  // the action (act_dim) and returns its log-prob. Uses an internal batch-1 workspace.
  Real sample(const Eigen::Ref<const Vector>& obs, Rng& rng, Eigen::Ref<Vector> action);
  // Deterministic mean action mu(s) (act_dim).
  void mean_action(const Eigen::Ref<const Vector>& obs, Eigen::Ref<Vector> action);

  // Forward pass of the mean network on obs (obs_dim x n); resizes ws to n. Mean in ws.mean().
  void forward(const Eigen::Ref<const Matrix>& obs, GaussianPolicyWorkspace& ws) const;
  // Forward pass on obs already written to ws.mlp.input().
  void forward(GaussianPolicyWorkspace& ws) const;
  // Means of a batch of observations (act_dim x n) written to `mean` (convenience; allocates ws).
  void compute_mean(const Eigen::Ref<const Matrix>& obs, Matrix& mean) const;

  // Log-probs (batch) of actions (act_dim x batch) under the last forward pass in ws.
  void log_prob(const GaussianPolicyWorkspace& ws, const Eigen::Ref<const Matrix>& actions,
                Eigen::Ref<Vector> out) const;
  // Entropy (nats, state-independent) as the policy's math defines it: the true entropy of the
  // sampling distribution ([M]) or, with sigma_as_variance, [P]'s formula.
  Real entropy() const {
    return sigma_as_variance_ ? paper_gaussian_entropy(log_std())
                              : diag_gaussian_entropy(log_std());
  }
  // Per-state KL(old || pi_theta) (batch) under the last forward pass in ws; old_mean is
  // act_dim x ws.batch().
  void kl(const Eigen::Ref<const Matrix>& old_mean, const Eigen::Ref<const Vector>& old_log_std,
          const GaussianPolicyWorkspace& ws, Eigen::Ref<Vector> out) const;

  // Gradient w.r.t. params() of  sum_i w_i log pi(a_i | s_i) + entropy_weight * H, using the last
  // forward pass in ws. weights and actions have ws.batch() columns. grad has num_params().
  void weighted_log_prob_gradient(GaussianPolicyWorkspace& ws,
                                  const Eigen::Ref<const Matrix>& actions,
                                  const Eigen::Ref<const Vector>& weights, Real entropy_weight,
                                  Eigen::Ref<Vector> grad) const;

  // Gradient w.r.t. params() of mean_i KL(old_i || pi_theta(.|s_i)) (old fixed), using the last
  // forward pass in ws. old_mean is act_dim x ws.batch().
  void kl_gradient(GaussianPolicyWorkspace& ws, const Eigen::Ref<const Matrix>& old_mean,
                   const Eigen::Ref<const Vector>& old_log_std, Eigen::Ref<Vector> grad) const;

  // Generic backward: grad = (dMean-net VJP of d_mean) ++ d_log_std, after forward on ws.
  void backward(GaussianPolicyWorkspace& ws, const Eigen::Ref<const Matrix>& d_mean,
                const Eigen::Ref<const Vector>& d_log_std, Eigen::Ref<Vector> grad) const;

 private:
  Mlp net_;
  Vector params_;
  MlpWorkspace single_;             // batch-1 workspace for sample()/mean_action()
  bool sigma_as_variance_ = false;  // [P] Gaussian math (see set_sigma_as_variance)
};

}  // namespace codelevel
