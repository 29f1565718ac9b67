// `codelevel import` treats a results directory as input from a stranger: each test starts from a
// real export of a tiny swept study, makes it hostile in one way (a name that leaves its
// directory, a configuration that is not what its name says, swapped cell labels, runs of another
// numerics version, a forged foreign run, duplicate or out-of-range rows, control characters, a
// difference outside the iterations) and expects a one-line InputError (exit 2) naming the file,
// with nothing written: no store left behind, an existing store unchanged.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "../harness/harness_test_util.h"
#include "common/data_path.h"
#include "common/rng.h"
#include "expect_input_error.h"
#include "results/csv_text.h"

namespace fs = std::filesystem;

namespace codelevel::harness {

using namespace results;
namespace {

using testing::codelevel;
using testing::expect_input_error;
using testing::read_file;
using testing::TempDir;
using testing::write_file;

// The path of table `name` ("episodes.csv") in results directory `dir`: the .gz file if present.
std::string table_file(const std::string& dir, const std::string& name) {
  return fs::exists(dir + "/" + name + ".gz") ? dir + "/" + name + ".gz" : dir + "/" + name;
}

// Writes `text` to a table file, gzip-compressed if its name ends in .gz.
void write_table_file(const std::string& path, const std::string& text) {
  if (path.size() > 3 && path.substr(path.size() - 3) == ".gz") {
    write_gzip(path, text);
  } else {
    write_file(path, text);
  }
}

// Rewrites table `name` of `dir` through `edit`, which receives its records as parsed.
void edit_table(const std::string& dir, const std::string& name,
                const std::function<void(CsvTable&)>& edit) {
  const std::string path = table_file(dir, name);
  CsvTable t = parse_csv(read_maybe_gzip(path), path);
  edit(t);
  std::string text = csv_record(t.header);
  for (const auto& r : t.records) text += csv_record(r);
  write_table_file(path, text);
}

// Sets column `column` of every record of table `name` whose `key` column is `value`.
void set_field(const std::string& dir, const std::string& name, const std::string& key,
               const std::string& value, const std::string& column, const std::string& to) {
  edit_table(dir, name, [&](CsvTable& t) {
    for (auto& r : t.records) {
      if (r[t.column(key)] == value) r[t.column(column)] = to;
    }
  });
}

// Replaces `from` by `to` in the text of every table of `dir`.
void replace_in_tables(const std::string& dir, const std::string& from, const std::string& to) {
  for (const char* name : {"runs.csv", "study_runs.csv", "iterations.csv", "episodes.csv",
                           "diagnostics.csv", "timing.csv"}) {
    const std::string path = table_file(dir, name);
    if (!fs::exists(path)) continue;
    std::string text = read_maybe_gzip(path);
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
      text.replace(at, from.size(), to);
    }
    write_table_file(path, text);
  }
}

// Field `column` of record `row` of table `name`.
std::string field(const std::string& dir, const std::string& name, std::size_t row,
                  const std::string& column) {
  const std::string path = table_file(dir, name);
  const CsvTable t = parse_csv(read_maybe_gzip(path), path);
  return t.records.at(row)[t.column(column)];
}

// One fixture export per suite: the tiny study "ex" (ppo and trpo on Hopper-v2, 2 agents each,
// 3 iterations, diagnostics) swept and exported once; each test edits its own copy.
class ImportTrust : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    base_ = new TempDir;
    write_file(*base_ / "ex.toml", testing::tiny_study("ex", 2, 768, "\"ppo\", \"trpo\""));
    const auto s = codelevel("sweep --study " + *base_ / "ex.toml" + " --store " + *base_ / "a.db" +
                             " --jobs 2 -q");
    ASSERT_EQ(s.status, 0) << s.out;
    const auto e =
        codelevel("export --store " + *base_ / "a.db" + " --study ex --out " + *base_ / "clean");
    ASSERT_EQ(e.status, 0) << e.out;
  }
  static void TearDownTestSuite() {
    delete base_;
    base_ = nullptr;
  }
  void SetUp() override {
    fs::copy(*base_ / "clean", x(), fs::copy_options::recursive);
    version_ = field(x(), "runs.csv", 0, "numerics_version");
  }

  // The test's copy of the export.
  std::string x() const { return dir_ / "x"; }
  // A store of the pristine export (the same results as the swept store).
  std::string pristine_store() const {
    const std::string store = dir_ / "have.db";
    if (!fs::exists(store)) {
      const auto r = codelevel("import " + *base_ / "clean" + " --into " + store);
      EXPECT_EQ(r.status, 0) << r.out;
    }
    return store;
  }
  // Imports the test's copy into `store`.
  testing::ProcResult import_into(const std::string& store) const {
    return codelevel("import '" + x() + "' --into '" + store + "'");
  }
  // Expects the import of the test's copy into a new store to fail with `needle`, leaving no
  // store behind.
  void expect_refused(const std::string& needle) const {
    const std::string store = dir_ / "new.db";
    expect_input_error(import_into(store), needle);
    EXPECT_FALSE(fs::exists(store));
  }
  // Expects the import of the test's copy into the pristine store to fail with `needle`, leaving
  // the store as it was.
  void expect_refused_by_store(const std::string& needle) const {
    const std::string store = pristine_store();
    const auto before = testing::digests(store);
    expect_input_error(import_into(store), needle);
    EXPECT_EQ(testing::digests(store), before);
  }

  static TempDir* base_;
  TempDir dir_;
  std::string version_;  // the numerics version of the fixture's runs
};

