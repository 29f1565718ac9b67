// `codelevel numerics override`: exit 0 and "never acted" when no run changed, exit 1 naming the
// first difference when one did, exit 2 with one line for bad input (the plan and comparison:
// tests/harness/override_effect_test.cpp).
#include <gtest/gtest.h>

#include <string>

#include "../harness/numerics_verify_fixture.h"

namespace codelevel::harness {
namespace {

using testing::codelevel;
using testing::NumericsVerify;

TEST_F(NumericsVerify, OverrideCommandExitsBySaidEffect) {
  const std::string store = copy("cli.db");
  const auto inert = codelevel("numerics override --store '" + store +
                               "' --set reward_return_reset=false --where algo=trpo --runs 1");
  EXPECT_EQ(inert.status, 0) << inert.out;
  EXPECT_NE(inert.out.find("summary: reward_return_reset=false changed 0 of 2 run(s) over 3 "
                           "iteration(s) (algos trpo; envs Hopper-v2, Walker2d-v2): it never "
                           "acted on them"),
            std::string::npos)
      << inert.out;
  const auto acts = codelevel("numerics override --store '" + store +
                              "' --set push_terminal_observation=false --where algo=trpo "
                              "--where env=Walker2d-v2 --runs 1 --iterations 2");
  EXPECT_EQ(acts.status, 1) << acts.out;
  EXPECT_NE(acts.out.find("trpo/Walker2d-v2 #0 "), std::string::npos) << acts.out;
  EXPECT_NE(acts.out.find(" changed: iteration "), std::string::npos) << acts.out;
  EXPECT_NE(acts.out.find("changed 1 of 1 run(s) over 2 iteration(s)"), std::string::npos)
      << acts.out;
  const auto bad = codelevel("numerics override --store '" + store + "' --set bogus_key=1");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("bogus_key"), std::string::npos) << bad.out;
  const auto none = codelevel("numerics override --store '" + store + "'");
  EXPECT_EQ(none.status, 2) << none.out;
  EXPECT_NE(none.out.find("--set: at least one key=value override is needed"), std::string::npos)
      << none.out;
}

}  // namespace
}  // namespace codelevel::harness
