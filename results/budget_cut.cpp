#include "results/budget_cut.h"

#include <algorithm>

namespace codelevel::results {

void BudgetCut::add(const BudgetCut& other) {
  episodes += other.episodes;
  episode_steps += other.episode_steps;
  last_end = std::max(last_end, other.last_end);
}

BudgetCut cut_at_budget(std::vector<ForeignEpisode>& episodes, std::int64_t budget) {
  BudgetCut cut;
  std::vector<ForeignEpisode> kept;
  kept.reserve(episodes.size());
  for (const ForeignEpisode& e : episodes) {
    if (e.end_step <= budget) {
      kept.push_back(e);
      continue;
    }
    ++cut.episodes;
    cut.episode_steps += e.length;
    cut.last_end = std::max(cut.last_end, e.end_step);
  }
  episodes = std::move(kept);
  return cut;
}

}  // namespace codelevel::results
