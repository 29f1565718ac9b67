// Adam with PyTorch's update (torch.optim.Adam, no weight decay, no amsgrad):
//   m <- b1 m + (1-b1) g ; v <- b2 v + (1-b2) g^2 ; t <- t+1
//   p <- p - (lr / (1 - b1^t)) * m / (sqrt(v) / sqrt(1 - b2^t) + eps)
// Works in place on one flat parameter vector. The lr can be changed before any step (annealing).
#pragma once

#include <cstdint>

#include "algos/real.h"

namespace codelevel {

// Hyperparameters of Adam.
struct AdamConfig {
  Real learning_rate = 3e-4;  // step size (parameter units per unit normalised gradient)
  Real beta1 = 0.9;           // first-moment decay
  Real beta2 = 0.999;         // second-moment decay
  Real eps = 1e-5;            // added to sqrt(v_hat) (codelevel/[M] default 1e-5, torch's is 1e-8)
};

class Adam {
 public:
  Adam() = default;
  // Optimiser for num_params parameters; moments start at zero, step count 0.
  Adam(int num_params, AdamConfig config);

  // One update of params (num_params) with gradient grad (num_params) at the current lr.
  void step(Eigen::Ref<Vector> params, const Eigen::Ref<const Vector>& grad);

  // Sets the learning rate used by subsequent steps.
  void set_learning_rate(Real lr) { config_.learning_rate = lr; }
  // Current learning rate.
  Real learning_rate() const { return config_.learning_rate; }
  // Hyperparameters.
  const AdamConfig& config() const { return config_; }

  // First moment m (num_params), for checkpoints.
  const Vector& first_moment() const { return m_; }
  // Second moment v (num_params), for checkpoints.
  const Vector& second_moment() const { return v_; }
  // Number of steps taken (t).
  std::int64_t step_count() const { return t_; }
  // Restores a checkpointed state (sizes must match num_params).
  void set_state(const Vector& m, const Vector& v, std::int64_t step_count);

 private:
  AdamConfig config_;
  Vector m_, v_;
  std::int64_t t_ = 0;
};

}  // namespace codelevel
