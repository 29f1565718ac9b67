// The identity of one planned agent as the store records it: its study, cell, replicate, seed,
// resolved configuration (as text and hash) and run id. The harness plans runs (harness/run_plan.h,
// which adds the parsed configuration); the store registers them from this record alone.
#pragma once

#include <cstdint>
#include <string>

#include "results/cell.h"

namespace codelevel::results {

// One planned agent.
struct RunIdentity {
  std::string study;        // study name
  Cell key;                 // the cell as a struct (study_cells order)
  std::string cell;         // cell_string(key), runs.cell in the store
  int replicate = 0;        // 0-based index within the cell
  std::uint64_t seed = 0;   // agent_seed(config_hash, replicate)
  std::string algo;         // the resolved configuration's algorithm (runs.algo)
  std::string env;          // the resolved configuration's task (runs.env)
  std::string config_toml;  // the fully resolved configuration as canonical TOML
  std::string config_hash;  // FNV-1a digest of config_toml's configuration
  std::string run_id;       // make_run_id(config_hash, seed, numerics_version())
  int index = 0;            // position in plan order (0-based)
};

// The agent seed of replicate `replicate` of the cell whose resolved configuration has hash
// `config_hash` (the FNV-1a digest of the canonical TOML: algorithm, task, every switch and grid
// value, budget): derive_seed(fnv1a64("codelevel-agent/" + config_hash), "replicate#" +
// replicate). Independent of the study's name, so studies sharing a cell share its runs.
std::uint64_t agent_seed(const std::string& config_hash, int replicate);
// Whether a numerics version marks runs of another implementation ("foreign..."; imported or
// converted, never trained by codelevel: reference/results/README.md).
inline bool is_foreign_version(const std::string& numerics_version) {
  return numerics_version.rfind("foreign", 0) == 0;
}

// The run identity "<config_hash>-<seed>-<numerics_version>".
std::string make_run_id(const std::string& config_hash, std::uint64_t seed,
                        const std::string& numerics_version);

}  // namespace codelevel::results
