// `codelevel slurm` rejects unsafe --time, --partition and --dir values with a one-line error
// (exit 2), and a script for a directory named with shell syntax runs a shard there literally
// (the script itself: tests/harness/slurm_script_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "../harness/harness_test_util.h"
#include "harness/slurm_script.h"

namespace codelevel::harness {
namespace {

using testing::TempDir;
using testing::write_file;

TEST(SlurmScript, CliRejectsUnsafeOptionsAndRunsHostileDirSafely) {
  TempDir dir;
  write_file(dir / "t.toml", testing::tiny_study("t", 1, 256, "\"ppo\""));
  const std::string base = "slurm --study " + dir / "t.toml" + " --shards 1";
  for (const std::string& opt :
       {std::string("--time \"$(printf '1:00:00\\ntouch ") + dir / "M" + "')\"",
        std::string("--partition 'p;touch ") + dir / "M" + "'",
        std::string("--partition \"$(printf 'p\\ntouch ") + dir / "M" + "')\""}) {
    const auto r =
        testing::run_shell("'" + std::string(CODELEVEL_BINARY) + "' " + base + " " + opt);
    EXPECT_EQ(r.status, 2) << opt << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;  // one line
  }
  const std::string nl_dir = dir / "d\ntouch M";
  std::filesystem::create_directories(nl_dir);
  const auto nl = testing::codelevel(base + " --dir " + shell_quote(nl_dir));
  EXPECT_EQ(nl.status, 2) << nl.out;
  EXPECT_NE(nl.out.find("--dir"), std::string::npos) << nl.out;
  EXPECT_EQ(std::count(nl.out.begin(), nl.out.end(), '\n'), 1) << nl.out;

  // A directory name full of shell syntax is accepted and used literally.
  const std::string odd = dir / "o $(touch M) `touch M` ';touch M;' &";
  std::filesystem::create_directories(odd);
  const auto r = testing::codelevel(base + " --dir " + shell_quote(odd) + " --time 10:00");
  ASSERT_EQ(r.status, 0) << r.out;
  write_file(dir / "job.sbatch", r.out);
  const auto t = testing::run_shell("cd " + shell_quote(dir.path()) +
                                    " && SLURM_ARRAY_TASK_ID=1 bash job.sbatch");
  ASSERT_EQ(t.status, 0) << t.out;
  EXPECT_TRUE(std::filesystem::exists(odd + "/shard-1-of-1.db"));
  EXPECT_FALSE(std::filesystem::exists(dir / "M"));
  EXPECT_FALSE(std::filesystem::exists(odd + "/M"));
}

}  // namespace
}  // namespace codelevel::harness
