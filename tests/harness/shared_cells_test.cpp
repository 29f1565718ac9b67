// Runs are identified by their cell's resolved configuration, so studies that share a cell share
// its runs: a second study trains only the cells the first did not, and the selection flags
// (--only-agents, --only-envs) train a part of a study without changing its definition (`sweep
// --print-plan` marking reused runs: tests/apps/shared_cells_cli_test.cpp).
#include <gtest/gtest.h>

#include <atomic>

#include "common/error.h"
#include "harness/run_plan.h"
#include "harness/sweep.h"
#include "harness_test_util.h"
#include "results/store.h"
#include "results/store_status.h"

namespace codelevel::harness {

using namespace results;
namespace {

using testing::TempDir;

SweepOptions quiet(const std::string& store) {
  SweepOptions o;
  o.store_path = store;
  o.jobs = 2;
  o.progress = false;
  return o;
}

Study study(const std::string& name, const std::string& algos, int agents = 1) {
  return parse_study(testing::tiny_study(name, agents, 512, algos, true), name + ".toml");
}

TEST(SharedCells, SeedsAndRunIdsDoNotDependOnTheStudyName) {
  const auto a = plan_study(study("first", "\"ppo\", \"ppo-m\"", 2));
  const auto b = plan_study(study("second", "\"ppo-m\", \"ppo-noclip\"", 2));
  ASSERT_EQ(a[4].cell, "ppo-m/Hopper-v2");
  ASSERT_EQ(b[0].cell, "ppo-m/Hopper-v2");
  EXPECT_EQ(a[4].seed, b[0].seed);
  EXPECT_EQ(a[5].seed, b[1].seed);
  EXPECT_NE(a[4].seed, a[5].seed);
  EXPECT_EQ(a[4].run_id, b[0].run_id);
  EXPECT_EQ(a[4].seed, agent_seed(a[4].config_hash, 0));
  // Another budget is another configuration, hence other seeds.
  Study longer = study("first", "\"ppo\", \"ppo-m\"", 2);
  longer.steps = 768;
  EXPECT_NE(plan_study(longer)[4].seed, a[4].seed);
}

TEST(SharedCells, SecondStudyTrainsOnlyItsNewCells) {
  TempDir dir;
  std::atomic<bool> stop{false};
  const SweepSummary first =
      run_sweep(study("first", "\"ppo\", \"ppo-m\""), quiet(dir / "s.db"), stop);
  EXPECT_EQ(first.finished, 4);
  const SweepSummary second =
      run_sweep(study("second", "\"ppo\", \"ppo-m\", \"ppo-noclip\""), quiet(dir / "s.db"), stop);
  EXPECT_EQ(second.planned, 6);
  EXPECT_EQ(second.already_finished, 4);
  EXPECT_EQ(second.finished, 2);
  Store s = Store::open_existing(dir / "s.db", false);
  int second_cells = 0;
  for (const auto& c : cell_status(s, "second")) {
    ++second_cells;
    EXPECT_EQ(c.finished, 1) << c.cell;
  }
  EXPECT_EQ(second_cells, 6);
}

TEST(SharedCells, OnlyFlagsTrainAPartAndKeepTheDefinition) {
  TempDir dir;
  std::atomic<bool> stop{false};
  const Study s = study("part", "\"ppo\"", 3);
  SweepOptions o = quiet(dir / "p.db");
  o.only_agents = 2;
  o.only_envs = {"Hopper-v2"};
  const SweepSummary part = run_sweep(s, o, stop);
  EXPECT_EQ(part.planned, 2);
  EXPECT_EQ(part.finished, 2);
  Store st = Store::open_existing(dir / "p.db", false);
  int absent = 0, finished = 0;
  for (const auto& c : cell_status(st, "part")) {
    absent += c.absent + c.pending;
    finished += c.finished;
  }
  EXPECT_EQ(finished, 2);
  EXPECT_EQ(absent, 4);  // the rest of the 2 x 3 plan is still the study's
  o.only_envs = {"Humanoid-v2"};
  EXPECT_THROW(run_sweep(s, o, stop), InputError);
  o.only_envs.clear();
  o.only_agents = 0;
  EXPECT_THROW(run_sweep(s, o, stop), InputError);
}

}  // namespace
}  // namespace codelevel::harness
