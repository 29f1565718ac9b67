#include "algos/running_stat.h"

#include <cmath>
#include <stdexcept>

namespace codelevel {

RunningStat::RunningStat(int dim, bool first_sample_quirk)
    : mean_(StatVector::Zero(dim)), s_(StatVector::Zero(dim)), quirk_(first_sample_quirk) {}

void RunningStat::push(const Eigen::Ref<const StatVector>& x) {
  ++n_;
  if (n_ == 1) {
    mean_ = x;
    return;  // S stays 0
  }
  const StatReal inv_n = StatReal(1) / static_cast<StatReal>(n_);
  for (Eigen::Index j = 0; j < mean_.size(); ++j) {
    const StatReal old_m = mean_(j);
    mean_(j) = old_m + (x(j) - old_m) * inv_n;
    s_(j) += (x(j) - old_m) * (x(j) - mean_(j));
  }
}

void RunningStat::push(StatReal x) {
  if (mean_.size() != 1) throw std::invalid_argument("RunningStat::push(StatReal): dim != 1");
  push(Eigen::Map<const StatVector>(&x, 1));
}

StatReal RunningStat::var(int j) const {
  if (n_ > 1) return s_(j) / static_cast<StatReal>(n_ - 1);
  if (n_ == 1 && !quirk_) return 0;
  return mean_(j) * mean_(j);
}

StatReal RunningStat::std(int j) const { return std::sqrt(var(j)); }

StatVector RunningStat::var() const {
  StatVector v(dim());
  for (int j = 0; j < dim(); ++j) v(j) = var(j);
  return v;
}

StatVector RunningStat::std() const { return var().cwiseSqrt(); }

void RunningStat::std_into(Eigen::Ref<StatVector> out) const {
  // std::sqrt, not Eigen's packet sqrt: with EIGEN_FAST_MATH (the default) that is a
  // reciprocal-sqrt estimate refined by Newton steps, off by an ulp at times. This file is
  // compiled with -fno-math-errno (algos/CMakeLists.txt), so the loop vectorises to exact
  // vector square roots.
  const Eigen::Index d = mean_.size();
  if (n_ > 1) {
    const StatReal denom = static_cast<StatReal>(n_ - 1);
    for (Eigen::Index j = 0; j < d; ++j) out(j) = std::sqrt(s_(j) / denom);
  } else if (n_ == 1 && !quirk_) {
    out.setZero();
  } else {
    for (Eigen::Index j = 0; j < d; ++j) out(j) = std::sqrt(mean_(j) * mean_(j));
  }
}

void RunningStat::set_state(const RunningStatState& s) {
  if (s.mean.size() != mean_.size() || s.sum_sq.size() != mean_.size())
    throw std::invalid_argument("RunningStat::set_state: dimension mismatch");
  n_ = s.count;
  mean_ = s.mean;
  s_ = s.sum_sq;
}

}  // namespace codelevel
