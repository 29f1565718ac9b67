// The paper-era code's ([P] code-for-paper models.py, spec algorithms.md §9) diagonal Gaussian,
// whose math treats v = exp(log_std) as the VARIANCE although actions are sampled with it as the
// standard deviation (a = mu + v eps). It is the `sigma_as_variance` switch; [M] (diag_gaussian.h)
// is the default. Means are (act_dim x batch), log_std is (act_dim), actions (act_dim x batch).
#pragma once

#include "algos/real.h"

namespace codelevel {

// [P] log pi(a) = -[1/2 sum (a-mu)^2 / v + 1/2 d log 2pi + sum log_std], v = exp(log_std), for
// every column, written to out (batch).
void paper_gaussian_log_prob(const Eigen::Ref<const Matrix>& mean,
                             const Eigen::Ref<const Vector>& log_std,
                             const Eigen::Ref<const Matrix>& actions, Eigen::Ref<Vector> out);

// [P] entropy 1/2 (sum log_std + d (1 + log 2pi)) (nats as [P] computes them; state-independent).
Real paper_gaussian_entropy(const Eigen::Ref<const Vector>& log_std);

// [P] per-state KL(p || q) = 1/2 [sum log vq - sum log vp - d + sum vp/vq + sum (mq-mp)^2/vq],
// v = exp(log_std), written to out (batch).
void paper_gaussian_kl(const Eigen::Ref<const Matrix>& mean_p,
                       const Eigen::Ref<const Vector>& log_std_p,
                       const Eigen::Ref<const Matrix>& mean_q,
                       const Eigen::Ref<const Vector>& log_std_q, Eigen::Ref<Vector> out);

}  // namespace codelevel
