#include "algos/fisher_vector_product.h"

namespace codelevel {

FisherVectorProduct::FisherVectorProduct(const GaussianPolicy& policy,
                                         const Eigen::Ref<const Matrix>& obs, Real damping)
    : policy_(policy), damping_(damping) {
  policy_.forward(obs, ws_);
  const Real m = static_cast<Real>(obs.cols());
  inv_var_scaled_ = ((Real(-2) * policy_.log_std().array()).exp() / m).matrix();
}

void FisherVectorProduct::apply(const Eigen::Ref<const Vector>& v, Eigen::Ref<Vector> out) {
  const Mlp& net = policy_.mean_net();
  const Real* params = policy_.params().data();
  net.jvp(params, v.data(), ws_.mlp);
  ws_.d_mean = inv_var_scaled_.asDiagonal() * ws_.mlp.jvp_output();
  net.backward(params, ws_.d_mean, ws_.mlp, out.data());
  const int a = policy_.act_dim();
  out.tail(a) = Real(2) * v.tail(a);
  out += damping_ * v;
}

}  // namespace codelevel
