// Whether a configuration override acts on stored runs (`codelevel numerics override`): retrains
// stored runs of this build's numerics version with "key=value" overrides applied to their stored
// configuration (same seed) and compares their first K iterations bit for bit with the stored rows
// (harness/numerics_verify.h). A run that comes out identical shows that the override changed no
// bit of it over those iterations: the switch never acted there (e.g. reward clipping at 10 on
// rewards that scaling keeps within +-10). The store is only read.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/numerics_verify.h"

namespace codelevel::harness {

// What to retrain.
struct OverrideOptions {
  std::string store_path;              // --store
  std::vector<std::string> overrides;  // --set key=value, applied to each run's configuration
  std::vector<std::string> where;      // --where key=value: only runs whose configuration has it
  int runs_per_pair = 2;               // --runs N: runs per (algo, env)
  std::optional<int> iterations;       // --iterations K; unset: the fewest stored among the runs
  int jobs = 1;                        // --jobs: worker threads
};

// The runs chosen, each with the overridden configuration in place of its stored one.
struct OverridePlan {
  std::vector<VerifyTarget> runs;  // config_toml: the stored one with the overrides applied
  int iterations = 0;              // K, iterations compared per run
  std::string version;             // the numerics version of the runs (this build's)
  int matching = 0;                // stored runs that match --where and that the overrides change
};

// Chooses the runs (store opened read-only, one snapshot): runs of this build's numerics version
// (or a version recorded as equivalent to it) whose configuration matches every --where and is
// changed by the overrides, N per (algo, env) in order of replicate then cell, each with K
// iterations stored. Throws InputError naming the input for an empty or malformed override, an
// unknown key or bad value, a missing store, no such run, or no run with K iterations stored.
OverridePlan plan_override_effect(const OverrideOptions& options);

}  // namespace codelevel::harness
