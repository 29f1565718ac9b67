// Switches of the suite that cannot act on a given configuration: each needs a setting the
// configuration does not have. A study that toggles only such switches on a cell compares seeds,
// not its candidate. The rules, proven bit for bit on short runs by tests/algos/trainer_test.cpp
// (TrainerSwitches.*Inert*, TrainerSwitches.TrpoIgnoresGradientClipping):
// - reward_return_reset acts only with reward_scaling = "returns" (no running return otherwise);
// - welford_first_sample_quirk (the one-sample variance mean^2) acts only with reward_scaling =
//   "returns": observations are normalised after their push, so the first is (x - mean) / sd = 0
//   whatever sd is, and scaling by rewards gives (r - mean) / sd + mean = r likewise;
// - reward_clipping acts only with reward scaling ("returns" or "rewards"): raw rewards are never
//   clipped;
// - gradient_clipping acts only with step = "ppo" (the TRPO step never reads it);
// - push_terminal_observation and observation_clipping act only with observation_normalization =
//   true (raw observations are neither pushed nor clipped).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "report/stored_results.h"

namespace codelevel::report {

// A switch that cannot act on a configuration.
struct InertSwitch {
  std::string key;        // its configuration key, e.g. "reward_return_reset"
  std::string candidate;  // the candidate it tests, e.g. "the reward-scaling return reset"
  std::string reason;     // e.g. "it acts only with reward_scaling = \"returns\"; this cell runs
                          // \"none\""
  // A switch on which the paper's code may differ from ours (a released-code behaviour or a
  // paper-era one): a report names it as an untested candidate when it cannot act. The others
  // (the clippings, TRPO's unread gradient clipping) only mark a study of them as seeds only.
  bool paper_candidate = false;
};

// The switches that cannot act on `run`'s configuration (its stored config_toml), in the order
// of the header comment.
std::vector<InertSwitch> inert_switches(const AgentRun& run);

// The same from configuration values as `--set` writes them (key -> "none", "false", "trpo"): a
// rule whose deciding key is absent does not fire.
std::vector<InertSwitch> inert_switches(const std::map<std::string, std::string>& values);

}  // namespace codelevel::report
