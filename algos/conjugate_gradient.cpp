#include "algos/conjugate_gradient.h"

namespace codelevel {

void conjugate_gradient(const LinearOperator& apply_a, const Eigen::Ref<const Vector>& b,
                        int iterations, Vector& x) {
  x = Vector::Zero(b.size());
  Vector r = b, p = b, ap(b.size());
  Real r_norm = r.squaredNorm();
  for (int it = 0; it < iterations; ++it) {
    if (r_norm == Real(0)) break;
    apply_a(p, ap);
    const Real curvature = p.dot(ap);
    if (!(curvature > Real(0))) break;
    const Real alpha = r_norm / curvature;
    x += alpha * p;
    r -= alpha * ap;
    const Real new_r_norm = r.squaredNorm();
    p = r + (new_r_norm / r_norm) * p;
    r_norm = new_r_norm;
  }
}

}  // namespace codelevel
