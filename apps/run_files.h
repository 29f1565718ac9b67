// The files `codelevel train` writes into its output directory (documented in README.md).
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "algos/trainer.h"

namespace codelevel::cli {

// Writer of one run directory: config.toml, metrics.csv, episodes.csv, summary.toml.
class RunFiles {
 public:
  // Creates `dir` and writes config.toml and the metrics.csv header.
  RunFiles(const std::string& dir, const TrainConfig& config, std::uint64_t seed);
  // Appends one iteration's row to metrics.csv (flushed).
  void append_iteration(const IterationMetrics& m);
  // Writes every completed episode to episodes.csv.
  void write_episodes(const std::vector<EpisodeRecord>& episodes);
  // Writes summary.toml for a finished run.
  void write_summary(double final5, double max_score, double seconds);
  // Writes summary.toml for a diverged run.
  void write_failure(const std::string& reason);

 private:
  std::string dir_;
  std::string hash_;
  std::uint64_t seed_;
  std::ofstream metrics_;
};

}  // namespace codelevel::cli
