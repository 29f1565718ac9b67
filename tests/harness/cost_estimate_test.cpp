// The cost estimate of a sweep (harness/cost_estimate.h, harness/step_cost.h): env steps with
// heldout batches, longest-first wall time, reuse of finished runs, only the remaining iterations
// of checkpointed runs, failed runs only when retried, and the calibration sources.
#include "harness/cost_estimate.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "common/error.h"
#include "harness/run_plan.h"
#include "harness_test_util.h"
#include "results/run_update.h"
#include "results/store.h"
#include "results/study.h"

namespace codelevel::harness {

using namespace results;
namespace {

using testing::read_file;
using testing::TempDir;

// Points the calibration cache into a temporary directory for the test's lifetime.
class CostEstimateTest : public ::testing::Test {
 protected:
  void SetUp() override { setenv("XDG_CACHE_HOME", (dir_ / "cache").c_str(), 1); }
  void TearDown() override { unsetenv("XDG_CACHE_HOME"); }
  TempDir dir_;
};

// Options with a 1-iteration calibration (fast) on host "h".
EstimateOptions fast_options() {
  EstimateOptions o;
  o.calibration_iterations = 1;
  o.host = "h";
  return o;
}

TEST(StepCost, SimulatedEnvStepsCountHeldoutBatches) {
  TrainConfig c;
  c.steps_per_iteration = 256;
  c.diagnostics_every = 2;
  EXPECT_EQ(simulated_env_steps(c, 0, 3), 3 * 256 + 2 * 256);  // heldout at iterations 0 and 2
  EXPECT_EQ(simulated_env_steps(c, 1, 3), 2 * 256 + 256);
  EXPECT_EQ(simulated_env_steps(c, 3, 3), 0);
  c.diagnostics_every = 0;
  EXPECT_EQ(simulated_env_steps(c, 0, 10), 10 * 256);
}

TEST(StepCost, PpoAndTrpoUpdatesCostDifferently) {
  StepCost cost;
  cost.rollout_per_env_step = 1e-4;
  cost.value_per_sample_epoch = 1e-6;
  cost.policy_per_unit = 2e-6;
  TrainConfig ppo;
  ppo.diagnostics_every = 0;
  TrainConfig trpo = ppo;
  trpo.step = PolicyStep::kTrpo;
  const double t = ppo.steps_per_iteration;
  const double fp = learned_rollout_factor("ppo", ppo.env);
  const double ft = learned_rollout_factor("trpo", trpo.env);
  EXPECT_GE(fp, 0.5);
  EXPECT_THROW(learned_rollout_factor("ppo", "NoSuchTask-v0"), InputError);
  EXPECT_DOUBLE_EQ(predicted_seconds(cost, ppo, 0, 1),
                   fp * 1e-4 * t + 1e-6 * ppo.value_epochs * t + 2e-6 * ppo.ppo_epochs * t);
  EXPECT_DOUBLE_EQ(predicted_seconds(cost, trpo, 0, 1),
                   ft * 1e-4 * t + 1e-6 * trpo.value_epochs * t + 2e-6 * t);
}

TEST(CostEstimate, MakespanTakesTheLongestFirst) {
  EXPECT_DOUBLE_EQ(makespan({2, 3, 2, 3, 2}, 2), 7.0);
  EXPECT_DOUBLE_EQ(makespan({2, 3, 2, 3, 2}, 1), 12.0);
  EXPECT_DOUBLE_EQ(makespan({5, 1}, 8), 5.0);
  EXPECT_DOUBLE_EQ(makespan({}, 2), 0.0);
}

TEST_F(CostEstimateTest, EmptyStoreCountsEveryRunAndMeasuresOnce) {
  const Study study = parse_study(testing::tiny_study("e", 3), "e.toml");
  const auto plan = plan_study(study);
  const CostEstimate e = estimate_cost(plan, {nullptr}, {}, fast_options());
  EXPECT_EQ(e.planned, 6);
  EXPECT_EQ(e.to_train, 6);
  EXPECT_EQ(e.reused, 0);
  ASSERT_EQ(e.groups.size(), 2u);
  for (const auto& g : e.groups) {
    EXPECT_EQ(g.runs, 3);
    EXPECT_EQ(g.iterations, 3 * 3);
    EXPECT_EQ(g.env_steps, 3 * (3 * 256 + 2 * 256));
    EXPECT_GT(g.seconds, 0.0);
    EXPECT_EQ(g.calibration.rfind("measured", 0), 0u) << g.calibration;
  }
  const std::string text = cost_estimate_text(e);
  EXPECT_NE(text.find("calibration: measured on this machine"), std::string::npos) << text;
  EXPECT_NE(text.find("2 measured now"), std::string::npos) << text;
  // The second estimate reads the cache.
  const CostEstimate again = estimate_cost(plan, {nullptr}, {}, fast_options());
  EXPECT_NE(cost_estimate_text(again).find("2 from the cache"), std::string::npos);
  EXPECT_DOUBLE_EQ(again.total_seconds(), e.total_seconds());
}

TEST_F(CostEstimateTest, StoreRunsAreReusedResumedOrCalibrate) {
  const Study study = parse_study(testing::tiny_study("s", 3), "s.toml");
  const auto plan = plan_study(study);  // ppo #0..2, trpo #0..2; 3 iterations each
  Store store = Store::open_or_create(dir_ / "r.db");
  store.register_study(study, run_identities(plan), run_identities(plan));
  auto set_state = [&](const PlannedRun& r, const std::string& status, int done, bool checkpoint,
                       double seconds) {
    store.start_run(r.run_id, "h", true);
    RunUpdate u;
    u.run_id = r.run_id;
    u.status = status;
    u.iterations_done = done;
    if (checkpoint) u.checkpoint = std::string(16, 'x');
    u.cpu_seconds = seconds;
    u.seconds = 4 * seconds;  // wall time on a shared machine: not what calibrates
    if (status == "failed") u.failure_reason = "test";
    store.update_run(u);
  };
  set_state(plan[0], "finished", 3, false, 1.28);  // ppo #0: 1280 env steps in 1.28 s
  set_state(plan[1], "pending", 2, true, 0.5);     // ppo #1: resumes at iteration 2
  set_state(plan[3], "failed", 1, false, 0.1);     // trpo #0: failed, not retried
  const CostEstimate e = estimate_cost(plan, {&store}, {}, fast_options());
  EXPECT_EQ(e.reused, 1);
  EXPECT_EQ(e.resumed, 1);
  EXPECT_EQ(e.failed_skipped, 1);
  EXPECT_EQ(e.to_train, 4);  // ppo #1 (the rest), ppo #2, trpo #1, trpo #2
  ASSERT_EQ(e.groups.size(), 2u);
  const CostGroup& ppo = e.groups[0];
  EXPECT_EQ(ppo.algo, "ppo");
  EXPECT_EQ(ppo.runs, 2);
  EXPECT_EQ(ppo.iterations, 1 + 3);                      // the rest of #1, all of #2
  EXPECT_EQ(ppo.env_steps, (256 + 256) + 1280);          // iteration 2 has a heldout batch
  EXPECT_NEAR(ppo.seconds, 1e-3 * ppo.env_steps, 1e-9);  // the finished run's 1 ms per step
  EXPECT_EQ(ppo.calibration, "store (1 finished runs)");
  const CostGroup& trpo = e.groups[1];
  EXPECT_EQ(trpo.runs, 2);
  EXPECT_EQ(trpo.iterations, 2 * 3);
  EXPECT_EQ(trpo.calibration.rfind("measured", 0), 0u);
  const std::string text = cost_estimate_text(e);
  EXPECT_NE(text.find("calibration: store"), std::string::npos) << text;
  EXPECT_NE(text.find("calibration: measured"), std::string::npos) << text;

  EstimateOptions retry = fast_options();
  retry.retry_failed = true;
  EXPECT_EQ(estimate_cost(plan, {&store}, {}, retry).to_train, 5);
  EstimateOptions measured = fast_options();
  measured.measured_only = true;
  const CostEstimate m = estimate_cost(plan, {&store}, {}, measured);
  EXPECT_EQ(m.groups[0].calibration.rfind("measured", 0), 0u);

  // A finished run without a CPU time (trained before store format 3) does not calibrate.
  Store old = Store::open_or_create(dir_ / "old.db");
  old.register_study(study, run_identities(plan), run_identities(plan));
  old.start_run(plan[0].run_id, "h", true);
  RunUpdate u;
  u.run_id = plan[0].run_id;
  u.status = "finished";
  u.iterations_done = 3;
  u.seconds = 1.28;
  old.update_run(u);
  const CostEstimate o = estimate_cost(plan, {&old}, {}, fast_options());
  EXPECT_EQ(o.reused, 1);
  EXPECT_EQ(o.groups[0].calibration.rfind("measured", 0), 0u);
  EXPECT_EQ(cost_estimate_text(m).find("calibration: store"), std::string::npos);
  EstimateOptions other_host = fast_options();
  other_host.host = "elsewhere";
  EXPECT_EQ(estimate_cost(plan, {&store}, {}, other_host).groups[0].calibration.rfind("store", 0),
            std::string::npos);
}

}  // namespace
}  // namespace codelevel::harness
