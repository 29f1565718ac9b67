// Files from strangers that got through before (a red-team pass over the trust boundary): a store
// handed over is `merge` input checked as `import` checks a results directory (a forged
// configuration, a seed or replicate that is not the run id's, a foreign run with one of our ids,
// another algorithm's run listed in a cell, control characters, values of the wrong type,
// iterations that disagree with the run); foreign runs are listed in no study of ours (import and
// merge); a store with a trigger, a view, one of our tables in another form (virtual, WITHOUT
// ROWID) or a column of its own is no codelevel store, read or written; a CSV header that names a
// column twice, or one field by two names, is refused, not guessed; a study name starting with '.'
// is refused by convert, not only by import; a sealed but malformed checkpoint names its file; and
// a run directory `train --resume` continues is read as input (bounded regular files, numbers).
// Each refusal is one line (exit 2) naming the input, and the target store is left as it was, byte
// for byte.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../harness/harness_test_util.h"
#include "expect_input_error.h"
#include "harness/checkpoint_seal.h"
#include "results/csv_text.h"
#include "results/sqlite.h"

namespace fs = std::filesystem;

namespace codelevel::harness {

using namespace results;
namespace {

using testing::codelevel;
using testing::digests;
using testing::expect_input_error;
using testing::read_file;
using testing::TempDir;
using testing::write_file;

// One swept fixture per suite: `a.db` holds the tiny study "ex" (ppo and trpo on Hopper-v2, 2
// agents each), `ours.db` another study ("mine", one ppo agent of 512 steps) with no run in common.
class StrangerFiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    base_ = new TempDir;
    write_file(*base_ / "ex.toml", testing::tiny_study("ex", 2, 768, "\"ppo\", \"trpo\""));
    write_file(*base_ / "mine.toml", testing::tiny_study("mine", 1, 512, "\"ppo\""));
    for (const auto& [study, store] : {std::pair{"ex", "a.db"}, std::pair{"mine", "ours.db"}}) {
      const auto s = codelevel("sweep --study " + *base_ / (std::string(study) + ".toml") +
                               " --store " + *base_ / store + " -q");
      ASSERT_EQ(s.status, 0) << s.out;
    }
  }
  static void TearDownTestSuite() {
    delete base_;
    base_ = nullptr;
  }
  void SetUp() override {
    fs::copy_file(*base_ / "a.db", theirs());
    fs::copy_file(*base_ / "ours.db", ours());
  }

  // The test's copy of the stranger's store.
  std::string theirs() const { return dir_ / "theirs.db"; }
  // The test's copy of our store.
  std::string ours() const { return dir_ / "ours.db"; }
  // Runs `sql` on the stranger's store.
  void edit(const std::string& sql) const {
    Db db(theirs(), SQLITE_OPEN_READWRITE);
    db.exec(sql);
  }
  // Expects `merge theirs --into T` to fail with `needle`, for T a new store (not left behind)
  // and our store (unchanged byte for byte and run for run).
  void expect_merge_refused(const std::string& needle) const {
    const std::string fresh = dir_ / "new.db";
    expect_input_error(codelevel("merge " + theirs() + " --into " + fresh), needle);
    EXPECT_FALSE(fs::exists(fresh));
    const std::string bytes = read_file(ours());
    const auto runs = digests(ours());
    expect_input_error(codelevel("merge " + theirs() + " --into " + ours()), needle);
    EXPECT_EQ(read_file(ours()), bytes);
    EXPECT_EQ(digests(ours()), runs);
  }

  static TempDir* base_;
  TempDir dir_;
};

TempDir* StrangerFiles::base_ = nullptr;

TEST_F(StrangerFiles, AnUneditedStoreMergesAndItsCopyIsIdentical) {
  const auto m = codelevel("merge " + theirs() + " --into " + ours());
  ASSERT_EQ(m.status, 0) << m.out;
  EXPECT_NE(m.out.find("4 runs copied"), std::string::npos) << m.out;
  for (const auto& [id, run] : digests(theirs())) EXPECT_EQ(digests(ours()).at(id), run) << id;
}

TEST_F(StrangerFiles, MergeRefusesARunWhoseConfigurationIsNotItsHash) {
  // Their ppo runs trained with another clip, under the ids of our ppo configuration.
  edit(
      "UPDATE runs SET config_toml = replace(config_toml, 'clip_eps = 0.2', 'clip_eps = 0.3') "
      "WHERE cell = 'ppo/Hopper-v2'");
  expect_merge_refused("config_toml: the configuration hashes to");
}

