// The episodes of another implementation's log as the conversion reads them
// (results/foreign_runs.h): one log per env file (a monitor.csv) or per run (a CleanRL CSV, a
// TensorBoard or W&B export).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace codelevel::results {

// One episode of a foreign run.
struct ForeignEpisode {
  std::int64_t end_step = 0;  // env steps of the agent when the episode ended (>= 1)
  std::int64_t length = 0;    // env steps of the episode (0: the format does not say)
  double ret = 0.0;           // its (undiscounted, unscaled) return
  double time = std::numeric_limits<double>::quiet_NaN();  // its monitor `t` (NaN: none)
};

// One log: a file, or one run of a file that holds several (a W&B panel export).
struct ForeignLog {
  std::string source;                    // the file, and for a W&B export the run's column
  std::string env_id;                    // the env id its header names ("": it names none)
  std::optional<double> t_start;         // the wall time a monitor's `t` counts from
  std::vector<ForeignEpisode> episodes;  // in file order
};

}  // namespace codelevel::results
