// The Slurm array job of `codelevel slurm`: task K of 1..N runs `codelevel sweep --shard K/N`
// into its own store DIR/shard-K-of-N.db; `codelevel merge DIR/shard-*-of-N.db --into results.db`
// combines them afterwards. Tasks checkpoint on SIGTERM (sent 120 s before the time limit) and
// resume when resubmitted.
#pragma once

#include <string>
#include <vector>

namespace codelevel::harness {

// What the array job runs.
struct SlurmJob {
  std::string binary;                     // absolute path of the codelevel executable
  std::string study;                      // --study argument (name, or absolute path)
  std::string study_name;                 // the study's name (job name)
  int shards = 1;                         // N
  int cpus_per_task = 1;                  // --cpus-per-task, also the sweep's --jobs
  std::string out_dir;                    // absolute directory for shard stores and logs
  std::string time_limit;                 // --time ("" = partition default)
  std::string partition;                  // --partition ("" = default)
  std::string mem;                        // --mem, e.g. 4G ("" = the partition's default)
  std::string account;                    // --account ("" = the user's default)
  std::string qos;                        // --qos ("" = default)
  std::vector<std::string> sbatch_lines;  // extra #SBATCH options as given, e.g. --gres=gpu:1
  std::string data_dir;                   // CODELEVEL_DATA_DIR to export ("" = binary's default)
  std::vector<std::string> sweep_args;    // extra sweep arguments (overrides)
};

// Quotes `s` for a POSIX shell (single quotes).
std::string shell_quote(const std::string& s);

// True if `t` is a valid sbatch --time value (M, M:S, H:M:S, D-H, D-H:M, D-H:M:S, UNLIMITED).
bool is_slurm_time(const std::string& t);

// The --time of a script when none is given: a day. A task stopped by its limit checkpoints and
// resumes when resubmitted, so the limit bounds a submission, not the work.
inline constexpr const char* kDefaultSlurmTime = "24:00:00";

// True if `m` is a valid sbatch --mem value: a whole number with an optional K, M, G or T.
bool is_slurm_memory(const std::string& m);

// The --time to suggest for tasks whose slowest is predicted to take `seconds`: 1.5 x that,
// rounded up to whole hours, at least 1 hour, as D-HH:MM:SS or HH:MM:SS.
std::string suggested_slurm_time(double seconds);

// Throws InputError naming the option unless every value of `job` is safe in the script:
// --time in a Slurm format, --mem a size, --partition, --account, --qos and the study name in a
// safe charset, each --sbatch-line an option ("-..."), no control characters anywhere, and no
// '"', '\' or '%' in the output directory (an #SBATCH path).
void validate_slurm_job(const SlurmJob& job);

// The sbatch script text (validate_slurm_job first). Every value interpolated into a shell line is
// single-quoted; the #SBATCH lines hold only validated values and the double-quoted output path.
std::string slurm_script(const SlurmJob& job);

}  // namespace codelevel::harness
