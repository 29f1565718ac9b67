// Trainer::checkpoint()/restore() continue bit-identically to an uninterrupted run, for PPO and
// TRPO with diagnostics, including a restore into a fresh Trainer and a round trip through bytes.
#include <gtest/gtest.h>

#include <cstring>

#include "algos/trainer.h"
#include "common/error.h"

namespace codelevel {
namespace {

TrainConfig tiny(const std::string& algo) {
  TrainConfig c = resolve_config(algo, "Hopper-v2",
                                 {"steps_per_iteration=256", "num_minibatches=4", "ppo_epochs=2",
                                  "value_epochs=2", "diagnostics_every=2", "iterations=6"});
  return c;
}

// Bitwise equality of two doubles (NaN-safe).
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

void expect_same(const IterationMetrics& a, const IterationMetrics& b) {
  EXPECT_EQ(a.iteration, b.iteration);
  EXPECT_EQ(a.env_steps, b.env_steps);
  EXPECT_EQ(a.episodes, b.episodes);
  EXPECT_TRUE(same_bits(a.mean_return, b.mean_return)) << a.iteration;
  EXPECT_TRUE(same_bits(a.policy_loss, b.policy_loss)) << a.iteration;
  EXPECT_TRUE(same_bits(a.value_loss, b.value_loss)) << a.iteration;
  EXPECT_TRUE(same_bits(a.entropy, b.entropy)) << a.iteration;
  EXPECT_TRUE(same_bits(a.mean_std, b.mean_std)) << a.iteration;
  EXPECT_TRUE(same_bits(a.policy_lr, b.policy_lr)) << a.iteration;
  EXPECT_EQ(a.trpo_accepted_step, b.trpo_accepted_step);
  ASSERT_EQ(a.has_diagnostics, b.has_diagnostics);
  if (a.has_diagnostics) {
    EXPECT_TRUE(same_bits(a.diagnostics.heldout.max_ratio, b.diagnostics.heldout.max_ratio));
    EXPECT_TRUE(same_bits(a.diagnostics.train.mean_kl, b.diagnostics.train.mean_kl));
  }
}

class CheckpointContinuation : public ::testing::TestWithParam<std::string> {};

TEST_P(CheckpointContinuation, ResumeIsBitIdentical) {
  const TrainConfig config = tiny(GetParam());
  const std::uint64_t seed = 1234;
  Trainer full(config, seed);
  std::vector<IterationMetrics> reference;
  while (!full.finished()) reference.push_back(full.run_iteration());

  for (int cut : {1, 3, 5}) {
    std::string bytes;
    {
      Trainer first(config, seed);
      for (int i = 0; i < cut; ++i) expect_same(first.run_iteration(), reference[i]);
      bytes = first.checkpoint();
    }  // the interrupted trainer is gone
    Trainer resumed(config, seed);
    resumed.restore(bytes);
    EXPECT_EQ(resumed.iteration(), cut);
    for (int i = cut; i < config.iterations; ++i)
      expect_same(resumed.run_iteration(), reference[i]);
    EXPECT_TRUE(resumed.finished());
    EXPECT_EQ(resumed.checkpoint(), full.checkpoint()) << "cut " << cut;
    ASSERT_EQ(resumed.episodes().size(), full.episodes().size());
    for (std::size_t i = 0; i < full.episodes().size(); ++i) {
      EXPECT_TRUE(same_bits(resumed.episodes()[i].ret, full.episodes()[i].ret));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Algos, CheckpointContinuation,
                         ::testing::Values("ppo", "trpo", "trpo-plus", "ppo-m"));

TEST(CheckpointContinuation, RejectsForeignCheckpoint) {
  Trainer a(tiny("ppo"), 1);
  a.run_iteration();
  Trainer b(tiny("trpo"), 1);
  EXPECT_THROW(b.restore(a.checkpoint()), InputError);
  EXPECT_THROW(b.restore("garbage"), InputError);
}

}  // namespace
}  // namespace codelevel
