#include "algos/observation_normalizer.h"

#include <algorithm>

namespace codelevel {

ObservationNormalizer::ObservationNormalizer(int obs_dim, bool normalize, StatReal clip,
                                             bool first_sample_quirk)
    : stat_(obs_dim, first_sample_quirk), normalize_(normalize), clip_(clip) {}

void ObservationNormalizer::filter(const Eigen::Ref<const StatVector>& raw,
                                   Eigen::Ref<Vector> out) {
  if (normalize_) stat_.push(raw);
  apply(raw, out);
}

void ObservationNormalizer::apply(const Eigen::Ref<const StatVector>& raw,
                                  Eigen::Ref<Vector> out) const {
  if (!normalize_) {
    out = raw.cast<Real>();
    return;
  }
  for (int j = 0; j < stat_.dim(); ++j) {
    StatReal z = (raw(j) - stat_.mean()(j)) / (stat_.std(j) + StatReal(1e-8));
    if (clip_ > 0) z = std::min(std::max(z, -clip_), clip_);
    out(j) = static_cast<Real>(z);
  }
}

}  // namespace codelevel
