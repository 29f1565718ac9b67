// Replacing a results directory whole (results/output_directory.h): the earlier directory stays at
// --out until the new one is complete and is swapped in in one step; a failed fill leaves it as it
// was and nothing beside it; the names that may be replaced and the paths normalised.
#include "results/output_directory.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "../harness/harness_test_util.h"

namespace fs = std::filesystem;

namespace codelevel::results {
namespace {

using harness::testing::input_error_of;
using harness::testing::read_file;
using harness::testing::TempDir;
using harness::testing::write_file;

// A minimal results directory at `dir` holding `mark` in its runs.csv.
void results_dir(const fs::path& dir, const std::string& mark) {
  fs::create_directories(dir / "studies");
  write_file(dir / "runs.csv", mark);
  write_file(dir / "study_runs.csv", "study,cell,replicate,run_id\n");
}

std::size_t entries(const std::string& dir) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(OutputDirectoryReplace, TheEarlierDirectoryStaysUntilTheNewOneIsSwappedIn) {
  TempDir dir;
  results_dir(dir / "out", "old");
  replace_directory(dir / "out", [&](const fs::path& partial) {
    EXPECT_EQ(read_file(dir / "out/runs.csv"), "old");  // still there while the new one is made
    EXPECT_NE(partial.filename().string().find("out.partial-"), std::string::npos);
    results_dir(partial, "new");
  });
  EXPECT_EQ(read_file(dir / "out/runs.csv"), "new");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(OutputDirectoryReplace, AFailedFillLeavesTheEarlierDirectoryAndNothingElse) {
  TempDir dir;
  results_dir(dir / "out", "old");
  EXPECT_THROW(replace_directory(dir / "out",
                                 [](const fs::path& partial) {
                                   results_dir(partial, "new");
                                   throw std::runtime_error("disk full");
                                 }),
               std::runtime_error);
  EXPECT_EQ(read_file(dir / "out/runs.csv"), "old");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(OutputDirectoryReplace, OnlyAnEarlierResultsDirectoryIsReplaced) {
  TempDir dir;
  EXPECT_NO_THROW(check_replaceable_output(dir / "missing"));
  fs::create_directories(dir / "empty");
  EXPECT_NO_THROW(check_replaceable_output(dir / "empty"));
  results_dir(dir / "ex", "");
  fs::create_directories(dir / "ex/report/t");
  EXPECT_NO_THROW(check_replaceable_output(dir / "ex"));
  write_file(dir / "ex/results.db", "");
  EXPECT_NE(input_error_of([&] { check_replaceable_output(dir / "ex"); }).find("'results.db'"),
            std::string::npos);
  fs::create_directories(dir / "half/studies");
  EXPECT_NE(input_error_of([&] { check_replaceable_output(dir / "half"); }).find("no runs.csv"),
            std::string::npos);
  write_file(dir / "file", "");
  EXPECT_NE(input_error_of([&] { check_replaceable_output(dir / "file"); }).find("not a directory"),
            std::string::npos);
}

TEST(OutputDirectoryReplace, PathsAreNormalised) {
  EXPECT_EQ(output_directory_path("theirs/"), fs::path("theirs"));
  EXPECT_EQ(output_directory_path("./a//b/"), fs::path("a/b"));
  EXPECT_EQ(output_directory_path("/tmp/x/"), fs::path("/tmp/x"));
  for (const char* bad : {"", "/", ".", "./", "a/..", ".."}) {
    EXPECT_THROW(output_directory_path(bad), InputError) << bad;
  }
}

TEST(OutputDirectoryReplace, TheStoreIsNeverInsideTheOutput) {
  TempDir dir;
  fs::create_directories(dir / "proj");
  write_file(dir / "proj/results.db", "");
  EXPECT_THROW(check_output_outside_store(dir / "proj", dir / "proj/results.db"), InputError);
  EXPECT_THROW(check_output_outside_store(dir.path(), dir / "proj/results.db"), InputError);
  EXPECT_THROW(check_output_outside_store(dir / "proj/results.db", dir / "proj/results.db"),
               InputError);
  EXPECT_THROW(check_output_outside_store(dir / "proj/results.db/x", dir / "proj/results.db"),
               InputError);
  EXPECT_NO_THROW(check_output_outside_store(dir / "ex", dir / "proj/results.db"));
  EXPECT_NO_THROW(check_output_outside_store(dir / "proj2", dir / "proj/results.db"));
}

}  // namespace
}  // namespace codelevel::results
