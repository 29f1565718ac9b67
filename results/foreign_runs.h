// Episode logs of another implementation as a results directory of the exchange format
// (reference/results/README.md, "Runs of another implementation"), so that `codelevel import` and
// `codelevel report` take them as they are: baselines/Stable-Baselines3 `monitor.csv` files (a
// `#{...}` line, then `r,l,t`: return, length, wall time per episode), CleanRL-style CSV files
// (`global_step` and `episodic_return`, or `charts/episodic_return` as openrlbenchmark's
// run_df.csv writes it, with `episodic_length` or `charts/episodic_length`), TensorBoard CSV
// exports of charts/episodic_return (results/tensorboard_csv.h) and W&B panel exports of it
// (results/wandb_export.h). A monitor file is one env's; the env files of one agent are grouped and
// merged (results/foreign_agents.h); any other file is one agent (a W&B export one per run).
//
// Episodes are binned into iterations of steps_per_iteration env steps by the step at which they
// ended: iteration k holds the episodes ending in (k T, (k + 1) T], its env_steps is
// min((k + 1) T, steps) and its mean_return the mean of their returns (-1 if none ended), as our
// own iterations are; so final5, max and last100 (stats/scores.h) mean for these runs what they
// mean for ours. In a monitor file an episode ends at the sum of the lengths so far (one env per
// file); in a CleanRL file at its global_step (summed over the vectorised envs, as CleanRL counts).
// A run longer than the budget compared (SB3's and CleanRL's 1,000,000 steps against the paper's
// 999,424) is cut at it (results/budget_cut.h): the episodes ending after it are dropped, and the
// study, the runs and the conversion's summary say how many.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "results/budget_cut.h"
#include "results/foreign_agents.h"
#include "results/foreign_log.h"

namespace codelevel::results {

// The file formats read (sb3_progress holds no episodes: results/sb3_progress.h).
enum class ForeignFormat { monitor, cleanrl, tensorboard, wandb, sb3_progress };

// Parses "monitor", "cleanrl", "tensorboard", "wandb" or "sb3-progress"; throws InputError naming
// `option` and the formats read otherwise.
ForeignFormat parse_foreign_format(const std::string& text, const std::string& option);

// The formats read, as the errors list them.
std::string foreign_formats_read();

// The logs of one file (one, but a W&B export has one per run), each episode in file order; throws
// InputError naming the file and line on a missing column, a non-numeric or non-finite field, a
// length < 1, a step that goes back, a monitor header that is not JSON, or a file of a format that
// is not read (a TensorBoard event file, SB3's evaluations.npz: the error lists those read).
// A UTF-8 byte order mark and CRLF line ends are read; columns the format does not use are
// ignored (SB3's is_success).
std::vector<ForeignLog> read_foreign_logs(ForeignFormat format, const std::string& path,
                                          bool wandb_step_is_env_step = false);

// The episodes of a file of one log (read_foreign_logs).
std::vector<ForeignEpisode> read_foreign_episodes(ForeignFormat format, const std::string& path);

// One iteration of a binned run.
struct ForeignIteration {
  std::int64_t env_steps = 0;  // env steps at the end of the iteration
  double mean_return = -1.0;   // mean return of the episodes that ended in it; -1 if none did
  std::int64_t episodes = 0;   // how many ended in it
};

// Bins episodes into ceil(steps / steps_per_iteration) iterations (see the header comment); also
// sets each episode's iteration in `iteration_of` (same order as `episodes`). Throws InputError
// naming `source` if an episode ends after `steps` (naming --cut-at-steps), or if the returns of
// the run are so large that their sum overflows.
std::vector<ForeignIteration> bin_foreign_episodes(const std::vector<ForeignEpisode>& episodes,
                                                   std::int64_t steps, int steps_per_iteration,
                                                   const std::string& source,
                                                   std::vector<std::int64_t>& iteration_of);

// What to convert.
struct ForeignConversion {
  ForeignFormat format = ForeignFormat::monitor;
  std::vector<std::string> files;  // the logs; replicate r is the r-th agent they group into
  std::string study;               // the study written (its name; a file name's stem)
  std::string algo;                // the cell the runs stand for: a preset (e.g. "ppo")
  std::string env;                 // and an env id of ours (e.g. "Hopper-v2")
  std::string implementation;      // their label: runs' algo, numerics_version "foreign:<label>"
  std::string run_env;             // their env id for runs.csv ("" = env)
  std::int64_t steps = 0;          // their nominal budget (0: not given; with a cut, only stated:
                                   // SB3 trains on to the end of the rollout that passes it)
  std::int64_t cut_at_steps = 0;   // the budget compared: later episodes dropped (0: steps)
  ForeignGrouping grouping = ForeignGrouping::automatic;  // which files are one agent
  bool allow_env_mismatch = false;      // convert a file whose header names another env
  bool wandb_step_is_env_step = false;  // a W&B export's `Step` column counts env steps
  int steps_per_iteration = 2048;       // T, env steps per iteration (ours: 2048)
  int time_limit = 1000;                // an episode this long reached the time limit (0: none did)
  std::string paper_table;              // the study's paper_table ("" = none)
  std::string out_dir;                  // the results directory written (replaced whole)
};

// What was written.
struct ForeignSummary {
  int files = 0;                   // input files
  int runs = 0;                    // agents
  std::int64_t episodes = 0;       // episodes kept over all agents
  int iterations = 0;              // iterations per run
  std::int64_t budget = 0;         // the env-step budget of the study written
  BudgetCut cut;                   // what --cut-at-steps dropped, over all agents
  int runs_cut = 0;                // agents of which it dropped an episode
  std::vector<std::string> notes;  // one line each: merged env files, sampled exports
};

// Writes out_dir/{studies/<study>.toml, runs.csv, study_runs.csv, iterations.csv, episodes.csv},
// replacing out_dir whole; an out_dir that holds anything but an earlier conversion (e.g. an
// export of ours) is refused. A run's seed is its replicate (the files do not say theirs); every
// episode up to the budget is kept. A monitor header's env_id must be --run-env (or, without it,
// of --env's task), unless allow_env_mismatch; a run without an episode is refused (an empty log
// is not a finished run). The study's description and each run's code_version state the files
// and the cut. Throws InputError naming the option or file on bad input, before anything is
// written.
ForeignSummary convert_foreign_runs(const ForeignConversion& conversion);

}  // namespace codelevel::results
