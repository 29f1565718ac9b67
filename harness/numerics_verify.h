// The proof that a change of the numerics version moves no bit (`codelevel numerics verify`):
// picks stored runs of an older numerics version, N per (version, algo, env), retrains their first
// K iterations with this build (Trainer(config from runs.config_toml, runs.seed)) and compares,
// bit for bit and in the stored representation, every deterministic stored value of those
// iterations: the iterations rows (no wall times), the diagnostics rows and the episodes rows
// (results/stored_rows.h; values an imported run does not hold are counted, not compared). The
// store is only read.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "results/run_records.h"
#include "results/stored_rows.h"

namespace codelevel::harness {

// What to verify.
struct VerifyOptions {
  std::string store_path;              // --store
  int iterations = 3;                  // --iterations K: iterations retrained per run
  int runs_per_pair = 2;               // --runs N: runs per (numerics version, algo, env)
  std::optional<std::string> version;  // --version V; unset: every stored version but this build's
  int jobs = 1;                        // --jobs: worker threads
};

// One stored run chosen for verification: its `runs` columns and its stored rows.
struct VerifyTarget : results::StoredRunRecord {
  results::StoredRows stored;  // its stored rows of iterations < K
};

// The runs chosen from a store.
struct VerifyPlan {
  std::vector<std::string> versions;  // the stored numerics versions verified, sorted
  std::vector<VerifyTarget> runs;     // ordered by version, algo, env, then replicate, cell
};

// The outcome of one run.
struct VerifyResult {
  VerifyTarget target;
  bool identical = false;
  std::int64_t compared = 0;    // stored values compared bit for bit
  std::int64_t not_stored = 0;  // recomputed values the store does not hold (e.g. imported runs)
  std::string difference;       // the first difference ("" when identical), e.g. "iteration 1:
                                // iterations.mean_return stored 0x1.8p+3, recomputed 0x1.9p+3"
};

// Chooses the runs to verify from the store (opened read-only, read in one snapshot): the runs of
// the selected versions with at least K stored iterations, N per (version, algo, env) in order of
// replicate then cell (so replicate 0 of N cells first), every pair with stored iterations
// covered. Throws InputError naming the input on bad options, a missing or foreign store, no runs
// of the version, or a pair none of whose runs has K iterations stored.
VerifyPlan plan_numerics_verify(const VerifyOptions& options);

// Retrains the first `iterations` iterations of `target` and compares them with its stored rows.
VerifyResult verify_run(const VerifyTarget& target, int iterations);

// Verifies every run of `plan` on `jobs` threads; `on_result` is called once per run, in plan
// order, as results become available. Returns all results in plan order.
std::vector<VerifyResult> verify_numerics(
    const VerifyPlan& plan, int iterations, int jobs,
    const std::function<void(const VerifyResult&)>& on_result);

}  // namespace codelevel::harness