TempDir* ImportTrust::base_ = nullptr;

// A run id of the fixture for (cell, replicate) as study_runs.csv lists it.
std::string run_of(const std::string& dir, const std::string& cell, int replicate) {
  const std::string path = table_file(dir, "study_runs.csv");
  const CsvTable t = parse_csv(read_maybe_gzip(path), path);
  for (const auto& r : t.records) {
    if (r[t.column("cell")] == cell && r[t.column("replicate")] == std::to_string(replicate)) {
      return r[t.column("run_id")];
    }
  }
  return "";
}

// Item 1: names that become paths stay inside their directory.

TEST_F(ImportTrust, ConfigHashThatLeavesTheDirectoryIsRefused) {
  const std::string id = run_of(x(), "ppo/Hopper-v2", 0);
  const std::string hash = id.substr(0, 16);
  // The victim: a file two levels above configs/, i.e. next to the results directory.
  fs::create_directories(dir_ / "victim");
  fs::copy_file(x() + "/configs/" + hash + ".toml", dir_ / "victim/owned.toml");
  const std::string bad = "../../victim/owned";
  replace_in_tables(x(), id, bad + id.substr(16));
  set_field(x(), "runs.csv", "run_id", bad + id.substr(16), "config_hash", bad);
  expect_refused("is not a config hash");
  // An absolute path as the hash.
  fs::remove_all(x());
  fs::copy(*base_ / "clean", x(), fs::copy_options::recursive);
  const std::string abs = (dir_ / "victim/owned");
  replace_in_tables(x(), id, abs + id.substr(16));
  set_field(x(), "runs.csv", "run_id", abs + id.substr(16), "config_hash", abs);
  expect_refused("is not a config hash");
}

TEST_F(ImportTrust, SymlinkLeadingOutsideTheDirectoryIsRefused) {
  const std::string id = run_of(x(), "ppo/Hopper-v2", 0);
  const std::string cfg = x() + "/configs/" + id.substr(0, 16) + ".toml";
  fs::copy_file(cfg, dir_ / "outside.toml");
  fs::remove(cfg);
  fs::create_symlink(dir_ / "outside.toml", cfg);
  expect_refused("leads outside");
  // A link inside the directory is fine.
  fs::remove(cfg);
  fs::copy_file(dir_ / "outside.toml", x() + "/configs/copy.toml.inside");
  fs::create_symlink(x() + "/configs/copy.toml.inside", cfg);
  EXPECT_EQ(import_into(dir_ / "ok.db").status, 0);
  // A table that is a link outside.
  fs::rename(x() + "/runs.csv", dir_ / "runs.csv");
  fs::create_symlink(dir_ / "runs.csv", x() + "/runs.csv");
  expect_refused("leads outside");
}

