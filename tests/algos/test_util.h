// Helpers shared by the algos tests: central finite differences and small random fixtures.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "algos/real.h"
#include "common/rng.h"

namespace codelevel::testing {

// A tolerance written for a float64 build, scaled by the machine epsilon of Real (x 2^29 in a
// float32 build): hand-computed values carry the rounding error of the precision they run in.
constexpr double tol(double float64_tol) {
  return float64_tol *
         (std::numeric_limits<Real>::epsilon() / std::numeric_limits<double>::epsilon());
}

// Step of the central differences: 1e-6 in float64, 5e-3 in float32 (about cbrt(eps), where
// truncation and rounding error balance).
constexpr Real kFdStep = sizeof(Real) == 8 ? Real(1e-6) : Real(5e-3);

// Tolerance of an analytic-vs-finite-difference comparison: `float64_tol` in float64, 5e-3 in
// float32 (central differences there are good to ~1e-4; a wrong gradient is off by O(1)).
constexpr double fd_tol(double float64_tol) { return sizeof(Real) == 8 ? float64_tol : 5e-3; }

// Central-difference gradient of f at x with step h.
inline Vector numeric_gradient(const std::function<Real(const Vector&)>& f, const Vector& x,
                               Real h = kFdStep) {
  Vector g(x.size());
  Vector xp = x;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const Real orig = xp(i);
    xp(i) = orig + h;
    const Real fp = f(xp);
    xp(i) = orig - h;
    const Real fm = f(xp);
    xp(i) = orig;
    g(i) = (fp - fm) / (2 * h);
  }
  return g;
}

// Matrix of standard normals (rows x cols) from rng.
inline Matrix random_matrix(int rows, int cols, Rng& rng, Real scale = 1.0) {
  Matrix m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = scale * rng.normal();
  return m;
}

// Vector of standard normals from rng.
inline Vector random_vector(int n, Rng& rng, Real scale = 1.0) {
  Vector v(n);
  for (int i = 0; i < n; ++i) v(i) = scale * rng.normal();
  return v;
}

// Max |a - b| / max(1, |b|) over entries (a plain loop: GCC 12 warns falsely on Eigen's AVX-512
// max-with-constant packet here).
inline Real max_rel_error(const Vector& a, const Vector& b) {
  Real worst = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::abs(a(i) - b(i)) / std::max(Real(1), std::abs(b(i))));
  }
  return worst;
}

}  // namespace codelevel::testing
