// The switch catalog (harness/switch_catalog.h): every switch of the configuration is in it once,
// its levels are valid settings, and its "acts only with" rules agree with the trainer: on three
// short runs, toggling a switch the catalog calls inert leaves the run identical bit for bit,
// toggling one it says acts changes it.
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "algos/train_config.h"
#include "algos/trainer.h"
#include "common/error.h"
#include "harness/switch_catalog.h"

namespace codelevel::harness {
namespace {

// Every key of a configuration with its value as the canonical TOML prints it, late keys too.
std::map<std::string, std::string> config_values(const TrainConfig& c) {
  std::map<std::string, std::string> out;
  std::istringstream in(to_toml(c) + late_keys_at_default(c));
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find(" = ");
    if (eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 3);
  }
  return out;
}

TEST(SwitchCatalog, EveryConfigurationSwitchIsInTheCatalogOnce) {
  const std::map<std::string, std::string> values = config_values(TrainConfig{});
  for (const auto& [key, value] : values) {
    if (key == "algo" || key == "env") continue;  // the run's identity, chosen by --algo/--env
    const bool boolean = value == "true" || value == "false";
    const bool option = value.front() == '"';
    if (boolean || option) {
      EXPECT_NE(find_switch(key), nullptr) << key << " is not in the catalog";
    }
  }
  for (const SwitchEntry& s : kSwitchCatalog) {
    const std::string key(s.key);
    ASSERT_EQ(values.count(key), 1u) << key << " is no configuration key";
    int n = 0;
    for (const SwitchEntry& t : kSwitchCatalog) n += t.key == s.key ? 1 : 0;
    EXPECT_EQ(n, 1) << key;
    const std::string& v = values.at(key);
    switch (s.levels.kind) {
      case LevelKind::kOnOff:
        EXPECT_TRUE(v == "true" || v == "false") << key;
        break;
      case LevelKind::kOption:
        EXPECT_EQ(v.front(), '"') << key;
        break;
      case LevelKind::kBound:
      case LevelKind::kEps:
        EXPECT_NO_THROW(std::stod(v)) << key;
        break;
    }
    EXPECT_EQ(s.levels.choices != nullptr, s.levels.kind == LevelKind::kOption) << key;
    EXPECT_FALSE(s.name.empty()) << key;
    EXPECT_FALSE(s.meaning.empty()) << key;
  }
}

// The paper's §3 list (../shared/spec/algorithms.md §2), in its order.
TEST(SwitchCatalog, TheNineAreThePapersInItsOrder) {
  std::vector<std::string> nine;
  for (const SwitchEntry& s : kSwitchCatalog) {
    if (s.kind != SwitchKind::kCodeLevelOptimization) {
      EXPECT_EQ(s.paper_number, 0) << s.key;
      continue;
    }
    nine.push_back(std::string(s.key));
    EXPECT_EQ(s.paper_number, static_cast<int>(nine.size())) << s.key;
  }
  EXPECT_EQ(nine, (std::vector<std::string>{"value_clipping", "reward_scaling", "initialization",
                                            "lr_annealing", "reward_clipping",
                                            "observation_normalization", "observation_clipping",
                                            "activation", "gradient_clipping"}));
}

TEST(SwitchCatalog, LevelsAreSettingsOfTheirKey) {
  for (const SwitchEntry& s : kSwitchCatalog) {
    for (std::string_view level : {s.levels.off, s.levels.on}) {
      if (level.empty()) continue;
      TrainConfig c;
      EXPECT_NO_THROW(apply_override(c, std::string(s.key) + "=" + std::string(level))) << s.key;
    }
  }
  EXPECT_EQ(find_switch("step")->levels.choices(), "\"ppo\" or \"trpo\"");
  EXPECT_EQ(find_switch("gamma"), nullptr);
}

// A tiny Hopper-v2 run of `algo` with `sets`: 3 iterations of 256 steps. Value clipping binds at
// width 0.001, and max_kl_final differs from every preset's max_kl, so the linear KL schedule
// moves the bound.
TrainConfig tiny(const std::string& algo, std::vector<std::string> sets) {
  std::vector<std::string> all = {
      "iterations=3",   "steps_per_iteration=256", "num_minibatches=4",    "ppo_epochs=2",
      "value_epochs=2", "diagnostics_every=0",     "value_clip_eps=0.001", "max_kl_final=0.5"};
  all.insert(all.end(), sets.begin(), sets.end());
  return resolve_config(algo, "Hopper-v2", all);
}

// Per-iteration numbers and final parameters of a run.
struct Trace {
  std::vector<double> numbers;
  Vector policy, value;
  bool operator==(const Trace& o) const {
    return numbers == o.numbers && policy == o.policy && value == o.value;
  }
};

Trace run(const TrainConfig& c) {
  Trainer t(c, 4);
  Trace tr;
  while (!t.finished()) {
    const IterationMetrics m = t.run_iteration();
    for (double v : {m.mean_return, double(m.episodes), m.policy_loss, m.value_loss, m.entropy}) {
      tr.numbers.push_back(v);
    }
  }
  tr.policy = t.policy().params();
  tr.value = t.value_function().params();
  return tr;
}

// The --set text that moves switch `s` of `c` to another level, one that binds if it acts: the
// other boolean, another option name, a tight bound.
std::string toggle(const SwitchEntry& s, const TrainConfig& c) {
  const std::string key(s.key);
  const std::string now = config_values(c).at(key);
  switch (s.levels.kind) {
    case LevelKind::kOnOff:
      return key + "=" + (now == "true" ? "false" : "true");
    case LevelKind::kOption: {
      // choices(): "\"a\", \"b\" or \"c\""; the first name that is not the current one.
      const std::string choices = s.levels.choices();
      for (std::size_t a = choices.find('"'); a != std::string::npos;) {
        const std::size_t b = choices.find('"', a + 1);
        const std::string name = choices.substr(a, b - a + 1);
        if (name != now) return key + "=" + name.substr(1, name.size() - 2);
        a = choices.find('"', b + 1);
      }
      break;
    }
    case LevelKind::kBound:
    case LevelKind::kEps: {
      const std::map<std::string, std::string> tight = {{"reward_clipping", "0.5"},
                                                        {"observation_clipping", "0.1"},
                                                        {"gradient_clipping", "0.001"},
                                                        {"clip_eps", "0.001"}};
      return key + "=" + tight.at(key);
    }
  }
  ADD_FAILURE() << "no other level of " << key;
  return "";
}

// For every switch of the catalog on configuration (algo, sets): inert as the catalog says =>
// the toggled run is identical; acting => it differs. Returns the keys found inert.
std::vector<std::string> check_against_trainer(const std::string& algo,
                                               const std::vector<std::string>& sets) {
  const TrainConfig base = tiny(algo, sets);
  const SwitchSettings settings = switch_settings(base);
  const Trace reference = run(base);
  std::vector<std::string> inert;
  for (const SwitchEntry& s : kSwitchCatalog) {
    std::vector<std::string> toggled = sets;
    toggled.push_back(toggle(s, base));
    const bool acts = switch_acts(s, settings).value();
    const bool changed = !(run(tiny(algo, toggled)) == reference);
    EXPECT_EQ(changed, acts) << algo << " with " << toggled.back() << ": the catalog says it "
                             << (acts ? "acts" : "cannot act");
    if (!acts) inert.push_back(std::string(s.key));
  }
  return inert;
}

// The TRPO preset: no reward scaling, observations normalised, no value clipping.
TEST(SwitchCatalogAgreesWithTheTrainer, TrpoPreset) {
  // Value clipping and lr annealing act under TRPO too: its value network is trained as PPO's.
  const SwitchSettings trpo = switch_settings(tiny("trpo", {"value_clipping=true"}));
  EXPECT_TRUE(*switch_acts(*find_switch("value_clipping"), trpo));
  EXPECT_TRUE(*switch_acts(*find_switch("lr_annealing"), trpo));
  EXPECT_FALSE(*switch_acts(*find_switch("gradient_clipping"), trpo));
  EXPECT_EQ(check_against_trainer("trpo", {}),
            (std::vector<std::string>{"reward_clipping", "gradient_clipping", "clip_eps",
                                      "policy_optimizer", "reward_return_reset",
                                      "welford_first_sample_quirk", "value_clip_signed_max"}));
}

// PPO with every optimization on (value clipping too; the Hopper preset has it off).
TEST(SwitchCatalogAgreesWithTheTrainer, PpoWithValueClipping) {
  EXPECT_EQ(check_against_trainer("ppo", {"value_clipping=true"}),
            std::vector<std::string>{"kl_schedule"});
}

// PPO scaling raw rewards, observations not normalised.
TEST(SwitchCatalogAgreesWithTheTrainer, PpoWithoutObservationNormalization) {
  EXPECT_EQ(check_against_trainer("ppo", {"observation_normalization=false",
                                          "reward_scaling=rewards", "value_clipping=true"}),
            (std::vector<std::string>{"observation_clipping", "kl_schedule", "reward_return_reset",
                                      "welford_first_sample_quirk", "push_terminal_observation"}));
}

TEST(SwitchSettings, AStoredConfigurationReadsAsItsResolvedOne) {
  const TrainConfig c = tiny("trpo", {"observation_normalization=false"});
  const SwitchSettings stored = stored_switch_settings(to_toml(c), "runs.config_toml of r0");
  EXPECT_EQ(stored.step, PolicyStep::kTrpo);
  EXPECT_EQ(stored.reward_scaling, RewardScalingMode::kNone);
  EXPECT_EQ(stored.observation_normalization, false);
  EXPECT_EQ(stored.value_clipping, false);
  try {
    stored_switch_settings("step = \"trpo\"\n", "runs.config_toml of r0");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("runs.config_toml of r0"), std::string::npos) << e.what();
  }
}

TEST(SwitchSettings, FromSetTextsUnknownDecidersDecideNothing) {
  const SwitchSettings s =
      switch_settings_from_values({{"reward_scaling", "none"}, {"lr_annealing", "0"}});
  EXPECT_EQ(s.reward_scaling, RewardScalingMode::kNone);
  EXPECT_FALSE(s.step.has_value());
  EXPECT_FALSE(switch_acts(*find_switch("gradient_clipping"), s).has_value());
  EXPECT_TRUE(*switch_acts(*find_switch("lr_annealing"), s));
  EXPECT_FALSE(*switch_acts(*find_switch("reward_clipping"), s));
  EXPECT_EQ(switch_settings_from_values({{"value_clipping", "1"}}).value_clipping, true);
  try {
    switch_settings_from_values({{"step", "a2c"}});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "config key 'step' must be \"ppo\" or \"trpo\", got 'a2c'");
  }
}

}  // namespace
}  // namespace codelevel::harness
