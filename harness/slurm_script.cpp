#include "harness/slurm_script.h"

#include <sstream>

namespace codelevel::harness {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

std::string slurm_script(const SlurmJob& job) {
  const std::string n = std::to_string(job.shards);
  const std::string dir = job.out_dir;
  std::ostringstream o;
  o << "#!/bin/bash\n";
  o << "# codelevel study '" << job.study_name << "' as a Slurm array of " << n
    << " shards (written by `codelevel slurm`).\n";
  o << "# Submit:  sbatch <this file>\n";
  o << "# Then:    " << shell_quote(job.binary) << " merge " << shell_quote(dir) << "/shard-*-of-"
    << n << ".db --into results.db\n";
  o << "# A task stopped by its time limit checkpoints (SIGTERM) and resumes when resubmitted.\n";
  o << "#SBATCH --job-name=codelevel-" << job.study_name << "\n";
  o << "#SBATCH --array=1-" << n << "\n";
  o << "#SBATCH --ntasks=1\n";
  o << "#SBATCH --cpus-per-task=" << job.cpus_per_task << "\n";
  o << "#SBATCH --output=" << dir << "/slurm-%A_%a.out\n";
  o << "#SBATCH --signal=B:TERM@120\n";
  if (!job.time_limit.empty()) o << "#SBATCH --time=" << job.time_limit << "\n";
  if (!job.partition.empty()) o << "#SBATCH --partition=" << job.partition << "\n";
  o << "set -euo pipefail\n";
  if (!job.data_dir.empty()) o << "export CODELEVEL_DATA_DIR=" << shell_quote(job.data_dir) << "\n";
  o << "K=\"${SLURM_ARRAY_TASK_ID:?not running as a Slurm array task}\"\n";
  o << "exec " << shell_quote(job.binary) << " sweep --study " << shell_quote(job.study)
    << " --shard \"$K/" << n << "\" --jobs " << job.cpus_per_task << " --store " << shell_quote(dir)
    << "/shard-\"$K\"-of-" << n << ".db";
  for (const auto& a : job.sweep_args) o << " " << shell_quote(a);
  o << "\n";
  return o.str();
}

}  // namespace codelevel::harness