TEST_F(ImportTrust, StudyNameThatIsNoNameIsRefused) {
  // A hidden name passes the study check's characters but is no study name of ours.
  std::string def = read_file(x() + "/studies/ex.toml");
  def.replace(def.find("name = \"ex\""), 11, "name = \".ex\"");
  fs::remove(x() + "/studies/ex.toml");
  write_file(x() + "/studies/.ex.toml", def);
  replace_in_tables(x(), "\nex,", "\n.ex,");
  expect_refused("study name '.ex'");
}

// Item 2: a configuration must be what its name says.

TEST_F(ImportTrust, ConfigurationThatDoesNotHashToItsNameIsRefused) {
  const std::string hash = run_of(x(), "ppo/Hopper-v2", 0).substr(0, 16);
  const std::string cfg = x() + "/configs/" + hash + ".toml";
  std::string text = read_file(cfg);
  text.replace(text.find("gamma = 0.99"), 12, "gamma = 0.98");
  write_file(cfg, text);
  expect_refused("configs/" + hash + ".toml: the configuration hashes to");
}

TEST_F(ImportTrust, ConfigurationThatIsNotTomlIsRefused) {
  const std::string id = run_of(x(), "ppo/Hopper-v2", 0);
  const std::string text = "algo = [\n";
  char hash[20];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(fnv1a64(text)));
  write_file(x() + "/configs/" + hash + ".toml", text);
  const std::string forged = hash + id.substr(16);
  replace_in_tables(x(), id, forged);
  set_field(x(), "runs.csv", "run_id", forged, "config_hash", hash);
  expect_refused(std::string(hash) + ".toml:");
  expect_refused("malformed TOML");
}

TEST_F(ImportTrust, ConfigurationOfAnotherAlgorithmIsRefused) {
  const std::string id = run_of(x(), "ppo/Hopper-v2", 0);
  set_field(x(), "runs.csv", "run_id", id, "algo", "trpo");
  expect_refused("is 'trpo' on 'Hopper-v2', its configuration");
}

// Item 3: the cell and replicate of our runs follow from the study and the configuration.

TEST_F(ImportTrust, SwappedCellLabelsAreRefused) {
  edit_table(x(), "study_runs.csv", [](CsvTable& t) {
    for (auto& r : t.records) {
      std::string& cell = r[t.column("cell")];
      cell = cell == "ppo/Hopper-v2" ? "trpo/Hopper-v2" : "ppo/Hopper-v2";
    }
  });
  expect_refused("is not cell 'trpo/Hopper-v2' of study 'ex': its configuration has algo 'ppo'");
}

TEST_F(ImportTrust, UnknownCellIsRefused) {
  const std::string id = run_of(x(), "ppo/Hopper-v2", 1);
  set_field(x(), "study_runs.csv", "run_id", id, "cell", "ppo/Walker2d-v2");
  expect_refused("study_runs.csv:3: cell 'ppo/Walker2d-v2' is not a cell of study 'ex'");
}

TEST_F(ImportTrust, SwappedReplicatesAreRefusedBySeed) {
  const std::string r0 = run_of(x(), "ppo/Hopper-v2", 0), r1 = run_of(x(), "ppo/Hopper-v2", 1);
  set_field(x(), "study_runs.csv", "run_id", r0, "replicate", "1");
  set_field(x(), "study_runs.csv", "run_id", r1, "replicate", "0");
  expect_refused("replicate 1 of its configuration has seed");
}

