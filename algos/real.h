// Scalar and Eigen container types shared by every numerical component in algos/.
// Batches are stored column-major with one sample per column (feature_dim x batch).
#pragma once

#include <Eigen/Core>

namespace codelevel {

// The scalar of the networks, losses, advantages and optimizers: float (the default, as the
// paper's PyTorch code) or double (CMake -DCODELEVEL_PRECISION=float64).
#if defined(CODELEVEL_REAL_FLOAT64)
using Real = double;
#else
using Real = float;
#endif
// Dynamic column-major matrix; batches are (feature_dim x batch_size).
using Matrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;
// Dynamic column vector (flat parameter vectors, per-sample scalars over a batch).
using Vector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;

// The scalar of running statistics (observation normaliser, reward scaler): always double, as
// [M]'s numpy RunningStat; a float Welford mean stops moving after ~1e7 samples.
using StatReal = double;
// Dynamic column vector of StatReal (raw observations, running means and variances).
using StatVector = Eigen::Matrix<StatReal, Eigen::Dynamic, 1>;

// Name of the network precision ("float32" / "float64").
constexpr const char* real_precision_name() { return sizeof(Real) == 4 ? "float32" : "float64"; }

}  // namespace codelevel
