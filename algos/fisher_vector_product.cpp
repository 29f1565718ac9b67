#include "algos/fisher_vector_product.h"

namespace codelevel {

FisherVectorProduct::FisherVectorProduct(const GaussianPolicy& policy,
                                         const Eigen::Ref<const Matrix>& obs, Real damping)
    : policy_(policy), damping_(damping) {
  policy_.forward(obs, ws_);
  const Real m = static_cast<Real>(obs.cols());
  // The mean block's precision: 1/sigma^2 ([M]) or, with [P]'s math, 1/v = 1/exp(log_std).
  const Real power = policy_.sigma_as_variance() ? Real(-1) : Real(-2);
  inv_var_scaled_ = ((power * policy_.log_std().array()).exp() / m).matrix();
  log_std_fisher_ = policy_.sigma_as_variance() ? Real(0.5) : Real(2);
}

void FisherVectorProduct::apply(const Eigen::Ref<const Vector>& v, Eigen::Ref<Vector> out) {
  const Mlp& net = policy_.mean_net();
  const Real* params = policy_.params().data();
  net.jvp(params, v.data(), ws_.mlp);
  ws_.d_mean = inv_var_scaled_.asDiagonal() * ws_.mlp.jvp_output();
  net.backward(params, ws_.d_mean, ws_.mlp, out.data());
  const int a = policy_.act_dim();
  out.tail(a) = log_std_fisher_ * v.tail(a);
  out += damping_ * v;
}

}  // namespace codelevel
