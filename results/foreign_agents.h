// Which logs are one agent. Stable-Baselines3 wraps each of an agent's n_envs vectorised envs in
// its own Monitor, so an agent trained with n_envs: 2 leaves 0.monitor.csv and 1.monitor.csv in its
// log folder; those files are one agent, not two. Grouping: `file` (every file an agent), `dir`
// (the files of one directory an agent) or `automatic` (the default: a directory's files named
// <n>.monitor.csv, as SB3 names them, are one agent when there are several; any other file is its
// own). The env files of one agent are merged: their episodes in order of wall time (the header's
// t_start plus `t`; env index on ties), each ending at env step n_envs x its own env's step count,
// as SB3's VecEnv counts (every env steps once per vector step, num_timesteps += n_envs).
#pragma once

#include <string>
#include <vector>

#include "results/foreign_log.h"

namespace codelevel::results {

// How logs are grouped into agents.
enum class ForeignGrouping { automatic, dir, file };

// Parses "auto", "dir" or "file"; throws InputError naming `option` otherwise.
ForeignGrouping parse_foreign_grouping(const std::string& text, const std::string& option);

// One agent: its logs (one per env) merged.
struct ForeignAgent {
  std::vector<std::string> sources;      // its logs, in env order
  std::string env_id;                    // the env id its logs name ("": none does)
  std::vector<ForeignEpisode> episodes;  // merged, in the order they ended
};

// Groups `logs` into agents in order of their first log. `per_env` says whether each log is one
// env's (monitor files) or a whole agent's (CleanRL, TensorBoard, W&B: their global_step already
// counts every env); with per_env false only `file` grouping applies, and `dir` is an InputError
// naming `option`. Throws InputError when the env files of one agent name different env ids.
std::vector<ForeignAgent> group_foreign_logs(const std::vector<ForeignLog>& logs,
                                             ForeignGrouping grouping, bool per_env,
                                             const std::string& option);

// Merges the env logs of one agent (their end_step counts their own env's steps) as above.
ForeignAgent merge_vectorised_envs(const std::vector<ForeignLog>& envs);

}  // namespace codelevel::results
