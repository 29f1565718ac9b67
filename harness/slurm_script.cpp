#include "harness/slurm_script.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <regex>
#include <sstream>
#include <string_view>

#include "common/error.h"

namespace codelevel::harness {
namespace {

// Throws InputError naming `option` if `value` holds a control character (a newline would end a
// comment or #SBATCH line and start a shell command).
void reject_control_characters(const std::string& option, const std::string& value) {
  for (char c : value) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      throw InputError(option + " must not contain control characters (newline, tab, ...)");
    }
  }
}

// `value` for an error message: control characters as \n, \t or \xHH, so the message is one line.
std::string printable(const std::string& value) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (char c : value) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += std::string("\\x") + hex[u >> 4] + hex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

// Throws InputError unless every character of `value` is a letter, a digit or one of `extra`.
void require_charset(const std::string& option, const std::string& value, const char* extra,
                     const std::string& allowed) {
  for (char c : value) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) ||
                    std::string_view(extra).find(c) != std::string_view::npos;
    if (!ok) throw InputError(option + " '" + printable(value) + "' may only contain " + allowed);
  }
}

}  // namespace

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

bool is_slurm_time(const std::string& t) {
  // sbatch --time: M, M:S, H:M:S, D-H, D-H:M, D-H:M:S, or INFINITE / UNLIMITED.
  static const std::regex kTime(R"(\d{1,9}(:\d{1,9}){0,2}|\d{1,9}-\d{1,9}(:\d{1,9}){0,2})");
  return t == "INFINITE" || t == "UNLIMITED" || std::regex_match(t, kTime);
}

bool is_slurm_memory(const std::string& m) {
  static const std::regex kMemory(R"(\d{1,12}[KMGT]?)");
  return std::regex_match(m, kMemory);
}

std::string suggested_slurm_time(double seconds) {
  const double s = std::max(seconds, 0.0) * 1.5;
  const long hours = std::max(1L, static_cast<long>(std::ceil(s / 3600.0)));
  const long days = hours / 24;
  char text[32];
  if (days > 0) {
    std::snprintf(text, sizeof text, "%ld-%02ld:00:00", days, hours % 24);
  } else {
    std::snprintf(text, sizeof text, "%02ld:00:00", hours);
  }
  return text;
}

void validate_slurm_job(const SlurmJob& job) {
  if (job.shards < 1) throw InputError("--shards must be >= 1, got " + std::to_string(job.shards));
  if (job.cpus_per_task < 1) {
    throw InputError("--cpus-per-task must be >= 1, got " + std::to_string(job.cpus_per_task));
  }
  if (job.study_name.empty()) throw InputError("the study name is empty");
  require_charset("study name", job.study_name, "-_.", "letters, digits, '-', '_' and '.'");
  if (!job.time_limit.empty() && !is_slurm_time(job.time_limit)) {
    throw InputError("--time '" + printable(job.time_limit) +
                     "' is not a Slurm time (M, M:S, H:M:S, D-H, D-H:M, D-H:M:S, UNLIMITED)");
  }
  if (!job.partition.empty()) {
    require_charset("--partition", job.partition, "-_.,", "letters, digits, '-', '_', '.', ','");
  }
  if (!job.mem.empty() && !is_slurm_memory(job.mem)) {
    throw InputError("--mem '" + printable(job.mem) +
                     "' is not a Slurm memory size (a whole number with K, M, G or T, e.g. 4G)");
  }
  if (!job.account.empty()) {
    require_charset("--account", job.account, "-_.", "letters, digits, '-', '_', '.'");
  }
  if (!job.qos.empty()) require_charset("--qos", job.qos, "-_.", "letters, digits, '-', '_', '.'");
  for (const std::string& line : job.sbatch_lines) {
    reject_control_characters("--sbatch-line", line);
    if (line.rfind("-", 0) != 0) {
      throw InputError("--sbatch-line '" + line +
                       "' is not an sbatch option (it must start with '-', e.g. --gres=gpu:1; "
                       "'#SBATCH ' is written before it)");
    }
  }
  reject_control_characters("--dir", job.out_dir);
  for (char c : job.out_dir) {
    if (c == '"' || c == '\\' || c == '%') {
      throw InputError("--dir '" + printable(job.out_dir) +
                       "' must not contain '\"', '\\' or '%' (it is an #SBATCH --output path)");
    }
  }
  reject_control_characters("the codelevel executable path", job.binary);
  reject_control_characters("--study", job.study);
  reject_control_characters("CODELEVEL_DATA_DIR", job.data_dir);
  for (const auto& a : job.sweep_args) {
    reject_control_characters("option '" + printable(a) + "'", a);
  }
}

std::string slurm_script(const SlurmJob& job) {
  validate_slurm_job(job);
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
  o << "#SBATCH --output=\"" << dir << "/slurm-%A_%a.out\"\n";
  o << "#SBATCH --signal=B:TERM@120\n";
  if (!job.time_limit.empty()) o << "#SBATCH --time=" << job.time_limit << "\n";
  if (!job.partition.empty()) o << "#SBATCH --partition=" << job.partition << "\n";
  if (!job.mem.empty()) o << "#SBATCH --mem=" << job.mem << "\n";
  if (!job.account.empty()) o << "#SBATCH --account=" << job.account << "\n";
  if (!job.qos.empty()) o << "#SBATCH --qos=" << job.qos << "\n";
  for (const std::string& line : job.sbatch_lines) o << "#SBATCH " << line << "\n";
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
