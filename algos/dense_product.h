// The matrix products of the MLPs (forward, weight gradient, input gradient, JVP) as one
// register-blocked kernel without operand packing.
//
// Why not Eigen's GEMM: the products are small in one dimension (64-sample minibatches, 64 hidden
// units), where Eigen spends a quarter of its time packing operands into panels and runs a 48 x 4
// tile that leaves a 16-row remainder on 64 rows. Here the left operand is read in place
// (column-major, columns of `m` contiguous scalars), the right operand through two strides (so a
// transposed operand costs nothing), and the 64 x 6 output tile stays in registers over the whole
// inner dimension. Rows below a multiple of the vector width run as transposed products (one
// row of C at a time, vectorised over its columns) where B's rows are contiguous, as in the
// heads' weight gradients, instead of being padded to a full vector.
//
// Summation order: every output element is its row offset (or 0, or the existing C value) plus
// the products over p = 0..k-1 in increasing order, one multiply-add each. The order does not
// depend on the tile shape, so it is the same on every vector width; the multiply-adds are fused
// (explicit FMA instructions, also at -O0) wherever the target has FMA, so only FMA or no FMA
// changes the last bits between machines.
#pragma once

#include <Eigen/Core>

#include "algos/real.h"

namespace codelevel {

// A read-only k x n operand: element (p, j) is data[r(p) * row_stride + c(j) * col_stride],
// where r and c are the identity or look-ups in row_index / col_index (so a minibatch can be
// read straight out of the rollout's columns, without a gathered copy).
struct StridedOperand {
  const Real* data;                // element (0, 0) of the underlying storage
  Eigen::Index row_stride;         // scalars between storage rows r and r + 1
  Eigen::Index col_stride;         // scalars between storage columns c and c + 1
  const int* row_index = nullptr;  // k storage rows (null: row p is storage row p)
  const int* col_index = nullptr;  // n storage columns (null: column j is storage column j)
};

// Whether dense_product writes C or adds to it.
enum class ProductUpdate { kAssign, kAccumulate };

// C (m x n, column-major, leading dimension ldc) = [C +] [row_offset ⊗ 1ᵀ +] A * B, with A m x k
// column-major (leading dimension lda) and B the k x n operand `b`. row_offset (m scalars, may be
// null) is added to every column first (a bias), only with kAssign.
void dense_product(Eigen::Index m, Eigen::Index n, Eigen::Index k, const Real* a, Eigen::Index lda,
                   StridedOperand b, Real* c, Eigen::Index ldc, ProductUpdate update,
                   const Real* row_offset = nullptr);

}  // namespace codelevel
