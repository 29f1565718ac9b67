#include "algos/dense_product.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

#if defined(__AVX512F__) || defined(__FMA__)
#include <immintrin.h>
#endif

namespace codelevel {

namespace {

// Register blocking per instruction set: an output tile of kRowVectors vectors (of kLanes rows)
// by kTileCols columns stays in registers (AVX-512: 4 x 6 accumulators of 32 zmm; AVX and SSE:
// 2 x 6 of 16).
#if defined(__AVX512F__)
constexpr int kVectorBytes = 64;
constexpr int kRowVectors = 4;
#elif defined(__AVX__)
constexpr int kVectorBytes = 32;
constexpr int kRowVectors = 2;
#else
constexpr int kVectorBytes = 16;
constexpr int kRowVectors = 2;
#endif
constexpr int kTileCols = 6;
constexpr int kLanes = kVectorBytes / static_cast<int>(sizeof(Real));

// One SIMD register of Reals (GCC/Clang vector extension; lowered to the target's vectors).
typedef Real Pack __attribute__((vector_size(kVectorBytes)));

inline Pack load(const Real* p) {
  Pack v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store(Real* p, const Pack& v) { std::memcpy(p, &v, sizeof v); }

// Every lane = x. x - 0 is exactly x (also for -0, unlike x + 0), so this folds to one
// broadcast.
inline Pack splat(Real x) { return x - Pack{}; }

// a * b + c per lane, fused (one rounding) wherever the target has FMA: explicitly, so the
// result does not depend on the optimiser contracting the expression (it does not at -O0).
inline Pack multiply_add(const Pack& a, const Pack& b, const Pack& c) {
#if defined(__AVX512F__)
  if constexpr (sizeof(Real) == 4) {
    return reinterpret_cast<Pack>(_mm512_fmadd_ps(
        reinterpret_cast<__m512>(a), reinterpret_cast<__m512>(b), reinterpret_cast<__m512>(c)));
  } else {
    return reinterpret_cast<Pack>(_mm512_fmadd_pd(
        reinterpret_cast<__m512d>(a), reinterpret_cast<__m512d>(b), reinterpret_cast<__m512d>(c)));
  }
#elif defined(__FMA__)
  if constexpr (sizeof(Real) == 4) {
    return reinterpret_cast<Pack>(_mm256_fmadd_ps(
        reinterpret_cast<__m256>(a), reinterpret_cast<__m256>(b), reinterpret_cast<__m256>(c)));
  } else {
    return reinterpret_cast<Pack>(_mm256_fmadd_pd(
        reinterpret_cast<__m256d>(a), reinterpret_cast<__m256d>(b), reinterpret_cast<__m256d>(c)));
  }
#else
  return a * b + c;
#endif
}

// Index of operand row p / column j in the underlying storage (the identity without a list).
inline Eigen::Index source_row(const StridedOperand& b, Eigen::Index p) {
  return b.row_index != nullptr ? b.row_index[p] : p;
}
inline Eigen::Index source_col(const StridedOperand& b, Eigen::Index j) {
  return b.col_index != nullptr ? b.col_index[j] : j;
}

// The MV*kLanes x NR output tile at c (operand columns j0..j0+NR-1), over the whole inner
// dimension k. kRowIndexed: the operand's rows go through b.row_index.
template <int MV, int NR, bool kRowIndexed>
void tile(Eigen::Index k, const Real* a, Eigen::Index lda, const StridedOperand& b, Eigen::Index j0,
          Real* c, Eigen::Index ldc, ProductUpdate update, const Real* row_offset) {
  Pack acc[NR][MV];
  for (int j = 0; j < NR; ++j) {
    for (int v = 0; v < MV; ++v) {
      if (update == ProductUpdate::kAccumulate) {
        acc[j][v] = load(c + j * ldc + v * kLanes);
      } else if (row_offset != nullptr) {
        acc[j][v] = load(row_offset + v * kLanes);
      } else {
        acc[j][v] = Pack{};
      }
    }
  }
  const Real* col[NR];
  for (int j = 0; j < NR; ++j) col[j] = b.data + source_col(b, j0 + j) * b.col_stride;
  const Eigen::Index row_stride = b.row_stride;
  const int* row_index = b.row_index;
  for (Eigen::Index p = 0; p < k; ++p) {
    const Real* ap = a + p * lda;
    Pack av[MV];
    for (int v = 0; v < MV; ++v) av[v] = load(ap + v * kLanes);
    const Eigen::Index row = (kRowIndexed ? row_index[p] : p) * row_stride;
    for (int j = 0; j < NR; ++j) {
      const Pack bv = splat(col[j][row]);
      for (int v = 0; v < MV; ++v) acc[j][v] = multiply_add(av[v], bv, acc[j][v]);
    }
  }
  for (int j = 0; j < NR; ++j) {
    for (int v = 0; v < MV; ++v) store(c + j * ldc + v * kLanes, acc[j][v]);
  }
}

using TileFn = void (*)(Eigen::Index, const Real*, Eigen::Index, const StridedOperand&,
                        Eigen::Index, Real*, Eigen::Index, ProductUpdate, const Real*);

// kTiles[kRowIndexed][(mv - 1) * kTileCols + nr - 1] is tile<mv, nr, kRowIndexed>.
template <bool kRowIndexed, std::size_t... I>
constexpr auto make_tiles(std::index_sequence<I...>) {
  return std::array<TileFn, sizeof...(I)>{
      &tile<static_cast<int>(I / kTileCols) + 1, static_cast<int>(I % kTileCols) + 1,
            kRowIndexed>...};
}
constexpr std::array kTiles = {
    make_tiles<false>(std::make_index_sequence<kRowVectors * kTileCols>{}),
    make_tiles<true>(std::make_index_sequence<kRowVectors * kTileCols>{})};

// The tile function for mv row vectors, nr columns and operand b.
inline TileFn tile_for(int mv, int nr, const StridedOperand& b) {
  return kTiles[b.row_index != nullptr ? 1 : 0][(mv - 1) * kTileCols + (nr - 1)];
}

// x * y + s as the vector tiles compute it: fused where the target has FMA.
inline Real multiply_add(Real x, Real y, Real s) {
#if defined(__AVX512F__) || defined(__FMA__)
  return std::fma(x, y, s);
#else
  return s + x * y;
#endif
}

// The last rows (fewer than kLanes) of a product with few columns: one scalar multiply-add
// chain per element, in the same order as the tiles (a batch-1 forward would spend more on
// padding than on arithmetic).
void scalar_rows(int rows, Eigen::Index n, Eigen::Index k, const Real* a, Eigen::Index lda,
                 StridedOperand b, Real* c, Eigen::Index ldc, ProductUpdate update,
                 const Real* row_offset) {
  for (Eigen::Index j = 0; j < n; ++j) {
    for (int i = 0; i < rows; ++i) {
      Real s = update == ProductUpdate::kAccumulate ? c[j * ldc + i]
               : row_offset != nullptr              ? row_offset[i]
                                                    : Real(0);
      for (Eigen::Index p = 0; p < k; ++p) {
        s = multiply_add(a[p * lda + i],
                         b.data[source_row(b, p) * b.row_stride + source_col(b, j) * b.col_stride],
                         s);
      }
      c[j * ldc + i] = s;
    }
  }
}

// The last rows (fewer than kLanes) run through tile<1, nr> on a zero-padded copy of their part
// of A (kLanes x k, reused across calls; it only grows, and every lane is rewritten per call) and a
// kLanes x kTileCols staging tile.
void remainder_rows(int rows, Eigen::Index n, Eigen::Index k, const Real* a, Eigen::Index lda,
                    StridedOperand b, Real* c, Eigen::Index ldc, ProductUpdate update,
                    const Real* row_offset) {
  thread_local std::vector<Real> padded;
  padded.resize(static_cast<std::size_t>(kLanes * k));
  for (Eigen::Index p = 0; p < k; ++p) {
    for (int r = 0; r < kLanes; ++r) padded[p * kLanes + r] = r < rows ? a[p * lda + r] : Real(0);
  }
  Real offset[kLanes] = {};
  if (row_offset != nullptr) std::copy(row_offset, row_offset + rows, offset);
  Real staged[kLanes * kTileCols] = {};
  for (Eigen::Index j0 = 0; j0 < n; j0 += kTileCols) {
    const int nr = static_cast<int>(std::min<Eigen::Index>(kTileCols, n - j0));
    Real* cj = c + j0 * ldc;
    if (update == ProductUpdate::kAccumulate) {
      for (int j = 0; j < nr; ++j)
        std::copy(cj + j * ldc, cj + j * ldc + rows, staged + j * kLanes);
    }
    tile_for(1, nr, b)(k, padded.data(), kLanes, b, j0, staged, kLanes, update,
                       row_offset != nullptr ? offset : nullptr);
    for (int j = 0; j < nr; ++j)
      std::copy(staged + j * kLanes, staged + j * kLanes + rows, cj + j * ldc);
  }
}

// Whether the last rows can run as transposed products: C(r, :)ᵀ = Bᵀ A(r, :)ᵀ, with Bᵀ read in
// place as a column-major left operand (B's rows contiguous, no index lists; the heads' weight
// gradients, where B is the layer input transposed) and the output assigned.
inline bool transposable_rows(Eigen::Index n, const StridedOperand& b, ProductUpdate update,
                              const Real* row_offset) {
  return n >= kTileCols && b.col_stride == 1 && b.row_index == nullptr && b.col_index == nullptr &&
         update == ProductUpdate::kAssign && row_offset == nullptr;
}

// The last rows (fewer than kLanes) as transposed products, one row at a time: row r of C (n
// elements, stride ldc) = Bᵀ (n x k) times row r of A (k elements, stride lda), vectorised over
// the n columns instead of padded to kLanes rows. Every element is the same chain as before
// (+0, then p = 0..k-1 in increasing order, fma(x, y, s) = fma(y, x, s)), so the bits are equal.
void transposed_rows(int rows, Eigen::Index n, Eigen::Index k, const Real* a, Eigen::Index lda,
                     StridedOperand b, Real* c, Eigen::Index ldc) {
  thread_local std::vector<Real> row;
  row.resize(static_cast<std::size_t>(n));
  for (int r = 0; r < rows; ++r) {
    dense_product(n, 1, k, b.data, b.row_stride, {a + r, lda, 0}, row.data(), n,
                  ProductUpdate::kAssign);
    for (Eigen::Index j = 0; j < n; ++j) c[j * ldc + r] = row[j];
  }
}

}  // namespace

void dense_product(Eigen::Index m, Eigen::Index n, Eigen::Index k, const Real* a, Eigen::Index lda,
                   StridedOperand b, Real* c, Eigen::Index ldc, ProductUpdate update,
                   const Real* row_offset) {
  const Eigen::Index vector_rows = m - m % kLanes;
  for (Eigen::Index i0 = 0; i0 < vector_rows; i0 += kRowVectors * kLanes) {
    const int mv =
        static_cast<int>(std::min<Eigen::Index>(kRowVectors, (vector_rows - i0) / kLanes));
    const Real* off = row_offset != nullptr ? row_offset + i0 : nullptr;
    for (Eigen::Index j0 = 0; j0 < n; j0 += kTileCols) {
      const int nr = static_cast<int>(std::min<Eigen::Index>(kTileCols, n - j0));
      tile_for(mv, nr, b)(k, a + i0, lda, b, j0, c + j0 * ldc + i0, ldc, update, off);
    }
  }
  if (vector_rows < m && transposable_rows(n, b, update, row_offset)) {
    transposed_rows(static_cast<int>(m - vector_rows), n, k, a + vector_rows, lda, b,
                    c + vector_rows, ldc);
  } else if (vector_rows < m && n < kTileCols) {
    scalar_rows(static_cast<int>(m - vector_rows), n, k, a + vector_rows, lda, b, c + vector_rows,
                ldc, update, row_offset != nullptr ? row_offset + vector_rows : nullptr);
  } else if (vector_rows < m) {
    remainder_rows(static_cast<int>(m - vector_rows), n, k, a + vector_rows, lda, b,
                   c + vector_rows, ldc, update,
                   row_offset != nullptr ? row_offset + vector_rows : nullptr);
  }
}

}  // namespace codelevel
