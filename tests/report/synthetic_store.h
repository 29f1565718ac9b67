// Builds small result stores for the report tests: results/schema.sql executed on a new SQLite
// file, then studies and runs with chosen per-iteration returns, episodes and diagnostics.
#pragma once

#include <sqlite3.h>

#include <optional>
#include <string>
#include <vector>

namespace codelevel::report::testing {

// One synthetic agent.
struct SyntheticRun {
  std::string study;                // runs.study
  std::string cell;                 // runs.cell
  std::string algo;                 // runs.algo
  std::string env;                  // runs.env
  int replicate = 0;                // runs.replicate
  std::optional<long long> seed;    // runs.seed (absent: 1000 + replicate)
  std::string run_id;               // runs.run_id ("" = synthetic_run_id of study, cell, replicate)
  std::string status = "finished";  // runs.status
  std::string failure_reason;       // runs.failure_reason
  std::vector<double> mean_returns;  // iterations.mean_return per iteration (NaN: text 'NaN')
  std::vector<double> episodes;      // episodes.return in completion order (NaN: text 'NaN'),
                                     // two per iteration, 1000 steps long
  bool episodes_truncated = false;   // episodes.truncated of every episode
  bool diagnostics = false;          // write train and heldout diagnostics every 2 iterations
  std::string config_toml = "step = \"ppo\"\nclip_eps = 0.2\n";  // runs.config_toml
  std::string config_hash;                            // runs.config_hash ("" = "cfg-<algo>")
  std::string numerics_version = "test0001+float32";  // runs.numerics_version
  double seconds = 12.5;                              // runs.seconds
  std::optional<double> cpu_seconds;                  // runs.cpu_seconds (absent: NULL)
};

// A new store file with the schema and meta.format.
class SyntheticStore {
 public:
  // Creates (overwrites) `path`; `format` is meta.format.
  explicit SyntheticStore(const std::string& path, const std::string& format = "codelevel-store-3");
  ~SyntheticStore();
  SyntheticStore(const SyntheticStore&) = delete;
  SyntheticStore& operator=(const SyntheticStore&) = delete;

  // Records a study definition in the studies table.
  void add_study(const std::string& name, const std::string& definition);
  // Inserts one run with its iterations, episodes and diagnostics; returns its run id.
  std::string add_run(const SyntheticRun& run);
  // Lists run `run_id` in study_runs as replicate `replicate` of `cell` of `study` (a study with
  // study_runs rows is read through them: a run may belong to several studies).
  void add_study_run(const std::string& study, const std::string& run_id, const std::string& cell,
                     int replicate);
  // Sets runs.config_toml of every run stored as `cell` (runs.cell; the resolved configuration
  // reports read, e.g. report/inert_switches.h).
  void set_config(const std::string& cell, const std::string& config_toml);

 private:
  void exec(const std::string& sql);
  sqlite3* db_ = nullptr;
};

// The run id add_run gives the run of `study`, `cell` and `replicate`.
std::string synthetic_run_id(const std::string& study, const std::string& cell, int replicate);

// The text of a file.
std::string read_text(const std::string& path);

// Writes `text` to `path`.
void write_text(const std::string& path, const std::string& text);

// A fresh empty temporary directory.
std::string temp_dir(const std::string& tag);

}  // namespace codelevel::report::testing
