// The first columns of the per-row tables (report/row_head.h): a plain study keeps its labels,
// a grid study gets its algorithm and one column per grid key, a design study keeps its labels.
#include "report/row_head.h"

#include <gtest/gtest.h>

namespace codelevel::report {
namespace {

// A report of `rows` over a study with `grid` axes (none: a plain study).
struct Fixture {
  StudyResults results;
  StudyReport report;
  explicit Fixture(std::vector<TableRow> rows, bool grid) {
    if (grid) results.study.grid.push_back({});
    report.results = &results;
    report.rows = std::move(rows);
  }
};

TEST(RowHead, APlainStudyKeepsItsLabels) {
  Fixture f({{"PPO", "ppo", {}, {}}}, false);
  const auto keys = row_grid_keys(f.report);
  EXPECT_TRUE(keys.empty());
  EXPECT_EQ(row_head_columns(f.report, keys), std::vector<std::string>{"Step"});
  EXPECT_EQ(row_head_texts(f.report.rows[0], keys), std::vector<std::string>{"PPO"});
}

TEST(RowHead, AGridStudyHasAColumnPerKeyInOrderOfFirstAppearance) {
  // The second row lacks "lr" (a grid point without that axis) and adds "seed_offset".
  Fixture f({{"PPO (clip=true, lr=1e-05)", "ppo", {}, {{"clip", "true"}, {"lr", "1e-05"}}},
             {"TRPO+ (clip=false, seed_offset=3)",
              "trpo-plus",
              {},
              {{"clip", "false"}, {"seed_offset", "3"}}}},
            true);
  const auto keys = row_grid_keys(f.report);
  EXPECT_EQ(keys, (std::vector<std::string>{"clip", "lr", "seed_offset"}));
  EXPECT_EQ(row_head_columns(f.report, keys),
            (std::vector<std::string>{"Step", "clip", "lr", "seed_offset"}));
  EXPECT_EQ(row_head_texts(f.report.rows[0], keys),
            (std::vector<std::string>{"PPO", "true", "1e-05", "-"}));
  EXPECT_EQ(row_head_texts(f.report.rows[1], keys),
            (std::vector<std::string>{"TRPO+", "false", "-", "3"}));
}

TEST(RowHead, ADesignStudyKeepsItsLabels) {
  Fixture f({{"PPO run 3 (+-+)", "ppo", {}, {{"a", "1"}}}}, true);
  f.results.study.design = StudyDesign{};
  const auto keys = row_grid_keys(f.report);
  EXPECT_TRUE(keys.empty());
  EXPECT_EQ(row_head_columns(f.report, keys), std::vector<std::string>{"Cell"});
  EXPECT_EQ(row_head_texts(f.report.rows[0], keys), std::vector<std::string>{"PPO run 3 (+-+)"});
}

}  // namespace
}  // namespace codelevel::report
