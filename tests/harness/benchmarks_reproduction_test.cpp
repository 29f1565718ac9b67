// BENCHMARKS.md's "The reproduction as it stands" block is what scripts/benchmarks-reproduction.sh
// makes from the shipped results (reference/results/tables: the committed reports, runs.csv,
// study_runs.csv, timing.csv), and the script notices when the block trails them.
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
}

}  // namespace
}  // namespace codelevel::harness
