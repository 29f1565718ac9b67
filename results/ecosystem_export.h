// A study's agents in the shapes the RL ecosystem reads: per-agent score arrays as rliable takes
// them (scores.json: score -> algorithm -> task -> the list of per-agent scores; scores.csv, the
// same in long form) and a long-format learning-curve CSV as openrlbenchmark and W&B exports use
// (curves.csv: run_id, algo, env, seed, iteration, env_step, episodic_return, episodes). The
// algorithm is the run's own name (a preset of ours, or another implementation's label), plus the
// grid point of a grid study; the task is the cell's env id (the one a foreign run is compared as).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "results/study_results.h"
#include "stats/scores.h"

namespace codelevel::results {

// One agent's score.
struct AgentScore {
  std::string algorithm;  // the run's algo (+ " [grid point]")
  std::string task;       // the cell's env id
  std::string run_id;     // the store's run id
  std::int64_t seed = 0;  // the agent seed (an unsigned seed as stored; written unsigned)
  std::string score;      // the score's name (final5, max, last100)
  double value = 0.0;     // its value (NaN: no episode to compute it from)
};

// One point of a learning curve: an iteration in which an episode ended.
struct CurvePoint {
  std::string run_id, algorithm, task;
  std::int64_t seed = 0;
  int iteration = 0;
  std::int64_t env_step = 0;     // env steps at the end of the iteration
  double episodic_return = 0.0;  // mean return of the episodes that ended in it
  std::int64_t episodes = 0;     // how many
};

// Every finished agent's `scores` (in study cell order), and its curve points.
std::vector<AgentScore> agent_scores(const StudyResults& results,
                                     const std::vector<stats::Score>& scores);
std::vector<CurvePoint> curve_points(const StudyResults& results);

// scores.json text: {"<score>": {"<algorithm>": {"<task>": [v, ...]}}}, keys in first-appearance
// order, numbers in shortest round-trip decimal, NaN as null.
std::string rliable_scores_json(const std::vector<AgentScore>& scores);

// scores.csv text: algorithm,task,run_id,seed,score,value.
std::string scores_csv(const std::vector<AgentScore>& scores);

// curves.csv text: run_id,algo,env,seed,iteration,env_step,episodic_return,episodes.
std::string curves_csv(const std::vector<CurvePoint>& points);

}  // namespace codelevel::results
