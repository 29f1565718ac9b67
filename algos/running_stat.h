// Per-dimension running mean / variance (Welford, in double: StatReal), as [M] RunningStat
// (torch_utils.py):
//   n += 1; M += (x - M) / n; S += (x - M_old) (x - M_new)
//   var = S / (n - 1) for n > 1 (sample variance). For n = 1 [M] returns var = M^2 (so the first
//   sample normalises to 0 and the first scaled reward is ~±1); with the quirk off var = 0 then.
//   For n = 0, var = M^2 = 0.
#pragma once

#include <cstdint>

#include "algos/real.h"

namespace codelevel {

// Serializable state of a RunningStat.
struct RunningStatState {
  std::int64_t count = 0;  // n, number of pushed samples
  StatVector mean;         // M (dim)
  StatVector sum_sq;       // S, sum of squared deviations (dim)
};

class RunningStat {
 public:
  // Statistics of dim-dimensional samples; first_sample_quirk = [M]'s var = M^2 at n = 1.
  explicit RunningStat(int dim = 1, bool first_sample_quirk = true);

  // Adds one sample (dim).
  void push(const Eigen::Ref<const StatVector>& x);
  // Adds one scalar sample (dim must be 1).
  void push(StatReal x);

  // Dimension.
  int dim() const { return static_cast<int>(mean_.size()); }
  // Number of samples n.
  std::int64_t count() const { return n_; }
  // Running mean (dim).
  const StatVector& mean() const { return mean_; }
  // Variance of dimension j (see header comment for n <= 1).
  StatReal var(int j) const;
  // Standard deviation of dimension j.
  StatReal std(int j) const;
  // Variance (dim).
  StatVector var() const;
  // Standard deviation (dim).
  StatVector std() const;
  // Standard deviation written to out (dim), vectorised and without allocation; bit-identical
  // to std(j) for every j.
  void std_into(Eigen::Ref<StatVector> out) const;

  // Whether var = M^2 at n = 1.
  bool first_sample_quirk() const { return quirk_; }
  // Current state for checkpoints.
  RunningStatState state() const { return {n_, mean_, s_}; }
  // Restores a state (dimension must match).
  void set_state(const RunningStatState& s);

 private:
  std::int64_t n_ = 0;
  StatVector mean_, s_;  // M and S (dim)
  bool quirk_ = true;
};

}  // namespace codelevel
