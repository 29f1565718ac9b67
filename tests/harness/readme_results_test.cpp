// The results block near the top of README.md is what scripts/readme-results.sh makes from the
// committed reports of the shipped results (reference/results/*/report/*/report.md), and the
// script notices a hand edit inside the block.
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

TEST(ReadmeResults, BlockIsGeneratedFromTheCommittedReports) {
  const auto r = run_shell("'" + data_path("scripts/readme-results.sh") + "' --check 2>&1");
  EXPECT_EQ(r.status, 0) << r.out;
}

TEST(ReadmeResults, CheckFailsOnAHandEditInsideTheBlock) {
  // A copy of the files the script reads, with one number of the block changed.
  TempDir tmp;
  const fs::path root = tmp.path();
  fs::create_directories(root / "scripts");
  fs::create_directories(root / "reference");
  fs::copy_file(data_path("scripts/readme-results.sh"), root / "scripts/readme-results.sh");
  fs::copy_file(data_path("scripts/generated-block.sh"), root / "scripts/generated-block.sh");
  fs::copy(data_path("reference/results"), root / "reference/results", fs::copy_options::recursive);
  std::string readme = read_file(data_path("README.md"));
  const auto begin = readme.find("<!-- results:begin");
  const auto row = readme.find("\n| PPO |", begin);
  ASSERT_NE(row, std::string::npos) << "README.md: no PPO row in the results block";
  const auto digit = readme.find_first_of("0123456789", row + 7);
  readme[digit] = readme[digit] == '9' ? '8' : static_cast<char>(readme[digit] + 1);
  std::ofstream(root / "README.md") << readme;
  const auto stale =
      run_shell("'" + (root / "scripts/readme-results.sh").string() + "' --check 2>&1");
  EXPECT_EQ(stale.status, 1) << stale.out;
  EXPECT_NE(stale.out.find("README.md"), std::string::npos) << stale.out;
  const auto fix = run_shell("'" + (root / "scripts/readme-results.sh").string() + "' 2>&1");
  ASSERT_EQ(fix.status, 0) << fix.out;
  EXPECT_EQ(read_file((root / "README.md").string()), read_file(data_path("README.md")));
}

}  // namespace
}  // namespace codelevel::harness
