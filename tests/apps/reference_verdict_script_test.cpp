// The main job's bit-for-bit verdict (scripts/reference-verdict.sh, called by scripts/reproduce.sh
// and bench/degraded/check.sh) on two hand-made stores: YES only when every finished run of the
// study is a reference run and no shared iteration differs; one differing value is NO; otherwise
// the statistical verdict of check-verdict.sh from the report's status.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>

#include "cli_run.h"
#include "common/data_path.h"

namespace {

using codelevel::testing::Result;
using codelevel::testing::run_shell;

// A scratch directory removed at the end of the test.
class ReferenceVerdictScript : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/codelevel-reference-verdict-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Creates store NAME with the tables the script reads and runs SQL in it; returns its path.
  std::string store(const std::string& name, const std::string& sql) {
    const std::string path = dir_ + "/" + name;
    const Result r =
        run_shell("sqlite3 '" + path +
                  "' \"CREATE TABLE study_runs (study TEXT, run_id TEXT);"
                  " CREATE TABLE runs (run_id TEXT PRIMARY KEY, status TEXT);"
                  " CREATE TABLE iterations (run_id TEXT, iteration INTEGER, mean_return REAL,"
                  " episodes INTEGER, env_steps INTEGER); " +
                  sql + "\"");
    EXPECT_EQ(r.status, 0) << r.output;
    return path;
  }

  // The script on stores MINE and REF with report status RC.
  Result verdict(const std::string& mine, const std::string& ref, const std::string& rc) {
    return run_shell("'" + codelevel::data_path("scripts/reference-verdict.sh") + "' '" + mine +
                     "' quick '" + ref + "' " + rc + " ours-v theirs-v");
  }

  std::string dir_;
};

// Two finished runs of study quick, three iterations each; `last` is run b's last mean_return.
std::string two_runs(const std::string& last) {
  return "INSERT INTO study_runs VALUES ('quick','a'),('quick','b');"
         " INSERT INTO runs VALUES ('a','finished'),('b','finished');"
         " INSERT INTO iterations VALUES ('a',0,1.5,2,2048),('a',1,2.5,2,4096),('a',2,3.5,3,6144),"
         "('b',0,1.0,2,2048),('b',1,2.0,2,4096),('b',2," +
         last + ",3,6144);";
}

TEST_F(ReferenceVerdictScript, TheReferencesOwnRunsAreYes) {
  const std::string mine = store("mine.db", two_runs("3.0"));
  const std::string ref = store("ref.db", two_runs("3.0"));
  // The report's status does not matter when every run is the reference's, bit for bit.
  const Result r = verdict(mine, ref, "4");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output,
            "reproduces the suite's reference: YES: all 2 runs are bit-identical to the shipped "
            "reference runs (numerics version ours-v)\n");
}

TEST_F(ReferenceVerdictScript, OneDifferingValueIsNo) {
  const std::string mine = store("mine.db", two_runs("3.0"));
  const std::string ref = store("ref.db", two_runs("3.0000001"));
  const Result r = verdict(mine, ref, "0");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("NO: 1 iterations of the 2 runs shared with the reference differ"),
            std::string::npos)
      << r.output;
}

TEST_F(ReferenceVerdictScript, RunsTheReferenceLacksGoToTheStatisticalVerdict) {
  const std::string mine = store("mine.db", two_runs("3.0"));
  // The reference holds run a only: b is not shared, so the report's status decides.
  const std::string ref = store("ref.db",
                                "INSERT INTO runs VALUES ('a','finished');"
                                " INSERT INTO iterations VALUES ('a',0,1.5,2,2048),"
                                "('a',1,2.5,2,4096),('a',2,3.5,3,6144);");
  const Result inconclusive = verdict(mine, ref, "4");
  EXPECT_EQ(inconclusive.status, 0) << inconclusive.output;
  EXPECT_NE(inconclusive.output.find("reproduces the suite's reference: INCONCLUSIVE"),
            std::string::npos)
      << inconclusive.output;
  const Result no = verdict(mine, ref, "1");
  EXPECT_EQ(no.status, 1) << no.output;
  const Result crash = verdict(mine, ref, "134");
  EXPECT_EQ(crash.status, 134) << crash.output;
  EXPECT_NE(crash.output.find("ERROR: report exited 134"), std::string::npos) << crash.output;
}

TEST_F(ReferenceVerdictScript, AMissingStoreOrAStrangeStudyNameIsAnError) {
  const std::string mine = store("mine.db", two_runs("3.0"));
  const Result missing = verdict(mine, dir_ + "/absent.db", "0");
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("no store '" + dir_ + "/absent.db'"), std::string::npos)
      << missing.output;
  const Result quoted =
      run_shell("'" + codelevel::data_path("scripts/reference-verdict.sh") + "' '" + mine +
                "' \"quick' OR 1=1 --\" '" + mine + "' 0 ours-v theirs-v");
  EXPECT_EQ(quoted.status, 2) << quoted.output;
  EXPECT_NE(quoted.output.find("is not a plain name"), std::string::npos) << quoted.output;
}

}  // namespace
