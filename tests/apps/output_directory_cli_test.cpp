// `export` and `convert` replace only an earlier results directory at --out (issue 31): never the
// store, other files, a plain file, or a DIR.partial or DIR.old of someone else's; a trailing
// slash names the directory; an export that cannot be written (`ulimit -f`) exits 1 and leaves
// the earlier export and nothing beside it (results/output_directory.h; the swap itself:
// tests/results/output_directory_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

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

// The names in `dir` that start with `prefix`.
std::vector<std::string> names_starting(const std::string& dir, const std::string& prefix) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0) out.push_back(name);
  }
  return out;
}

// A monitor.csv of 10 episodes of 256 steps.
std::string monitor() {
  std::string s = "#{\"t_start\": 0, \"env_id\": \"Hopper-v4\"}\nr,l,t\n";
  for (int e = 0; e < 10; ++e) s += std::to_string(10 + e) + ",256,0\n";
  return s;
}

TEST(OutputDirectory, ExportRefusesAnOutThatHoldsTheStore) {
  TempDir dir;
  fs::create_directories(dir / "proj");
  testing::sweep_one_agent(dir, dir / "proj/results.db");
  const auto r = codelevel("export --store " + dir / "proj/results.db" + " --study tiny --out " +
                           dir / "proj");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("holds the store"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir / "proj/results.db"));
  // Nor through a hard link to it in an earlier export.
  ASSERT_EQ(
      codelevel("export --store " + dir / "proj/results.db" + " --study tiny --out " + dir / "ex")
          .status,
      0);
  fs::create_hard_link(dir / "proj/results.db", dir / "ex/studies/copy.toml");
  const auto linked =
      codelevel("export --store " + dir / "proj/results.db" + " --study tiny --out " + dir / "ex");
  EXPECT_EQ(linked.status, 2) << linked.out;
  EXPECT_NE(linked.out.find("a hard link to the store"), std::string::npos) << linked.out;
  EXPECT_TRUE(fs::exists(dir / "ex/studies/copy.toml"));
}

TEST(OutputDirectory, ExportAndConvertRefuseAnythingButAnEarlierResultsDirectory) {
  TempDir dir;
  testing::sweep_one_agent(dir, dir / "r.db");
  const std::string ex = "export --store " + dir / "r.db" + " --study tiny --out ";
  fs::create_directories(dir / "theirs");
  write_file(dir / "theirs/notes.txt", "mine");
  write_file(dir / "plain", "a file");
  for (const char* out : {"theirs", "plain"}) {
    const auto r = codelevel(ex + dir / out);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_NE(r.out.find("it would be replaced whole"), std::string::npos) << r.out;
    write_file(dir / "m0.csv", monitor());
    const auto c = codelevel(
        "convert --format monitor --algo ppo --env Hopper-v2 --implementation sb3 --steps 2560 "
        "--steps-per-iteration 256 --study t --out " +
        dir / out + " " + dir / "m0.csv");
    EXPECT_EQ(c.status, 2) << c.out;
  }
  EXPECT_EQ(read_file(dir / "theirs/notes.txt"), "mine");
  EXPECT_EQ(read_file(dir / "plain"), "a file");
  // An earlier export, with the reports made from it, is replaced.
  ASSERT_EQ(codelevel(ex + dir / "ex").status, 0);
  fs::create_directories(dir / "ex/report/tiny");
  write_file(dir / "ex/report/tiny/report.md", "old report");
  const auto again = codelevel(ex + dir / "ex");
  EXPECT_EQ(again.status, 0) << again.out;
  EXPECT_FALSE(fs::exists(dir / "ex/report"));
  EXPECT_TRUE(fs::exists(dir / "ex/runs.csv"));
}

TEST(OutputDirectory, PartialAndOldDirectoriesOfOthersAreLeftAlone) {
  TempDir dir;
  testing::sweep_one_agent(dir, dir / "r.db");
  for (const char* d : {"ex.partial", "ex.old"}) {
    fs::create_directories(dir / d);
    write_file(dir / (std::string(d) + "/keep"), d);
  }
  for (int i = 0; i < 2; ++i) {
    const auto r =
        codelevel("export --store " + dir / "r.db" + " --study tiny --out " + dir / "ex");
    ASSERT_EQ(r.status, 0) << r.out;
  }
  EXPECT_EQ(read_file(dir / "ex.partial/keep"), "ex.partial");
  EXPECT_EQ(read_file(dir / "ex.old/keep"), "ex.old");
  // Nothing of this export's own is left beside it.
  EXPECT_EQ(names_starting(dir.path(), "ex").size(), 3u);
}

TEST(OutputDirectory, ATrailingSlashNamesTheDirectory) {
  TempDir dir;
  testing::sweep_one_agent(dir, dir / "r.db");
  write_file(dir / "m0.csv", monitor());
  for (int i = 0; i < 2; ++i) {
    const auto e =
        codelevel("export --store " + dir / "r.db" + " --study tiny --out " + dir / "ex/");
    ASSERT_EQ(e.status, 0) << e.out;
    const auto c = codelevel(
        "convert --format monitor --algo ppo --env Hopper-v2 --implementation sb3 --steps 2560 "
        "--steps-per-iteration 256 --study t --out " +
        dir / "theirs/ " + dir / "m0.csv");
    ASSERT_EQ(c.status, 0) << c.out;
  }
  for (const char* d : {"ex", "theirs"}) {
    EXPECT_TRUE(fs::exists(dir / (std::string(d) + "/runs.csv"))) << d;
    EXPECT_TRUE(names_starting(dir / d, ".").empty()) << d;
    EXPECT_EQ(names_starting(dir.path(), d).size(), 1u) << d;
  }
  const auto root = codelevel("export --store " + dir / "r.db" + " --study tiny --out /");
  EXPECT_EQ(root.status, 2) << root.out;
}

TEST(OutputDirectory, ADiskFullExportLeavesTheEarlierExportAndNothingBesideIt) {
  TempDir dir;
  testing::sweep_one_agent(dir, dir / "r.db");
  const std::string args = "export --store " + dir / "r.db" + " --study tiny --out " + dir / "ex";
  ASSERT_EQ(codelevel(args).status, 0);
  const std::string runs = read_file(dir / "ex/runs.csv");
  // A reader keeps the store's WAL index (32 KiB) in place, so the export can read under the limit.
  const Store reader = Store::open_existing(dir / "r.db", false);
  const auto r = testing::codelevel_with_file_limit(1, args);
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("cannot write '" + dir / "ex.partial-"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("File too large"), std::string::npos) << r.out;
  EXPECT_EQ(read_file(dir / "ex/runs.csv"), runs);
  EXPECT_EQ(names_starting(dir.path(), "ex").size(), 1u);
}

}  // namespace
}  // namespace codelevel::harness
