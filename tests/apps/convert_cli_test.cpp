// `codelevel convert` end to end: two monitor.csv files of "another implementation" become a
// results directory that `import` loads and `report` labels as foreign; `report --check
// --reference-store --reference-study` compares them with our runs of the same cell at the same
// budget (it used to call every foreign cell not comparable, its configuration hash being empty);
// bad input is one line and exit 2 (the reading and binning: tests/results/foreign_runs_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "../harness/harness_test_util.h"
#include "expect_input_error.h"

namespace codelevel::harness {
namespace {

using testing::codelevel;
using testing::TempDir;
using testing::tiny_study;
using testing::write_file;

using testing::expect_input_error;

// A monitor file of episodes of `length` steps and returns 10, 11, 12, ... over 2560 steps.
std::string monitor(int length, double first_return) {
  std::string s = "#{\"t_start\": 0, \"env_id\": \"Hopper-v4\"}\nr,l,t\n";
  for (int e = 0; (e + 1) * length <= 2560; ++e) {
    s += std::to_string(first_return + e) + "," + std::to_string(length) + ",0\n";
  }
  return s;
}

TEST(ConvertCommand, ForeignRunsAreImportedReportedAndCheckedAgainstOurCell) {
  TempDir dir;
  write_file(dir / "t.toml", tiny_study("t", 2, 2560, "\"ppo\""));
  ASSERT_EQ(codelevel("sweep --study " + dir / "t.toml" + " --store " + dir / "ours.db -q").status,
            0);
  write_file(dir / "m0.csv", monitor(20, 10));
  write_file(dir / "m1.csv", monitor(32, 14));
  const auto conv = codelevel(
      "convert --format monitor --algo ppo --env Hopper-v2 --implementation sb3-ppo "
      "--run-env Hopper-v4 --steps 2560 --steps-per-iteration 256 --study theirs --out " +
      dir / "conv " + dir / "m0.csv " + dir / "m1.csv");
  ASSERT_EQ(conv.status, 0) << conv.out;
  EXPECT_NE(conv.out.find("converted 2 file(s), 208 episodes, into 10 iterations"),
            std::string::npos)
      << conv.out;
  ASSERT_EQ(codelevel("import " + dir / "conv --into " + dir / "theirs.db").status, 0);

  const std::string study = dir / "conv/studies/theirs.toml";
  const auto md = codelevel("report --store " + dir / "theirs.db --study " + study);
  ASSERT_EQ(md.status, 0) << md.out;
  EXPECT_NE(md.out.find("holds foreign runs, not trained by codelevel: sb3-ppo on Hopper-v4"),
            std::string::npos)
      << md.out;
  EXPECT_NE(md.out.find("- Compute: 2 finished agents of another implementation (their training "
                        "time is not on record).\n"),
            std::string::npos)
      << md.out;

  const auto check = codelevel("report --store " + dir / "theirs.db --study " + study +
                               " --check --tolerance 0.15 --reference-store " +
                               dir / "ours.db --reference-study " +
                               dir / "t.toml --no-figures --out " + dir / "rep");
  EXPECT_NE(check.status, 2) << check.out;
  EXPECT_NE(check.out.find("ppo/Hopper-v2: runs of another implementation, compared with the "
                           "reference's runs of this cell at the same budget"),
            std::string::npos)
      << check.out;
  EXPECT_EQ(check.out.find("ppo/Hopper-v2: INCONCLUSIVE: not comparable"), std::string::npos)
      << check.out;
  EXPECT_NE(check.out.find("vs reference"), std::string::npos) << check.out;

  // Without --reference-study the reference store has no study 'theirs'.
  expect_input_error(codelevel("report --store " + dir / "theirs.db --study " + study +
                               " --check --tolerance 0.15 --reference-store " + dir / "ours.db"),
                     "--reference-store: ");
  expect_input_error(codelevel("report --store " + dir / "theirs.db --study " + study +
                               " --check --tolerance 0.15 --reference-store " +
                               dir / "ours.db --reference-study nope"),
                     "--reference-study: unknown study 'nope'");
  expect_input_error(codelevel("report --store " + dir / "theirs.db --study " + study +
                               " --check --tolerance 0.15 --reference-study t"),
                     "--reference-study is used with --reference-store");

  const std::string base =
      "convert --format monitor --algo ppo --env Hopper-v2 --implementation "
      "x --steps 2560 --study s --out " +
      dir / "bad ";
  expect_input_error(
      codelevel("convert --format sb3 --algo ppo --env Hopper-v2 --implementation x --steps 2560 "
                "--study s --out " +
                dir / "bad " + dir / "m0.csv"),
      "unknown --format 'sb3'");
  expect_input_error(
      codelevel("convert --format monitor --algo ppq --env Hopper-v2 --implementation x --steps "
                "2560 --study s --out " +
                dir / "bad " + dir / "m0.csv"),
      "'ppq'");
  expect_input_error(codelevel(base + dir / "nope.csv"), "nope.csv");
  expect_input_error(codelevel(base + "--paper-table table9 " + dir / "m0.csv"),
                     "--paper-table 'table9': no such paper table");
  expect_input_error(codelevel(base), "no input files");
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
}

}  // namespace
}  // namespace codelevel::harness
