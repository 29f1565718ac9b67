// Every file a command writes is checked (issue 31): under a file-size limit (`ulimit -f`,
// SIGXFSZ ignored so the write fails with EFBIG) or on a full disk, `train`, `report`,
// `env replay` (to a file or to standard output) exit 1 naming the file and leave no partial file
// behind (common/atomic_file.h); reading a store under the limit says what failed.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <tuple>

#include "../harness/harness_test_util.h"
#include "results/store.h"

namespace fs = std::filesystem;

namespace codelevel::harness {
namespace {

using results::Store;
using testing::codelevel;
using testing::read_file;
using testing::TempDir;
using testing::write_file;

TEST(CheckedWrites, TrainUnderAFileSizeLimitFailsWithoutPartialFiles) {
  TempDir dir;
  const std::string train =
      "train --algo ppo --env Hopper-v2 --set steps_per_iteration=256 -q --steps ";
  // 512 bytes: config.toml cannot be written; 1024 bytes: metrics.csv fills up after a few rows.
  for (const auto& [blocks, steps, file] :
       {std::tuple{1, 768, "config.toml"}, std::tuple{2, 4096, "metrics.csv"}}) {
    const std::string out = dir / ("run" + std::to_string(blocks));
    const auto r =
        testing::codelevel_with_file_limit(blocks, train + std::to_string(steps) + " --out " + out);
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find("cannot write '" + out + "/" + file + "': File too large"),
              std::string::npos)
        << r.out;
    EXPECT_FALSE(fs::exists(out + "/summary.toml"));
    EXPECT_FALSE(fs::exists(out + "/episodes.csv"));
    for (const auto& e : fs::directory_iterator(out)) {
      EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
    }
  }
}

TEST(CheckedWrites, ReportUnderAFileSizeLimitFailsAndSaysWhy) {
  TempDir dir;
  testing::sweep_one_agent(dir, dir / "r.db");
  const std::string args = "report --store " + dir / "r.db" + " --study " + dir / "tiny.toml" +
                           " --no-figures --out " + dir / "rep";
  // Reading a store writes its WAL index: the limit stops that, and the error says so (it said
  // "not a codelevel store").
  const auto shm = testing::codelevel_with_file_limit(1, args);
  EXPECT_EQ(shm.status, 1) << shm.out;
  EXPECT_NE(shm.out.find("cannot write '" + dir / "r.db-shm' (the WAL index"), std::string::npos)
      << shm.out;
  EXPECT_EQ(shm.out.find("not a codelevel store"), std::string::npos) << shm.out;
  // With the index in place, the store is read and the report's first file fails.
  const Store reader = Store::open_existing(dir / "r.db", false);
  const auto r = testing::codelevel_with_file_limit(1, args);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("cannot write '" + dir / "rep/report.md': File too large"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "rep/report.md"));
}

TEST(CheckedWrites, EnvReplayToAFullDiskFails) {
  const auto full = codelevel("env replay --env Hopper-v2 --actions zero --out /dev/full");
  EXPECT_EQ(full.status, 1) << full.out;
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  // Standard output is checked too (it was not: exit 0).
  const auto out = ::codelevel::testing::capture_stdout(
      std::string("'") + CODELEVEL_BINARY +
      "' env replay --env Hopper-v2 --actions zero 2>&1 >/dev/full");
  EXPECT_EQ(out.status, 1) << out.output;
  EXPECT_NE(out.output.find("cannot write standard output: No space left on device"),
            std::string::npos)
      << out.output;
  TempDir dir;
  const auto r = testing::codelevel_with_file_limit(
      4, "env replay --env Hopper-v2 --actions sin --out " + dir / "r.csv");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("cannot write '" + dir / "r.csv'"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "r.csv"));
}

}  // namespace
}  // namespace codelevel::harness
