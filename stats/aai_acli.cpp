#include "stats/aai_acli.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "common/algorithm_id.h"
#include "common/error.h"

namespace codelevel::stats {

namespace {

CellMeans means_of_strata(const Strata& s) {
  return {mean_of(s[0]), mean_of(s[1]), mean_of(s[2]), mean_of(s[3])};
}

}  // namespace

double aai(const CellMeans& m) {
  return std::max(std::abs(m.ppo - m.trpo_plus), std::abs(m.ppo_m - m.trpo));
}

double acli(const CellMeans& m) {
  return std::max(std::abs(m.ppo - m.ppo_m), std::abs(m.trpo_plus - m.trpo));
}

CellMeans cell_means(const CellSamples& s) {
  return {mean_of(s.ppo), mean_of(s.ppo_m), mean_of(s.trpo), mean_of(s.trpo_plus)};
}

AaiAcliCi aai_acli_ci(const CellSamples& samples, const BootstrapParams& params) {
  validate(params);
  const std::array<std::span<const double>, 4> cells = {samples.ppo, samples.ppo_m, samples.trpo,
                                                        samples.trpo_plus};
  Strata strata;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (cells[c].empty()) {
      throw InputError("AAI/ACLI: cell '" + algorithm_id_text(kTableOneAlgorithms[c]) +
                       "' has no agents");
    }
    for (double v : cells[c]) {
      if (!std::isfinite(v)) {
        throw InputError("AAI/ACLI: cell '" + algorithm_id_text(kTableOneAlgorithms[c]) +
                         "' holds a non-finite score (an agent without a score, or diverged)");
      }
    }
    strata.emplace_back(cells[c].begin(), cells[c].end());
  }
  const auto aai_of = [](const Strata& s) { return aai(means_of_strata(s)); };
  const auto acli_of = [](const Strata& s) { return acli(means_of_strata(s)); };
  return {stratified_bootstrap_ci(strata, aai_of, params),
          stratified_bootstrap_ci(strata, acli_of, params)};
}

}  // namespace codelevel::stats
