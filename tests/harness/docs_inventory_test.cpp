// The inventories the documents keep of the tree agree with it: reference/studies/README.md's
// table of studies (cells x agents, runs, new runs) with the study files, and
// reference/results/README.md's table of shipped directories with reference/results/. An earlier
// table said trust-region was 6 x 10 = 60 runs after its file had grown to three tasks (90), and
// named neither push-terminal nor attribution/ and ablation/.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "common/data_path.h"
#include "harness/run_plan.h"
#include "harness_test_util.h"
#include "results/cell.h"
#include "results/study.h"

namespace fs = std::filesystem;

namespace codelevel::harness {

using namespace results;
namespace {

using testing::read_file;

// One row of the studies table: `name` | what | `cells` x `agents` | `runs` [(`fresh` new...)].
struct StudyRow {
  std::string name;
  int cells = 0;             // cells of the study
  int agents = 0;            // agents per cell
  int runs = 0;              // cells x agents
  std::optional<int> fresh;  // runs not shared with table2 or table3, when stated
};

// The columns of a Markdown table row, trimmed ("| a | b |" -> {"a", "b"}).
std::vector<std::string> columns(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line.substr(1));
  std::string col;
  while (std::getline(ss, col, '|')) {
    const auto b = col.find_first_not_of(' ');
    const auto e = col.find_last_not_of(' ');
    out.push_back(b == std::string::npos ? "" : col.substr(b, e - b + 1));
  }
  return out;
}

// Parses a row of the studies table; nullopt for a line that is not one.
std::optional<StudyRow> parse_study_row(const std::string& line) {
  if (line.rfind("| `", 0) != 0) return std::nullopt;
  const std::vector<std::string> c = columns(line);
  if (c.size() < 4) return std::nullopt;
  StudyRow row;
  row.name = c[0].substr(1, c[0].find('`', 1) - 1);
  const std::string& shape = c[c.size() - 2];  // "9 x 10"
  const auto x = shape.find(" x ");
  if (x == std::string::npos) return std::nullopt;
  row.cells = std::stoi(shape.substr(0, x));
  row.agents = std::stoi(shape.substr(x + 3));
  const std::string& runs = c.back();  // "90 (30 new; 60 are table2's)"
  row.runs = std::stoi(runs);
  const auto open = runs.find('(');
  if (open != std::string::npos && runs.find(" new", open) != std::string::npos) {
    row.fresh = std::stoi(runs.substr(open + 1));
  }
  return row;
}

// Every row of the table headed "| study | what | cells x agents | runs |".
std::vector<StudyRow> studies_table(const std::string& readme) {
  std::vector<StudyRow> rows;
  const auto header = readme.find("| study | what | cells x agents | runs |");
  if (header == std::string::npos) return rows;
  std::stringstream ss(readme.substr(header));
  std::string line;
  std::getline(ss, line);  // header
  std::getline(ss, line);  // separator
  while (std::getline(ss, line) && line.rfind("|", 0) == 0) {
    if (auto row = parse_study_row(line)) rows.push_back(*row);
  }
  return rows;
}

TEST(DocsInventory, StudyRowParsesCellsAgentsRunsAndNewRuns) {
  const auto row = parse_study_row(
      "| `trust-region` | Paper Fig. 2: PPO | x | 9 x 10 | 90 (30 new; 60 are table2's) |");
  ASSERT_TRUE(row);
  EXPECT_EQ(row->name, "trust-region");
  EXPECT_EQ(row->cells, 9);
  EXPECT_EQ(row->agents, 10);
  EXPECT_EQ(row->runs, 90);
  ASSERT_TRUE(row->fresh);
  EXPECT_EQ(*row->fresh, 30);
  const auto plain = parse_study_row("| `table2` | Paper Table 2 | 12 x 80 | 960 |");
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->runs, 960);
  EXPECT_FALSE(plain->fresh);
  EXPECT_FALSE(parse_study_row("|---|---|---|---|"));
}

TEST(DocsInventory, StudiesReadmeTableMatchesEveryStudyFile) {
  const std::string readme = read_file(data_path("reference/studies/README.md"));
  const std::vector<StudyRow> rows = studies_table(readme);
  ASSERT_FALSE(rows.empty()) << "reference/studies/README.md: no table of studies";
  // The runs of table2 and table3, against which a row's "new" runs are counted.
  std::set<std::string> tables;
  for (const char* name : {"table2", "table3"}) {
    for (const auto& r : plan_study(load_study(name))) tables.insert(r.run_id);
  }
  std::set<std::string> listed;
  for (const StudyRow& row : rows) {
    listed.insert(row.name);
    const Study s = load_study(row.name);
    const auto plan = plan_study(s);
    EXPECT_EQ(static_cast<int>(study_cells(s).size()), row.cells) << row.name << ": cells";
    EXPECT_EQ(s.agents, row.agents) << row.name << ": agents per cell";
    EXPECT_EQ(static_cast<int>(plan.size()), row.runs) << row.name << ": runs";
    if (row.fresh) {
      int fresh = 0;
      for (const auto& r : plan) fresh += tables.count(r.run_id) == 0 ? 1 : 0;
      EXPECT_EQ(fresh, *row.fresh) << row.name << ": runs not shared with table2 or table3";
    }
  }
  for (const auto& f : fs::directory_iterator(data_path("reference/studies"))) {
    if (f.path().extension() != ".toml") continue;
    const std::string name = f.path().stem().string();
    EXPECT_TRUE(listed.count(name)) << "reference/studies/README.md: no row for " << name;
  }
}

TEST(DocsInventory, ResultsReadmeNamesEveryShippedDirectory) {
  const std::string readme = read_file(data_path("reference/results/README.md"));
  const std::string table = readme.substr(0, readme.find("## Layout"));
  int shipped = 0;
  for (const auto& dir : fs::directory_iterator(data_path("reference/results"))) {
    if (!fs::exists(dir.path() / "runs.csv")) continue;
    ++shipped;
    const std::string name = "`" + dir.path().filename().string() + "/`";
    EXPECT_NE(table.find("| " + name + " |"), std::string::npos)
        << "reference/results/README.md, 'What lives here': no row for " << name;
  }
  EXPECT_GT(shipped, 0);
}

}  // namespace
}  // namespace codelevel::harness
