// `codelevel slurm` as a cluster user meets it (issue 36, item 7): --mem, --account, --qos and
// repeated --sbatch-line become #SBATCH lines, --time has a default (and --estimate suggests one
// from its prediction), --dir is created if missing, and each bad value is a one-line error naming
// its option.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../harness/harness_test_util.h"
#include "expect_input_error.h"
#include "harness/slurm_script.h"

namespace codelevel::harness {
namespace {

using testing::codelevel;
using testing::expect_input_error;
using testing::TempDir;
using testing::write_file;

TEST(SlurmClusterOptions, SbatchLinesDefaultTimeAndACreatedDir) {
  TempDir dir;
  write_file(dir / "t.toml", testing::tiny_study("t", 2, 256, "\"ppo\""));
  const std::string base = "slurm --study " + dir / "t.toml" + " --shards 2";
  const auto r = codelevel(base + " --dir " + dir / "new/shards" +
                           " --mem 4G --account proj-42 --qos normal --partition cpu"
                           " --sbatch-line --constraint=avx2 --sbatch-line '--mail-type=END'");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* line :
       {"#SBATCH --time=24:00:00\n", "#SBATCH --partition=cpu\n", "#SBATCH --mem=4G\n",
        "#SBATCH --account=proj-42\n", "#SBATCH --qos=normal\n", "#SBATCH --constraint=avx2\n",
        "#SBATCH --mail-type=END\n", "#SBATCH --cpus-per-task=1\n"}) {
    EXPECT_NE(r.out.find(line), std::string::npos) << line << r.out;
  }
  EXPECT_TRUE(std::filesystem::is_directory(dir / "new/shards"));
  const auto t = codelevel(base + " --dir " + dir / "x --time 2-00:00:00");
  EXPECT_NE(t.out.find("#SBATCH --time=2-00:00:00\n"), std::string::npos) << t.out;

  expect_input_error(codelevel(base + " --dir " + dir / "x --mem lots"),
                     "--mem 'lots' is not a Slurm memory size");
  expect_input_error(codelevel(base + " --dir " + dir / "x --account 'a;b'"),
                     "--account 'a;b' may only contain");
  expect_input_error(codelevel(base + " --dir " + dir / "x --qos 'q q'"),
                     "--qos 'q q' may only contain");
  expect_input_error(codelevel(base + " --dir " + dir / "x --sbatch-line 'echo hi'"),
                     "--sbatch-line 'echo hi' is not an sbatch option");
  write_file(dir / "file", "");
  expect_input_error(codelevel(base + " --dir " + dir / "file"), "is not a directory");

  // --estimate writes nothing (the missing --dir stays missing) and suggests a --time.
  const auto e = codelevel(base + " --dir " + dir / "never --estimate --calibration-iterations 1");
  ASSERT_EQ(e.status, 0) << e.out;
  EXPECT_NE(e.out.find("suggested --time "), std::string::npos) << e.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "never"));
}

TEST(SlurmClusterOptions, SuggestedTimeIsOneAndAHalfTimesInWholeHours) {
  EXPECT_EQ(suggested_slurm_time(0), "01:00:00");
  EXPECT_EQ(suggested_slurm_time(3600), "02:00:00");         // 1.5 h -> 2 h
  EXPECT_EQ(suggested_slurm_time(20 * 3600), "1-06:00:00");  // 30 h
  EXPECT_TRUE(is_slurm_time(suggested_slurm_time(100 * 3600)));
  EXPECT_TRUE(is_slurm_memory("512M"));
  EXPECT_TRUE(is_slurm_memory("16000"));
  EXPECT_FALSE(is_slurm_memory("4 G"));
}

}  // namespace
}  // namespace codelevel::harness
