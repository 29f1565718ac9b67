// Conjugate gradient for A x = b with A symmetric positive definite, as [M] cg_solve: x0 = 0,
// a FIXED number of iterations and no residual tolerance (it only stops early if the residual
// becomes exactly zero or the curvature p^T A p is not positive, to avoid 0/0).
#pragma once

#include <functional>

#include "algos/real.h"

namespace codelevel {

// The linear operator: writes A v to out (same length as v).
using LinearOperator = std::function<void(const Vector& v, Vector& out)>;

// Runs `iterations` CG steps from x = 0 and writes the solution estimate to x (resized to b).
void conjugate_gradient(const LinearOperator& apply_a, const Eigen::Ref<const Vector>& b,
                        int iterations, Vector& x);

}  // namespace codelevel
