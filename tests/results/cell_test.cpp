// Cells as structs: the name the store records, the grid label, a study's cells in plan order, and
// that the plan hands the report the very cells the study defines (no name is parsed back).
#include <gtest/gtest.h>

#include "harness/run_plan.h"
#include "results/cell.h"
#include "results/study.h"

namespace codelevel::results {
namespace {

TEST(Cell, NameAndGridLabel) {
  const Cell c{"ppo", "Walker2d-v2", {{"value_clipping", "true"}, {"policy_lr", "8e-05"}}};
  EXPECT_EQ(cell_string(c), "ppo/Walker2d-v2/value_clipping=true/policy_lr=8e-05");
  EXPECT_EQ(grid_label(c), "value_clipping=true, policy_lr=8e-05");
  EXPECT_EQ(cell_string(Cell{"trpo", "Hopper-v2", {}}), "trpo/Hopper-v2");
  EXPECT_EQ(grid_label(Cell{"trpo", "Hopper-v2", {}}), "");
}

TEST(Cell, EqualityIsFieldByField) {
  const Cell a{"ppo", "Hopper-v2", {{"policy_lr", "1e-05"}}};
  EXPECT_EQ(a, (Cell{"ppo", "Hopper-v2", {{"policy_lr", "1e-05"}}}));
  EXPECT_NE(a, (Cell{"ppo", "Hopper-v2", {{"policy_lr", "0.0001"}}}));
  EXPECT_NE(a, (Cell{"ppo", "Walker2d-v2", {{"policy_lr", "1e-05"}}}));
  EXPECT_NE(a, (Cell{"ppo", "Hopper-v2", {}}));
}

TEST(Cell, StudyCellsAreAlgosTimesEnvsTimesGrid) {
  Study d;
  d.algos = {"ppo", "trpo"};
  d.envs = {"Hopper-v2"};
  d.grid = {StudyGridAxis{"a", {"1", "2"}}, StudyGridAxis{"b", {"x", "y", "z"}}};
  const auto cells = study_cells(d);
  ASSERT_EQ(cells.size(), 12u);
  EXPECT_EQ(cell_string(cells[0]), "ppo/Hopper-v2/a=1/b=x");
  EXPECT_EQ(cell_string(cells[3]), "ppo/Hopper-v2/a=2/b=x");
  EXPECT_EQ(cell_string(cells[11]), "trpo/Hopper-v2/a=2/b=z");
}

TEST(Cell, ThePlanCarriesTheStudysCells) {
  const Study s = parse_study(
      "name = \"c\"\nagents = 2\nsteps = 4096\nenvs = [\"Hopper-v2\"]\nalgos = [\"ppo\"]\n"
      "[[grid]]\nkey = \"policy_lr\"\nvalues = [1e-5, 1e-4]\n",
      "c.toml");
  const std::vector<Cell> cells = study_cells(s);
  const auto plan = harness::plan_study(s);
  ASSERT_EQ(plan.size(), 4u);
  for (const auto& run : plan) {
    EXPECT_EQ(run.key, cells[static_cast<std::size_t>(run.index / 2)]);
    EXPECT_EQ(run.cell, cell_string(run.key));
  }
  EXPECT_EQ(plan[0].cell, "ppo/Hopper-v2/policy_lr=1e-05");
  EXPECT_EQ(plan[2].cell, "ppo/Hopper-v2/policy_lr=0.0001");
}

}  // namespace
}  // namespace codelevel::results
