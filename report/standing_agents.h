// Standing still, the local optimum of the hopping and walking tasks: an agent can learn to stay
// upright until the time limit without moving forward, collecting little more than the healthy
// reward per step (about 1000 on Hopper-v2 against 2000-3500 for a hopping agent). A study that
// declares `standing` in its [report] (env id -> the largest reward per env step an episode may
// earn and still count as standing) gets, per cell of those tasks, how many agents end standing,
// from which iteration, how their scores differ from the rest, and how much the number of standing
// agents alone moves a cell mean of our size and of the paper's.
//
// Definitions (one place): an episode stands if it reached the time limit (truncated) with
// return / length below the declared bound. An iteration stands if more than half of the episodes
// that finished in it stand. An agent ends standing if more than half of the episodes of its last
// kStandingWindow iterations (final5's window) stand; its onset is the first iteration of the
// standing iterations that last to the end (iterations without a finished episode neither break
// nor start a spell).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "report/cell_summary.h"
#include "report/stored_results.h"
#include "stats/paper_reference.h"
#include "stats/proportion_ci.h"
#include "stats/scores.h"

namespace codelevel::report {

// Iterations at the end of a run whose episodes decide whether the agent ends standing.
inline constexpr int kStandingWindow = 5;
// A spell of at least this many standing iterations counts as having stood (at any time).
inline constexpr int kMinStandingSpell = 10;

// One agent of a cell, classified.
struct StandingAgent {
  int replicate = 0;         // agent index within the cell
  double score = 0.0;        // its score (the report's score definition)
  bool at_end = false;       // standing in the last kStandingWindow iterations
  std::optional<int> onset;  // at_end: first iteration (0-based) of the final standing spell
  int longest_spell = 0;     // most consecutive standing iterations anywhere in the run
};

// The standing analysis of one cell.
struct StandingCell {
  std::size_t summary = 0;              // index into StudyReport::summaries
  double max_reward_per_step = 0.0;     // the declared bound of the cell's task
  std::vector<StandingAgent> agents;    // agents with a finite score, by replicate
  int at_end = 0;                       // agents standing at the end
  int stood = 0;                        // agents with a spell >= kMinStandingSpell, at any time
  stats::ProportionCi fraction;         // at_end / agents, Wilson interval
  std::optional<double> mean_standing;  // mean score of the agents standing at the end
  std::optional<double> mean_moving;    // mean score of the others
  // With both groups present: the standard deviation of a cell mean of n agents that comes from
  // the binomial count of standing agents alone, |mean_moving - mean_standing| sqrt(p (1-p) / n)
  // at p = fraction.value, for n = agents.size() and for the paper's agents per estimate.
  std::optional<double> count_sd_ours;
  std::optional<double> count_sd_paper;
  int paper_agents = 0;  // the paper's agents per estimate (0: no paper table)
  // The standing fraction p at which (1 - p) mean_moving + p mean_standing equals the paper's
  // mean (absent without a paper cell or both groups; may lie outside [0, 1]).
  std::optional<double> paper_fraction;
};

// True if the episode counts as standing under `max_reward_per_step`.
bool episode_stands(const StoredEpisode& episode, double max_reward_per_step);

// Classifies one agent (its score is `score`). The episodes finished per iteration come from
// run.episodes_per_iteration when it has one entry per iteration, else from run.episodes.
StandingAgent classify_standing(const AgentRun& run, double score, double max_reward_per_step);

// The standing analysis of every cell of `results` whose task is in `bounds` (env id -> max reward
// per step) and that has an agent with a score; `summaries` and `paper_cells` are per cell as in
// StudyReport, `paper_agents` the paper's agents per estimate (0: none), `confidence` the
// interval's level.
std::vector<StandingCell> standing_cells(
    const StudyResults& results, const std::vector<CellSummary>& summaries,
    const std::map<std::string, double>& bounds,
    const std::vector<std::optional<stats::PaperCell>>& paper_cells, stats::Score score,
    int paper_agents, double confidence);

}  // namespace codelevel::report
