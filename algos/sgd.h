// Plain SGD (the [M] `ppo_lr` != -1 path: torch.optim.SGD without momentum): p <- p - lr * g.
#pragma once

#include "algos/real.h"

namespace codelevel {

class Sgd {
 public:
  // Optimiser with learning rate `lr`.
  explicit Sgd(Real lr = 1e-3) : lr_(lr) {}
  // One update p <- p - lr * g in place.
  void step(Eigen::Ref<Vector> params, const Eigen::Ref<const Vector>& grad) const {
    params -= lr_ * grad;
  }
  // Sets the learning rate used by subsequent steps.
  void set_learning_rate(Real lr) { lr_ = lr; }
  // Current learning rate.
  Real learning_rate() const { return lr_; }

 private:
  Real lr_;
};

}  // namespace codelevel
