// `numerics override`: which stored runs an override is applied to, and whether it acts on them.
// On the tiny swept store (ppo, trpo x Hopper-v2, Walker2d-v2, 2 agents, 3 iterations): the
// switches that cannot act on TRPO's configuration (report/inert_switches.h) leave its runs
// identical bit for bit, one that acts changes them; bad input is a one-line error naming it, and
// the store is only read (the command: tests/apps/numerics_override_cli_test.cpp).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/error.h"
#include "harness/override_effect.h"
#include "numerics_verify_fixture.h"

namespace codelevel::harness {
namespace {

using testing::NumericsVerify;
using testing::read_file;

OverrideOptions override_options(const std::string& store, std::vector<std::string> sets,
                                 std::vector<std::string> where = {}) {
  OverrideOptions o;
  o.store_path = store;
  o.overrides = std::move(sets);
  o.where = std::move(where);
  o.jobs = 2;
  return o;
}

// The number of runs of `plan` the overrides changed.
int changed(const OverridePlan& plan) {
  VerifyPlan runs;
  runs.runs = plan.runs;
  int n = 0;
  for (const auto& r : verify_numerics(runs, plan.iterations, 2, nullptr)) n += r.identical ? 0 : 1;
  return n;
}

TEST_F(NumericsVerify, OverridesThatCannotActLeaveTheRunsIdentical) {
  const std::string store = copy("inert.db");
  const std::string before = read_file(store);
  // TRPO scales no rewards: neither the return reset nor the first-sample quirk can act.
  const OverridePlan reset =
      plan_override_effect(override_options(store, {"reward_return_reset=false"}, {"algo=trpo"}));
  ASSERT_EQ(reset.runs.size(), 4u);  // 2 per (trpo, env)
  EXPECT_EQ(reset.matching, 4);
  EXPECT_EQ(reset.iterations, 3);  // the fewest stored
  for (const auto& t : reset.runs) {
    EXPECT_EQ(t.algo, "trpo");
    EXPECT_NE(t.config_toml.find("reward_return_reset = false"), std::string::npos);
  }
  EXPECT_EQ(changed(reset), 0);
  EXPECT_EQ(changed(plan_override_effect(
                override_options(store, {"welford_first_sample_quirk=false"}, {"algo=trpo"}))),
            0);
  // PPO scales by returns: the quirk acts there; TRPO normalises observations: the push acts.
  EXPECT_EQ(changed(plan_override_effect(override_options(
                store, {"welford_first_sample_quirk=false"}, {"algo=ppo", "env=Hopper-v2"}))),
            2);
  EXPECT_EQ(changed(plan_override_effect(
                override_options(store, {"push_terminal_observation=false"}, {"algo=trpo"}))),
            4);
  EXPECT_EQ(read_file(store), before);
}

TEST_F(NumericsVerify, OverrideSelectsByConfigurationAndSkipsRunsItDoesNotChange) {
  const std::string store = copy("select.db");
  // A configuration key selects: only PPO scales by returns.
  OverrideOptions o = override_options(store, {"reward_clipping=-1"}, {"reward_scaling=returns"});
  o.runs_per_pair = 1;
  o.iterations = 2;
  const OverridePlan plan = plan_override_effect(o);
  ASSERT_EQ(plan.runs.size(), 2u);  // ppo on each task, replicate 0
  EXPECT_EQ(plan.matching, 4);
  EXPECT_EQ(plan.iterations, 2);
  for (const auto& t : plan.runs) {
    EXPECT_EQ(t.algo, "ppo");
    EXPECT_EQ(t.replicate, 0);
    EXPECT_EQ(t.stored.iterations.rows.size(), 2u);
  }
  // TRPO already runs reward_scaling = "none": nothing to change is an error naming the filter.
  try {
    plan_override_effect(override_options(store, {"reward_scaling=none"}, {"algo=trpo"}));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("with algo=trpo that the overrides change"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(NumericsVerify, OverrideBadInputIsAOneLineErrorNamingIt) {
  const std::string store = copy("bad.db");
  auto error = [&](OverrideOptions o) -> std::string {
    try {
      plan_override_effect(o);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(error(override_options(store, {})), "--set: at least one key=value override is needed");
  EXPECT_EQ(error(override_options(store, {"reward_clipping"})),
            "--set 'reward_clipping': expected key=value");
  EXPECT_EQ(error(override_options(store, {"x=1"}, {"=3"})), "--where '=3': expected key=value");
  EXPECT_NE(error(override_options(store, {"no_such_key=1"})).find("no_such_key"),
            std::string::npos);
  // A run's iterations derive from its steps: they are not an override (it was accepted).
  EXPECT_NE(error(override_options(store, {"iterations=2"}))
                .find("--set iterations=2: 'iterations' cannot be overridden"),
            std::string::npos)
      << error(override_options(store, {"iterations=2"}));
  OverrideOptions deep = override_options(store, {"reward_clipping=-1"});
  deep.iterations = 50;
  EXPECT_NE(error(deep).find("--iterations 50: none of the"), std::string::npos) << error(deep);
  OverrideOptions zero = override_options(store, {"reward_clipping=-1"});
  zero.runs_per_pair = 0;
  EXPECT_EQ(error(zero), "--runs must be at least 1, got 0");
  EXPECT_NE(error(override_options(
                      copy("other.db", "UPDATE runs SET numerics_version = 'other0+float32'"),
                      {"reward_clipping=-1"}))
                .find("has no run of this build's numerics version"),
            std::string::npos);
}

}  // namespace
}  // namespace codelevel::harness
