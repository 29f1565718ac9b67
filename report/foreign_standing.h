// Where another implementation's single agent falls among ours. With one seed per task (the SB3
// RL Zoo's), a cell of foreign runs has no CI and the check cannot compare means; what one agent
// can say is its rank: its percentile among the reference cell's agents and the share of those
// below it. Printed by `report --check --reference-store` for each foreign cell with fewer than 2
// agents; it is a rank, not a test (one agent estimates nothing about its implementation's mean).
#pragma once

#include <string>
#include <vector>

#include "report/stored_results.h"
#include "stats/scores.h"

namespace codelevel::report {

// One foreign agent's rank among a reference cell's agents.
struct ForeignStanding {
  std::string cell;          // the cell, "<algo>/<env>"
  std::string run_id;        // the foreign agent
  double score = 0.0;        // its score
  int reference_agents = 0;  // the reference cell's agents with a finite score
  int below = 0;             // of them, scoring below it
  int equal = 0;             // scoring exactly its score
  double percentile = 0.0;   // 100 x (below + equal / 2) / reference_agents
};

// The standing of every agent of each foreign cell of `results` with fewer than 2 agents against
// the same cell (algo and env) of `reference`; cells without a reference cell, or whose agent or
// reference scores are not finite, are left out.
std::vector<ForeignStanding> foreign_standings(const StudyResults& results,
                                               const StudyResults& reference, stats::Score score);

}  // namespace codelevel::report
