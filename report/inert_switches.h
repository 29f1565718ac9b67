// Switches of the suite that cannot act on a given configuration: each needs a setting the
// configuration does not have. A study that toggles only such switches on a cell compares seeds,
// not its candidate. Which switch acts only with which setting is the switch catalog's
// (harness/switch_catalog.h; proven bit for bit on short runs by
// tests/harness/switch_catalog_test.cpp and tests/algos/trainer_test.cpp), e.g. the reward
// clipping acts only with reward scaling ("returns" or "rewards"), the gradient clipping only with
// step = "ppo", the terminal-observation push only with observation_normalization = true. This
// file reads a stored configuration into the catalog's typed view and returns what it answers,
// typed.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "harness/switch_catalog.h"
#include "report/stored_results.h"

namespace codelevel::report {

// Why a switch cannot act, where its acts-only-with rule alone would not say why.
enum class InertExplanation {
  rule,                  // the rule says it: it acts only with its decider at one of its levels
  clips_scaled_rewards,  // the reward clipping clips scaled rewards only (needs reward scaling)
  trpo_never_reads,      // the TRPO step never reads it (the gradient clipping), as the released
                         // code
};

// A switch that cannot act on a configuration. report/vocabulary.h words it
// (inert_candidate_text, inert_reason_text).
struct InertSwitch {
  std::string key;                              // its configuration key, e.g. "reward_return_reset"
  const harness::SwitchEntry* entry = nullptr;  // its catalog entry (name, rule)
  std::string runs;  // the level the configuration holds of the rule's decider, as --set writes
                     // it ("none", "false", "trpo")
  InertExplanation explanation = InertExplanation::rule;  // why, beyond the rule
  // A switch on which the paper's code may differ from ours (a released-code behaviour the
  // catalog lists, SwitchKind::kReleasedCode): a report names it as an untested candidate when it
  // cannot act. The others (the clippings, TRPO's unread gradient clipping) only mark a study of
  // them as seeds only.
  bool paper_candidate = false;
};

// The switches that cannot act on `run`'s configuration (its stored config_toml), in catalog
// order. Throws InputError naming the run if a deciding key has the wrong type or no valid value.
std::vector<InertSwitch> inert_switches(const AgentRun& run);

// The same from configuration values as `--set` writes them (key -> "none", "false", "trpo"): a
// rule whose deciding key is absent does not fire. Throws InputError naming the key for a
// deciding value that is no level of it.
std::vector<InertSwitch> inert_switches(const std::map<std::string, std::string>& values);

}  // namespace codelevel::report
