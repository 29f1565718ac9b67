// Numbers other implementations publish for the paper's tasks
// (reference/published/other-implementations.toml): per source, its implementation, where the
// numbers are printed and what they measure, and per (our preset, our env id) the mean and
// standard deviation over its seeds. None follows the paper's protocol; a report sets them beside
// our agents under the score definition nearest to their metric as context, without a verdict.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "stats/scores.h"

namespace codelevel::stats {

// One published number: a mean over seeds and its standard deviation.
struct PublishedValue {
  double mean = 0;  // mean over seeds (episode return)
  double sd = 0;    // standard deviation over seeds (episode return)
};

// One source of published numbers.
struct PublishedSource {
  std::string id;               // the name a study's [report] published uses
  std::string implementation;   // whose code
  std::string citation;         // where the numbers are printed, and their definition there
  std::string env_version;      // the task versions they ran ("v2", "v3", "v4")
  int seeds = 0;                // agents per number
  std::int64_t steps = 0;       // env steps per agent
  Score score = Score::final5;  // our score definition nearest to their metric
  std::string metric;           // their metric, in words
  // preset name -> our env id -> value, for the cells the source reports.
  std::map<std::string, std::map<std::string, PublishedValue>> results;
};

// Loads a file of sources; throws InputError naming the file (and line) on a missing key, a
// wrong type, a duplicate id, seeds below 1 or a negative sd.
std::vector<PublishedSource> load_published_sources(const std::string& path);

// The suite's file, data_path("reference/published/other-implementations.toml").
std::vector<PublishedSource> load_published_sources();

}  // namespace codelevel::stats
