// Scalar and Eigen container types shared by every numerical component in algos/.
// Batches are stored column-major with one sample per column (feature_dim x batch).
#pragma once

#include <Eigen/Core>

namespace codelevel {

// The scalar type of every network, loss and normaliser (double precision throughout).
using Real = double;
// Dynamic column-major matrix; batches are (feature_dim x batch_size).
using Matrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;
// Dynamic column vector (flat parameter vectors, per-sample scalars over a batch).
using Vector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;

}  // namespace codelevel
