// Coverage of the attribution section's effect CIs (stats/factorial_effects.h: estimate +-
// t_{df} SE, SE from the pooled higher-order contrasts; and the Sidak simultaneous margin) on the
// shipped attribution study (1 agent per design point, so agents cannot be redrawn within a
// point). The resampling scheme is a residual bootstrap of the fitted effects model:
//   - the truth: mu_r = mean(y) + sum over the main-effect and two-factor columns of
//     (estimate / 2) x_r (the effects the section prints, fitted to the shipped agents);
//   - residuals e_r = y_r - mu_r (the higher-order contrasts), rescaled by sqrt(N / (N - p)) with
//     p = 1 + the fitted columns, so their variance is unbiased;
//   - a simulated study: y*_r = mu_r + e*_r with e* drawn with replacement from the rescaled
//     residuals, its effects estimated by stats::estimate_effects as the report does.
// It assumes homoscedastic, exchangeable errors across design points (what the pooled-contrast
// SE itself assumes) and no three-factor or higher interactions.
#pragma once

#include <cstdint>
#include <string>

#include "bench/interval_coverage/tally.h"

namespace codelevel::bench {

// What to simulate.
struct AttributionCoverageOptions {
  std::string scores;      // export-scores scores.csv of the attribution study
  std::string study_file;  // the study's TOML (its [design] generators and factor levels)
  std::string score = "final5";
  int datasets = 2000;       // simulated studies per task
  double confidence = 0.95;  // the report's --confidence
  std::uint64_t seed = 1;    // seed of the simulation streams
};

// Adds per task: the effect CIs pooled over every printed effect (note: the lowest effect), and
// the simultaneous margin (every effect covered at once). Throws codelevel::InputError for a
// missing or malformed file, or a run that matches no design point.
void simulate_attribution(const AttributionCoverageOptions& o, Tallies& tallies);

}  // namespace codelevel::bench
