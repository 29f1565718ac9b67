// Preset resolution and --set overrides: the paper's per-(algorithm, env) values, errors naming
// the bad key or value, and the canonical TOML / hash.
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "algos/train_config.h"
#include "common/data_path.h"
#include "common/error.h"

namespace codelevel {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrainConfig, PresetsMatchReleasedConfigs) {
  const auto hopper_ppo = resolve_config("ppo", "Hopper-v2", {});
  EXPECT_FALSE(hopper_ppo.opt.value_clipping);
  EXPECT_EQ(hopper_ppo.value_lr, 2.5e-4);
  EXPECT_EQ(hopper_ppo.iterations, 488);
  const auto walker_noclip = resolve_config("ppo-noclip", "Walker2d-v2", {});
  EXPECT_EQ(walker_noclip.clip_eps, 1e32);
  EXPECT_EQ(walker_noclip.opt.reward_scaling, RewardScalingMode::kRewards);
  EXPECT_EQ(walker_noclip.entropy_coeff, -0.01);
  EXPECT_EQ(walker_noclip.opt.observation_clipping, -1.0);
  EXPECT_EQ(walker_noclip.lambda, 0.85);
  const auto humanoid_trpo_plus = resolve_config("trpo-plus", "Humanoid-v2", {});
  EXPECT_EQ(humanoid_trpo_plus.step, PolicyStep::kTrpo);
  EXPECT_EQ(humanoid_trpo_plus.opt.initialization, InitScheme::kXavier);
  EXPECT_TRUE(humanoid_trpo_plus.opt.value_clipping);
  EXPECT_EQ(humanoid_trpo_plus.max_kl, 0.1);
  EXPECT_EQ(humanoid_trpo_plus.kl_schedule, KlSchedule::kConstant);
  const auto ppom = resolve_config("ppo-m", "Humanoid-v4", {});  // v4 uses the family's values
  EXPECT_EQ(ppom.policy_lr, 9e-5);
  EXPECT_TRUE(ppom.opt.observation_normalization);
  EXPECT_EQ(ppom.opt.reward_clipping, -1.0);
  const auto trpo = resolve_config("trpo", "Hopper-v2", {});
  EXPECT_EQ(trpo.max_kl, 0.13);
  EXPECT_EQ(trpo.opt.reward_scaling, RewardScalingMode::kNone);
}

TEST(TrainConfig, OverridesApplyAndRoundTrip) {
  const auto c = resolve_config("ppo", "Walker2d-v2",
                                {"policy_lr=1e-5", "value_clipping=false", "hidden_sizes=32,16"});
  EXPECT_EQ(c.policy_lr, 1e-5);
  EXPECT_FALSE(c.opt.value_clipping);
  EXPECT_EQ(c.hidden_sizes, (std::vector<int>{32, 16}));
  const std::string text = to_toml(c);
  EXPECT_NE(text.find("policy_lr = 1e-05\n"), std::string::npos);
  EXPECT_NE(text.find("hidden_sizes = [32, 16]\n"), std::string::npos);
  EXPECT_NE(config_hash(c), config_hash(resolve_config("ppo", "Walker2d-v2", {})));
  EXPECT_EQ(config_hash(c), config_hash(resolve_config(
                                "ppo", "Walker2d-v2",
                                {"hidden_sizes=[32,16]", "policy_lr=1e-5", "value_clipping=0"})));
}

