// ValueDenseNet of [M]: a separate MLP obs -> 64 -> 64 -> 1 (tanh) with one flat parameter vector.
#pragma once

#include <vector>

#include "algos/initialization.h"
#include "algos/mlp.h"
#include "algos/real.h"
#include "common/rng.h"

namespace codelevel {

class ValueFunction {
 public:
  ValueFunction() = default;
  // Value network for obs_dim-dimensional observations (parameters zero until initialize()).
  explicit ValueFunction(int obs_dim, std::vector<int> hidden = {64, 64},
                         Activation activation = Activation::kTanh);

  // Observation dimension.
  int obs_dim() const { return net_.in_dim(); }
  // Number of parameters.
  int num_params() const { return net_.num_params(); }
  // The network (output dimension 1).
  const Mlp& net() const { return net_; }
  // Flat parameter vector.
  Vector& params() { return params_; }
  const Vector& params() const { return params_; }

  // Orthogonal: sqrt2 hidden, 1.0 head; xavier; normal. Biases 0.
  void initialize(InitScheme scheme, Rng& rng);

  // Forward pass on obs (obs_dim x n) into ws (resized to n); values are ws.output().row(0).
  void forward(const Eigen::Ref<const Matrix>& obs, MlpWorkspace& ws) const;
  // Forward pass on obs already in ws.input().
  void forward(MlpWorkspace& ws) const { net_.forward(params_.data(), ws); }
  // Values V(s) of a batch of observations (n) written to `values` (convenience; allocates).
  void predict(const Eigen::Ref<const Matrix>& obs, Vector& values) const;
  // Gradient w.r.t. params() given dLoss/dV (1 x batch, or batch-vector transposed) after forward.
  void backward(MlpWorkspace& ws, const Eigen::Ref<const Matrix>& d_values,
                Eigen::Ref<Vector> grad) const;

 private:
  Mlp net_;
  Vector params_;
};

}  // namespace codelevel
