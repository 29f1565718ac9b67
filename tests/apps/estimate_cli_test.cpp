// `codelevel sweep --estimate` and `codelevel slurm --estimate` as a user runs them: nothing is
// trained or written (no store created, an existing store byte for byte unchanged, no shard
// store), the runs a store already holds are not counted, the calibration source is named.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "../harness/harness_test_util.h"

namespace codelevel::harness {

using namespace results;
namespace {

using testing::codelevel;
using testing::read_file;
using testing::TempDir;
using testing::write_file;

// The listing of a directory (names), sorted.
std::vector<std::string> listing(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The integer printed right before `suffix` in `text` (-1 if absent).
int count_before(const std::string& text, const std::string& suffix) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("(\\d+) " + suffix))) return -1;
  return std::stoi(m[1]);
}

TEST(EstimateCli, SweepEstimateOfAMissingStoreCreatesNothing) {
  TempDir dir;
  write_file(dir / "e.toml", testing::tiny_study("e", 2));
  const auto r = testing::run_shell("cd '" + dir.path() + "' && XDG_CACHE_HOME='" + dir / "cache" +
                                    "' '" + CODELEVEL_BINARY +
                                    "' sweep --study e.toml --store r.db --jobs 2 --estimate "
                                    "--calibration-iterations 1");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "r.db"));
  EXPECT_EQ(listing(dir.path()), (std::vector<std::string>{"cache", "e.toml"}));
  EXPECT_EQ(count_before(r.out, "to train"), 4) << r.out;
  EXPECT_NE(r.out.find("absent: nothing to reuse"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("calibration: measured on this machine"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("core-hours"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wall time with --jobs 2"), std::string::npos) << r.out;
}

TEST(EstimateCli, SweepEstimateCountsOnlyWhatTheStoreLacksAndWritesNothing) {
  TempDir dir;
  write_file(dir / "e.toml", testing::tiny_study("e", 3));
  const std::string store = dir / "r.db";
  const auto trained = codelevel("sweep --study '" + dir / "e.toml" + "' --store '" + store +
                                 "' --only-agents 1 --jobs 2 --quiet");
  ASSERT_EQ(trained.status, 0) << trained.out;
  const std::string before = read_file(store);
  const auto files_before = listing(dir.path());
  const auto r = testing::run_shell("XDG_CACHE_HOME='" + dir / "cache" + "' '" + CODELEVEL_BINARY +
                                    "' sweep --study '" + dir / "e.toml" + "' --store '" + store +
                                    "' --estimate --calibration-iterations 1");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(count_before(r.out, "finished in the store"), 2) << r.out;
  EXPECT_EQ(count_before(r.out, "to train"), 4) << r.out;
  EXPECT_NE(r.out.find("calibration: store"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("store (1 finished runs)"), std::string::npos) << r.out;
  EXPECT_EQ(read_file(store), before);
  // Nothing but SQLite's WAL index of a reader (an empty -wal and the -shm), as `status` leaves.
  auto files_after = listing(dir.path());
  std::erase_if(files_after, [](const std::string& f) {
    return f == "cache" || f == "r.db-wal" || f == "r.db-shm";
  });
  EXPECT_EQ(files_after, files_before);
  if (std::filesystem::exists(store + "-wal")) {
    EXPECT_EQ(std::filesystem::file_size(store + "-wal"), 0u);
  }

  const auto m = testing::run_shell("XDG_CACHE_HOME='" + dir / "cache" + "' '" + CODELEVEL_BINARY +
                                    "' sweep --study '" + dir / "e.toml" + "' --store '" + store +
                                    "' --estimate --calibration measured "
                                    "--calibration-iterations 1");
  ASSERT_EQ(m.status, 0) << m.out;
  EXPECT_EQ(m.out.find("calibration: store"), std::string::npos) << m.out;
  EXPECT_NE(m.out.find("2 measured now"), std::string::npos) << m.out;
  EXPECT_EQ(read_file(store), before);

  const auto only =
      testing::run_shell("XDG_CACHE_HOME='" + dir / "cache" + "' '" + CODELEVEL_BINARY +
                         "' sweep --study '" + dir / "e.toml" + "' --store '" + store +
                         "' --estimate --only-agents 1 --calibration-iterations 1");
  ASSERT_EQ(only.status, 0) << only.out;
  EXPECT_EQ(count_before(only.out, "to train"), 0) << only.out;
}

TEST(EstimateCli, SlurmEstimateWritesNoScriptAndNoStore) {
  TempDir dir;
  write_file(dir / "e.toml", testing::tiny_study("e", 2));
  const auto r = testing::run_shell("XDG_CACHE_HOME='" + dir / "cache" + "' '" + CODELEVEL_BINARY +
                                    "' slurm --study '" + dir / "e.toml" + "' --shards 2 " +
                                    "--cpus-per-task 2 --dir '" + dir.path() +
                                    "' --estimate --calibration-iterations 1");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.find("#SBATCH"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 array tasks x 2 CPUs"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 of 2 present"), std::string::npos) << r.out;
  EXPECT_EQ(count_before(r.out, "to train"), 4) << r.out;
  EXPECT_NE(r.out.find("calibration: measured"), std::string::npos) << r.out;
  EXPECT_EQ(listing(dir.path()), (std::vector<std::string>{"cache", "e.toml"}));
}

TEST(EstimateCli, BadCalibrationIsAnInputError) {
  TempDir dir;
  write_file(dir / "e.toml", testing::tiny_study("e", 2));
  const auto r = codelevel("sweep --study '" + dir / "e.toml" + "' --store '" + dir / "r.db" +
                           "' --estimate --calibration guess");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("--calibration"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "r.db"));
}

}  // namespace
}  // namespace codelevel::harness
