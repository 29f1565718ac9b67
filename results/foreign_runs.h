// Episode logs of another implementation as a results directory of the exchange format
// (reference/results/README.md, "Runs of another implementation"), so that `codelevel import` and
// `codelevel report` take them as they are: baselines/Stable-Baselines3 `monitor.csv` files (a
// `#{...}` line, then `r,l,t`: return, length, wall time per episode) and CleanRL-style CSV files
// (`global_step` and `episodic_return`, or `charts/episodic_return` as openrlbenchmark's
// run_df.csv writes it, with `episodic_length` or `charts/episodic_length`). One file is one agent.
//
// Episodes are binned into iterations of steps_per_iteration env steps by the step at which they
// ended: iteration k holds the episodes ending in (k T, (k + 1) T], its env_steps is
// min((k + 1) T, steps) and its mean_return the mean of their returns (-1 if none ended), as our
// own iterations are; so final5, max and last100 (stats/scores.h) mean for these runs what they
// mean for ours. In a monitor file an episode ends at the sum of the lengths so far (one env per
// file); in a CleanRL file at its global_step (summed over the vectorised envs, as CleanRL counts).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace codelevel::results {

// The file formats read.
enum class ForeignFormat { monitor, cleanrl };

// Parses "monitor" or "cleanrl"; throws InputError naming `option` otherwise.
ForeignFormat parse_foreign_format(const std::string& text, const std::string& option);

// One episode of a foreign run.
struct ForeignEpisode {
  std::int64_t end_step = 0;  // env steps of the agent when the episode ended (>= 1)
  std::int64_t length = 0;    // env steps of the episode
  double ret = 0.0;           // its (undiscounted, unscaled) return
};

// The episodes of one file, in file order; throws InputError naming the file and line on a
// missing column, a non-numeric or non-finite field, a length < 1 or a step that goes back.
std::vector<ForeignEpisode> read_foreign_episodes(ForeignFormat format, const std::string& path);

// One iteration of a binned run.
struct ForeignIteration {
  std::int64_t env_steps = 0;  // env steps at the end of the iteration
  double mean_return = -1.0;   // mean return of the episodes that ended in it; -1 if none did
  std::int64_t episodes = 0;   // how many ended in it
};

// Bins episodes into ceil(steps / steps_per_iteration) iterations (see the header comment); also
// sets each episode's iteration in `iteration_of` (same order as `episodes`). Throws InputError
// naming `source` if an episode ends after `steps`.
std::vector<ForeignIteration> bin_foreign_episodes(const std::vector<ForeignEpisode>& episodes,
                                                   std::int64_t steps, int steps_per_iteration,
                                                   const std::string& source,
                                                   std::vector<std::int64_t>& iteration_of);

// What to convert.
struct ForeignConversion {
  ForeignFormat format = ForeignFormat::monitor;
  std::vector<std::string> files;  // one agent per file; replicate r is the r-th file
  std::string study;               // the study written (its name; a file name's stem)
  std::string algo;                // the cell the runs stand for: a preset (e.g. "ppo")
  std::string env;                 // and an env id of ours (e.g. "Hopper-v2")
  std::string implementation;      // their label: runs' algo, numerics_version "foreign:<label>"
  std::string run_env;             // their env id for runs.csv ("" = env)
  std::int64_t steps = 0;          // the env-step budget every agent trained for
  int steps_per_iteration = 2048;  // T, env steps per iteration (ours: 2048)
  int time_limit = 1000;           // an episode this long reached the time limit (0: none did)
  std::string paper_table;         // the study's paper_table ("" = none)
  std::string out_dir;             // the results directory written (replaced whole)
};

// What was written.
struct ForeignSummary {
  int runs = 0;               // agents (files)
  std::int64_t episodes = 0;  // episodes over all files
  int iterations = 0;         // iterations per run
};

// Writes out_dir/{studies/<study>.toml, runs.csv, study_runs.csv, iterations.csv, episodes.csv},
// replacing out_dir whole; an out_dir that holds anything but an earlier conversion (e.g. an
// export of ours) is refused. A run's seed is its replicate (the files do not say theirs); every
// episode is kept. Throws InputError naming the option or file on bad input, before anything is
// written.
ForeignSummary convert_foreign_runs(const ForeignConversion& conversion);

}  // namespace codelevel::results
