#include "algos/observation_normalizer.h"

#include <algorithm>

namespace codelevel {

ObservationNormalizer::ObservationNormalizer(int obs_dim, bool normalize, StatReal clip,
                                             bool first_sample_quirk)
    : stat_(obs_dim, first_sample_quirk),
      normalize_(normalize),
      clip_(clip),
      scratch_std_(StatVector::Zero(obs_dim)) {}

void ObservationNormalizer::filter(const Eigen::Ref<const StatVector>& raw,
                                   Eigen::Ref<Vector> out) {
  if (normalize_) stat_.push(raw);
  apply(raw, out);
}

void ObservationNormalizer::observe(const Eigen::Ref<const StatVector>& raw) {
  if (normalize_) stat_.push(raw);
}

void ObservationNormalizer::apply(const Eigen::Ref<const StatVector>& raw,
                                  Eigen::Ref<Vector> out) const {
  if (!normalize_) {
    out = raw.cast<Real>();
    return;
  }
  // The same operations per element as (x - mean) / (std + 1e-8), clipped, in double; as
  // whole-vector expressions they vectorise (376 dims of Humanoid: 1.8 µs per step as a loop).
  stat_.std_into(scratch_std_);
  auto z = (raw.array() - stat_.mean().array()) / (scratch_std_.array() + StatReal(1e-8));
  if (clip_ > 0) {
    out = z.max(-clip_).min(clip_).cast<Real>().matrix();
  } else {
    out = z.cast<Real>().matrix();
  }
}

}  // namespace codelevel
