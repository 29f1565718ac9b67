#include "algos/paper_era_gaussian.h"

#include "algos/diag_gaussian.h"

namespace codelevel {

void paper_gaussian_log_prob(const Eigen::Ref<const Matrix>& mean,
                             const Eigen::Ref<const Vector>& log_std,
                             const Eigen::Ref<const Matrix>& actions, Eigen::Ref<Vector> out) {
  const Real d = static_cast<Real>(log_std.size());
  const Real constant = Real(0.5) * d * kLog2Pi + log_std.sum();
  const auto inv_v = (-log_std.array()).exp().matrix();
  for (Eigen::Index i = 0; i < mean.cols(); ++i) {
    const Real quad = ((actions.col(i) - mean.col(i)).array().square() * inv_v.array()).sum();
    out(i) = -(Real(0.5) * quad + constant);
  }
}

Real paper_gaussian_entropy(const Eigen::Ref<const Vector>& log_std) {
  return Real(0.5) * (log_std.sum() + static_cast<Real>(log_std.size()) * (Real(1) + kLog2Pi));
}

void paper_gaussian_kl(const Eigen::Ref<const Matrix>& mean_p,
                       const Eigen::Ref<const Vector>& log_std_p,
                       const Eigen::Ref<const Matrix>& mean_q,
                       const Eigen::Ref<const Vector>& log_std_q, Eigen::Ref<Vector> out) {
  const Real d = static_cast<Real>(log_std_p.size());
  const Vector inv_v_q = (-log_std_q.array()).exp().matrix();
  const Real v_ratio = ((log_std_p - log_std_q).array().exp()).sum();
  const Real state_free = (log_std_q.sum() - log_std_p.sum()) - d + v_ratio;
  for (Eigen::Index i = 0; i < mean_p.cols(); ++i) {
    const Real maha = ((mean_q.col(i) - mean_p.col(i)).array().square() * inv_v_q.array()).sum();
    out(i) = Real(0.5) * (state_free + maha);
  }
}

}  // namespace codelevel
