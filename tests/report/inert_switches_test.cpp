// The switches that cannot act on a configuration (report/inert_switches.h), on hand-written
// configurations; tests/harness/switch_catalog_test.cpp proves the catalog's rules bit for bit on
// short runs.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "common/error.h"
#include "report/inert_switches.h"
#include "report/run_config.h"
#include "report/vocabulary.h"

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
  // The trpo preset's reward scaling and observation normalization.
  EXPECT_EQ(keys("reward_scaling = \"none\"\nobservation_normalization = true\n"),
            (std::vector<std::string>{"reward_clipping", "reward_return_reset",
                                      "welford_first_sample_quirk"}));
  // The ppo preset: every switch acts.
  EXPECT_TRUE(keys("reward_scaling = \"returns\"\nobservation_normalization = true\n").empty());
  // Scaling by rewards keeps no running return and no one-sample divisor; no normaliser.
  EXPECT_EQ(keys("reward_scaling = \"rewards\"\nobservation_normalization = false\n"),
            (std::vector<std::string>{"observation_clipping", "reward_return_reset",
                                      "welford_first_sample_quirk", "push_terminal_observation"}));
  // The TRPO step never reads the gradient clipping, the ratio clip or the policy optimizer.
  EXPECT_EQ(
      keys("step = \"trpo\"\nreward_scaling = \"returns\"\nobservation_normalization = true\n"),
      (std::vector<std::string>{"gradient_clipping", "clip_eps", "policy_optimizer"}));
  // The PPO step never reads the KL schedule; the paper-era value loss needs value clipping.
  EXPECT_EQ(keys("step = \"ppo\"\nvalue_clipping = false\n"),
            (std::vector<std::string>{"kl_schedule", "value_clip_signed_max"}));
  // Keys absent (an old or foreign configuration): nothing is claimed.
  EXPECT_TRUE(keys("algo = \"trpo\"\n").empty());
}

TEST(InertSwitches, ReasonsNameTheSetting) {
  AgentRun run;
  run.config_toml = "reward_scaling = \"returns\"\nobservation_normalization = false\n";
  const auto w = inert_switches(run);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].key, "observation_clipping");
  EXPECT_FALSE(w[0].paper_candidate);
  EXPECT_TRUE(w[1].paper_candidate);
  EXPECT_EQ(w[1].explanation, InertExplanation::rule);
  EXPECT_EQ(w[1].runs, "false");
  EXPECT_EQ(inert_candidate_text(w[1]),
            "the terminal-observation push into the observation normaliser");
  EXPECT_EQ(inert_reason_text(w[1]),
            "it acts only with observation_normalization = true; this cell runs false");
  // The words the committed reports print, from the catalog and its rules.
  run.config_toml = "step = \"trpo\"\nreward_scaling = \"none\"\n";
  const auto t = inert_switches(run);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].explanation, InertExplanation::clips_scaled_rewards);
  EXPECT_EQ(t[0].runs, "none");
  EXPECT_EQ(inert_reason_text(t[0]),
            "it clips scaled rewards only, so it acts only with reward scaling; this cell runs "
            "reward_scaling = \"none\"");
  EXPECT_EQ(t[1].explanation, InertExplanation::trpo_never_reads);
  EXPECT_EQ(inert_candidate_text(t[1]), "the gradient clipping");
  EXPECT_EQ(inert_reason_text(t[1]),
            "the TRPO step never reads it, as the released code; this cell runs step = \"trpo\"");
  EXPECT_EQ(inert_reason_text(t[2]), "it acts only with step = \"ppo\"; this cell runs \"trpo\"");
  EXPECT_EQ(inert_candidate_text(t[4]), "the reward-scaling return reset");
  EXPECT_TRUE(t[4].paper_candidate);
  EXPECT_EQ(inert_reason_text(t[4]),
            "it acts only with reward_scaling = \"returns\"; this cell runs \"none\"");
}

TEST(InertSwitches, FromValuesAsSetWritesThem) {
  const auto keys_of = [](const std::map<std::string, std::string>& values) {
    std::vector<std::string> out;
    for (const InertSwitch& w : inert_switches(values)) out.push_back(w.key);
    return out;
  };
  EXPECT_EQ(keys_of({{"observation_normalization", "false"}, {"observation_clipping", "10"}}),
            (std::vector<std::string>{"observation_clipping", "push_terminal_observation"}));
  EXPECT_EQ(keys_of({{"reward_scaling", "none"}}),
            (std::vector<std::string>{"reward_clipping", "reward_return_reset",
                                      "welford_first_sample_quirk"}));
  EXPECT_EQ(keys_of({{"observation_normalization", "0"}}),
            (std::vector<std::string>{"observation_clipping", "push_terminal_observation"}));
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
  run.config_toml = "reward_scaling = \"raw\"\n";
  try {
    inert_switches(run);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "run run-7: config key 'reward_scaling' must be \"returns\", \"rewards\" or "
              "\"none\", got 'raw'");
  }
}

}  // namespace
}  // namespace codelevel::report
