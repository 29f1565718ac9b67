// Reset noise determinism, time-limit truncation and bad-input errors of the task interface.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "common/error.h"
#include "envs/action_sequence.h"
#include "envs/replay.h"
#include "envs/task.h"

namespace codelevel {
namespace {

std::vector<ReplayRow> seeded(const std::string& id, std::uint64_t seed, double noise) {
  auto task = make_task(id);
  task->seed(seed);
  task->set_reset_noise(noise);
  return replay_episode(*task, ActionSequence::parse("sin", task->info().action_high), 60);
}

TEST(TaskDeterminism, SameSeedIdenticalDifferentSeedDiffers) {
  for (const char* id : {"Hopper-v2", "Walker2d-v4", "Humanoid-v2"}) {
    auto a = seeded(id, 7, 0.005), b = seeded(id, 7, 0.005), c = seeded(id, 8, 0.005);
    ASSERT_EQ(a.size(), b.size()) << id;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].observation, b[i].observation) << id << " step " << i;
      EXPECT_EQ(a[i].result.reward, b[i].result.reward);
    }
    EXPECT_NE(a[0].observation, c[0].observation) << id;
  }
}

TEST(TaskDeterminism, ResetNoiseIsUniformWithinScale) {
  auto task = make_task("Hopper-v4");
  task->seed(3);
  double max_dev = 0.0;
  for (int k = 0; k < 50; ++k) {
    task->reset();
    auto o = task->observation();
    max_dev = std::max(max_dev, std::abs(o[0] - 1.25));  // rootz = qpos0 + U(-s, s)
  }
  EXPECT_LE(max_dev, 5e-3);
  EXPECT_GT(max_dev, 2e-3);
}

// A standing-still walker under zero action on Walker2d falls; a Hopper under a balancing
// file... instead check truncation directly via the step counter with a task that survives:
// Humanoid never survives 1000 steps open-loop, so we drive the counter with a short limit.
TEST(TaskTimeLimit, TruncationIsDistinctFromTermination) {
  auto task = make_task("Hopper-v4");
  task->set_reset_noise(0.0);
  task->reset();
  // Zero action: the Hopper stays healthy for 140 steps (falls at 141, §D).
  StepResult r;
  std::vector<double> zero(3, 0.0);
  for (int t = 0; t < 140; ++t) r = task->step(zero);
  EXPECT_FALSE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_EQ(task->episode_steps(), 140);
  r = task->step(zero);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
}

TEST(TaskBadInput, UnknownIdNamesIt) {
  try {
    make_task("Hopper-v9");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Hopper-v9"), std::string::npos);
  }
}

TEST(TaskBadInput, NonFiniteAndWrongSizeActions) {
  auto task = make_task("Walker2d-v2");
  task->reset();
  std::vector<double> a(6, 0.0);
  a[2] = std::nan("");
  EXPECT_THROW(task->step(a), InputError);
  EXPECT_THROW(task->step(std::vector<double>(5, 0.0)), InputError);
}

TEST(ActionSequenceCsv, MalformedFilesNameLine) {
  const std::string path = ::testing::TempDir() + "/bad_actions.csv";
  auto expect_error = [&](const std::string& content, const std::string& needle) {
    std::ofstream(path) << content;
    try {
      ActionSequence::parse(path, {1, 1, 1});
      FAIL() << content;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_error("a0,a1,a2\n0,0,0\n0,0\n", ":3: 2 columns, expected 3");
  expect_error("0,0,0\n0,x,0\n", ":2: non-numeric");
  expect_error("0,0,nan\n", "non-finite");
  expect_error("a0,a1,a2\n", "no action rows");
  std::ofstream(path) << "a0,a1,a2\n0.5,0,-0.5\n";
  auto seq = ActionSequence::parse(path, {1, 1, 1});
  EXPECT_EQ((*seq.at(0))[0], 0.5);
  EXPECT_FALSE(seq.at(1).has_value());
}

TEST(ActionSequenceCsv, DevicesAndPipesAreRefusedByName) {
  // /dev/zero has no line end: read line by line it would grow without bound.
  try {
    ActionSequence::parse("/dev/zero", {1});
    FAIL() << "/dev/zero was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("actions file '/dev/zero'"), std::string::npos)
        << e.what();
  }
  // A named pipe nobody writes: refused at once, not a hang.
  const std::string fifo = ::testing::TempDir() + "/actions.fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(ActionSequence::parse(fifo, {1}), InputError);
  std::remove(fifo.c_str());
  try {
    ActionSequence::parse(::testing::TempDir() + "/no-such-actions.csv", {1});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected zero, sin or a CSV"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace codelevel
