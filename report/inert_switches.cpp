#include "report/inert_switches.h"

#include <map>

#include <fmt/format.h>

#include "report/run_config.h"

namespace codelevel::report {

std::vector<InertSwitch> inert_switches(const AgentRun& run) {
  std::map<std::string, std::string> values;
  if (const std::string v = config_string(run, "reward_scaling"); !v.empty()) {
    values["reward_scaling"] = v;
  }
  if (const std::string v = config_string(run, "step"); !v.empty()) values["step"] = v;
  if (const auto v = config_bool(run, "observation_normalization")) {
    values["observation_normalization"] = *v ? "true" : "false";
  }
  return inert_switches(values);
}

std::vector<InertSwitch> inert_switches(const std::map<std::string, std::string>& values) {
  const auto value = [&](const char* key) {
    const auto it = values.find(key);
    return it == values.end() ? std::string() : it->second;
  };
  std::vector<InertSwitch> out;
  const std::string scaling = value("reward_scaling");
  if (!scaling.empty() && scaling != "returns") {
    const std::string why = fmt::format(
        "it acts only with reward_scaling = \"returns\"; this cell runs \"{}\"", scaling);
    out.push_back({"reward_return_reset", "the reward-scaling return reset", why, true});
    out.push_back({"welford_first_sample_quirk",
                   "the running statistics' first-sample variance quirk", why, true});
  }
  if (scaling == "none") {
    out.push_back({"reward_clipping", "the reward clipping",
                   "it clips scaled rewards only, so it acts only with reward scaling; this cell "
                   "runs reward_scaling = \"none\"",
                   false});
  }
  if (value("step") == "trpo") {
    out.push_back({"gradient_clipping", "the gradient clipping",
                   "the TRPO step never reads it, as the released code; this cell runs step = "
                   "\"trpo\"",
                   false});
  }
  if (value("observation_normalization") == "false") {
    const std::string why =
        "it acts only with observation_normalization = true; this cell runs false";
    out.push_back({"push_terminal_observation",
                   "the terminal-observation push into the observation normaliser", why, true});
    out.push_back({"observation_clipping", "the observation clipping", why, false});
  }
  return out;
}

}  // namespace codelevel::report
