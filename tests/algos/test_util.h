// Helpers shared by the algos tests: central finite differences and small random fixtures.
#pragma once

#include <functional>

#include "algos/real.h"
#include "common/rng.h"

namespace codelevel::testing {

// Central-difference gradient of f at x with step h.
inline Vector numeric_gradient(const std::function<Real(const Vector&)>& f, const Vector& x,
                               Real h = 1e-6) {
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

// Max |a - b| / max(1, |b|) over entries.
inline Real max_rel_error(const Vector& a, const Vector& b) {
  return ((a - b).array().abs() / b.array().abs().max(Real(1))).maxCoeff();
}

}  // namespace codelevel::testing
