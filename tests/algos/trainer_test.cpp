// Trainer behaviour: run-twice determinism, seed sensitivity, checkpoint continuation, and one
// test per switch showing that toggling it changes a short run.
#include <gtest/gtest.h>

#include <cmath>

#include "algos/train_config.h"
#include "algos/trainer.h"
#include "common/error.h"
#include "test_util.h"

namespace codelevel {
namespace {

using namespace testing;  // codelevel::testing (test_util.h)

// A tiny Hopper-v2 PPO configuration: 3 iterations of 256 steps, 4 minibatches, 2 epochs.
TrainConfig tiny(const std::string& algo = "ppo", std::vector<std::string> extra = {}) {
  std::vector<std::string> sets = {"iterations=3", "steps_per_iteration=256", "num_minibatches=4",
                                   "ppo_epochs=2", "value_epochs=2"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return resolve_config(algo, "Hopper-v2", sets);
}

// Everything a run produced: per-iteration metrics and the final parameters.
struct Trace {
  std::vector<double> numbers;
  Vector policy, value;
  bool operator==(const Trace& o) const {
    return numbers == o.numbers && policy == o.policy && value == o.value;
  }
};

Trace run(const TrainConfig& c, std::uint64_t seed) {
  Trainer t(c, seed);
  Trace tr;
  while (!t.finished()) {
    const IterationMetrics m = t.run_iteration();
    for (double v :
         {m.mean_return, double(m.episodes), m.policy_loss, m.value_loss, m.entropy, m.mean_std,
          double(m.diagnostics.train.mean_kl), double(m.diagnostics.heldout.max_ratio)}) {
      tr.numbers.push_back(v);
    }
  }
  tr.policy = t.policy().params();
  tr.value = t.value_function().params();
  return tr;
}

TEST(TrainerDeterminism, SameSeedBitIdentical) {
  for (const char* algo : {"ppo", "trpo"}) {
    const TrainConfig c = tiny(algo, {"diagnostics_every=2"});
    EXPECT_TRUE(run(c, 11) == run(c, 11)) << algo;
  }
}

TEST(TrainerDeterminism, DifferentSeedDiffers) {
  const TrainConfig c = tiny();
  EXPECT_FALSE(run(c, 1) == run(c, 2));
}

TEST(TrainerCheckpoint, ResumeContinuesBitIdentically) {
  const TrainConfig c = tiny("ppo", {"iterations=4", "diagnostics_every=3"});
  const Trace straight = run(c, 5);
  Trainer first(c, 5);
  std::vector<double> numbers;
  auto record = [&](const IterationMetrics& m) {
    for (double v :
         {m.mean_return, double(m.episodes), m.policy_loss, m.value_loss, m.entropy, m.mean_std,
          double(m.diagnostics.train.mean_kl), double(m.diagnostics.heldout.max_ratio)}) {
      numbers.push_back(v);
    }
  };
  record(first.run_iteration());
  record(first.run_iteration());
  const std::string blob = first.checkpoint();
  Trainer second(c, 999);  // a different seed: everything must come from the checkpoint
  second.restore(blob);
  EXPECT_EQ(second.iteration(), 2);
  while (!second.finished()) record(second.run_iteration());
  EXPECT_EQ(numbers, straight.numbers);
  EXPECT_EQ(second.policy().params(), straight.policy);
  EXPECT_EQ(second.value_function().params(), straight.value);
}

TEST(TrainerCheckpoint, RejectsForeignOrCorruptCheckpoint) {
  Trainer a(tiny(), 1);
  a.run_iteration();
  const std::string blob = a.checkpoint();
  Trainer other(tiny("ppo", {"gamma=0.98"}), 1);
  EXPECT_THROW(other.restore(blob), InputError);
  Trainer same(tiny(), 1);
  EXPECT_THROW(same.restore(blob.substr(0, blob.size() / 2)), InputError);
  EXPECT_THROW(same.restore("garbage"), InputError);
  // Byte 8 (after the magic) is sizeof(Real): a checkpoint of the other precision is refused.
  std::string other_precision = blob;
  other_precision[8] = static_cast<char>(sizeof(Real) == 4 ? 8 : 4);
  try {
    same.restore(other_precision);
    ADD_FAILURE() << "restored a checkpoint of another precision";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("precision"), std::string::npos) << e.what();
  }
}

TEST(TrainerMetrics, EpisodesAndStepsAreCounted) {
  Trainer t(tiny(), 3);
  const IterationMetrics m = t.run_iteration();
  EXPECT_EQ(m.env_steps, 256);
  EXPECT_GT(m.episodes, 0);  // an untrained Hopper falls within ~20-50 steps
  EXPECT_GT(m.mean_return, 0.0);
  int steps_in_episodes = 0;
  for (const auto& e : t.episodes()) steps_in_episodes += e.length;
  EXPECT_LE(steps_in_episodes, 256);
  EXPECT_NEAR(m.policy_lr, 3e-4, tol(1e-15));  // iteration 0 of lr annealing: factor 1
}

// Observations pushed into the normaliser in one iteration: the reset observation at its start,
// then one per step, and at each episode end the terminal observation (as the released Env.step
// filters every returned state) before the reset observation.
TEST(TrainerMetrics, TerminalObservationsArePushedIntoTheNormaliser) {
  for (const bool push : {true, false}) {
    Trainer t(tiny("ppo", {"diagnostics_every=0", push ? "push_terminal_observation=true"
                                                       : "push_terminal_observation=false"}),
              3);
    t.run_iteration();
    const auto ends = static_cast<std::int64_t>(t.episodes().size());
    ASSERT_GT(ends, 0);
    EXPECT_EQ(t.observation_normalizer().stat().count(), 1 + 256 + (push ? ends : 0)) << push;
  }
}

TEST(TrainerMetrics, LrAnnealingFollowsSchedule) {
  Trainer t(tiny(), 3);
  std::vector<double> lrs;
  while (!t.finished()) lrs.push_back(t.run_iteration().value_lr);
  ASSERT_EQ(lrs.size(), 3u);
  EXPECT_DOUBLE_EQ(lrs[1], 2.5e-4 * (1.0 - 1.0 / 3.0));
  EXPECT_DOUBLE_EQ(lrs[2], 2.5e-4 * (1.0 - 2.0 / 3.0));
}

TEST(TrainerMetrics, KlScheduleLinearMovesDelta) {
  auto bounds = [](const TrainConfig& c) {
    Trainer t(c, 1);
    std::vector<double> b;
    while (!t.finished()) b.push_back(t.run_iteration().kl_bound);
    return b;
  };
  const auto constant = bounds(tiny("trpo-plus"));
  const auto linear = bounds(tiny("trpo-plus", {"kl_schedule=linear"}));
  EXPECT_EQ(constant, std::vector<double>(3, 0.04));
  EXPECT_NEAR(linear[0], 0.04 + 0.03 / 3, tol(1e-15));
  EXPECT_NEAR(linear[2], 0.07, tol(1e-15));
}

// One test per switch: the toggled run's trace differs from the baseline's.
struct SwitchCase {
  const char* name;
  const char* algo;
  std::vector<std::string> base;
  std::vector<std::string> toggled;
};

class SwitchChangesBehaviour : public ::testing::TestWithParam<SwitchCase> {};

TEST_P(SwitchChangesBehaviour, ToggleChangesShortRun) {
  const SwitchCase& s = GetParam();
  const Trace a = run(tiny(s.algo, s.base), 4);
  const Trace b = run(tiny(s.algo, s.toggled), 4);
  EXPECT_FALSE(a == b) << s.name;
}

INSTANTIATE_TEST_SUITE_P(
    AllSwitches, SwitchChangesBehaviour,
    ::testing::Values(
        SwitchCase{"value_clipping",
                   "ppo",
                   {"value_clipping=false", "value_clip_eps=0.001"},
                   {"value_clipping=true", "value_clip_eps=0.001"}},
        SwitchCase{"reward_scaling_none", "ppo", {}, {"reward_scaling=none"}},
        SwitchCase{"reward_scaling_rewards", "ppo", {}, {"reward_scaling=rewards"}},
        SwitchCase{"initialization", "ppo", {}, {"initialization=xavier"}},
        SwitchCase{"lr_annealing", "ppo", {}, {"lr_annealing=false"}},
        SwitchCase{"reward_clipping", "ppo", {"reward_clipping=-1"}, {"reward_clipping=0.5"}},
        SwitchCase{"observation_normalization", "ppo", {}, {"observation_normalization=false"}},
        SwitchCase{"observation_clipping",
                   "ppo",
                   {"observation_clipping=-1"},
                   {"observation_clipping=0.5"}},
        SwitchCase{"activation", "ppo", {}, {"activation=relu"}},
        SwitchCase{"gradient_clipping", "ppo", {}, {"gradient_clipping=0.001"}},
        SwitchCase{"clip_eps_noclip", "ppo", {"clip_eps=0.001"}, {"clip_eps=1e32"}},
        SwitchCase{"entropy_coeff", "ppo", {}, {"entropy_coeff=-0.01"}},
        SwitchCase{"step_method", "ppo", {}, {"step=trpo"}},
        SwitchCase{"kl_schedule", "trpo-plus", {}, {"kl_schedule=linear"}},
        SwitchCase{"reward_return_reset", "ppo", {}, {"reward_return_reset=false"}},
        SwitchCase{"welford_quirk", "ppo", {}, {"welford_first_sample_quirk=false"}},
        SwitchCase{"push_terminal_observation", "ppo", {}, {"push_terminal_observation=false"}}),
    [](const auto& info) { return std::string(info.param.name); });

// TRPO ignores gradient clipping, as the released code does.
TEST(TrainerSwitches, TrpoIgnoresGradientClipping) {
  EXPECT_TRUE(run(tiny("trpo"), 4) == run(tiny("trpo", {"gradient_clipping=0.001"}), 4));
}

// The switches that cannot act on a configuration (report/inert_candidates.h states these rules
// in the reports): the return reset and the first-sample quirk without return-based reward
// scaling, the reward clipping without reward scaling, the terminal-observation push and the
// observation clipping without observation normalization.
TEST(TrainerSwitches, ReturnResetIsInertWithoutReturnScaling) {
  EXPECT_TRUE(run(tiny("trpo"), 4) == run(tiny("trpo", {"reward_return_reset=false"}), 4));
  EXPECT_TRUE(run(tiny("ppo", {"reward_scaling=rewards"}), 4) ==
              run(tiny("ppo", {"reward_scaling=rewards", "reward_return_reset=false"}), 4));
}

TEST(TrainerSwitches, TerminalPushIsInertWithoutObservationNormalization) {
  const std::vector<std::string> off = {"observation_normalization=false"};
  std::vector<std::string> toggled = off;
  toggled.push_back("push_terminal_observation=false");
  EXPECT_TRUE(run(tiny("trpo", off), 4) == run(tiny("trpo", toggled), 4));
  // With normalization on it acts (the trpo preset normalises observations).
  EXPECT_FALSE(run(tiny("trpo"), 4) == run(tiny("trpo", {"push_terminal_observation=false"}), 4));
}

TEST(TrainerSwitches, ClippingsAreInertWithoutTheirScaling) {
  // The trpo preset scales no rewards and has reward_clipping off; clipping raw rewards at 0.5
  // would bind on nearly every step if it acted.
  EXPECT_TRUE(run(tiny("trpo"), 4) == run(tiny("trpo", {"reward_clipping=0.5"}), 4));
  const std::vector<std::string> raw = {"observation_normalization=false"};
  std::vector<std::string> clipped = raw;
  clipped.push_back("observation_clipping=0.1");
  EXPECT_TRUE(run(tiny("trpo", raw), 4) == run(tiny("trpo", clipped), 4));
  // With their scaling on, the same bounds act.
  EXPECT_FALSE(run(tiny("ppo"), 4) == run(tiny("ppo", {"reward_clipping=0.5"}), 4));
  EXPECT_FALSE(run(tiny("trpo"), 4) == run(tiny("trpo", {"observation_clipping=0.1"}), 4));
}

// The quirk sets the variance after one sample to mean^2. Observations are normalised after the
// push, so the first one is (x - mean) / sd = 0 whatever its sd; reward scaling by rewards likewise
// gives (r - mean) / sd + mean = r. Only scaling by returns divides by the one-sample sd itself.
TEST(TrainerSwitches, FirstSampleQuirkIsInertWithoutReturnScaling) {
  EXPECT_TRUE(run(tiny("trpo"), 4) == run(tiny("trpo", {"welford_first_sample_quirk=false"}), 4));
  EXPECT_TRUE(run(tiny("ppo", {"reward_scaling=rewards"}), 4) ==
              run(tiny("ppo", {"reward_scaling=rewards", "welford_first_sample_quirk=false"}), 4));
  EXPECT_FALSE(run(tiny("ppo"), 4) == run(tiny("ppo", {"welford_first_sample_quirk=false"}), 4));
}

}  // namespace
}  // namespace codelevel
