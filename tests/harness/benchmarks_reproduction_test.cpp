// BENCHMARKS.md's "The reproduction as it stands" block is what scripts/benchmarks-reproduction.sh
// makes from the shipped results (reference/results/tables' committed reports; runs.csv,
// study_runs.csv and timing.csv of every shipped results directory), and the script notices when
// the block trails them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/data_path.h"
#include "harness_test_util.h"

namespace fs = std::filesystem;

namespace codelevel::harness {
namespace {

using testing::read_file;
using testing::run_shell;
using testing::TempDir;

TEST(BenchmarksReproduction, BlockIsGeneratedFromTheShippedResults) {
  const auto r =
      run_shell("'" + data_path("scripts/benchmarks-reproduction.sh") + "' --check 2>&1");
  EXPECT_EQ(r.status, 0) << r.out;
}

TEST(BenchmarksReproduction, CheckFailsWhenTheShippedTimingChanges) {
  // A copy of the files the script reads, with one more CPU second on the first shipped run.
  TempDir tmp;
  const fs::path root = tmp.path();
  fs::create_directories(root / "scripts");
  fs::create_directories(root / "reference/results");
  fs::copy_file(data_path("scripts/benchmarks-reproduction.sh"),
                root / "scripts/benchmarks-reproduction.sh");
  fs::copy_file(data_path("scripts/generated-block.sh"), root / "scripts/generated-block.sh");
  fs::copy(data_path("reference/results/tables"), root / "reference/results/tables",
           fs::copy_options::recursive);
  for (const char* dir : {"ablation", "attribution", "quick"}) {
    fs::create_directories(root / "reference/results" / dir);
    for (const char* csv : {"runs.csv", "timing.csv", "study_runs.csv"}) {
      const std::string shipped = std::string("reference/results/") + dir + "/" + csv;
      fs::copy_file(data_path(shipped), root / shipped);
    }
  }
  fs::copy_file(data_path("BENCHMARKS.md"), root / "BENCHMARKS.md");
  const fs::path timing = root / "reference/results/tables/timing.csv";
  std::string text = read_file(timing.string());
  const auto first = text.find('\n') + 1;
  const auto cpu = text.find(',', text.find(',', first) + 1) + 1;
  ASSERT_NE(text[cpu], ',') << "timing.csv: the first run has no cpu_seconds";
  text.insert(cpu, "3600");
  std::ofstream(timing) << text;
  const auto script = "'" + (root / "scripts/benchmarks-reproduction.sh").string() + "'";
  const auto stale = run_shell(script + " --check 2>&1");
  EXPECT_EQ(stale.status, 1) << stale.out;
  EXPECT_NE(stale.out.find("BENCHMARKS.md"), std::string::npos) << stale.out;
  const auto fix = run_shell(script + " 2>&1");
  ASSERT_EQ(fix.status, 0) << fix.out;
  EXPECT_EQ(run_shell(script + " --check 2>&1").status, 0);
  EXPECT_NE(read_file((root / "BENCHMARKS.md").string()), read_file(data_path("BENCHMARKS.md")));
  // Every results directory's compute is counted: the ablation study's hours are in the block.
  EXPECT_NE(
      read_file((root / "BENCHMARKS.md").string()).find("| ablation | ablation | Walker2d-v2 |"),
      std::string::npos);
  // A results directory without its timing is named, and nothing is written.
  fs::remove(root / "reference/results/quick/timing.csv");
  const std::string before = read_file((root / "BENCHMARKS.md").string());
  const auto missing = run_shell(script + " 2>&1");
  EXPECT_EQ(missing.status, 2) << missing.out;
  EXPECT_NE(missing.out.find("reference/results/quick/timing.csv is missing"), std::string::npos)
      << missing.out;
  EXPECT_EQ(read_file((root / "BENCHMARKS.md").string()), before);
}

}  // namespace
}  // namespace codelevel::harness
