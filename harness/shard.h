// Deterministic slices of a study's runs for running on several machines (`--shard K/N`):
// K is 1-based (1..N, matching `sbatch --array=1-N`), and run i of the plan (0-based plan order)
// belongs to shard (i mod N) + 1, so every run is in exactly one shard and the cells' costs are
// spread evenly.
#pragma once

#include <string>
#include <vector>

#include "harness/run_plan.h"

namespace codelevel::harness {

// One slice K of N.
struct Shard {
  int index = 1;  // K, 1-based
  int count = 1;  // N
};

// Parses "K/N" with 1 <= K <= N; throws InputError naming the text otherwise.
Shard parse_shard(const std::string& text);

// Whether plan position `index` belongs to `shard`.
bool in_shard(int index, const Shard& shard);

// The runs of `plan` that belong to `shard`, in plan order.
std::vector<PlannedRun> select_shard(const std::vector<PlannedRun>& plan, const Shard& shard);

}  // namespace codelevel::harness
