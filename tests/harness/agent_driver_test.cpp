// The one agent driver (harness/agent_driver.h): its checkpoint cadence, its stop at an
// iteration boundary and its divergence rule are those of both `train` and `sweep`; a stored run
// with iterations but no checkpoint is refused, never silently restarted (`train` failing a
// diverged run: tests/apps/agent_driver_cli_test.cpp).
#include "harness/agent_driver.h"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "harness/sweep.h"
#include "harness_test_util.h"
#include "results/store.h"
#include "results/store_connection.h"

namespace codelevel::harness {
namespace {

using results::parse_study;
using results::Stmt;
using results::Store;
using results::store_connection;

// A RunSink that records what it is told.
struct RecordingSink : RunSink {
  std::vector<int> iterations, checkpoints;
  int finished_calls = 0, interrupted_calls = 0, failed_calls = 0, kept = -1;
  std::string reason;
  void iteration_done(const Trainer&, const IterationMetrics& m) override {
    iterations.push_back(m.iteration);
  }
  void checkpoint(const Trainer& t) override { checkpoints.push_back(t.iteration()); }
  void finished(const Trainer&) override { ++finished_calls; }
  void interrupted(const Trainer&) override { ++interrupted_calls; }
  void failed(const Trainer&, const std::string& r, int k) override {
    ++failed_calls;
    reason = r;
    kept = k;
  }
};

TrainConfig tiny(std::vector<std::string> extra = {}) {
  std::vector<std::string> sets = {"iterations=5", "steps_per_iteration=64", "num_minibatches=2",
                                   "ppo_epochs=1", "value_epochs=1",         "diagnostics_every=0"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  return resolve_config("ppo", "Hopper-v2", sets);
}

TEST(AgentDriver, CheckpointsAfterEveryKthIterationButTheLast) {
  Trainer trainer(tiny(), 1);
  RecordingSink sink;
  const DriveOutcome o = drive_agent(trainer, sink, 2, nullptr);
  EXPECT_EQ(o.result, DriveResult::kFinished);
  EXPECT_EQ(sink.iterations, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(sink.checkpoints, (std::vector<int>{2, 4}));
  EXPECT_EQ(sink.finished_calls, 1);
  RecordingSink never;
  Trainer other(tiny(), 1);
  drive_agent(other, never, 0, nullptr);
  EXPECT_TRUE(never.checkpoints.empty());
}

TEST(AgentDriver, StopsAtAnIterationBoundary) {
  Trainer trainer(tiny(), 1);
  RecordingSink sink;
  const std::atomic<bool> stop{true};
  EXPECT_EQ(drive_agent(trainer, sink, 1, &stop).result, DriveResult::kInterrupted);
  EXPECT_EQ(sink.interrupted_calls, 1);
  EXPECT_TRUE(sink.iterations.empty());
  EXPECT_EQ(trainer.iteration(), 0);
}

TEST(AgentDriver, ADivergedRunFailsWithTheIterationsBeforeIt) {
  Trainer trainer(tiny({"policy_lr=1e6", "value_lr=1e6"}), 1);
  RecordingSink sink;
  const DriveOutcome o = drive_agent(trainer, sink, 1, nullptr);
  ASSERT_EQ(o.result, DriveResult::kFailed);
  EXPECT_EQ(sink.failed_calls, 1);
  EXPECT_EQ(sink.finished_calls, 0);
  EXPECT_EQ(o.reason.rfind("diverged", 0), 0u) << o.reason;
  EXPECT_EQ(sink.reason, o.reason);
  EXPECT_EQ(sink.kept, static_cast<int>(sink.iterations.size()));
}

TEST(AgentDriver, AStoredRunWithoutItsCheckpointIsNotRestarted) {
  testing::TempDir dir;
  Study study = parse_study(testing::tiny_study("nock", 1, 768, "\"ppo\""), "nock.toml");
  SweepOptions o;
  o.store_path = dir / "s.db";
  o.progress = false;
  o.checkpoint_every = 1;
  std::atomic<bool> stop{false};
  ASSERT_EQ(run_sweep(study, o, stop).finished, 1);
  {
    Store st = Store::open_existing(dir / "s.db", true);
    store_connection(st).exec("UPDATE runs SET status = 'running', checkpoint = NULL");
  }
  const SweepSummary again = run_sweep(study, o, stop);
  EXPECT_EQ(again.failed, 1);
  ASSERT_EQ(again.failures.size(), 1u);
  EXPECT_NE(again.failures[0].second.find("no checkpoint"), std::string::npos)
      << again.failures[0].second;
  Store st = Store::open_existing(dir / "s.db", false);
  Stmt q(store_connection(st), "SELECT count(*) FROM iterations");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.int64(0), 3) << "the stored rows stay";
}

}  // namespace
}  // namespace codelevel::harness
