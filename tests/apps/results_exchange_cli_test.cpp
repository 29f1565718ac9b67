// Results as text through the command: export -> import -> report equals the original report
// (every format), a second import leaves identical runs untouched, a conflicting duplicate or a
// malformed file is refused with nothing written, and the shipped example of foreign runs imports
// and reports as foreign (exact numbers and CSV fields: tests/results/results_exchange_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "../harness/harness_test_util.h"
#include "common/data_path.h"
#include "results/csv_text.h"
#include "results/results_export.h"
#include "results/store.h"

namespace fs = std::filesystem;

namespace codelevel::harness {

using namespace results;
namespace {

using testing::codelevel;
using testing::read_file;
using testing::TempDir;
using testing::write_file;

// Runs the codelevel binary inside `cwd`.
testing::ProcResult codelevel_in(const std::string& cwd, const std::string& args) {
  return testing::run_shell("cd '" + cwd + "' && '" + CODELEVEL_BINARY + "' " + args);
}

// Sweeps a tiny two-algorithm study (with diagnostics) into DIR/a/results.db.
void sweep_tiny(const TempDir& dir) {
  write_file(dir / "ex.toml", testing::tiny_study("ex", 2, 768, "\"ppo\", \"trpo\""));
  fs::create_directories(dir / "a");
  const auto r = codelevel("sweep --study " + dir / "ex.toml" + " --store " + dir / "a/results.db" +
                           " --jobs 2 -q");
  ASSERT_EQ(r.status, 0) << r.out;
}

// The report of DIR/<sub>/results.db in every format, run from inside DIR/<sub>.
std::map<std::string, std::string> report(const TempDir& dir, const std::string& sub) {
  const auto r = codelevel_in(dir / sub, "report --store results.db --study " + dir / "ex.toml" +
                                             " --format md,csv,html --out out");
  EXPECT_EQ(r.status, 0) << r.out;
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir / (sub + "/out"))) {
    if (e.is_regular_file()) {
      files[fs::relative(e.path(), dir / (sub + "/out")).string()] = read_file(e.path().string());
    }
  }
  return files;
}

TEST(ResultsExchange, ExportImportReportEqualsTheOriginalReport) {
  TempDir dir;
  sweep_tiny(dir);
  const auto ex =
      codelevel("export --store " + dir / "a/results.db" + " --study ex --out " + dir / "exported");
  ASSERT_EQ(ex.status, 0) << ex.out;
  EXPECT_NE(ex.out.find("4 runs"), std::string::npos) << ex.out;
  fs::create_directories(dir / "b");
  const auto im = codelevel("import " + dir / "exported" + " --into " + dir / "b/results.db");
  ASSERT_EQ(im.status, 0) << im.out;
  EXPECT_NE(im.out.find("4 runs added"), std::string::npos) << im.out;
  const auto a = report(dir, "a");
  const auto b = report(dir, "b");
  ASSERT_GE(a.size(), 3u);
  EXPECT_EQ(a, b);
  // A second import changes nothing.
  const auto before = testing::digests(dir / "b/results.db");
  const auto again = codelevel("import " + dir / "exported" + " --into " + dir / "b/results.db");
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("4 identical runs untouched"), std::string::npos) << again.out;
  EXPECT_EQ(testing::digests(dir / "b/results.db"), before);
  // Importing into the original store finds every run identical too.
  const auto into_a = codelevel("import " + dir / "exported" + " --into " + dir / "a/results.db");
  EXPECT_NE(into_a.out.find("4 identical runs untouched"), std::string::npos) << into_a.out;
}

TEST(ResultsExchange, ConflictingDuplicateIsRefusedAndNothingIsWritten) {
  TempDir dir;
  sweep_tiny(dir);
  ASSERT_EQ(
      codelevel("export --store " + dir / "a/results.db" + " --study ex --out " + dir / "exported")
          .status,
      0);
  // One value of one iteration changed by an ulp-sized amount.
  std::string it = read_maybe_gzip(dir / "exported/iterations.csv.gz");
  const auto line = it.find('\n') + 1;
  const auto c1 = it.find(',', it.find(',', it.find(',', line) + 1) + 1);
  const auto c2 = it.find(',', c1 + 1);
  double v = 0;
  ASSERT_TRUE(parse_exact_number(it.substr(c1 + 1, c2 - c1 - 1), v));
  it.replace(c1 + 1, c2 - c1 - 1, exact_number(std::nextafter(v, 1e300)));
  write_gzip(dir / "exported/iterations.csv.gz", it);
  const auto before = testing::digests(dir / "a/results.db");
  const auto r = codelevel("import " + dir / "exported" + " --into " + dir / "a/results.db");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("conflicts"), std::string::npos) << r.out;
  EXPECT_EQ(testing::digests(dir / "a/results.db"), before);
  // Into a new store the same files import (there is nothing to conflict with).
  EXPECT_EQ(codelevel("import " + dir / "exported" + " --into " + dir / "new.db").status, 0);
}

