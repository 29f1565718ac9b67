#include "algos/gaussian_policy.h"

namespace codelevel {

void GaussianPolicyWorkspace::resize(const GaussianPolicy& policy, int batch) {
  mlp.resize(policy.mean_net(), batch);
  d_mean.resize(policy.act_dim(), batch);
  d_log_std.resize(policy.act_dim());
}

GaussianPolicy::GaussianPolicy(int obs_dim, int act_dim, std::vector<int> hidden,
                               Activation activation)
    : net_(obs_dim, act_dim, std::move(hidden), activation),
      params_(Vector::Zero(net_.num_params() + act_dim)),
      single_(net_, 1) {}

void GaussianPolicy::initialize(InitScheme scheme, Rng& rng) {
  initialize_mlp(net_, params_.data(), scheme, kHiddenGain, kPolicyHeadGain, rng);
  log_std().setZero();
}

Real GaussianPolicy::sample(const Eigen::Ref<const Vector>& obs, Rng& rng,
                            Eigen::Ref<Vector> action) {
  single_.input() = obs;
  net_.forward(params_.data(), single_);
  const auto ls = log_std();
  for (int j = 0; j < act_dim(); ++j)
    action(j) = single_.output()(j, 0) + std::exp(ls(j)) * rng.normal();
  Real lp = 0;
  if (sigma_as_variance_) {
    paper_gaussian_log_prob(single_.output(), ls, action, Eigen::Map<Vector>(&lp, 1));
  } else {
    diag_gaussian_log_prob(single_.output(), ls, action, Eigen::Map<Vector>(&lp, 1));
  }
  return lp;
}

void GaussianPolicy::mean_action(const Eigen::Ref<const Vector>& obs, Eigen::Ref<Vector> action) {
  single_.input() = obs;
  net_.forward(params_.data(), single_);
  action = single_.output().col(0);
}

void GaussianPolicy::forward(const Eigen::Ref<const Matrix>& obs,
                             GaussianPolicyWorkspace& ws) const {
  ws.resize(*this, static_cast<int>(obs.cols()));
  ws.mlp.input() = obs;
  net_.forward(params_.data(), ws.mlp);
}

void GaussianPolicy::forward(GaussianPolicyWorkspace& ws) const {
  net_.forward(params_.data(), ws.mlp);
}

void GaussianPolicy::compute_mean(const Eigen::Ref<const Matrix>& obs, Matrix& mean) const {
  GaussianPolicyWorkspace ws;
  forward(obs, ws);
  mean = ws.mean();
}

void GaussianPolicy::log_prob(const GaussianPolicyWorkspace& ws,
                              const Eigen::Ref<const Matrix>& actions,
                              Eigen::Ref<Vector> out) const {
  if (sigma_as_variance_) {
    paper_gaussian_log_prob(ws.mean(), log_std(), actions, out);
  } else {
    diag_gaussian_log_prob(ws.mean(), log_std(), actions, out);
  }
}

void GaussianPolicy::kl(const Eigen::Ref<const Matrix>& old_mean,
                        const Eigen::Ref<const Vector>& old_log_std,
                        const GaussianPolicyWorkspace& ws, Eigen::Ref<Vector> out) const {
  if (sigma_as_variance_) {
    paper_gaussian_kl(old_mean, old_log_std, ws.mean(), log_std(), out);
  } else {
    diag_gaussian_kl(old_mean, old_log_std, ws.mean(), log_std(), out);
  }
}

void GaussianPolicy::weighted_log_prob_gradient(GaussianPolicyWorkspace& ws,
                                                const Eigen::Ref<const Matrix>& actions,
                                                const Eigen::Ref<const Vector>& weights,
                                                Real entropy_weight,
                                                Eigen::Ref<Vector> grad) const {
  const auto ls = log_std();
  if (sigma_as_variance_) {
    // [P], v = exp(log_std): d log pi / d mu = (a - mu) / v ;
    // d log pi / d log_std = 1/2 (a - mu)^2 / v - 1 ; d H / d log_std = 1/2.
    const auto inv_v = (-ls.array()).exp();
    ws.d_mean = actions - ws.mean();
    ws.d_log_std.setConstant(Real(0.5) * entropy_weight - weights.sum());
    for (Eigen::Index i = 0; i < ws.d_mean.cols(); ++i) {
      auto col = ws.d_mean.col(i).array();
      ws.d_log_std.array() += (Real(0.5) * weights(i)) * col.square() * inv_v;
      col *= weights(i) * inv_v;
    }
    backward(ws, ws.d_mean, ws.d_log_std, grad);
    return;
  }
  // d log pi / d mu = (a - mu) / sigma^2 ; d log pi / d log sigma = z^2 - 1, z = (a - mu)/sigma.
  const auto inv_var = (Real(-2) * ls.array()).exp();
  ws.d_mean = actions - ws.mean();  // (a - mu)
  ws.d_log_std.setConstant(entropy_weight - weights.sum());
  for (Eigen::Index i = 0; i < ws.d_mean.cols(); ++i) {
    auto col = ws.d_mean.col(i).array();
    ws.d_log_std.array() += weights(i) * col.square() * inv_var;
    col *= weights(i) * inv_var;
  }
  backward(ws, ws.d_mean, ws.d_log_std, grad);
}

void GaussianPolicy::kl_gradient(GaussianPolicyWorkspace& ws,
                                 const Eigen::Ref<const Matrix>& old_mean,
                                 const Eigen::Ref<const Vector>& old_log_std,
                                 Eigen::Ref<Vector> grad) const {
  const Real inv_n = Real(1) / static_cast<Real>(ws.batch());
  const auto ls = log_std();
  if (sigma_as_variance_) {
    // [P] KL(p||q), v = exp(log_std): dKL/dmu_q = (mu_q - mu_p)/v_q ;
    // dKL/dlog_std_q = 1/2 [1 - (v_p + (mu_q - mu_p)^2) / v_q].
    const auto inv_v = (-ls.array()).exp();
    ws.d_mean = ws.mean() - old_mean;
    ws.d_log_std = (Real(0.5) * (Real(1) - old_log_std.array().exp() * inv_v) -
                    Real(0.5) * inv_n * ws.d_mean.array().square().rowwise().sum() * inv_v)
                       .matrix();
    for (Eigen::Index i = 0; i < ws.d_mean.cols(); ++i) ws.d_mean.col(i).array() *= inv_v * inv_n;
    backward(ws, ws.d_mean, ws.d_log_std, grad);
    return;
  }
  // KL(p||q), q = pi_theta: dKL/dmu_q = (mu_q - mu_p)/s_q^2 ;
  // dKL/dlog s_q = 1 - (s_p^2 + (mu_q - mu_p)^2) / s_q^2.
  const auto inv_var = (Real(-2) * ls.array()).exp();
  ws.d_mean = ws.mean() - old_mean;
  const Real n = static_cast<Real>(ws.batch());
  ws.d_log_std = (n * (Real(1) - (Real(2) * old_log_std.array()).exp() * inv_var) -
                  ws.d_mean.array().square().rowwise().sum() * inv_var)
                     .matrix() *
                 inv_n;
  for (Eigen::Index i = 0; i < ws.d_mean.cols(); ++i) ws.d_mean.col(i).array() *= inv_var * inv_n;
  backward(ws, ws.d_mean, ws.d_log_std, grad);
}

void GaussianPolicy::backward(GaussianPolicyWorkspace& ws, const Eigen::Ref<const Matrix>& d_mean,
                              const Eigen::Ref<const Vector>& d_log_std,
                              Eigen::Ref<Vector> grad) const {
  net_.backward(params_.data(), d_mean, ws.mlp, grad.data());
  grad.tail(act_dim()) = d_log_std;
}

}  // namespace codelevel