TEST_F(ImportTrust, DuplicateMembershipRowIsRefused) {
  const std::string text = read_file(x() + "/study_runs.csv");
  const auto line2 = text.find('\n') + 1;
  write_file(x() + "/study_runs.csv",
             text + text.substr(line2, text.find('\n', line2) + 1 - line2));
  expect_refused("study_runs.csv:6: run '");
}

// Item 4: a cell holds runs of one numerics version.

// Turns the test's copy into the same runs under numerics version `other`.
void as_version(const std::string& dir, const std::string& version, const std::string& other) {
  replace_in_tables(dir, "-" + version, "-" + other);
  replace_in_tables(dir, "," + version + ",", "," + other + ",");
}

TEST_F(ImportTrust, RunsOfAnotherNumericsVersionAreNotPooledIntoACell) {
  as_version(x(), version_, "0123456789ab+float32");
  ASSERT_EQ(import_into(dir_ / "other.db").status, 0);  // alone, they import
  expect_refused_by_store("study 'ex', cell 'ppo/Hopper-v2' would hold runs of numerics version '" +
                          version_ + "'");
  // merge refuses it too.
  const std::string store = pristine_store();
  const auto before = testing::digests(store);
  const auto m = codelevel("merge " + dir_ / "other.db" + " --into " + store);
  expect_input_error(m, "merge: study 'ex', cell 'ppo/Hopper-v2' would hold runs of numerics");
  EXPECT_NE(m.out.find("0123456789ab+float32"), std::string::npos) << m.out;
  EXPECT_EQ(testing::digests(store), before);
}

// Item 5: a foreign run never takes the form of one of our run ids.

TEST_F(ImportTrust, ForeignRunWithOneOfOurRunIdsIsRefused) {
  const std::string id = run_of(x(), "ppo/Hopper-v2", 0);
  set_field(x(), "runs.csv", "run_id", id, "numerics_version", "foreign:forged");
  set_field(x(), "runs.csv", "run_id", id, "config_hash", "");
  expect_refused("foreign run '" + id + "' has the form of our run ids");
  // Any id of that shape, not only one of this study's.
  replace_in_tables(x(), id, "0123456789abcdef-5-anything");
  expect_refused("has the form of our run ids");
}

TEST_F(ImportTrust, ForeignRunsOfOneReplicateAreRefused) {
  fs::remove_all(x());
  fs::copy(data_path("reference/results/examples/foreign-example"), x(),
           fs::copy_options::recursive);
  set_field(x(), "study_runs.csv", "run_id", "my-ppo-seed2", "replicate", "0");
  expect_refused(
      "study 'foreign-example', cell 'ppo/Hopper-v2', replicate 0 is run 'my-ppo-seed1'");
}

// Item 6: duplicate rows and nan are input, not SQL errors.

TEST_F(ImportTrust, DuplicateEpisodeIsAnInputErrorNamingTheLine) {
  const std::string path = x() + "/episodes.csv.gz";
  const std::string text = read_maybe_gzip(path);
  const auto line2 = text.find('\n') + 1;
  write_gzip(path, text + text.substr(line2, text.find('\n', line2) + 1 - line2));
  const auto lines = std::count(text.begin(), text.end(), '\n');
  expect_refused("episodes.csv.gz:" + std::to_string(lines + 1) + ": run '");
  expect_refused("is listed twice (also line 2)");
}

TEST_F(ImportTrust, DuplicateDiagnosticIsAnInputErrorNamingTheLine) {
  const std::string path = x() + "/diagnostics.csv.gz";
  const std::string text = read_maybe_gzip(path);
  const auto line2 = text.find('\n') + 1;
  write_gzip(path, text + text.substr(line2, text.find('\n', line2) + 1 - line2));
  expect_refused("diagnostics of iteration 0 (also line 2)");
}

