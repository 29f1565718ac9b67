// A digest of the deterministic content of a stored run: its identity, configuration, status,
// failure reason, and every metric, diagnostic and episode value bit for bit (doubles as hex
// floats). Wall times, host names and checkpoints are excluded. Two stores hold the same results
// exactly when their digests match run for run.
#pragma once

#include <string>
#include <vector>

#include "results/sqlite.h"
#include "results/store.h"

namespace codelevel::results {

// One run's digest.
struct RunDigest {
  std::string run_id;
  std::string study;
  std::string cell;
  int replicate = 0;
  std::string status;
  std::string digest;  // 16 hex digits
};

// The digest of `run_id` in the store ("" if absent).
std::string run_digest(const Store& store, const std::string& run_id);

// Digests of every run of `study` in the store (all studies if empty), ordered by run_id.
std::vector<RunDigest> store_digests(const Store& store, const std::string& study);

}  // namespace codelevel::results
