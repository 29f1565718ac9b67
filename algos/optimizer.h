// An optimiser chosen at run time: Adam (default) or plain SGD, over one flat parameter vector.
#pragma once

#include <cstdint>
#include <string_view>

#include "algos/adam.h"
#include "algos/config_options.h"
#include "algos/real.h"
#include "algos/sgd.h"

namespace codelevel {

class Optimizer {
 public:
  Optimizer() = default;
  // Optimiser of `kind` for num_params parameters; for SGD only config.learning_rate is used.
  Optimizer(OptimizerKind kind, int num_params, AdamConfig config)
      : kind_(kind), adam_(num_params, config), sgd_(config.learning_rate) {}

  // One update in place.
  void step(Eigen::Ref<Vector> params, const Eigen::Ref<const Vector>& grad) {
    if (kind_ == OptimizerKind::kAdam)
      adam_.step(params, grad);
    else
      sgd_.step(params, grad);
  }
  // Sets the learning rate of subsequent steps (lr annealing: lr0 * (1 - i / train_steps)).
  void set_learning_rate(Real lr) {
    adam_.set_learning_rate(lr);
    sgd_.set_learning_rate(lr);
  }
  // Current learning rate.
  Real learning_rate() const { return sgd_.learning_rate(); }
  // Update rule.
  OptimizerKind kind() const { return kind_; }
  // The Adam state (moments and step count; untouched for SGD) for checkpoints.
  const Adam& adam() const { return adam_; }
  Adam& adam() { return adam_; }

 private:
  OptimizerKind kind_ = OptimizerKind::kAdam;
  Adam adam_;
  Sgd sgd_;
};

}  // namespace codelevel