TEST(ResultsExchange, DefinitionsThatDifferOnlyInTheirReportAreTheSameStudy) {
  // A definition is the study's runs plus what its report shows ([report]); a store written by a
  // build that did not store [report] yet imports and merges with one that does.
  TempDir dir;
  sweep_tiny(dir);
  ASSERT_EQ(
      codelevel("export --store " + dir / "a/results.db" + " --study ex --out " + dir / "exported")
          .status,
      0);
  const std::string def = read_file(dir / "exported/studies/ex.toml");
  const auto at = def.find("\n[report]");
  const std::string other_report =
      at != std::string::npos ? def.substr(0, at + 1) : def + "\n[report]\nclaims = []\n";
  ASSERT_NE(other_report, def);
  write_file(dir / "exported/studies/ex.toml", other_report);
  const auto before = testing::digests(dir / "a/results.db");
  auto r = codelevel("import " + dir / "exported" + " --into " + dir / "a/results.db");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(testing::digests(dir / "a/results.db"), before);
  // The same runs swept from the other definition merge as identical duplicates.
  fs::create_directories(dir / "other");
  write_file(dir / "other/ex.toml", other_report);
  ASSERT_EQ(codelevel("sweep --study " + dir / "other/ex.toml" + " --store " + dir / "c.db" +
                      " --jobs 2 -q")
                .status,
            0);
  r = codelevel("merge " + dir / "c.db" + " --into " + dir / "a/results.db");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(testing::digests(dir / "a/results.db"), before);
  // Another number of agents is another study: refused, nothing written.
  const auto agents = def.find("agents = 2");
  ASSERT_NE(agents, std::string::npos) << def;
  std::string more = def;
  more.replace(agents, 10, "agents = 3");
  write_file(dir / "exported/studies/ex.toml", more);
  r = codelevel("import " + dir / "exported" + " --into " + dir / "a/results.db");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("another definition"), std::string::npos) << r.out;
  EXPECT_EQ(testing::digests(dir / "a/results.db"), before);
}

TEST(ResultsExchange, MalformedFilesAreOneLineErrorsNamingTheFile) {
  TempDir dir;
  sweep_tiny(dir);
  ASSERT_EQ(
      codelevel("export --store " + dir / "a/results.db" + " --study ex --out " + dir / "exported")
          .status,
      0);
  const std::string runs = read_file(dir / "exported/runs.csv");
  write_file(dir / "exported/runs.csv", runs + "oops,ppo\n");
  auto r = codelevel("import " + dir / "exported" + " --into " + dir / "x.db");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("runs.csv:"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir / "x.db"));  // nothing written, no store left behind
  write_file(dir / "exported/runs.csv", runs);
  fs::remove(dir / "exported/iterations.csv.gz");
  r = codelevel("import " + dir / "exported" + " --into " + dir / "x.db");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("iterations.csv"), std::string::npos) << r.out;
  r = codelevel("export --store " + dir / "a/results.db" + " --study nope --out " + dir / "e2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("no study 'nope'"), std::string::npos) << r.out;
}

TEST(ResultsExchange, ShippedForeignExampleImportsAndIsLabelledForeign) {
  TempDir dir;
  const std::string ex = data_path("reference/results/examples/foreign-example");
  const auto im = codelevel("import " + ex + " --into " + dir / "f.db");
  ASSERT_EQ(im.status, 0) << im.out;
  const auto r = codelevel("report --store " + dir / "f.db" + " --study " + ex +
                           "/studies/foreign-example.toml --format md");
  ASSERT_EQ(r.status, 0) << r.out;
  // final5 of each hand-written run is the mean of its 5 iterations: 1951.2, 1771.25, 2094.3.
  EXPECT_NE(r.out.find("1939 ["), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(n=3)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("holds foreign runs"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("my-ppo on Hopper-v4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1000000 env steps"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace codelevel::harness