TEST(TrainConfig, BadInputsNameTheirInput) {
  EXPECT_NE(error_of([] { resolve_config("ppo2", "Hopper-v2", {}); }).find("'ppo2'"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("ppo", "Hopper-v9", {}); }).find("'Hopper-v9'"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              resolve_config("ppo", "Hopper-v2", {"value_cliping=true"});
            }).find("unknown config key 'value_cliping'"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              resolve_config("ppo", "Hopper-v2", {"ppo_epochs=ten"});
            }).find("'ppo_epochs' must be an integer"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              resolve_config("ppo", "Hopper-v2", {"value_clipping=maybe"});
            }).find("boolean"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              resolve_config("ppo", "Hopper-v2", {"reward_scaling=sometimes"});
            }).find("reward_scaling"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("ppo", "Hopper-v2", {"gamma=1.5"}); }).find("gamma"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("ppo", "Hopper-v2", {"policy_lr"}); }).find("key=value"),
            std::string::npos);
  EXPECT_NE(error_of([] { resolve_config("ppo", "Hopper-v2", {"env=Walker2d-v2"}); }).find("--env"),
            std::string::npos);
}

// A mistyped key is answered with the key it was meant to be: case, '-' and missing '_' first,
// then the nearest by edit distance, then keys sharing its first word.
TEST(TrainConfig, UnknownKeysSuggestTheirNearestKeys) {
  auto err = [](const std::string& kv) {
    return error_of([&] { resolve_config("ppo", "Hopper-v2", {kv}); });
  };
  EXPECT_NE(err("valueclipping=true").find("(did you mean value_clipping?)"), std::string::npos);
  EXPECT_NE(err("Reward_Scaling=false").find("(did you mean reward_scaling?)"), std::string::npos);
  EXPECT_NE(err("policy-lr=1e-4").find("(did you mean policy_lr?)"), std::string::npos);
  EXPECT_NE(err("cg_dampin=0.1").find("(did you mean cg_damping?)"), std::string::npos);
  EXPECT_NE(err("value_cliping=true").find("(did you mean value_clipping"), std::string::npos);
  EXPECT_NE(err("zzzz=1").find("codelevel config show lists every key"), std::string::npos);
}

// Numbers are decimal: strtod would read "0x10" as 16 and " 0.1" as 0.1.
TEST(TrainConfig, NumbersAreDecimalOnly) {
  auto err = [](const std::string& kv) {
    return error_of([&] { resolve_config("ppo", "Hopper-v2", {kv}); });
  };
  EXPECT_NE(err("clip_eps=0x10").find("'clip_eps' must be a number, got '0x10'"),
            std::string::npos);
  EXPECT_NE(err("clip_eps= 0.1").find("must be a number"), std::string::npos);
  EXPECT_NE(err("clip_eps=1e-400").find("must be a number"), std::string::npos);
  EXPECT_NE(err("clip_eps=inf").find("must be a number"), std::string::npos);
  EXPECT_EQ(resolve_config("ppo", "Hopper-v2", {"clip_eps=+0.25"}).clip_eps, 0.25);
  EXPECT_EQ(resolve_config("ppo", "Hopper-v2", {"clip_eps=2.5e-1"}).clip_eps, 0.25);
  EXPECT_EQ(resolve_config("ppo", "Hopper-v2", {"clip_eps=3"}).clip_eps, 3.0);
}

// A network too large to train is refused before anything is allocated: 376 * w + w * 17
// weights for one hidden layer of width w, against the limit 2^24.
TEST(TrainConfig, AbsurdNetworksAreRefused) {
  const std::string e =
      error_of([] { resolve_config("ppo", "Hopper-v2", {"hidden_sizes=[100000000]"}); });
  EXPECT_NE(e.find("config key 'hidden_sizes' gives a network of about 3.93e+10 weights"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("the limit is 16777216"), std::string::npos) << e;
  // 376 * 42000 + 42000 * 17 = 16506000 <= 2^24: accepted; 43000 gives 16899000: refused.
  EXPECT_EQ(resolve_config("ppo", "Hopper-v2", {"hidden_sizes=[42000]"}).hidden_sizes,
            (std::vector<int>{42000}));
  EXPECT_NE(error_of([] {
              resolve_config("ppo", "Hopper-v2", {"hidden_sizes=[43000]"});
            }).find("hidden_sizes"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              resolve_config("ppo", "Hopper-v2", {"hidden_sizes=[64,5000,5000]"});
            }).find("hidden_sizes"),
            std::string::npos);
}

}  // namespace
}  // namespace codelevel

