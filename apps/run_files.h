// The files `codelevel train` writes into its output directory (documented in README.md).
#pragma once

#include <string>
#include <vector>

#include "algos/trainer.h"
#include "common/append_file.h"
#include "harness/agent_driver.h"

namespace codelevel::cli {

// Writer of one run directory: config.toml, metrics.csv, episodes.csv, summary.toml, and
// checkpoint.bin (with --checkpoint-every); the RunSink of `codelevel train`. Every file but the
// growing metrics.csv is written whole under a temporary name and renamed into place; every write
// is checked, a failed one throws FileWriteError naming the file (common/file_write_error.h).
class RunFiles : public harness::RunSink {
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
  // Appends one iteration's row to metrics.csv (written at once).
  void append_iteration(const IterationMetrics& m);
  // Writes every completed episode to episodes.csv.
  void write_episodes(const std::vector<EpisodeRecord>& episodes);
  // Writes summary.toml for a finished run.
  void write_summary(double final5, double max_score, double seconds);
  // Writes summary.toml for a diverged run.
  void write_failure(const std::string& reason);

  // Sets whether checkpoint.bin is written (at checkpoint boundaries and at the end).
  void set_checkpointing(bool on) { checkpointing_ = on; }
  // RunSink: appends the iteration's row to metrics.csv.
  void iteration_done(const Trainer& trainer, const IterationMetrics& m) override;
  // RunSink: writes checkpoint.bin.
  void checkpoint(const Trainer& trainer) override;
  // RunSink: writes episodes.csv and, when checkpointing, the final checkpoint.bin.
  void finished(const Trainer& trainer) override;
  // RunSink: writes the failure summary.toml.
  void failed(const Trainer& trainer, const std::string& reason, int iterations_kept) override;
  // RunSink: nothing (`train` has no stop flag).
  void interrupted(const Trainer& trainer) override;

 private:
  std::string dir_;
  std::string hash_;
  std::uint64_t seed_;
  AppendFile metrics_;
  bool checkpointing_ = false;
};

}  // namespace codelevel::cli