TEST_F(ImportTrust, NanWhereTheFormatAllowsItImportsAndReimportsAsIdentical) {
  const std::string id = run_of(x(), "ppo/Hopper-v2", 0);
  edit_table(x(), "iterations.csv", [&](CsvTable& t) {
    for (auto& r : t.records) {
      if (r[t.column("run_id")] == id && r[t.column("iteration")] == "1") {
        r[t.column("mean_return")] = "nan";
      }
    }
  });
  edit_table(x(), "episodes.csv", [&](CsvTable& t) { t.records[0][t.column("return")] = "nan"; });
  edit_table(x(), "diagnostics.csv",
             [&](CsvTable& t) { t.records[0][t.column("max_ratio")] = "-nan"; });
  const auto r = import_into(dir_ / "n.db");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto again = import_into(dir_ / "n.db");
  EXPECT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("4 identical runs untouched"), std::string::npos) << again.out;
  // The report reads the stored nan as a non-finite value of that run.
  write_file(dir_ / "ex.toml", read_file(x() + "/studies/ex.toml"));
  const auto rep = codelevel("report --store " + dir_ / "n.db" + " --study " + dir_ / "ex.toml" +
                             " --format md");
  EXPECT_EQ(rep.status, 0) << rep.out;
  EXPECT_NE(rep.out.find("NaN"), std::string::npos) << rep.out;
}

// Item 7: values out of range, ambiguous files, text that is not plain.

TEST_F(ImportTrust, ValuesOutOfRangeAreRefused) {
  const std::string id = run_of(x(), "ppo/Hopper-v2", 0);
  struct Case {
    std::string table, column, value, needle;
  };
  const Case cases[] = {
      {"episodes.csv", "length", "-1", "length -1 is out of range"},
      {"episodes.csv", "truncated", "2", "truncated 2 is out of range [0, 1]"},
      {"episodes.csv", "iteration", "3", "iteration 3 is out of range [0, 2]"},
      {"episodes.csv", "idx", "-4", "idx -4 is out of range"},
      {"iterations.csv", "episodes", "-2", "episodes -2 is out of range"},
      {"iterations.csv", "env_steps", "-256", "env_steps -256 is out of range"},
      {"diagnostics.csv", "iteration", "-1", "iteration -1 is out of range"},
      {"study_runs.csv", "replicate", "4294967296", "replicate 4294967296 is out of range [0, 1]"},
      {"timing.csv", "seconds", "-1", "seconds '-1' is not a time in seconds"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.table + "." + c.column);
    fs::remove_all(x());
    fs::copy(*base_ / "clean", x(), fs::copy_options::recursive);
    edit_table(x(), c.table, [&](CsvTable& t) {
      for (auto& r : t.records) {
        if (r[t.column("run_id")] == id) {
          r[t.column(c.column)] = c.value;
          break;
        }
      }
    });
    expect_refused(c.needle);
  }
}

TEST_F(ImportTrust, TableAsBothGzipAndPlainIsAmbiguous) {
  write_file(x() + "/episodes.csv", "run_id,idx,iteration,length,return,truncated\n");
  expect_refused("episodes.csv.gz' and '");
}

