#include "report/run_config.h"

#include <toml++/toml.h>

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

}  // namespace codelevel::report