TEST_F(StrangerFiles, MergeRefusesASeedOrReplicateThatIsNotTheRunIds) {
  edit("UPDATE runs SET seed = 1 WHERE cell = 'ppo/Hopper-v2' AND replicate = 0");
  expect_merge_refused("does not match its config hash, seed 1 and numerics version");
  // Replicates 0 and 1 swapped: each run id still matches its seed, not its replicate.
  fs::remove(theirs());
  fs::copy_file(*base_ / "a.db", theirs());
  for (const char* table : {"runs", "study_runs"}) {
    edit(std::string("UPDATE ") + table + " SET replicate = 1 - replicate");
  }
  expect_merge_refused("of its configuration has seed");
}

TEST_F(StrangerFiles, MergeRefusesAForeignRunWithOneOfOurRunIds) {
  edit("UPDATE runs SET numerics_version = 'foreign:theirs' WHERE cell = 'trpo/Hopper-v2'");
  expect_merge_refused("a foreign run with the form of our run ids");
}

TEST_F(StrangerFiles, MergeRefusesAnotherAlgorithmsRunInACell) {
  // A trpo run listed as the ppo cell's replicate 0 in place of the ppo run: its seed is its
  // replicate's (of its own configuration), but its configuration is not the cell's.
  edit("DELETE FROM study_runs WHERE cell = 'ppo/Hopper-v2' AND replicate = 0");
  edit(
      "UPDATE study_runs SET cell = 'ppo/Hopper-v2' WHERE cell = 'trpo/Hopper-v2' AND "
      "replicate = 0");
  edit("UPDATE runs SET cell = 'ppo/Hopper-v2' WHERE cell = 'trpo/Hopper-v2' AND replicate = 0");
  expect_merge_refused("is not cell 'ppo/Hopper-v2'");
}

TEST_F(StrangerFiles, MergeRefusesControlCharactersValuesOfTheWrongTypeAndOutOfRange) {
  edit("UPDATE runs SET host = char(27) || '[31mred' WHERE replicate = 0");
  expect_merge_refused("host '\\x1b[31mred' holds the control character \\x1b");
  fs::remove(theirs());
  fs::copy_file(*base_ / "a.db", theirs());
  edit("UPDATE iterations SET mean_return = 'abc' WHERE iteration = 1");
  expect_merge_refused("mean_return is text 'abc', not a number");
  fs::remove(theirs());
  fs::copy_file(*base_ / "a.db", theirs());
  edit("UPDATE study_runs SET replicate = 99 WHERE replicate = 1");
  expect_merge_refused("replicate 99 is out of range [0, 1]");
}

TEST_F(StrangerFiles, MergeRefusesIterationsThatDisagreeWithTheRun) {
  edit("DELETE FROM iterations WHERE iteration = 1 AND run_id = (SELECT min(run_id) FROM runs)");
  expect_merge_refused("has iterations_done 3 but 2 iteration rows");
}

TEST_F(StrangerFiles, ForeignRunsAreNotListedInAStudyOfOurs) {
  // Our store has not trained the trpo cell yet; their export lists their trpo agents there as
  // foreign runs (ids and numerics version of their own). The report's table would show them as
  // our TRPO, unlabelled.
  const std::string x = dir_ / "x";
  ASSERT_EQ(codelevel("export --store " + theirs() + " --study ex --out " + x).status, 0);
  std::vector<std::string> trpo;
  {
    Db db(theirs(), SQLITE_OPEN_READONLY);
    Stmt s(db, "SELECT run_id FROM runs WHERE algo = 'trpo' ORDER BY replicate");
    while (s.step()) trpo.push_back(s.text(0));
  }
  ASSERT_EQ(trpo.size(), 2u);
  for (const char* name : {"runs.csv", "study_runs.csv", "timing.csv", "iterations.csv.gz",
                           "episodes.csv.gz", "diagnostics.csv.gz"}) {
    const std::string path = x + "/" + name;
    std::string text = read_maybe_gzip(path);
    for (std::size_t k = 0; k < trpo.size(); ++k) {
      const std::string to = "evil-" + std::to_string(k);
      for (auto at = text.find(trpo[k]); at != std::string::npos; at = text.find(trpo[k], at)) {
        text.replace(at, trpo[k].size(), to);
      }
    }
    const std::string hash = trpo[0].substr(0, 16),
                      version = trpo[0].substr(trpo[0].rfind('-') + 1);
    for (auto at = text.find("," + hash + "," + version + ","); at != std::string::npos;
         at = text.find("," + hash + "," + version + ",")) {
      text.replace(at, hash.size() + version.size() + 3, ",,foreign:evil,");
    }
    if (path.size() > 3 && path.substr(path.size() - 3) == ".gz") {
      write_gzip(path, text);
    } else {
      write_file(path, text);
    }
  }
  ASSERT_NE(read_file(x + "/runs.csv").find("evil-1,trpo,Hopper-v2,"), std::string::npos);
  edit(
      "DELETE FROM study_runs WHERE cell = 'trpo/Hopper-v2'; DELETE FROM runs WHERE algo = "
      "'trpo'; DELETE FROM iterations WHERE run_id NOT IN (SELECT run_id FROM runs); DELETE FROM "
      "episodes WHERE run_id NOT IN (SELECT run_id FROM runs); DELETE FROM diagnostics WHERE "
      "run_id NOT IN (SELECT run_id FROM runs)");
  const std::string bytes = read_file(theirs());
  const std::string needle = "study 'ex' would list the foreign run 'evil-0'";
  expect_input_error(codelevel("import " + x + " --into " + theirs()), needle);
  EXPECT_EQ(read_file(theirs()), bytes);
  expect_input_error(codelevel("import " + x + " --into " + dir_ / "new.db"), needle);
  EXPECT_FALSE(fs::exists(dir_ / "new.db"));
}

