// The runs of a study: every cell (algos x envs x grid points) times `agents` replicates, each
// with its fully resolved configuration, seed and run id. Plan order (documented in
// reference/studies/README.md): algos outermost, then envs, then grid axes in file order (first
// axis outermost), then replicate.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algos/train_config.h"
#include "results/run_identity.h"
#include "results/study.h"

namespace codelevel::harness {

// One planned agent: its identity as the store records it plus the parsed configuration.
struct PlannedRun : results::RunIdentity {
  TrainConfig config;  // fully resolved configuration (config_toml = to_toml(config))
};

// The results layer's types the plan is made of.
using results::agent_seed;
using results::make_run_id;
using results::Study;

// The store records of `plan` (what Store::register_study takes).
std::vector<results::RunIdentity> run_identities(const std::vector<PlannedRun>& plan);

// Throws InputError unless `assignment` ("key=value") sets a configuration key to a valid value
// (the check a study's design factors get; results::parse_study).
void check_config_value(const std::string& assignment);

// Plans every run of `study` (cell configs: preset, study `set`, grid values; iterations =
// steps / steps_per_iteration). Throws InputError naming the study and cell on a bad config.
std::vector<PlannedRun> plan_study(const Study& study);

}  // namespace codelevel::harness