TEST_F(ImportTrust, ControlCharactersAndNonUtf8AreRefusedAndNeverEchoedRaw) {
  const std::string id = run_of(x(), "ppo/Hopper-v2", 0);
  set_field(x(), "timing.csv", "run_id", id, "host", "evil\x1b]0;owned\x07\nhost");
  auto r = import_into(dir_ / "c.db");
  expect_input_error(r, "host 'evil\\x1b]0;owned\\x07\\nhost' holds the control");
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos);
  fs::remove_all(x());
  fs::copy(*base_ / "clean", x(), fs::copy_options::recursive);
  set_field(x(), "runs.csv", "run_id", id, "code_version", "caf\xe9");
  expect_refused("code_version 'caf\\xe9' is not UTF-8 at byte 3");
  // A failed run's reason.
  fs::remove_all(x());
  fs::copy(*base_ / "clean", x(), fs::copy_options::recursive);
  set_field(x(), "runs.csv", "run_id", id, "status", "failed");
  set_field(x(), "runs.csv", "run_id", id, "failure_reason", std::string("nul\0here", 8));
  expect_refused("failure_reason 'nul\\x00here' holds the control character \\x00");
  // A study's description (a TOML escape).
  fs::remove_all(x());
  fs::copy(*base_ / "clean", x(), fs::copy_options::recursive);
  std::string def = read_file(x() + "/studies/ex.toml");
  def.replace(def.find("tiny test study"), 15, "tiny \\u001b[2J study");
  write_file(x() + "/studies/ex.toml", def);
  r = import_into(dir_ / "d.db");
  expect_input_error(r, "the value of 'description' 'tiny \\x1b[2J study' holds the control");
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos);
  // A study file whose name holds one, and a study name the study check quotes.
  fs::remove_all(x());
  fs::copy(*base_ / "clean", x(), fs::copy_options::recursive);
  fs::rename(x() + "/studies/ex.toml", x() + "/studies/e\x1bx.toml");
  r = import_into(dir_ / "d.db");
  expect_input_error(r, "the file name '");
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos);
  fs::rename(x() + "/studies/e\x1bx.toml", x() + "/studies/ex.toml");
  def = read_file(x() + "/studies/ex.toml");
  def.replace(def.find("name = \"ex\""), 11, "name = \"e\\u001bx\"");
  write_file(x() + "/studies/ex.toml", def);
  r = import_into(dir_ / "d.db");
  expect_input_error(r, "e\\x1bx");
  EXPECT_EQ(r.out.find('\x1b'), std::string::npos);
  // A line feed in a description is text a sweep accepts (the report shows it), so it imports.
  def = read_file(*base_ / "clean/studies/ex.toml");
  def.replace(def.find("tiny test study"), 15, "two\\nlines");
  write_file(x() + "/studies/ex.toml", def);
  r = import_into(dir_ / "e.db");
  EXPECT_EQ(r.status, 0) << r.out;
}

// Item 8: identical means every table equal.

TEST_F(ImportTrust, EpisodeOrDiagnosticDifferenceIsAConflict) {
  const std::string id = run_of(x(), "trpo/Hopper-v2", 0);
  edit_table(x(), "episodes.csv", [&](CsvTable& t) {
    for (auto& r : t.records) {
      if (r[t.column("run_id")] == id) {
        double v = 0;
        ASSERT_TRUE(parse_exact_number(r[t.column("return")], v));
        r[t.column("return")] = exact_number(std::nextafter(v, 1e300));
        break;
      }
    }
  });
  expect_refused_by_store("conflicts with its finished copy");
  expect_refused_by_store("episode 0: return stored");
  fs::remove_all(x());
  fs::copy(*base_ / "clean", x(), fs::copy_options::recursive);
  edit_table(x(), "diagnostics.csv", [&](CsvTable& t) {
    for (auto& r : t.records) {
      if (r[t.column("run_id")] == id) {
        r[t.column("mean_kl")] = "0.5";
        break;
      }
    }
  });
  expect_refused_by_store("diagnostics (iteration 0, heldout) mean_kl stored");
  // A dropped diagnostic row differs too.
  fs::remove_all(x());
  fs::copy(*base_ / "clean", x(), fs::copy_options::recursive);
  edit_table(x(), "diagnostics.csv", [&](CsvTable& t) { t.records.erase(t.records.begin()); });
  expect_refused_by_store("diagnostics (iteration 0, heldout) not imported");
  // And the original store finds the pristine export identical.
  fs::remove_all(x());
  fs::copy(*base_ / "clean", x(), fs::copy_options::recursive);
  const auto ok = import_into(*base_ / "a.db");
  EXPECT_NE(ok.out.find("4 identical runs untouched"), std::string::npos) << ok.out;
}

}  // namespace
}  // namespace codelevel::harness
