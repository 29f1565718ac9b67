// Stable-Baselines3's progress.csv (its CSV logger): one row per log, `time/total_timesteps` and
// `rollout/ep_rew_mean`, the mean return of the last (up to) 100 finished episodes (SB3's
// ep_info_buffer, maxlen 100) when the row was logged. It holds no episode and no per-iteration
// mean, so final5 and max cannot be computed from it; last100 can, at a logged step: the row with
// the largest total_timesteps at or before the budget (SB3 logs after every rollout, so with
// n_steps x n_envs = 2048 a row falls on 999,424 exactly).
#pragma once

#include <cstdint>
#include <string>

namespace codelevel::results {

// A progress.csv's last100 score at the budget.
struct ProgressLast100 {
  std::string source;           // the file
  std::int64_t step = 0;        // the env step of the row it comes from (<= the budget)
  double last100 = 0.0;         // that row's rollout/ep_rew_mean
  std::int64_t later_rows = 0;  // rows after the budget (left out)
};

// Reads `path`; throws InputError naming the file (and line) on a missing column, a bad number,
// steps that go back, or no row with an ep_rew_mean at or before `budget`.
ProgressLast100 read_sb3_progress_last100(const std::string& path, std::int64_t budget);

// Throws InputError unless `score` is "last100", saying why progress.csv cannot give it.
void check_sb3_progress_score(const std::string& score);

}  // namespace codelevel::results
