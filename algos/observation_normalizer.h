// Observation normalisation + clipping (paper optimisations 6 and 7; [M] ZFilter with center and
// scale, spec §2.6-2.7). For every observation, the reset observation included:
//   1. push the raw obs into a per-dimension RunningStat (stats are never reset);
//   2. z = (x - mean) / (std + 1e-8) with the UPDATED stats;
//   3. if clip > 0: z = clip(z, -clip, clip).
// With normalize = false the filter is the identity ([M] uses Identity() when norm_states is off):
// no statistics are updated and no clipping is applied.
#pragma once

#include "algos/real.h"
#include "algos/running_stat.h"

namespace codelevel {

class ObservationNormalizer {
 public:
  // Filter for obs_dim-dimensional observations. clip <= 0 disables clipping.
  explicit ObservationNormalizer(int obs_dim, bool normalize = true, StatReal clip = 10.0,
                                 bool first_sample_quirk = true);

  // Updates the statistics with raw (obs_dim, double), then writes the normalised obs to out
  // (obs_dim, computed in double and rounded to Real).
  void filter(const Eigen::Ref<const StatVector>& raw, Eigen::Ref<Vector> out);
  // Updates the statistics with raw (obs_dim, double) without producing a normalised obs (the
  // terminal observation of an episode). No-op when normalisation is off.
  void observe(const Eigen::Ref<const StatVector>& raw);
  // Normalises (and clips) without updating the statistics.
  void apply(const Eigen::Ref<const StatVector>& raw, Eigen::Ref<Vector> out) const;

  // Observation dimension.
  int obs_dim() const { return stat_.dim(); }
  // Whether normalisation is on.
  bool normalize() const { return normalize_; }
  // Clip bound (<= 0: off).
  StatReal clip() const { return clip_; }
  // The running statistics (for checkpoints: stat().state() / mutable_stat().set_state()).
  const RunningStat& stat() const { return stat_; }
  RunningStat& mutable_stat() { return stat_; }

 private:
  RunningStat stat_;
  bool normalize_;
  StatReal clip_;                   // clip bound in normalised units (<= 0: off)
  mutable StatVector scratch_std_;  // apply()'s per-dimension std (obs_dim), reused per call
};

}  // namespace codelevel
