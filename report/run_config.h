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

// The keys whose values differ between two runs' configurations (or that only one has), sorted.
std::vector<std::string> differing_config_keys(const AgentRun& a, const AgentRun& b);

}  // namespace codelevel::report
