#include "algos/mlp.h"

#include <algorithm>
#include <stdexcept>

namespace codelevel {

namespace {

// Batches are processed in column chunks of this many samples: Eigen's GEMM packs a whole
// operand panel into a temporary, and for thousands of columns that temporary exceeds Eigen's
// stack-allocation limit and is heap-allocated (and page-faulted) on every call.
constexpr Eigen::Index kChunk = 256;

}  // namespace

void MlpWorkspace::resize(const Mlp& mlp, int batch) {
  const int n_layers = mlp.num_layers();
  const bool same_shape = batch == batch_ && static_cast<int>(acts_.size()) == n_layers + 1 &&
                          acts_.front().rows() == mlp.in_dim() &&
                          acts_.back().rows() == mlp.out_dim();
  if (same_shape) return;
  batch_ = batch;
  acts_.resize(n_layers + 1);
  deltas_.resize(n_layers);
  tangents_.resize(n_layers + 1);
  acts_[0].resize(mlp.in_dim(), batch);
  tangents_[0].resize(0, 0);  // the input tangent is always zero and never materialised
  for (int l = 0; l < n_layers; ++l) {
    acts_[l + 1].resize(mlp.layer_out(l), batch);
    deltas_[l].resize(mlp.layer_out(l), batch);
    tangents_[l + 1].resize(mlp.layer_out(l), batch);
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
    const Matrix& in = ws.acts_[l];
    const auto w = weight(params, l);
    for (Eigen::Index c = 0; c < in.cols(); c += kChunk) {
      const Eigen::Index n = std::min(kChunk, in.cols() - c);
      out.middleCols(c, n).noalias() = w * in.middleCols(c, n);
    }
    out.colwise() += bias(params, l);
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
    const Matrix& in = ws.acts_[l];
    auto gw = weight(grad, l);
    gw.setZero();
    for (Eigen::Index c = 0; c < d.cols(); c += kChunk) {
      const Eigen::Index n = std::min(kChunk, d.cols() - c);
      gw.noalias() += d.middleCols(c, n) * in.middleCols(c, n).transpose();
    }
    bias(grad, l) = d.rowwise().sum();
    if (l > 0) {
      Matrix& prev = ws.deltas_[l - 1];
      const auto wt = weight(params, l).transpose();
      for (Eigen::Index c = 0; c < d.cols(); c += kChunk) {
        const Eigen::Index n = std::min(kChunk, d.cols() - c);
        prev.middleCols(c, n).noalias() = wt * d.middleCols(c, n);
      }
      multiply_activation_derivative(activation_, prev, ws.acts_[l]);
    }
  }
}

void Mlp::jvp(const Real* params, const Real* v, MlpWorkspace& ws) const {
  const int L = num_layers();
  for (int l = 0; l < L; ++l) {
    Matrix& t = ws.tangents_[l + 1];
    const Matrix& in = ws.acts_[l];
    for (Eigen::Index c = 0; c < in.cols(); c += kChunk) {
      const Eigen::Index n = std::min(kChunk, in.cols() - c);
      t.middleCols(c, n).noalias() = weight(v, l) * in.middleCols(c, n);
      if (l > 0)
        t.middleCols(c, n).noalias() += weight(params, l) * ws.tangents_[l].middleCols(c, n);
    }
    t.colwise() += bias(v, l);
    if (l + 1 < L) multiply_activation_derivative(activation_, t, ws.acts_[l + 1]);
  }
}

}  // namespace codelevel
