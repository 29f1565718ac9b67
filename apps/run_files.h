// The files `codelevel train` writes into its output directory (documented in README.md).
#pragma once

#include <fstream>
#include <string>
#include <vector>

#include "algos/trainer.h"

namespace codelevel::cli {

// Writer of one run directory: config.toml, metrics.csv, episodes.csv, summary.toml, and
// checkpoint.bin (with --checkpoint-every).
class RunFiles {
 public:
  // Creates `dir` and writes config.toml and the metrics.csv header. With `resume`, the directory
  // must hold a run of the same configuration and seed (else InputError); nothing is rewritten.
  RunFiles(const std::string& dir, const TrainConfig& config, std::uint64_t seed,
           bool resume = false);
  // Resume: keeps the header and the first `iterations` rows of metrics.csv (atomically), opens
  // it for appending and returns those rows' mean_return values.
  std::vector<double> resume_metrics(int iterations);
  // Writes Trainer::checkpoint() bytes to checkpoint.bin, sealed with a checksum
  // (harness/checkpoint_seal.h), atomically (temp file + rename).
  void write_checkpoint(const std::string& bytes);
  // The Trainer::checkpoint() bytes of checkpoint.bin; throws InputError naming the file if it is
  // missing, truncated or fails its checksum.
  std::string read_checkpoint() const;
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
