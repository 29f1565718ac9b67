// Every cell's bootstrap draws from its own stream, derived from the report seed and the cell
// name, so the Monte-Carlo errors of different cells are independent.
#include <gtest/gtest.h>

#include <set>

#include "common/rng.h"
#include "fixtures.h"
#include "report/cell_summary.h"
#include "results/study_results.h"

namespace codelevel::report {
namespace {

TEST(BootstrapStreams, EachCellSeedIsDerivedFromTheReportSeedAndTheCellName) {
  const std::string dir = testing::temp_dir("streams");
  testing::write_text(dir + "/synth.toml", testing::synth_study_toml());
  {
    testing::SyntheticStore st(dir + "/results.db");
    testing::fill_synth(st);
  }
  const StudyResults results = load_study_results(dir + "/results.db", dir + "/synth.toml");
  stats::BootstrapParams params;
  params.seed = 7;
  const std::vector<CellSummary> cells = summarize_cells(results, stats::Score::final5, params);
  std::set<std::uint64_t> seeds;
  for (const CellSummary& c : cells) {
    ASSERT_TRUE(c.ci.has_value());
    EXPECT_EQ(c.ci->seed, derive_seed(7, cell_string(c.cell->key))) << cell_string(c.cell->key);
    seeds.insert(c.ci->seed);
  }
  EXPECT_EQ(seeds.size(), cells.size());
}

}  // namespace
}  // namespace codelevel::report
