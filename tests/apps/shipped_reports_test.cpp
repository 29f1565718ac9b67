// The committed reports of the shipped results (reference/results/<dir>/report/<study>/report.md)
// are exactly what scripts/regenerate-reports.sh produces from the committed results: each is
// regenerated here from its directory (import into a fresh store, report) and compared, with
// its figures' gnuplot scripts and data (.gp, .dat: the text that draws every figure).
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "../harness/harness_test_util.h"
#include "common/data_path.h"

namespace fs = std::filesystem;

namespace codelevel::harness {

using namespace results;
namespace {

using testing::read_file;
using testing::run_shell;
using testing::TempDir;

// The names of the .gp and .dat files in `dir` (empty if it does not exist).
std::set<std::string> figure_texts(const fs::path& dir) {
  std::set<std::string> names;
  if (!fs::exists(dir)) return names;
  for (const auto& f : fs::directory_iterator(dir)) {
    const std::string ext = f.path().extension().string();
    if (ext == ".gp" || ext == ".dat") names.insert(f.path().filename().string());
  }
  return names;
}

TEST(ShippedReports, CommittedReportsAreRegeneratedFromTheCommittedResults) {
  const fs::path root = data_path("reference/results");
  int checked = 0;
  for (const auto& dir : fs::directory_iterator(root)) {
    if (!fs::exists(dir.path() / "report")) continue;
    TempDir tmp;
    const auto im =
        testing::codelevel("import '" + dir.path().string() + "' --into " + tmp / "results.db");
    ASSERT_EQ(im.status, 0) << im.out;
    for (const auto& rep : fs::directory_iterator(dir.path() / "report")) {
      const std::string study = rep.path().filename().string();
      const fs::path committed = rep.path() / "report.md";
      ASSERT_TRUE(fs::exists(committed)) << committed;
      fs::remove_all(tmp / "out");
      const auto r = run_shell("cd '" + tmp.path() + "' && '" + CODELEVEL_BINARY +
                               "' report --store results.db --study '" +
                               (dir.path() / "studies" / (study + ".toml")).string() +
                               "' --format md --out out" + " --generator shipped-results");
      ASSERT_EQ(r.status, 0) << r.out;
      EXPECT_EQ(read_file(tmp / "out/report.md"), read_file(committed.string()))
          << committed << ": regenerate with scripts/regenerate-reports.sh";
      const fs::path figures = rep.path() / "figures";
      const std::set<std::string> ours = figure_texts(tmp / "out/figures");
      EXPECT_EQ(ours, figure_texts(figures)) << figures << ": regenerate";
      for (const std::string& name : ours) {
        if (!fs::exists(figures / name)) continue;
        EXPECT_EQ(read_file((fs::path(tmp / "out/figures") / name).string()),
                  read_file((figures / name).string()))
            << figures / name << ": regenerate with scripts/regenerate-reports.sh";
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 0) << "no committed report under " << root;
}

}  // namespace
}  // namespace codelevel::harness
