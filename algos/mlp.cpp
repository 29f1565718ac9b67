#include "algos/mlp.h"

#include <stdexcept>

#include "algos/dense_product.h"

namespace codelevel {

void MlpWorkspace::set_input_columns(const Eigen::Ref<const Matrix>& source,
                                     std::span<const int> columns) {
  if (static_cast<int>(columns.size()) != batch_ || source.rows() != acts_.front().rows()) {
    throw std::invalid_argument("MlpWorkspace::set_input_columns: shape mismatch");
  }
  source_ = source.data();
  source_stride_ = source.outerStride();
  columns_.assign(columns.begin(), columns.end());
}

StridedOperand MlpWorkspace::layer_input(int l) const {
  if (l == 0 && source_ != nullptr) {
    return {source_, 1, source_stride_, nullptr, columns_.data()};
  }
  return {acts_[l].data(), 1, acts_[l].rows()};
}

StridedOperand MlpWorkspace::layer_input_transposed(int l) const {
  if (l == 0 && source_ != nullptr) {
    return {source_, source_stride_, 1, columns_.data(), nullptr};
  }
  return {acts_[l].data(), acts_[l].rows(), 1};
}

void MlpWorkspace::resize(const Mlp& mlp, int batch) {
  source_ = nullptr;  // a set_input_columns() selection never outlives a resize
  const int n_layers = mlp.num_layers();
  const bool same_shape = batch == batch_ && static_cast<int>(acts_.size()) == n_layers + 1 &&
                          acts_.front().rows() == mlp.in_dim() &&
                          acts_.back().rows() == mlp.out_dim();
  if (same_shape) return;
  batch_ = batch;
  acts_.resize(n_layers + 1);
  deltas_.resize(n_layers);
  tangents_.resize(n_layers + 1);
  transposed_weights_.resize(n_layers);
  acts_[0].resize(mlp.in_dim(), batch);
  tangents_[0].resize(0, 0);  // the input tangent is always zero and never materialised
  for (int l = 0; l < n_layers; ++l) {
    acts_[l + 1].resize(mlp.layer_out(l), batch);
    deltas_[l].resize(mlp.layer_out(l), batch);
    tangents_[l + 1].resize(mlp.layer_out(l), batch);
    transposed_weights_[l].resize(mlp.layer_in(l), mlp.layer_out(l));
  }
}

Mlp::Mlp(int in_dim, int out_dim, std::vector<int> hidden, Activation activation)
    : activation_(activation) {
  if (in_dim <= 0 || out_dim <= 0) throw std::invalid_argument("Mlp: dimensions must be > 0");
  sizes_.push_back(in_dim);
  for (int h : hidden) {
    if (h <= 0) throw std::invalid_argument("Mlp: hidden sizes must be > 0");
    sizes_.push_back(h);
  }
  sizes_.push_back(out_dim);
  int off = 0;
  for (int l = 0; l < num_layers(); ++l) {
    offsets_.push_back(off);
    off += layer_out(l) * layer_in(l) + layer_out(l);
  }
  num_params_ = off;
}

void Mlp::forward(const Real* params, MlpWorkspace& ws) const {
  const int L = num_layers();
  for (int l = 0; l < L; ++l) {
    Matrix& out = ws.acts_[l + 1];
    dense_product(layer_out(l), ws.batch(), layer_in(l), params + weight_offset(l), layer_out(l),
                  ws.layer_input(l), out.data(), out.rows(), ProductUpdate::kAssign,
                  params + bias_offset(l));
    if (l + 1 < L) apply_activation(activation_, out);
  }
}

void Mlp::forward(const Real* params, const Eigen::Ref<const Matrix>& x, MlpWorkspace& ws) const {
  ws.resize(*this, static_cast<int>(x.cols()));
  ws.input() = x;
  forward(params, ws);
}

void Mlp::backward(const Real* params, const Eigen::Ref<const Matrix>& d_out, MlpWorkspace& ws,
                   Real* grad) const {
  const int L = num_layers();
  ws.deltas_[L - 1] = d_out;
  for (int l = L - 1; l >= 0; --l) {
    const Matrix& d = ws.deltas_[l];
    dense_product(layer_out(l), layer_in(l), d.cols(), d.data(), d.rows(),
                  ws.layer_input_transposed(l), grad + weight_offset(l), layer_out(l),
                  ProductUpdate::kAssign);
    bias(grad, l) = d.rowwise().sum();
    if (l > 0) {
      Matrix& prev = ws.deltas_[l - 1];
      Matrix& wt = ws.transposed_weights_[l];
      wt = weight(params, l).transpose();
      dense_product(layer_in(l), d.cols(), layer_out(l), wt.data(), wt.rows(),
                    {d.data(), 1, d.rows()}, prev.data(), prev.rows(), ProductUpdate::kAssign);
      multiply_activation_derivative(activation_, prev, ws.acts_[l]);
    }
  }
}

void Mlp::jvp(const Real* params, const Real* v, MlpWorkspace& ws) const {
  const int L = num_layers();
  for (int l = 0; l < L; ++l) {
    Matrix& t = ws.tangents_[l + 1];
    dense_product(layer_out(l), ws.batch(), layer_in(l), v + weight_offset(l), layer_out(l),
                  ws.layer_input(l), t.data(), t.rows(), ProductUpdate::kAssign,
                  v + bias_offset(l));
    if (l > 0) {
      dense_product(layer_out(l), ws.batch(), layer_in(l), params + weight_offset(l), layer_out(l),
                    {ws.tangents_[l].data(), 1, ws.tangents_[l].rows()}, t.data(), t.rows(),
                    ProductUpdate::kAccumulate);
    }
    if (l + 1 < L) multiply_activation_derivative(activation_, t, ws.acts_[l + 1]);
  }
}

}  // namespace codelevel
