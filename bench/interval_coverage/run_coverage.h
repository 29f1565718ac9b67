// Coverage of the intervals the reports form from whole runs rather than from one score per
// agent: the learning-curve bands (per-iteration mean return over agents, percentile bootstrap
// over agents, report/learning_curves.cpp) and the trust-region intervals (per-agent shares and
// mean-KL thirds, bootstrap over agents, report/trust_region_claims.cpp). Each shipped cell's
// finished agents are the truth; a simulated data set redraws every cell's agents (whole curves,
// whole diagnostic series) with replacement at the shipped n, and its intervals are formed as the
// report forms them (stats::bootstrap_mean_ci; the per-agent trust-region statistics by
// report::trust_region_agent itself).
#pragma once

#include <cstdint>
#include <string>

#include "bench/interval_coverage/tally.h"

namespace codelevel::bench {

// What to simulate from one study of an uncompressed export directory.
struct RunCoverageOptions {
  std::string export_dir;    // runs.csv, study_runs.csv, iterations.csv, diagnostics.csv, configs/
  std::string study;         // the study whose cells are measured (study_runs.csv)
  int datasets = 500;        // simulated data sets
  int resamples = 1000;      // bootstrap replicates of each interval (the report's B)
  double confidence = 0.95;  // nominal two-sided coverage
  int max_curve_points = 100;  // the report's thinning of a curve (StudyReportOptions)
  std::uint64_t seed = 1;      // seed of the simulation streams
  bool curves = true;          // measure the learning-curve bands
  bool trust_region = true;    // measure the trust-region intervals
};

// Adds the learning-curve band rows (pointwise: all points pooled, the note has the lowest
// point; simultaneous: every point of a curve covers at once) and the trust-region rows to
// `tallies`. Throws codelevel::InputError for a missing or malformed file.
void simulate_runs(const RunCoverageOptions& o, Tallies& tallies);

}  // namespace codelevel::bench