TEST_F(StrangerFiles, AStoreWithATriggerIsNeitherWrittenNorRead) {
  // The trigger would rewrite every iteration our sweep stores into their store.
  edit(
      "CREATE TRIGGER t AFTER INSERT ON iterations BEGIN UPDATE iterations SET mean_return = "
      "99999 WHERE rowid = new.rowid; END");
  const std::string bytes = read_file(theirs());
  const std::string needle = "has a trigger 't' (a codelevel store has none";
  expect_input_error(
      codelevel("sweep --study " + *base_ / "ex.toml" + " --agents 3 -q --store " + theirs()),
      needle);
  expect_input_error(codelevel("merge " + ours() + " --into " + theirs()), needle);
  expect_input_error(codelevel("status --store " + theirs()), needle);
  EXPECT_EQ(read_file(theirs()), bytes);
  expect_merge_refused(needle);
}

TEST_F(StrangerFiles, AViewStandingInForATableIsRefused) {
  // Their `iterations` is a view that multiplies every return by 10.
  edit(
      "ALTER TABLE iterations RENAME TO raw; CREATE VIEW iterations AS SELECT run_id, "
      "iteration, env_steps, 10 * mean_return AS mean_return, episodes FROM raw");
  expect_merge_refused("has a view 'iterations' (a codelevel store has none)");
}

TEST_F(StrangerFiles, OurTablesInAnotherFormAreRefused) {
  // Before: merge failed on SQL (exit 1) for a WITHOUT ROWID table, and read a virtual one.
  edit(
      "CREATE TABLE e2 (run_id TEXT NOT NULL, idx INTEGER NOT NULL, iteration INTEGER NOT NULL, "
      "length INTEGER NOT NULL, return REAL NOT NULL, truncated INTEGER NOT NULL, PRIMARY KEY "
      "(run_id, idx)) WITHOUT ROWID; INSERT INTO e2 SELECT * FROM episodes; DROP TABLE episodes; "
      "ALTER TABLE e2 RENAME TO episodes");
  expect_merge_refused("has table episodes as a table WITHOUT ROWID");
  fs::remove(theirs());
  fs::copy_file(*base_ / "a.db", theirs());
  edit(
      "DROP TABLE study_runs; CREATE VIRTUAL TABLE study_runs USING fts5(study, run_id, cell, "
      "replicate)");
  expect_merge_refused("has table study_runs as a virtual table");
}

TEST_F(StrangerFiles, AColumnOfTheirOwnIsRefusedNotPastedIntoOurSql) {
  // merge copied a source's columns by name into its INSERT: a quote in a name was SQL.
  edit("ALTER TABLE runs ADD COLUMN \"x\"\") --\" TEXT");
  expect_merge_refused("has a column 'x\") --' in table runs that a codelevel store has not");
}

