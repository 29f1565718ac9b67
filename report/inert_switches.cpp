#include "report/inert_switches.h"

#include "common/error.h"
#include "harness/switch_catalog.h"
#include "report/run_config.h"

namespace codelevel::report {

namespace {

using harness::Decider;
using harness::SwitchEntry;
using harness::SwitchSettings;

// Why switch `key` cannot act, beyond its rule.
InertExplanation explanation_of(std::string_view key) {
  if (key == "reward_clipping") return InertExplanation::clips_scaled_rewards;
  if (key == "gradient_clipping") return InertExplanation::trpo_never_reads;
  return InertExplanation::rule;
}

// The switches the catalog finds inert with `settings`.
std::vector<InertSwitch> inert_with(const SwitchSettings& settings) {
  std::vector<InertSwitch> out;
  for (const SwitchEntry& s : harness::kSwitchCatalog) {
    if (harness::switch_acts(s, settings).value_or(true)) continue;
    const auto level = harness::decider_level(settings, s.acts_only_with.decider);
    out.push_back({std::string(s.key), &s, std::string(*level), explanation_of(s.key),
                   s.kind == harness::SwitchKind::kReleasedCode});
  }
  return out;
}

}  // namespace

std::vector<InertSwitch> inert_switches(const AgentRun& run) {
  std::map<std::string, std::string> values;
  for (const Decider d : harness::kDeciders) {
    const std::string key(harness::decider_key(d));
    if (harness::decider_is_boolean(d)) {
      if (const auto v = config_bool(run, key.c_str())) values[key] = *v ? "true" : "false";
    } else if (std::string v = config_string(run, key.c_str()); !v.empty()) {
      values[key] = std::move(v);
    }
  }
  try {
    return inert_with(harness::switch_settings_from_values(values));
  } catch (const InputError& e) {
    throw InputError("run " + run.run_id + ": " + e.what());
  }
}

std::vector<InertSwitch> inert_switches(const std::map<std::string, std::string>& values) {
  return inert_with(harness::switch_settings_from_values(values));
}

}  // namespace codelevel::report