namespace codelevel {
namespace {

// The canonical TOML reads back into the same configuration (runs.config_toml is enough to rerun
// a stored run), and an incomplete or unknown-key text is a clear error.
TEST(TrainConfigToml, CanonicalTomlRoundTrips) {
  for (const char* algo : {"ppo", "ppo-m", "ppo-noclip", "trpo", "trpo-plus"}) {
    const TrainConfig c =
        resolve_config(algo, "Walker2d-v2", {"gamma=0.98", "hidden_sizes=[32,16]"});
    const TrainConfig back = parse_config_toml(to_toml(c), "runs.config_toml");
    EXPECT_EQ(to_toml(back), to_toml(c)) << algo;
    EXPECT_EQ(config_hash(back), config_hash(c)) << algo;
  }
  const std::string text = to_toml(resolve_config("ppo", "Hopper-v2", {}));
  const std::string no_gamma =
      text.substr(0, text.find("gamma")) + text.substr(text.find("lambda"));
  EXPECT_THROW(parse_config_toml(no_gamma, "x"), InputError);
  EXPECT_THROW(parse_config_toml(text + "bogus = 1\n", "x"), InputError);
  EXPECT_THROW(parse_config_toml("algo = [\n", "x"), InputError);
}

// A late key (sigma_as_variance, value_clip_signed_max) is in the canonical form only when set, so
// it leaves every stored configuration's text and hash as they were, and reads back either way.
TEST(TrainConfigToml, LateKeyAppearsOnlyWhenSet) {
  const TrainConfig c = resolve_config("trpo", "Walker2d-v2", {});
  EXPECT_FALSE(c.sigma_as_variance);
  EXPECT_EQ(to_toml(c).find("sigma_as_variance"), std::string::npos);
  const TrainConfig p = resolve_config("trpo", "Walker2d-v2", {"sigma_as_variance=true"});
  const std::string text = to_toml(p);
  EXPECT_NE(text.find("sigma_as_variance = true\n"), std::string::npos);
  EXPECT_NE(config_hash(p), config_hash(c));
  EXPECT_TRUE(parse_config_toml(text, "x").sigma_as_variance);
  EXPECT_FALSE(parse_config_toml(to_toml(c), "x").sigma_as_variance);
  EXPECT_EQ(late_keys_at_default(c), "sigma_as_variance = false\nvalue_clip_signed_max = false\n");
  EXPECT_EQ(late_keys_at_default(p), "value_clip_signed_max = false\n");
  const TrainConfig v = resolve_config("ppo", "Hopper-v2", {"value_clip_signed_max=true"});
  EXPECT_NE(to_toml(v).find("value_clip_signed_max = true\n"), std::string::npos);
  EXPECT_TRUE(parse_config_toml(to_toml(v), "x").value_clip_signed_max);
  EXPECT_EQ(to_toml(resolve_config("ppo", "Hopper-v2", {})).find("value_clip_signed_max"),
            std::string::npos);
  EXPECT_THROW(parse_config_toml(
                   text.substr(0, text.find("sigma_as_variance")) + "sigma_as_variance = 1\n", "x"),
               InputError);
}

// Every configuration shipped in reference/results/ still reads back to its own text and hash
// (its file name): no key added since changes a stored run's identity.
TEST(TrainConfigToml, ShippedConfigurationsKeepTheirHashes) {
  int checked = 0;
  for (const char* set : {"quick", "tables", "attribution"}) {
    const std::filesystem::path dir =
        data_path(std::string("reference/results/") + set + "/configs");
    ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      std::ifstream in(entry.path());
      const std::string text((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
      const TrainConfig c = parse_config_toml(text, entry.path().string());
      EXPECT_EQ(to_toml(c), text) << entry.path();
      EXPECT_EQ(config_hash(c), entry.path().stem().string()) << entry.path();
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
}  // namespace codelevel
