// Study and override values that used to be accepted and then misbehaved are InputErrors naming
// them, in the library and as one-line errors of the command (exit 2): iteration counts beyond an
// int, --agents beyond the study-file bound, a study name that differs from its file name, `--set
// iterations=` (decided by the step budget); and a description with a newline is stored by a sweep
// as valid TOML (the checks without the command: tests/harness/input_validation_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "../harness/harness_test_util.h"
#include "expect_input_error.h"
#include "harness/run_plan.h"
#include "results/store.h"
#include "results/study.h"

namespace codelevel::harness {

using namespace results;
namespace {

using testing::input_error_of;
using testing::TempDir;
using testing::write_file;

using testing::expect_input_error;

const char* kTinyTrain =
    "train --algo ppo --env Hopper-v2 --set steps_per_iteration=256 --set num_minibatches=4 "
    "--set ppo_epochs=1 --set value_epochs=1 -q";

TEST(InputValidation, IterationCountBeyondAnIntIsAnError) {
  Study s = parse_study(testing::tiny_study("t", 1), "t.toml");
  // 256 x (2^32 + 2) steps used to wrap to 2 iterations; 256 x 2^31 to a negative count.
  for (std::int64_t steps : {256LL * ((1LL << 32) + 2), 256LL << 31, 8796093026304LL}) {
    s.steps = steps;
    const std::string e = input_error_of([&] { plan_study(s); });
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
  EXPECT_NE(input_error_of([&] { apply_overrides(s, o); }).find("--agents"), std::string::npos);
  o.agents = 1000001;
  EXPECT_NE(input_error_of([&] { apply_overrides(s, o); }).find("--agents"), std::string::npos);
  // The product of cells and agents is bounded too (planning it would exhaust memory).
  s = parse_study(testing::tiny_study("t", 1) +
                      "[[grid]]\nkey = \"policy_lr\"\nvalues = [1e-5, 2e-5, 3e-5, 4e-5]\n",
                  "t.toml");
  o.agents = 1000000;
  EXPECT_NE(input_error_of([&] { apply_overrides(s, o); }).find("runs"), std::string::npos);
  TempDir dir;
  write_file(dir / "t.toml", testing::tiny_study("t", 1));
  expect_input_error(testing::codelevel("sweep --study " + dir / "t.toml" +
                                        " --agents 2147483647 --store " + dir / "x.db"),
                     "--agents");
  EXPECT_FALSE(std::filesystem::exists(dir / "x.db"));
}

TEST(InputValidation, StudyNameMustMatchItsFileName) {
  TempDir dir;
  write_file(dir / "other.toml", testing::tiny_study("t", 1));
  const std::string e = input_error_of([&] { load_study(dir / "other.toml"); });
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
  EXPECT_NE(input_error_of([&] { apply_overrides(s, o); }).find("'iterations'"), std::string::npos);
  std::string file = testing::tiny_study("t", 1);
  file.replace(file.find("set = ["), 7, "set = [\"iterations=100\", ");
  EXPECT_NE(input_error_of([&] { parse_study(file, "t.toml"); }).find("'iterations'"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] {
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

// A bad [report] entry used to pass `sweep` and `slurm` and fail only `report`, after the
// training; now both refuse the study before they create a store or a job.
TEST(InputValidation, SweepAndSlurmCheckTheReportSection) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"[report]\naggregats = [\"aai\"]\n", "unknown key 'aggregats'"},
      {"[report]\naggregates = [\"nope\"]\n", "unknown aggregate 'nope'"},
      {"[[report.figure]]\nkind = \"nope\"\n", "unknown figure kind 'nope'"}};
  for (const auto& [section, needle] : bad) {
    write_file(dir / "t.toml", testing::tiny_study("t", 1) + section);
    expect_input_error(
        testing::codelevel("sweep --study " + dir / "t.toml" + " --store " + dir / "x.db"), needle);
    EXPECT_FALSE(std::filesystem::exists(dir / "x.db")) << section;
    expect_input_error(testing::codelevel("slurm --study " + dir / "t.toml" + " --shards 2"),
                       needle);
  }
  write_file(dir / "t.toml",
             testing::tiny_study("t", 1) + "[report]\naggregates = [\"rliable\", \"scores\"]\n");
  const auto good = testing::codelevel("slurm --study " + dir / "t.toml" + " --shards 2");
  EXPECT_EQ(good.status, 0) << good.out;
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