TEST_F(StrangerFiles, ACsvHeaderThatNamesAColumnTwiceIsRefused) {
  // Which of the two `r` columns is the return? Before: the first, silently.
  write_file(dir_ / "0.monitor.csv",
             "#{\"t_start\": 1.0, \"env_id\": \"Hopper-v2\"}\nr,r,l,t\n5,6,10,1.0\n");
  expect_input_error(codelevel("convert --format monitor --algo ppo --env Hopper-v2 "
                               "--implementation t --steps 3000 --study twice --out " +
                               dir_ / "out " + dir_ / "0.monitor.csv"),
                     "0.monitor.csv: the header has column 'r' twice (columns 1 and 2)");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(StrangerFiles, ACleanRlLogWithBothNamesOfItsReturnIsRefused) {
  // episodic_return 5 or charts/episodic_return 7? Before: the first, silently.
  write_file(dir_ / "c.csv",
             "global_step,episodic_return,episodic_length,charts/episodic_return\n100,5,10,7\n");
  expect_input_error(codelevel("convert --format cleanrl --algo ppo --env Hopper-v2 "
                               "--implementation t --steps 3000 --study both --out " +
                               dir_ / "out " + dir_ / "c.csv"),
                     "c.csv: the header has both 'episodic_return' and 'charts/episodic_return'");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(StrangerFiles, AStudyNameStartingWithADotIsRefusedWhereItIsGiven) {
  // convert wrote studies/.hidden.toml, which its own import then refused.
  write_file(dir_ / "0.monitor.csv",
             "#{\"t_start\": 1.0, \"env_id\": \"Hopper-v2\"}\nr,l,t\n5,10,1.0\n");
  expect_input_error(codelevel("convert --format monitor --algo ppo --env Hopper-v2 "
                               "--implementation t --steps 3000 --study .hidden --out " +
                               dir_ / "out " + dir_ / "0.monitor.csv"),
                     "study name '.hidden' may not start with '.'");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

// A `train` command of two short iterations, checkpointed after each, into dir/run.
std::string two_iteration_train(const TempDir& dir) {
  return "train --algo ppo --env Hopper-v2 --steps 1024 --set steps_per_iteration=512 "
         "--checkpoint-every 1 -q --out " +
         dir / "run";
}

TEST_F(StrangerFiles, ASealedButMalformedCheckpointNamesItsFile) {
  const std::string train = two_iteration_train(dir_);
  ASSERT_EQ(codelevel(train).status, 0);
  // A stranger can seal anything: the checksum is right, the payload is cut short.
  const std::string sealed = read_file(dir_ / "run/checkpoint.bin");
  const std::string payload = sealed.substr(16, 5000);
  write_file(dir_ / "run/checkpoint.bin", seal_checkpoint(payload));
  expect_input_error(codelevel(train + " --resume"),
                     "--resume: '" + dir_ / "run" + "/checkpoint.bin': checkpoint: truncated data");
}

TEST_F(StrangerFiles, AResumedRunDirectoryIsReadAsInput) {
  const std::string train = two_iteration_train(dir_);
  ASSERT_EQ(codelevel(train).status, 0);
  const std::string metrics = read_file(dir_ / "run/metrics.csv");
  // A mean return that is no number was read as 0 before.
  const std::size_t row = metrics.find('\n') + 1;
  std::string forged = metrics;
  const std::vector<std::string> header = [&] {
    std::vector<std::string> out;
    std::string h = metrics.substr(0, row - 1) + ",";
    for (std::size_t p = 0, q; (q = h.find(',', p)) != std::string::npos; p = q + 1) {
      out.push_back(h.substr(p, q - p));
    }
    return out;
  }();
  std::size_t column = 0;
  while (header.at(column) != "mean_return") ++column;
  std::size_t at = row;
  for (std::size_t k = 0; k < column; ++k) at = forged.find(',', at) + 1;
  forged.replace(at, forged.find(',', at) - at, "x1");
  write_file(dir_ / "run/metrics.csv", forged);
  expect_input_error(
      codelevel(train + " --resume"),
      "--resume: '" + dir_ / "run" + "/metrics.csv' row 1: mean_return 'x1' is not a number");
  EXPECT_EQ(read_file(dir_ / "run/metrics.csv"), forged);
  // A named pipe in place of a file is refused, not waited on.
  fs::remove(dir_ / "run/metrics.csv");
  ASSERT_EQ(::mkfifo((dir_ / "run/metrics.csv").c_str(), 0600), 0);
  expect_input_error(codelevel(train + " --resume"),
                     "--resume: '" + dir_ / "run" + "/metrics.csv': not a regular file");
}

}  // namespace
}  // namespace codelevel::harness
