// The switches that cannot act on a configuration (report/inert_switches.h), on hand-written
// configurations; tests/algos/trainer_test.cpp proves each rule bit for bit on short runs.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "common/error.h"
#include "report/inert_switches.h"
#include "report/run_config.h"

namespace codelevel::report {
namespace {

std::vector<std::string> keys(const std::string& config_toml) {
  AgentRun run;
  run.run_id = "r0";
  run.config_toml = config_toml;
  std::vector<std::string> out;
  for (const InertSwitch& w : inert_switches(run)) out.push_back(w.key);
  return out;
}

TEST(InertSwitches, FromTheResolvedConfiguration) {
  // The trpo preset: no reward scaling, observations normalised.
  EXPECT_EQ(keys("reward_scaling = \"none\"\nobservation_normalization = true\n"),
            (std::vector<std::string>{"reward_return_reset", "welford_first_sample_quirk",
                                      "reward_clipping"}));
  // The ppo preset: every switch acts.
  EXPECT_TRUE(keys("reward_scaling = \"returns\"\nobservation_normalization = true\n").empty());
  // Scaling by rewards keeps no running return and no one-sample divisor; no normaliser.
  EXPECT_EQ(keys("reward_scaling = \"rewards\"\nobservation_normalization = false\n"),
            (std::vector<std::string>{"reward_return_reset", "welford_first_sample_quirk",
                                      "push_terminal_observation", "observation_clipping"}));
  // The TRPO step never reads the gradient clipping.
  EXPECT_EQ(
      keys("step = \"trpo\"\nreward_scaling = \"returns\"\nobservation_normalization = true\n"),
      std::vector<std::string>{"gradient_clipping"});
  // Keys absent (an old or foreign configuration): nothing is claimed.
  EXPECT_TRUE(keys("algo = \"trpo\"\n").empty());
}

TEST(InertSwitches, ReasonsNameTheSetting) {
  AgentRun run;
  run.config_toml = "reward_scaling = \"returns\"\nobservation_normalization = false\n";
  const auto w = inert_switches(run);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[1].key, "observation_clipping");
  EXPECT_TRUE(w[0].paper_candidate);
  EXPECT_FALSE(w[1].paper_candidate);
  EXPECT_EQ(w[0].candidate, "the terminal-observation push into the observation normaliser");
  EXPECT_EQ(w[0].reason,
            "it acts only with observation_normalization = true; this cell runs false");
}

TEST(InertSwitches, FromValuesAsSetWritesThem) {
  const auto keys_of = [](const std::map<std::string, std::string>& values) {
    std::vector<std::string> out;
    for (const InertSwitch& w : inert_switches(values)) out.push_back(w.key);
    return out;
  };
  EXPECT_EQ(keys_of({{"observation_normalization", "false"}, {"observation_clipping", "10"}}),
            (std::vector<std::string>{"push_terminal_observation", "observation_clipping"}));
  EXPECT_EQ(keys_of({{"reward_scaling", "none"}}),
            (std::vector<std::string>{"reward_return_reset", "welford_first_sample_quirk",
                                      "reward_clipping"}));
  // A rule whose deciding key is absent does not fire.
  EXPECT_TRUE(keys_of({{"lr_annealing", "false"}, {"reward_clipping", "10"}}).empty());
}

TEST(InertSwitches, DifferingConfigKeysOfTwoRuns) {
  AgentRun a, b;
  a.config_toml = "step = \"trpo\"\nmax_kl = 0.04\nhidden_sizes = [64, 64]\nx = true\n";
  b.config_toml = "step = \"trpo\"\nmax_kl = 0.07\nhidden_sizes = [64, 64]\ny = 1\n";
  EXPECT_EQ(differing_config_keys(a, b), (std::vector<std::string>{"max_kl", "x", "y"}));
  EXPECT_TRUE(differing_config_keys(a, a).empty());
}

TEST(InertSwitches, AMistypedKeyIsAnInputErrorNamingTheRun) {
  AgentRun run;
  run.run_id = "run-7";
  run.config_toml = "reward_scaling = \"none\"\nobservation_normalization = 1\n";
  try {
    inert_switches(run);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run-7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("observation_normalization"), std::string::npos);
  }
}

}  // namespace
}  // namespace codelevel::report
