// `codelevel train` drives its agent with the sweep's driver (harness/agent_driver.h): a diverged
// run fails with exit 3 and its summary records the reason, as a sweep records it.
#include <gtest/gtest.h>

#include <string>

#include "../harness/harness_test_util.h"

namespace codelevel::harness {
namespace {

TEST(AgentDriver, TrainFailsADivergedRunAsTheSweepDoes) {
  testing::TempDir dir;
  const testing::ProcResult r = testing::codelevel(
      "train --algo ppo --env Hopper-v2 --steps 320 --set steps_per_iteration=64 --set "
      "num_minibatches=2 --set ppo_epochs=1 --set value_epochs=1 --set policy_lr=1e6 --set "
      "value_lr=1e6 -q --out " +
      dir / "run");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("run diverged"), std::string::npos) << r.out;
  const std::string summary = testing::read_file(dir / "run/summary.toml");
  EXPECT_NE(summary.find("status = \"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("reason = \"diverged"), std::string::npos) << summary;
}

}  // namespace
}  // namespace codelevel::harness
