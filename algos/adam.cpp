#include "algos/adam.h"

#include <cmath>
#include <stdexcept>

namespace codelevel {

Adam::Adam(int num_params, AdamConfig config)
    : config_(config), m_(Vector::Zero(num_params)), v_(Vector::Zero(num_params)) {}

void Adam::step(Eigen::Ref<Vector> params, const Eigen::Ref<const Vector>& grad) {
  ++t_;
  const Real b1 = config_.beta1, b2 = config_.beta2;
  m_ = b1 * m_ + (Real(1) - b1) * grad;
  v_ = b2 * v_ + (Real(1) - b2) * grad.cwiseProduct(grad);
  const Real bias1 = Real(1) - std::pow(b1, static_cast<Real>(t_));
  const Real bias2 = Real(1) - std::pow(b2, static_cast<Real>(t_));
  const Real step_size = config_.learning_rate / bias1;
  const Real sqrt_bias2 = std::sqrt(bias2);
  params.array() -= step_size * m_.array() / (v_.array().sqrt() / sqrt_bias2 + config_.eps);
}

void Adam::set_state(const Vector& m, const Vector& v, std::int64_t step_count) {
  if (m.size() != m_.size() || v.size() != v_.size())
    throw std::invalid_argument("Adam::set_state: size mismatch");
  m_ = m;
  v_ = v;
  t_ = step_count;
}

}  // namespace codelevel
