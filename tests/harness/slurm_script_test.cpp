// The generated sbatch script is safe for any option value: unsafe values (a newline in any field,
// a --time that is not a Slurm time, a --partition outside its charset) are InputErrors, and every
// accepted value, however hostile ($(...), backticks, quotes, ';', '&', spaces), reaches the
// command as one literal argument. The script is run under bash with the codelevel binary replaced
// by a stub that records its arguments; no marker file may appear (the `slurm` command's options
// and a real shard: tests/apps/slurm_script_cli_test.cpp).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "common/error.h"
#include "harness/slurm_script.h"
#include "harness_test_util.h"

namespace codelevel::harness {

using namespace results;
namespace {

using testing::read_file;
using testing::TempDir;
using testing::write_file;

// Every file below `root` (relative paths), sorted.
std::vector<std::string> tree(const std::string& root) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    out.push_back(std::filesystem::relative(e.path(), root).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Splits NUL-terminated records.
std::vector<std::string> records(const std::string& bytes) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : bytes) {
    if (c == '\0') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  return out;
}

// The arguments of one "#SBATCH" line as sbatch reads them (quotes group, backslash escapes).
std::vector<std::string> sbatch_arguments(const std::string& line) {
  std::vector<std::string> args;
  std::size_t i = std::string("#SBATCH").size();
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i >= line.size()) break;
    std::string a;
    char quote = '\0';
    for (; i < line.size() && (quote || !std::isspace(static_cast<unsigned char>(line[i]))); ++i) {
      const char c = line[i];
      if (c == '\\' && i + 1 < line.size()) {
        a += line[++i];
      } else if (quote && c == quote) {
        quote = '\0';
      } else if (!quote && (c == '"' || c == '\'')) {
        quote = c;
      } else {
        a += c;
      }
    }
    args.push_back(a);
  }
  return args;
}

// Hostile but acceptable values: no control characters.
const char* kHostile = "x $(touch M1) `touch M2` ';touch M3;' & touch M4 | touch M5 ; #";

SlurmJob hostile_job(const TempDir& dir) {
  SlurmJob job;
  const std::string bin_dir = dir / (std::string("bin ") + kHostile + " \"q\"");
  const std::string out_dir = dir / (std::string("out ") + kHostile);
  std::filesystem::create_directories(bin_dir);
  std::filesystem::create_directories(out_dir);
  job.binary = bin_dir + "/codelevel";
  // The stub records its arguments and CODELEVEL_DATA_DIR, NUL-separated.
  write_file(job.binary, "#!/bin/bash\nprintf '%s\\0' \"$CODELEVEL_DATA_DIR\" \"$@\" > " +
                             shell_quote(dir / "argv.bin") + "\n");
  chmod(job.binary.c_str(), 0755);
  job.study = dir / (std::string("study ") + kHostile + ".toml");
  job.study_name = "t";
  job.shards = 3;
  job.cpus_per_task = 2;
  job.out_dir = out_dir;
  job.time_limit = "1-12:00:00";
  job.partition = "gpu,cpu_long";
  job.data_dir = dir / (std::string("data ") + kHostile + " \"dq\" \\");
  job.sweep_args = {"--set", std::string("x=") + kHostile, "--envs", "a'b\"c\\d$HOME"};
  return job;
}

TEST(SlurmScript, HostileValuesReachTheCommandLiterally) {
  TempDir dir;
  const SlurmJob job = hostile_job(dir);
  const std::string script = slurm_script(job);
  write_file(dir / "job.sbatch", script);
  const auto before = tree(dir.path());

  // The #SBATCH block is contiguous, before the first command, and parses as intended.
  std::istringstream lines(script);
  std::string line;
  bool commands_started = false;
  std::vector<std::vector<std::string>> directives;
  while (std::getline(lines, line)) {
    if (line.rfind("#SBATCH", 0) == 0) {
      EXPECT_FALSE(commands_started) << line;
      directives.push_back(sbatch_arguments(line));
    } else if (!line.empty() && line[0] != '#') {
      commands_started = true;
    }
  }
  const std::vector<std::vector<std::string>> expected_directives = {
      {"--job-name=codelevel-t"},
      {"--array=1-3"},
      {"--ntasks=1"},
      {"--cpus-per-task=2"},
      {"--output=" + job.out_dir + "/slurm-%A_%a.out"},
      {"--signal=B:TERM@120"},
      {"--time=1-12:00:00"},
      {"--partition=gpu,cpu_long"}};
  EXPECT_EQ(directives, expected_directives);

  const auto r = testing::run_shell("cd " + shell_quote(dir.path()) +
                                    " && SLURM_ARRAY_TASK_ID=2 bash job.sbatch");
  ASSERT_EQ(r.status, 0) << r.out;
  std::vector<std::string> expected = {
      job.data_dir, "sweep",  "--study", job.study, "--shard",
      "2/3",        "--jobs", "2",       "--store", job.out_dir + "/shard-2-of-3.db"};
  expected.insert(expected.end(), job.sweep_args.begin(), job.sweep_args.end());
  EXPECT_EQ(records(read_file(dir / "argv.bin")), expected);
  // Nothing else ran: the only new file is the stub's record.
  auto after = tree(dir.path());
  after.erase(std::remove(after.begin(), after.end(), "argv.bin"), after.end());
  EXPECT_EQ(after, before);
}

TEST(SlurmScript, UnsafeValuesAreInputErrors) {
  TempDir dir;
  const SlurmJob good = hostile_job(dir);
  auto rejects = [&](const std::string& what, auto mutate) {
    SlurmJob job = good;
    mutate(job);
    EXPECT_THROW(slurm_script(job), InputError) << what;
  };
  const std::string nl = "\ntouch MARK";
  rejects("time newline", [&](SlurmJob& j) { j.time_limit = "1:00:00" + nl; });
  rejects("time text", [](SlurmJob& j) { j.time_limit = "soon"; });
  rejects("time fields", [](SlurmJob& j) { j.time_limit = "1:2:3:4"; });
  rejects("time subst", [](SlurmJob& j) { j.time_limit = "$(touch MARK)"; });
  rejects("partition newline", [&](SlurmJob& j) { j.partition = "p" + nl; });
  rejects("partition ;", [](SlurmJob& j) { j.partition = "p;touch MARK"; });
  rejects("partition space", [](SlurmJob& j) { j.partition = "p --wrap=x"; });
  rejects("dir newline", [&](SlurmJob& j) { j.out_dir += nl; });
  rejects("dir quote", [](SlurmJob& j) { j.out_dir += "\""; });
  rejects("dir backslash", [](SlurmJob& j) { j.out_dir += "\\"; });
  rejects("dir percent", [](SlurmJob& j) { j.out_dir += "%j"; });
  rejects("dir carriage return", [](SlurmJob& j) { j.out_dir += "\rx"; });
  rejects("binary newline", [&](SlurmJob& j) { j.binary += nl; });
  rejects("study newline", [&](SlurmJob& j) { j.study += nl; });
  rejects("data dir newline", [&](SlurmJob& j) { j.data_dir += nl; });
  rejects("sweep arg newline", [&](SlurmJob& j) { j.sweep_args.push_back("x" + nl); });
  rejects("study name", [](SlurmJob& j) { j.study_name = "t;touch MARK"; });
  for (const char* t : {"30", "30:00", "12:00:00", "2-12", "2-12:30", "2-12:30:00", "UNLIMITED"}) {
    SlurmJob job = good;
    job.time_limit = t;
    EXPECT_NO_THROW(slurm_script(job)) << t;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "MARK"));
}

}  // namespace
}  // namespace codelevel::harness
