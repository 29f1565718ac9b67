// `codelevel status`: each study's table is as wide as its own cells (a study with long cell
// names does not widen another's), --summary prints one line per study, and "absent" counts the
// planned runs that are not in the store (here: not swept yet, sweep --only-agents); a store made
// by import counts against the study's plan (its agents per cell), not against the runs it was
// given, so an unfinished study is not called complete.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "../harness/harness_test_util.h"

namespace codelevel::harness {
namespace {

using testing::codelevel;
using testing::TempDir;
using testing::tiny_study;
using testing::write_file;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The line that starts with `prefix`, or "" when none does.
std::string line_starting(const std::string& text, const std::string& prefix) {
  for (const std::string& line : lines_of(text)) {
    if (line.rfind(prefix, 0) == 0) return line;
  }
  return "";
}

TEST(StatusCommand, EachStudyHasItsOwnWidthAndSummaryHasOneLinePerStudy) {
  TempDir dir;
  write_file(dir / "short.toml", tiny_study("short", 2, 768, "\"ppo\""));
  // A grid over two keys makes cell names of about 70 characters.
  write_file(dir / "long.toml",
             tiny_study("long", 1, 768, "\"ppo\"") +
                 "[[grid]]\nkey = \"observation_normalization\"\nvalues = [true, false]\n"
                 "[[grid]]\nkey = \"push_terminal_observation\"\nvalues = [true]\n");
  const std::string store = dir / "s.db";
  ASSERT_EQ(
      codelevel("sweep --study " + dir / "short.toml" + " --only-agents 1 --store " + store).status,
      0);
  ASSERT_EQ(codelevel("sweep --study " + dir / "long.toml" + " --store " + store).status, 0);

  const auto all = codelevel("status --store " + store);
  ASSERT_EQ(all.status, 0) << all.out;
  // The short study's row: cell, then planned 2, finished 1, failed 0, running 0, pending 0,
  // absent 1 (agent 1 was never swept), its cell column as wide as "ppo/Hopper-v2" (was: as
  // wide as the long study's cells).
  EXPECT_EQ(line_starting(all.out, "  ppo/Hopper-v2 "),
            "  ppo/Hopper-v2       2        1      0       0       0      1")
      << all.out;
  const std::string long_row = line_starting(
      all.out, "  ppo/Hopper-v2/observation_normalization=false/push_terminal_observation=true ");
  EXPECT_NE(long_row, "") << all.out;
  EXPECT_NE(
      all.out.find("absent = planned by the study (its agents per cell) but not in this store"),
      std::string::npos)
      << all.out;

  const auto summary = codelevel("status --store " + store + " --summary");
  ASSERT_EQ(summary.status, 0) << summary.out;
  EXPECT_EQ(
      line_starting(summary.out, "  long "),
      "  long        2        2      0       0       0      0   2/2 cells complete, 2/2 agents "
      "finished")
      << summary.out;
  EXPECT_EQ(
      line_starting(summary.out, "  short "),
      "  short       2        1      0       0       0      1   0/1 cells complete, 1/2 agents "
      "finished")
      << summary.out;
  EXPECT_EQ(summary.out.find("ppo/Hopper-v2"), std::string::npos) << summary.out;
}

// The shipped store's case (issue 36, item 6): an export holds only the finished runs, so an
// imported store's study_runs lists 1 of a cell's 3 agents and used to say "1/1 cells complete".
TEST(StatusCommand, AnImportedUnfinishedStudyCountsAgainstItsPlan) {
  TempDir dir;
  write_file(dir / "s.toml", tiny_study("s", 3, 768, "\"ppo\", \"trpo\""));
  ASSERT_EQ(codelevel("sweep --study " + dir / "s.toml --only-agents 1 --store " + dir / "a.db -q")
                .status,
            0);
  ASSERT_EQ(codelevel("export --store " + dir / "a.db --study s --out " + dir / "x").status, 0);
  ASSERT_EQ(codelevel("import " + dir / "x --into " + dir / "b.db").status, 0);
  const auto st = codelevel("status --store " + dir / "b.db");
  ASSERT_EQ(st.status, 0) << st.out;
  EXPECT_EQ(line_starting(st.out, "  ppo/Hopper-v2 "),
            "  ppo/Hopper-v2        3        1      0       0       0      2")
      << st.out;
  EXPECT_EQ(line_starting(st.out, "  total "),
            "  total                6        2      0       0       0      4   0/2 cells complete, "
            "2/6 agents finished")
      << st.out;
  const auto summary = codelevel("status --store " + dir / "b.db --summary");
  EXPECT_EQ(line_starting(summary.out, "  s "),
            "  s           6        2      0       0       0      4   0/2 cells complete, 2/6 "
            "agents finished")
      << summary.out;
}

}  // namespace
}  // namespace codelevel::harness
