// A run of another implementation cut at a budget: SB3 and CleanRL train for 1,000,000 env steps,
// the paper's budget is 488 x 2048 = 999,424, so the episodes that end after the common budget are
// dropped and the run is compared at it (codelevel convert --cut-at-steps). What was dropped is
// counted, so the conversion can state the cut.
#pragma once

#include <cstdint>
#include <vector>

#include "results/foreign_log.h"

namespace codelevel::results {

// What a cut dropped.
struct BudgetCut {
  std::int64_t episodes = 0;       // episodes that ended after the budget
  std::int64_t episode_steps = 0;  // their env steps (lengths; 0 where the format has none)
  std::int64_t last_end = 0;       // the env step the last of them ended at (0: none dropped)

  // Adds another run's cut.
  void add(const BudgetCut& other);
};

// Drops from `episodes` (in place, order kept) those ending after env step `budget`.
BudgetCut cut_at_budget(std::vector<ForeignEpisode>& episodes, std::int64_t budget);

}  // namespace codelevel::results
