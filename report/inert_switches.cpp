#include "report/inert_switches.h"

#include <fmt/format.h>

#include "report/run_config.h"

namespace codelevel::report {

std::vector<InertSwitch> inert_switches(const AgentRun& run) {
  std::vector<InertSwitch> out;
  const std::string scaling = config_string(run, "reward_scaling");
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
  if (config_string(run, "step") == "trpo") {
    out.push_back({"gradient_clipping", "the gradient clipping",
                   "the TRPO step never reads it, as the released code; this cell runs step = "
                   "\"trpo\"",
                   false});
  }
  if (config_bool(run, "observation_normalization") == false) {
    const std::string why =
        "it acts only with observation_normalization = true; this cell runs false";
    out.push_back({"push_terminal_observation",
                   "the terminal-observation push into the observation normaliser", why, true});
    out.push_back({"observation_clipping", "the observation clipping", why, false});
  }
  return out;
}

}  // namespace codelevel::report
