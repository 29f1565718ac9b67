// Math of the diagonal Gaussian with state-dependent mean and state-independent log-std ([M]
// models.py, spec §3). Means are (act_dim x batch), log_std is (act_dim), actions (act_dim x
// batch).
#pragma once

#include <cmath>
#include <numbers>

#include "algos/real.h"

namespace codelevel {

// log(2 pi).
inline constexpr Real kLog2Pi = 1.8378770664093453;

// log pi(a) = -[1/2 sum((a-mu)/sigma)^2 + 1/2 d log 2pi + sum log sigma] for every column,
// written to out (batch).
void diag_gaussian_log_prob(const Eigen::Ref<const Matrix>& mean,
                            const Eigen::Ref<const Vector>& log_std,
                            const Eigen::Ref<const Matrix>& actions, Eigen::Ref<Vector> out);

// Entropy sum log sigma + 1/2 d (1 + log 2pi) (nats; state-independent).
Real diag_gaussian_entropy(const Eigen::Ref<const Vector>& log_std);

// Per-state KL(p || q) = 1/2 [sum log sq^2 - sum log sp^2 - d + sum sp^2/sq^2 + sum (mq-mp)^2/sq^2]
// written to out (batch).
void diag_gaussian_kl(const Eigen::Ref<const Matrix>& mean_p,
                      const Eigen::Ref<const Vector>& log_std_p,
                      const Eigen::Ref<const Matrix>& mean_q,
                      const Eigen::Ref<const Vector>& log_std_q, Eigen::Ref<Vector> out);

}  // namespace codelevel
