// Reading a stored run's resolved configuration (runs.config_toml) from the report: a number, a
// string or a boolean by key. A configuration that is not TOML, or a key of another type, is an
// InputError naming the run.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "report/stored_results.h"

namespace codelevel::report {

// The number `key` of the run's configuration (absent if the key is).
std::optional<double> config_number(const AgentRun& run, const char* key);

// The string `key` of the run's configuration ("" if absent).
std::string config_string(const AgentRun& run, const char* key);

// The boolean `key` of the run's configuration (absent if the key is).
std::optional<bool> config_bool(const AgentRun& run, const char* key);

// A PPO clip_eps at or above this is PPO-NoClip's "no clipping" (its preset stores 1e32).
inline constexpr double kNoClipEps = 10.0;

// The run's PPO ratio clip epsilon: clip_eps if its step is PPO and it clips (below kNoClipEps);
// absent for a TRPO step, PPO-NoClip or a configuration without the key.
std::optional<double> ppo_clip_eps(const AgentRun& run);

// The run's TRPO trust-region bound delta: max_kl if its step is TRPO (absent otherwise).
std::optional<double> trpo_max_kl(const AgentRun& run);

// The keys whose values differ between two runs' configurations (or that only one has), sorted.
std::vector<std::string> differing_config_keys(const AgentRun& a, const AgentRun& b);

}  // namespace codelevel::report
