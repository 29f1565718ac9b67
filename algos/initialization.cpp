#include "algos/initialization.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/SVD>

namespace codelevel {

InitScheme parse_init_scheme(std::string_view name) {
  if (name == "orthogonal") return InitScheme::kOrthogonal;
  if (name == "xavier") return InitScheme::kXavier;
  if (name == "normal") return InitScheme::kNormal;
  throw InputError("initialization '" + std::string(name) +
                   "' is not \"orthogonal\", \"xavier\" or \"normal\"");
}

void orthogonal_fill(Eigen::Ref<Matrix> w, Real gain, Rng& rng) {
  const Eigen::Index rows = w.rows(), cols = w.cols();
  Matrix a(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) a(i, j) = rng.normal();
  if (rows >= cols) {
    Eigen::BDCSVD<Matrix> svd(a, Eigen::ComputeThinU);
    w = gain * svd.matrixU();  // rows x cols, orthonormal columns
  } else {
    Matrix at = a.transpose();
    Eigen::BDCSVD<Matrix> svd(at, Eigen::ComputeThinU);
    w = gain * svd.matrixU().transpose();  // rows x cols, orthonormal rows
  }
}

void xavier_uniform_fill(Eigen::Ref<Matrix> w, Real gain, Rng& rng) {
  const Real bound = gain * std::sqrt(Real(6) / static_cast<Real>(w.rows() + w.cols()));
  for (Eigen::Index i = 0; i < w.rows(); ++i)
    for (Eigen::Index j = 0; j < w.cols(); ++j) w(i, j) = rng.uniform(-bound, bound);
}

void initialize_mlp(const Mlp& mlp, Real* params, InitScheme scheme, Real hidden_gain,
                    Real output_gain, Rng& rng) {
  const int L = mlp.num_layers();
  for (int l = 0; l < L; ++l) {
    auto w = mlp.weight(params, l);
    auto b = mlp.bias(params, l);
    switch (scheme) {
      case InitScheme::kOrthogonal:
        orthogonal_fill(w, l + 1 < L ? hidden_gain : output_gain, rng);
        b.setZero();
        break;
      case InitScheme::kXavier:
        xavier_uniform_fill(w, Real(1), rng);
        b.setZero();
        break;
      case InitScheme::kNormal:
        for (Eigen::Index i = 0; i < w.rows(); ++i)
          for (Eigen::Index j = 0; j < w.cols(); ++j) w(i, j) = 0.01 + rng.normal();
        for (Eigen::Index i = 0; i < b.size(); ++i) b(i) = 0.01 + rng.normal();
        break;
    }
  }
}

}  // namespace codelevel
