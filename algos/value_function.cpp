#include "algos/value_function.h"

namespace codelevel {

ValueFunction::ValueFunction(int obs_dim, std::vector<int> hidden, Activation activation)
    : net_(obs_dim, 1, std::move(hidden), activation), params_(Vector::Zero(net_.num_params())) {}

void ValueFunction::initialize(InitScheme scheme, Rng& rng) {
  initialize_mlp(net_, params_.data(), scheme, kHiddenGain, kValueHeadGain, rng);
}

void ValueFunction::forward(const Eigen::Ref<const Matrix>& obs, MlpWorkspace& ws) const {
  net_.forward(params_.data(), obs, ws);
}

void ValueFunction::predict(const Eigen::Ref<const Matrix>& obs, Vector& values) const {
  MlpWorkspace ws;
  forward(obs, ws);
  values = ws.output().row(0).transpose();
}

void ValueFunction::backward(MlpWorkspace& ws, const Eigen::Ref<const Matrix>& d_values,
                             Eigen::Ref<Vector> grad) const {
  net_.backward(params_.data(), d_values, ws, grad.data());
}

}  // namespace codelevel
