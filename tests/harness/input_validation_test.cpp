// Study and override values that used to be accepted and then misbehaved are InputErrors naming
// them: iteration counts beyond an int, --agents beyond the study-file bound, duplicate grid
// values, a study name that differs from its file name, `--set iterations=` (decided by the step
// budget), a trailing comma in --envs; and a description with a newline is stored as valid TOML.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "common/error.h"
#include "harness/run_plan.h"
#include "harness_test_util.h"
#include "results/store.h"
#include "results/study.h"

namespace codelevel::harness {

using namespace results;
namespace {

using testing::TempDir;
using testing::write_file;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Expects exit status 2 and a one-line error containing `needle`.
void expect_input_error(const testing::ProcResult& r, const std::string& needle) {
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find(needle), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

const char* kTinyTrain =
    "train --algo ppo --env Hopper-v2 --set steps_per_iteration=256 --set num_minibatches=4 "
    "--set ppo_epochs=1 --set value_epochs=1 -q";

TEST(InputValidation, IterationCountBeyondAnIntIsAnError) {
  Study s = parse_study(testing::tiny_study("t", 1), "t.toml");
  // 256 x (2^32 + 2) steps used to wrap to 2 iterations; 256 x 2^31 to a negative count.
  for (std::int64_t steps : {256LL * ((1LL << 32) + 2), 256LL << 31, 8796093026304LL}) {
    s.steps = steps;
    const std::string e = error_of([&] { plan_study(s); });
    EXPECT_NE(e.find("more than the maximum"), std::string::npos) << steps << ": " << e;
  }
  s.steps = 256LL * 2147483647;  // the largest count is fine
  EXPECT_EQ(plan_study(s)[0].config.iterations, 2147483647);
  TempDir dir;
  expect_input_error(
      testing::codelevel(std::string(kTinyTrain) + " --steps " +
                         std::to_string(256LL * ((1LL << 32) + 2)) + " --out " + dir / "o"),
      "--steps");
}

TEST(InputValidation, AgentsOverrideHasTheStudyFileBound) {
  Study s = parse_study(testing::tiny_study("t", 1), "t.toml");
  StudyOverrides o;
  o.agents = 2147483647;
  EXPECT_NE(error_of([&] { apply_overrides(s, o); }).find("--agents"), std::string::npos);
  o.agents = 1000001;
  EXPECT_NE(error_of([&] { apply_overrides(s, o); }).find("--agents"), std::string::npos);
  // The product of cells and agents is bounded too (planning it would exhaust memory).
  s = parse_study(testing::tiny_study("t", 1) +
                      "[[grid]]\nkey = \"policy_lr\"\nvalues = [1e-5, 2e-5, 3e-5, 4e-5]\n",
                  "t.toml");
  o.agents = 1000000;
  EXPECT_NE(error_of([&] { apply_overrides(s, o); }).find("runs"), std::string::npos);
  TempDir dir;
  write_file(dir / "t.toml", testing::tiny_study("t", 1));
  expect_input_error(testing::codelevel("sweep --study " + dir / "t.toml" +
                                        " --agents 2147483647 --store " + dir / "x.db"),
                     "--agents");
  EXPECT_FALSE(std::filesystem::exists(dir / "x.db"));
}

TEST(InputValidation, DuplicateGridValuesAreErrors) {
  const std::string base = testing::tiny_study("t", 1);
  for (const char* grid : {"key = \"policy_lr\"\nvalues = [1e-4, 0.0001]\n",
                           "key = \"num_minibatches\"\nvalues = [32, 32.0]\n",
                           "key = \"reward_scaling\"\nvalues = [\"none\", \"none\"]\n"}) {
    const std::string e = error_of([&] { parse_study(base + "[[grid]]\n" + grid, "t.toml"); });
    EXPECT_NE(e.find("twice"), std::string::npos) << grid << ": " << e;
    EXPECT_NE(e.find("t.toml"), std::string::npos) << e;
  }
}

TEST(InputValidation, StudyNameMustMatchItsFileName) {
  TempDir dir;
  write_file(dir / "other.toml", testing::tiny_study("t", 1));
  const std::string e = error_of([&] { load_study(dir / "other.toml"); });
  EXPECT_NE(e.find("'t'"), std::string::npos) << e;
  EXPECT_NE(e.find("other"), std::string::npos) << e;
  write_file(dir / "t.toml", testing::tiny_study("t", 1));
  EXPECT_EQ(load_study(dir / "t.toml").name, "t");
  expect_input_error(
      testing::codelevel("sweep --study " + dir / "other.toml" + " --store " + dir / "x.db"),
      "must match");
}

TEST(InputValidation, IterationsCannotBeSet) {
  Study s = parse_study(testing::tiny_study("t", 1), "t.toml");
  StudyOverrides o;
  o.sets = {"iterations=100"};
  EXPECT_NE(error_of([&] { apply_overrides(s, o); }).find("'iterations'"), std::string::npos);
  std::string file = testing::tiny_study("t", 1);
  file.replace(file.find("set = ["), 7, "set = [\"iterations=100\", ");
  EXPECT_NE(error_of([&] { parse_study(file, "t.toml"); }).find("'iterations'"), std::string::npos);
  EXPECT_NE(error_of([&] {
              parse_study(
                  testing::tiny_study("t", 1) + "[[grid]]\nkey = \"iterations\"\nvalues = [1, 2]\n",
                  "t.toml");
            }).find("'iterations'"),
            std::string::npos);
  TempDir dir;
  expect_input_error(testing::codelevel(std::string(kTinyTrain) +
                                        " --steps 512 --set iterations=100 --out " + dir / "o"),
                     "'iterations'");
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

TEST(InputValidation, StoredDefinitionWithANewlineDescriptionParses) {
  TempDir dir;
  std::string file = testing::tiny_study("t", 1, 256, "\"ppo\"");
  file.replace(file.find("tiny test study"), 15, "two\\nlines");
  write_file(dir / "t.toml", file);
  const auto r = testing::codelevel("sweep --study " + dir / "t.toml" + " --steps 512 --store " +
                                    dir / "r.db -q");
  ASSERT_EQ(r.status, 0) << r.out;
  Store s = Store::open_existing(dir / "r.db", false);
  Stmt q(store_connection(s), "SELECT definition FROM studies WHERE name = 't'");
  ASSERT_TRUE(q.step());
  const Study stored = parse_study(q.text(0), "stored");  // used to be invalid TOML
  EXPECT_EQ(stored.description, "two\nlines");
  EXPECT_EQ(stored.steps, 512);
}

}  // namespace
}  // namespace codelevel::harness
