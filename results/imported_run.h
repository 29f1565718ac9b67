// One run as `codelevel import` read it from a results directory (reference/results/README.md),
// and whether a store's finished or failed copy of it holds the same results: every table equal
// (its runs row, iterations, diagnostics and episodes, doubles bit for bit).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "results/sqlite.h"

namespace codelevel::results {

// The episodes an export keeps of a run: the last 100 and every earlier one that reached the time
// limit (results_export.cpp).
inline constexpr std::int64_t kExportedRecentEpisodes = 100;

// One run of a results directory.
struct ImportedRun {
  std::string run_id, algo, env, config_hash, numerics_version, code_version, status,
      failure_reason, host, config_toml;
  std::uint64_t seed = 0;
  int iterations_done = 0;
  double seconds = 0.0;
  std::optional<double> cpu_seconds;    // none: not measured
  std::string started_at, finished_at;  // UTC "YYYY-MM-DDTHH:MM:SSZ"; "" if not recorded
  bool foreign = false;
  std::string owner_study, cell;  // first membership row
  int replicate = 0;
  std::string source;  // "runs.csv:<line>", for messages
  struct Iteration {
    std::int64_t iteration, env_steps, episodes;
    double mean_return;
  };
  std::vector<Iteration> iterations;
  struct Episode {
    std::int64_t idx, iteration, length, truncated;
    double ret;
  };
  std::vector<Episode> episodes;  // in idx order
  struct Diagnostic {
    std::int64_t iteration;
    std::string batch;
    double mean_kl, max_kl, max_ratio;
  };
  std::vector<Diagnostic> diagnostics;  // in (iteration, batch) order
};

// "" if the copy of `run.run_id` in `db` holds the same results as `run`, else the first
// difference ("episode 7: return stored 12.5, imported 12.500000000000002"). The store's copy may
// hold more episodes than an export keeps (every episode of a run it trained); those are not
// compared, but every episode an export of the store's copy would keep must be in `run`.
std::string stored_run_difference(const Db& db, const ImportedRun& run);

}  // namespace codelevel::results
