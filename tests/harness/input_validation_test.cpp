// Study values that used to be accepted and then misbehaved are InputErrors naming them:
// duplicate grid values and a trailing comma in --envs; and a description with control characters
// round-trips through the stored TOML (the checks that also run the command, such as iteration
// counts beyond an int or `--set iterations=`: tests/apps/input_validation_cli_test.cpp).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/error.h"
#include "harness/run_plan.h"
#include "harness_test_util.h"
#include "results/study.h"

namespace codelevel::harness {

using namespace results;
namespace {

using testing::input_error_of;

TEST(InputValidation, DuplicateGridValuesAreErrors) {
  const std::string base = testing::tiny_study("t", 1);
  for (const char* grid : {"key = \"policy_lr\"\nvalues = [1e-4, 0.0001]\n",
                           "key = \"num_minibatches\"\nvalues = [32, 32.0]\n",
                           "key = \"reward_scaling\"\nvalues = [\"none\", \"none\"]\n"}) {
    const std::string e =
        input_error_of([&] { parse_study(base + "[[grid]]\n" + grid, "t.toml"); });
    EXPECT_NE(e.find("twice"), std::string::npos) << grid << ": " << e;
    EXPECT_NE(e.find("t.toml"), std::string::npos) << e;
  }
}

TEST(InputValidation, TrailingCommaInAListIsAnError) {
  EXPECT_THROW(split_list("Hopper-v2,", "--envs"), InputError);
  EXPECT_THROW(split_list(",Hopper-v2", "--envs"), InputError);
  EXPECT_THROW(split_list("a,,b", "--envs"), InputError);
  EXPECT_EQ(split_list("a,b", "--envs"), (std::vector<std::string>{"a", "b"}));
}

TEST(InputValidation, DescriptionWithControlCharactersRoundTrips) {
  const Study s = parse_study(
      "name = \"t\"\ndescription = \"two\\nlines\\tand \\\"quotes\\\" \\\\ \\u0001\"\n"
      "agents = 1\nsteps = 256\nenvs = [\"Hopper-v2\"]\nalgos = [\"ppo\"]\n",
      "t.toml");
  EXPECT_EQ(s.description, "two\nlines\tand \"quotes\" \\ \x01");
  const std::string stored = study_to_toml(s);
  const Study back = parse_study(stored, "stored");
  EXPECT_EQ(back.description, s.description);
  EXPECT_EQ(study_to_toml(back), stored);
}

}  // namespace
}  // namespace codelevel::harness
