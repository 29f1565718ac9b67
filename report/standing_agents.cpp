#include "report/standing_agents.h"

#include <algorithm>
#include <cmath>

#include "stats/bootstrap.h"

namespace codelevel::report {

bool episode_stands(const StoredEpisode& episode, double max_reward_per_step) {
  return episode.truncated && episode.length > 0 &&
         episode.ret / static_cast<double>(episode.length) < max_reward_per_step;
}

StandingAgent classify_standing(const AgentRun& run, double score, double max_reward_per_step) {
  StandingAgent a;
  a.replicate = run.replicate;
  a.score = score;
  const int iterations = static_cast<int>(run.mean_returns.size());
  std::vector<int> finished(static_cast<std::size_t>(iterations), 0);
  std::vector<int> standing(static_cast<std::size_t>(iterations), 0);
  int window_finished = 0;
  int window_standing = 0;
  // The iterations table counts every finished episode; the episodes on record may be fewer
  // (exported results keep the last 100 and every truncated one, and every standing episode is a
  // truncated one), so the counts come from it when it covers the run.
  const bool counted = run.episodes_per_iteration.size() == finished.size();
  if (counted) finished = run.episodes_per_iteration;
  for (const StoredEpisode& e : run.episodes) {
    if (e.iteration < 0 || e.iteration >= iterations) continue;
    const bool stands = episode_stands(e, max_reward_per_step);
    if (!counted) ++finished[static_cast<std::size_t>(e.iteration)];
    standing[static_cast<std::size_t>(e.iteration)] += stands ? 1 : 0;
    if (e.iteration >= iterations - kStandingWindow) window_standing += stands ? 1 : 0;
  }
  for (int i = std::max(0, iterations - kStandingWindow); i < iterations; ++i) {
    window_finished += finished[static_cast<std::size_t>(i)];
  }
  int spell = 0;
  std::optional<int> spell_start;
  for (int i = 0; i < iterations; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (finished[k] == 0) continue;
    if (2 * standing[k] > finished[k]) {
      if (spell == 0) spell_start = i;
      ++spell;
      a.longest_spell = std::max(a.longest_spell, spell);
    } else {
      spell = 0;
      spell_start.reset();
    }
  }
  a.at_end = window_finished > 0 && 2 * window_standing > window_finished;
  if (a.at_end && spell > 0) a.onset = spell_start;
  return a;
}

std::vector<StandingCell> standing_cells(
    const StudyResults& results, const std::vector<CellSummary>& summaries,
    const std::map<std::string, double>& bounds,
    const std::vector<std::optional<stats::PaperCell>>& paper_cells, stats::Score score,
    int paper_agents, double confidence) {
  std::vector<StandingCell> out;
  for (std::size_t i = 0; i < results.cells.size() && i < summaries.size(); ++i) {
    const CellResults& cell = results.cells[i];
    const auto bound = bounds.find(cell.key.env);
    if (bound == bounds.end() || summaries[i].excluded) continue;
    StandingCell c;
    c.summary = i;
    c.max_reward_per_step = bound->second;
    c.paper_agents = paper_agents;
    std::vector<double> standing;
    std::vector<double> moving;
    for (const AgentRun& run : cell.finished) {
      const double s = agent_score(run, score);
      if (!std::isfinite(s)) continue;
      StandingAgent a = classify_standing(run, s, c.max_reward_per_step);
      c.at_end += a.at_end ? 1 : 0;
      c.stood += a.longest_spell >= kMinStandingSpell ? 1 : 0;
      (a.at_end ? standing : moving).push_back(s);
      c.agents.push_back(a);
    }
    if (c.agents.empty()) continue;
    const int n = static_cast<int>(c.agents.size());
    c.fraction = stats::wilson_interval(c.at_end, n, confidence);
    if (!standing.empty()) c.mean_standing = stats::mean_of(standing);
    if (!moving.empty()) c.mean_moving = stats::mean_of(moving);
    if (c.mean_standing && c.mean_moving) {
      const double gap = std::abs(*c.mean_moving - *c.mean_standing);
      const double p = c.fraction.value;
      c.count_sd_ours = gap * std::sqrt(p * (1.0 - p) / n);
      if (paper_agents > 0) c.count_sd_paper = gap * std::sqrt(p * (1.0 - p) / paper_agents);
      if (i < paper_cells.size() && paper_cells[i] && *c.mean_moving != *c.mean_standing) {
        c.paper_fraction =
            (*c.mean_moving - paper_cells[i]->mean) / (*c.mean_moving - *c.mean_standing);
      }
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace codelevel::report
