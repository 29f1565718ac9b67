// Fully connected network obs -> hidden... -> out with one flat parameter vector.
// The Mlp object only describes the architecture and parameter layout; parameters live in a
// caller-owned flat vector (so a policy can append log_std to the same vector) and all per-batch
// buffers live in an MlpWorkspace that is sized once and reused (no allocation per minibatch).
//
// Parameter layout, layer l = 0..L-1 in order: W_l (out_l x in_l, column-major), then b_l (out_l).
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "algos/activation.h"
#include "algos/dense_product.h"
#include "algos/real.h"

namespace codelevel {

class Mlp;

// Per-batch buffers of one Mlp: cached activations (forward), deltas (backward) and tangents (JVP).
class MlpWorkspace {
 public:
  MlpWorkspace() = default;
  // Creates buffers for `mlp` and `batch` samples.
  MlpWorkspace(const Mlp& mlp, int batch) { resize(mlp, batch); }
  // (Re)sizes the buffers; a no-op when the shape is unchanged.
  void resize(const Mlp& mlp, int batch);
  // Number of samples (columns) the buffers hold.
  int batch() const { return batch_; }
  // Network input (in_dim x batch). Fill it directly and call Mlp::forward(params, ws) to avoid a
  // copy. Ends a set_input_columns() selection.
  Matrix& input() {
    source_ = nullptr;
    return acts_.front();
  }
  // Makes the input columns[0..batch) of `source` (in_dim x any; kept by pointer, so its storage
  // must outlive the next forward/backward/jvp), read in place by the first layer instead of
  // copied into input(). columns.size() must equal batch().
  void set_input_columns(const Eigen::Ref<const Matrix>& source, std::span<const int> columns);
  // Network output after forward (out_dim x batch).
  const Matrix& output() const { return acts_.back(); }
  // Output tangent after Mlp::jvp (out_dim x batch).
  const Matrix& jvp_output() const { return tangents_.back(); }

 private:
  friend class Mlp;
  // Layer l's input as a product operand (in_l x batch), or its transpose (batch x in_l).
  StridedOperand layer_input(int l) const;
  StridedOperand layer_input_transposed(int l) const;
  int batch_ = 0;
  const Real* source_ = nullptr;    // set_input_columns(): the input's storage, else null
  Eigen::Index source_stride_ = 0;  // scalars between consecutive columns of *source_
  std::vector<int> columns_;        // set_input_columns(): batch column indices into *source_
  std::vector<Matrix> acts_;      // acts_[0] input, acts_[l+1] output of layer l (post-activation)
  std::vector<Matrix> deltas_;    // deltas_[l]: dLoss/d(pre-activation of layer l), out_l x batch
  std::vector<Matrix> tangents_;  // tangents_[l+1]: forward-mode tangent of acts_[l+1]
  std::vector<Matrix> transposed_weights_;  // [l]: W_lᵀ (in_l x out_l), for backward's products
};

class Mlp {
 public:
  Mlp() = default;
  // Architecture in_dim -> hidden[0] -> ... -> out_dim, `activation` after each hidden layer.
  Mlp(int in_dim, int out_dim, std::vector<int> hidden = {64, 64},
      Activation activation = Activation::kTanh);

  // Input dimension.
  int in_dim() const { return sizes_.front(); }
  // Output dimension.
  int out_dim() const { return sizes_.back(); }
  // Number of Linear layers (hidden layers + 1).
  int num_layers() const { return static_cast<int>(sizes_.size()) - 1; }
  // Input width of layer l.
  int layer_in(int l) const { return sizes_[l]; }
  // Output width of layer l.
  int layer_out(int l) const { return sizes_[l + 1]; }
  // Total number of parameters (length of the flat vector).
  int num_params() const { return num_params_; }
  // Offset of W_l within the flat vector.
  int weight_offset(int l) const { return offsets_[l]; }
  // Offset of b_l within the flat vector.
  int bias_offset(int l) const { return offsets_[l] + layer_out(l) * layer_in(l); }
  // Hidden-layer activation.
  Activation activation() const { return activation_; }
  // Hidden widths.
  std::vector<int> hidden() const { return {sizes_.begin() + 1, sizes_.end() - 1}; }

  // View of W_l (out_l x in_l) inside a flat parameter array.
  Eigen::Map<const Matrix> weight(const Real* params, int l) const {
    return {params + weight_offset(l), layer_out(l), layer_in(l)};
  }
  Eigen::Map<Matrix> weight(Real* params, int l) const {
    return {params + weight_offset(l), layer_out(l), layer_in(l)};
  }
  // View of b_l (out_l) inside a flat parameter array.
  Eigen::Map<const Vector> bias(const Real* params, int l) const {
    return {params + bias_offset(l), layer_out(l)};
  }
  Eigen::Map<Vector> bias(Real* params, int l) const {
    return {params + bias_offset(l), layer_out(l)};
  }

  // Forward pass on ws.input() (in_dim x ws.batch()); caches activations, result in ws.output().
  void forward(const Real* params, MlpWorkspace& ws) const;
  // Copies `x` (in_dim x n) into ws.input() (resizing ws to n columns if needed), then forward.
  void forward(const Real* params, const Eigen::Ref<const Matrix>& x, MlpWorkspace& ws) const;

  // Vector-Jacobian product (backprop) after forward on the same ws: writes
  // grad[0:num_params) = sum over samples of (d_out ⊙ dOut/dθ), d_out is out_dim x batch.
  void backward(const Real* params, const Eigen::Ref<const Matrix>& d_out, MlpWorkspace& ws,
                Real* grad) const;

  // Jacobian-vector product after forward on the same ws: the tangent of the outputs along the
  // parameter direction v (length num_params), written to ws.jvp_output() (out_dim x batch).
  void jvp(const Real* params, const Real* v, MlpWorkspace& ws) const;

 private:
  std::vector<int> sizes_;    // in_dim, hidden..., out_dim
  std::vector<int> offsets_;  // start of layer l's block in the flat vector
  int num_params_ = 0;
  Activation activation_ = Activation::kTanh;
};

}  // namespace codelevel
