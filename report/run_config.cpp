#include "report/run_config.h"

#include <map>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "algos/config_options.h"
#include "common/error.h"

namespace codelevel::report {

namespace {

// The run's configuration table.
toml::table run_config(const AgentRun& run) {
  try {
    return toml::parse(run.config_toml);
  } catch (const toml::parse_error& e) {
    throw InputError("run " + run.run_id +
                     ": its stored configuration is not TOML: " + std::string(e.description()));
  }
}

}  // namespace

std::optional<double> config_number(const AgentRun& run, const char* key) {
  const toml::table t = run_config(run);
  if (!t.contains(key)) return std::nullopt;
  if (const auto v = t[key].value<double>()) return *v;
  throw InputError("run " + run.run_id + ": configuration key '" + key + "' is not a number");
}

std::string config_string(const AgentRun& run, const char* key) {
  const toml::table t = run_config(run);
  if (!t.contains(key)) return "";
  if (const auto v = t[key].value<std::string>()) return *v;
  throw InputError("run " + run.run_id + ": configuration key '" + key + "' is not a string");
}

std::optional<bool> config_bool(const AgentRun& run, const char* key) {
  const toml::table t = run_config(run);
  if (!t.contains(key)) return std::nullopt;
  if (const auto* v = t[key].as_boolean()) return v->get();
  throw InputError("run " + run.run_id + ": configuration key '" + key + "' is not a boolean");
}

std::vector<std::string> differing_config_keys(const AgentRun& a, const AgentRun& b) {
  // Stored configurations are canonical (to_toml): one "key = value" line per key, so the value
  // texts compare as the values do.
  const auto lines = [](const AgentRun& run) {
    run_config(run);  // a configuration that is not TOML is an error naming the run
    std::map<std::string, std::string> out;
    std::istringstream in(run.config_toml);
    for (std::string line; std::getline(in, line);) {
      const auto eq = line.find(" = ");
      if (eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 3);
    }
    return out;
  };
  const auto la = lines(a), lb = lines(b);
  std::set<std::string> keys;
  for (const auto& [k, v] : la) {
    const auto it = lb.find(k);
    if (it == lb.end() || it->second != v) keys.insert(k);
  }
  for (const auto& [k, v] : lb) {
    if (la.count(k) == 0) keys.insert(k);
  }
  return {keys.begin(), keys.end()};
}

std::optional<double> ppo_clip_eps(const AgentRun& run) {
  if (config_string(run, "step") != option_name(PolicyStep::kPpo)) return std::nullopt;
  const std::optional<double> eps = config_number(run, "clip_eps");
  if (!eps || !(*eps < kNoClipEps)) return std::nullopt;
  return eps;
}

std::optional<double> trpo_max_kl(const AgentRun& run) {
  if (config_string(run, "step") != option_name(PolicyStep::kTrpo)) return std::nullopt;
  return config_number(run, "max_kl");
}

}  // namespace codelevel::report
