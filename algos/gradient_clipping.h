// Global L2 gradient clipping over one flat gradient (paper optimisation 9; torch
// clip_grad_norm_): coef = max_norm / (norm + 1e-6); if coef < 1 the gradient is scaled by coef.
#pragma once

#include "algos/real.h"

namespace codelevel {

// Clips grad in place and returns its L2 norm before clipping. max_norm <= 0 disables clipping
// ([M] uses -1 for "off"); the norm is still returned.
inline Real clip_gradient_norm(Eigen::Ref<Vector> grad, Real max_norm) {
  const Real norm = grad.norm();
  if (max_norm > 0) {
    const Real coef = max_norm / (norm + Real(1e-6));
    if (coef < Real(1)) grad *= coef;
  }
  return norm;
}

}  // namespace codelevel
