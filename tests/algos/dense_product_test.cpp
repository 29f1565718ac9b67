// dense_product against a hand-computed 2 x 2 case and against a plain triple loop that performs
// the documented multiply-add chain (offset or C first, then p = 0..k-1 in order): bit-identical
// where the compiler fuses multiply-adds (FMA targets), within rounding otherwise.
#include "algos/dense_product.h"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <vector>

#include "common/rng.h"

namespace codelevel {
namespace {

// Element (p, j) of the operand.
Real at(const StridedOperand& b, Eigen::Index p, Eigen::Index j) {
  const Eigen::Index r = b.row_index != nullptr ? b.row_index[p] : p;
  const Eigen::Index c = b.col_index != nullptr ? b.col_index[j] : j;
  return b.data[r * b.row_stride + c * b.col_stride];
}

// The documented chain for one element, with std::fma where the target fuses.
Real reference_element(Real start, const Matrix& a, const StridedOperand& b, Eigen::Index i,
                       Eigen::Index j) {
  Real s = start;
  for (Eigen::Index p = 0; p < a.cols(); ++p) {
#if defined(__AVX512F__) || defined(__FMA__)
    s = std::fma(a(i, p), at(b, p, j), s);
#else
    s += a(i, p) * at(b, p, j);
#endif
  }
  return s;
}

Matrix random_matrix(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  Matrix x(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j) {
    for (Eigen::Index i = 0; i < rows; ++i) x(i, j) = static_cast<Real>(rng.normal());
  }
  return x;
}

TEST(DenseProduct, TwoByTwoByHand) {
  // A = [1 2; 3 4], B = [5 6; 7 8] (column-major storage), offset (10, 20):
  // C = offset + A B = [10+19 10+22; 20+43 20+50].
  Matrix a(2, 2), b(2, 2), c(2, 2);
  a << 1, 2, 3, 4;
  b << 5, 6, 7, 8;
  const Real offset[2] = {10, 20};
  dense_product(2, 2, 2, a.data(), 2, {b.data(), 1, 2}, c.data(), 2, ProductUpdate::kAssign,
                offset);
  EXPECT_EQ(c(0, 0), 29);
  EXPECT_EQ(c(0, 1), 32);
  EXPECT_EQ(c(1, 0), 63);
  EXPECT_EQ(c(1, 1), 70);
  // The transposed operand reads B^T = [5 7; 6 8]; accumulating adds A B^T = [17 23; 39 53].
  dense_product(2, 2, 2, a.data(), 2, {b.data(), 2, 1}, c.data(), 2, ProductUpdate::kAccumulate);
  EXPECT_EQ(c(0, 0), 29 + 17);
  EXPECT_EQ(c(0, 1), 32 + 23);
  EXPECT_EQ(c(1, 0), 63 + 39);
  EXPECT_EQ(c(1, 1), 70 + 53);
}

// (m, n, k): the MLP shapes (Hopper, Humanoid, heads of 17 and 1 rows, batch 1 and 2048) and
// shapes that leave partial row vectors and column tiles.
class DenseProductShapes
    : public ::testing::TestWithParam<std::tuple<Eigen::Index, Eigen::Index, Eigen::Index>> {};

TEST_P(DenseProductShapes, MatchesTheDocumentedChainInEveryMode) {
  const auto [m, n, k] = GetParam();
  Rng rng(static_cast<std::uint64_t>(m * 1000003 + n * 1009 + k));
  const Matrix a = random_matrix(m, k, rng);
  const Matrix b_cols = random_matrix(k, n, rng);  // operand read as is
  const Matrix b_rows = random_matrix(n, k, rng);  // operand read transposed
  const Matrix start = random_matrix(m, n, rng);
  const Matrix offset = random_matrix(m, 1, rng);
  // Indexed variants read the same elements out of a wider storage: B's column j is storage
  // column 3 * j + 1 of a k x 3n matrix; B's row p is storage row 2 * p of a 2k x n matrix.
  Matrix wide(k, 3 * n), tall(2 * n, 2 * k);
  std::vector<int> col_index(n), row_index(k);
  for (Eigen::Index j = 0; j < n; ++j) {
    col_index[j] = static_cast<int>(3 * j + 1);
    wide.col(3 * j + 1) = b_cols.col(j);
  }
  for (Eigen::Index p = 0; p < k; ++p) {
    row_index[p] = static_cast<int>(2 * p);
    tall.col(2 * p).head(n) = b_rows.col(p);
  }
  const StridedOperand operands[4] = {{b_cols.data(), 1, k},
                                      {b_rows.data(), n, 1},
                                      {wide.data(), 1, k, nullptr, col_index.data()},
                                      {tall.data(), 2 * n, 1, row_index.data(), nullptr}};
  for (const StridedOperand& b : operands) {
    Matrix assigned(m, n), offset_c(m, n), accumulated = start;
    dense_product(m, n, k, a.data(), m, b, assigned.data(), m, ProductUpdate::kAssign);
    dense_product(m, n, k, a.data(), m, b, offset_c.data(), m, ProductUpdate::kAssign,
                  offset.data());
    dense_product(m, n, k, a.data(), m, b, accumulated.data(), m, ProductUpdate::kAccumulate);
    Real worst = 0;
    for (Eigen::Index j = 0; j < n; ++j) {
      for (Eigen::Index i = 0; i < m; ++i) {
        const Real e0 = reference_element(0, a, b, i, j);
        const Real e1 = reference_element(offset(i), a, b, i, j);
        const Real e2 = reference_element(start(i, j), a, b, i, j);
#if defined(__AVX512F__) || defined(__FMA__)
        ASSERT_EQ(assigned(i, j), e0) << "assign (" << i << ", " << j << ")";
        ASSERT_EQ(offset_c(i, j), e1) << "offset (" << i << ", " << j << ")";
        ASSERT_EQ(accumulated(i, j), e2) << "accumulate (" << i << ", " << j << ")";
#endif
        worst = std::max({worst, std::abs(assigned(i, j) - e0), std::abs(offset_c(i, j) - e1),
                          std::abs(accumulated(i, j) - e2)});
      }
    }
    // Without FMA both sides round the same products; sums of k unit normals stay well below 1.
    EXPECT_LE(worst, static_cast<Real>(1e-4) * static_cast<Real>(k));
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, DenseProductShapes,
                         ::testing::Values(std::make_tuple(64, 64, 376),
                                           std::make_tuple(64, 376, 64),
                                           std::make_tuple(376, 64, 64),
                                           std::make_tuple(17, 64, 64),
                                           std::make_tuple(1, 2048, 64), std::make_tuple(64, 1, 11),
                                           std::make_tuple(3, 5, 11), std::make_tuple(80, 7, 3),
                                           std::make_tuple(15, 13, 1), std::make_tuple(33, 6, 0)));

TEST(DenseProduct, LeavesColumnsOutsideTheLeadingDimensionAlone) {
  // C is the top 17 rows of a 20-row buffer: rows 17..19 must not be written.
  Rng rng(9);
  const Matrix a = random_matrix(17, 8, rng), b = random_matrix(8, 7, rng);
  Matrix c = Matrix::Constant(20, 7, Real(123));
  dense_product(17, 7, 8, a.data(), 17, {b.data(), 1, 8}, c.data(), 20, ProductUpdate::kAssign);
  for (Eigen::Index j = 0; j < 7; ++j) {
    for (Eigen::Index i = 17; i < 20; ++i) EXPECT_EQ(c(i, j), 123) << i << ", " << j;
    EXPECT_NEAR(c(0, j), (a.row(0) * b.col(j))(0), 1e-4);
  }
}

}  // namespace
}  // namespace codelevel
