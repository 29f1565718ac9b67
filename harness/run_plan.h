// The runs of a study: every cell (algos x envs x grid points) times `agents` replicates, each
// with its fully resolved configuration, seed and run id. Plan order (documented in
// reference/studies/README.md): algos outermost, then envs, then grid axes in file order (first
// axis outermost), then replicate.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algos/train_config.h"
#include "harness/study.h"

namespace codelevel::harness {

// One planned agent.
struct PlannedRun {
  std::string study;        // study name
  std::string cell;         // "<algo>/<env>[/<key>=<value>...]"
  int replicate = 0;        // 0-based index within the cell
  std::uint64_t seed = 0;   // agent_seed(config_hash, replicate)
  TrainConfig config;       // fully resolved configuration
  std::string config_toml;  // to_toml(config)
  std::string config_hash;  // config_hash(config)
  std::string run_id;       // make_run_id(config_hash, seed, numerics_version())
  int index = 0;            // position in plan order (0-based)
};

// The agent seed of replicate `replicate` of the cell whose resolved configuration has hash
// `config_hash` (config_hash(), the FNV-1a digest of the canonical TOML: algorithm, task, every
// switch and grid value, budget): derive_seed(fnv1a64("codelevel-agent/" + config_hash),
// "replicate#" + replicate). Independent of the study's name, so studies sharing a cell share its
// runs.
std::uint64_t agent_seed(const std::string& config_hash, int replicate);

// The run identity "<config_hash>-<seed>-<numerics_version>".
std::string make_run_id(const std::string& config_hash, std::uint64_t seed,
                        const std::string& numerics_version);

// Plans every run of `study` (cell configs: preset, study `set`, grid values; iterations =
// steps / steps_per_iteration). Throws InputError naming the study and cell on a bad config.
std::vector<PlannedRun> plan_study(const Study& study);

}  // namespace codelevel::harness
