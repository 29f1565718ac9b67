#include "algos/observation_normalizer.h"

#include <algorithm>

namespace codelevel {

ObservationNormalizer::ObservationNormalizer(int obs_dim, bool normalize, Real clip,
                                             bool first_sample_quirk)
    : stat_(obs_dim, first_sample_quirk), normalize_(normalize), clip_(clip), std_(obs_dim) {}

void ObservationNormalizer::filter(const Eigen::Ref<const Vector>& raw, Eigen::Ref<Vector> out) {
  if (normalize_) stat_.push(raw);
  apply(raw, out);
}

void ObservationNormalizer::apply(const Eigen::Ref<const Vector>& raw,
                                  Eigen::Ref<Vector> out) const {
  if (!normalize_) {
    out = raw;
    return;
  }
  for (int j = 0; j < stat_.dim(); ++j) {
    Real z = (raw(j) - stat_.mean()(j)) / (stat_.std(j) + Real(1e-8));
    if (clip_ > 0) z = std::min(std::max(z, -clip_), clip_);
    out(j) = z;
  }
}

}  // namespace codelevel
