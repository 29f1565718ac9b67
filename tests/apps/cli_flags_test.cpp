// The codelevel command's flags as a stranger types them: empty values, repeated list items,
// output paths that are a store or a file, absurd numbers and control characters are each one
// line naming the input with exit status 2, and nothing stored is changed. Each test is a finding
// of the command-line review (README, harness/README.md "Exit statuses").
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_run.h"

namespace {

using codelevel::testing::Result;
using codelevel::testing::run;

// Expects exit status 2 and exactly one line that says "error" and contains `needle`.
void expect_input_error(const std::string& args, const std::string& needle) {
  const Result r = run(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << args << "\n" << r.output;
  EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(needle), std::string::npos) << args << "\n" << r.output;
}

// A fresh directory under the test's temporary directory.
std::string fresh_dir(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "/cli_flags_" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The whole content of `path`.
std::string slurp(const std::string& path) {
  std::stringstream s;
  s << std::ifstream(path, std::ios::binary).rdbuf();
  return s.str();
}

// A monitor.csv of one agent: `episodes` episodes of 1000 steps, return 100 each.
void write_monitor(const std::string& path, int episodes) {
  std::ofstream f(path);
  f << "#{\"t_start\": 1700000000.0, \"env_id\": \"Hopper-v2\"}\nr,l,t\n";
  for (int e = 1; e <= episodes; ++e) f << "100.0,1000," << e << ".0\n";
}

// An empty value used to read as the option's absence: train wrote to its default directory,
// status listed every study, slurm dropped the time limit, export-scores used the study's score.
TEST(CliFlags, EmptyOptionValueIsAnError) {
  const std::string dir = fresh_dir("empty");
  expect_input_error("train --algo ppo --env Hopper-v2 --steps 2048 --out ''",
                     "--out is empty (give it a value, or leave the option out)");
  expect_input_error("status --store " + dir + "/never.db --study ''", "--study is empty");
  expect_input_error("slurm --study quick --shards 4 --time ''", "--time is empty");
  expect_input_error("slurm --study quick --shards 4 --mem ''", "--mem is empty");
  expect_input_error("export-scores --store " + dir + "/never.db --study quick --score '' --out " +
                         dir + "/scores",
                     "--score is empty");
  expect_input_error("report --store " + dir + "/never.db --study quick --out ''",
                     "--out is empty");
  expect_input_error("sweep --study quick --store '' --estimate", "--store is empty");
}

// A repeated --envs item was blamed on the study file ("study .../quick.toml: env 'Hopper-v2'
// listed twice"); the error now names the flag.
TEST(CliFlags, RepeatedOverrideItemNamesTheFlag) {
  const std::string dir = fresh_dir("repeated");
  expect_input_error(
      "sweep --study quick --store " + dir + "/never.db --envs Hopper-v2,Hopper-v2 --estimate",
      "--envs: 'Hopper-v2' listed twice in 'Hopper-v2,Hopper-v2'");
  expect_input_error("slurm --study quick --shards 2 --algos ppo,trpo,ppo",
                     "--algos: 'ppo' listed twice in 'ppo,trpo,ppo'");
  EXPECT_FALSE(std::filesystem::exists(dir + "/never.db"));
}

// `sweep --estimate --checkpoint-every 0` printed an estimate for a sweep that refuses to start;
// --progress-every 0 was reported as "got 0.000000".
TEST(CliFlags, SweepEstimateChecksWhatTheSweepChecks) {
  const std::string dir = fresh_dir("estimate");
  expect_input_error(
      "sweep --study quick --store " + dir + "/never.db --estimate --checkpoint-every 0",
      "--checkpoint-every must be >= 1, got 0");
  for (const std::string v : {"0", "-0.5"}) {
    const Result r = run("sweep --study quick --store " + dir + "/never.db --progress-every " + v);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(r.output.ends_with("--progress-every must be a positive number of seconds, got " +
                                   v + "\n"))
        << r.output;
  }
}

// `env replay --out results.db` replaced the store with a CSV.
TEST(CliFlags, EnvReplayDoesNotReplaceAStore) {
  const std::string dir = fresh_dir("replay");
  const std::string store = dir + "/results.db";
  {
    std::ofstream f(store, std::ios::binary);
    f.write("SQLite format 3\0", 16);
    f << std::string(4080, 'x');
  }
  const std::string before = slurp(store);
  expect_input_error("env replay --env Hopper-v2 --actions zero --steps 3 --out " + store,
                     "--out '" + store + "' is an SQLite database");
  EXPECT_EQ(slurp(store), before);
  // A CSV that is not a store is replaced as before.
  const std::string csv = dir + "/r.csv";
  std::ofstream(csv) << "old\n";
  EXPECT_EQ(run("env replay --env Hopper-v2 --actions zero --steps 3 --out " + csv).status, 0);
  EXPECT_EQ(slurp(csv).rfind("step,reward,", 0), 0u);
}

// `report --out FILE` failed with exit status 1 (the machine's) and Boost's "filesystem error:
// cannot create directories"; it is bad input, named before the store is read.
TEST(CliFlags, ReportOutThatIsAFile) {
  const std::string dir = fresh_dir("report_out");
  const std::string file = dir + "/notes.txt";
  std::ofstream(file) << "keep\n";
  expect_input_error("report --store " + dir + "/never.db --study quick --out " + file,
                     "--out '" + file + "' exists and is not a directory");
  EXPECT_EQ(slurp(file), "keep\n");
}

// --resamples 2000000000 ran for hours and gigabytes; --generator with a newline split the
// report's header line.
TEST(CliFlags, ReportAbsurdResamplesAndControlCharacters) {
  const std::string dir = fresh_dir("report_values");
  expect_input_error("report --store " + dir + "/never.db --study quick --resamples 2000000000",
                     "--resamples must be <= 10000000, got 2000000000");
  expect_input_error("report --store " + dir + "/never.db --study quick --generator 'a\nb'",
                     "--generator 'a\\nb' holds a control character");
}

// --iterations 0 and -1 silently ran the default 10 iterations.
TEST(CliFlags, BenchPhysicsLimitIterations) {
  expect_input_error("bench physics-limit --iterations 0", "--iterations must be >= 1, got 0");
  expect_input_error("bench physics-limit --iterations -1", "--iterations must be >= 1, got -1");
}

// `bench peer --help` exited 1 with "no peer is installed" where no peer is installed.
TEST(CliFlags, BenchPeerHelp) {
  const Result r = run("bench peer --help");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("usage: codelevel bench peer [--reps N] [--json FILE]"),
            std::string::npos)
      << r.output;
}

// `env list --help` was "env list takes no arguments, got '--help'" (exit 2); every command has
// --help (README).
TEST(CliFlags, EnvListHelp) {
  const Result r = run("env list --help");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.rfind("codelevel env list: the task ids", 0), 0u) << r.output;
  expect_input_error("env list extra", "env list takes no arguments, got 'extra'");
}

// The same monitor file twice became two agents; --cut-at-steps 0 was read as no cut and then
// blamed --steps; a tab in --implementation was written into runs.csv, which import refuses.
TEST(CliFlags, ConvertInputs) {
  const std::string dir = fresh_dir("convert");
  const std::string monitor = dir + "/monitor.csv";
  write_monitor(monitor, 10);
  const std::string base = "convert --format monitor --algo ppo --env Hopper-v2 --steps 10000 " +
                           std::string("--study theirs --out ") + dir + "/out ";
  expect_input_error(base + "--implementation sb3 " + monitor + " " + dir + "/./monitor.csv",
                     "input file '" + dir + "/./monitor.csv' is '" + monitor + "' again");
  expect_input_error(base + "--implementation sb3 --cut-at-steps 0 " + monitor,
                     "--cut-at-steps must be >= 1, got 0");
  expect_input_error(base + "--implementation 'a\tb' " + monitor,
                     "--implementation 'a\\tb' holds a control character");
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
  // The same file once converts.
  const Result ok = run(base + "--implementation sb3 " + monitor);
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("converted 1 file(s) as 1 agent(s), 10 episodes"), std::string::npos)
      << ok.output;
}

// `export-scores` is longer than the usage's old 10-character column, so its summary started
// one column later than every other command's.
TEST(CliFlags, UsageSummariesInOneColumn) {
  const Result r = run("--help");
  ASSERT_EQ(r.status, 0);
  std::istringstream lines(r.output);
  std::string line;
  std::size_t column = 0;
  int commands = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("  ", 0) != 0) continue;
    const std::size_t name_end = line.find(' ', 2);
    const std::size_t summary = line.find_first_not_of(' ', name_end);
    ASSERT_NE(summary, std::string::npos) << line;
    if (column == 0) column = summary;
    EXPECT_EQ(summary, column) << line;
    ++commands;
  }
  EXPECT_EQ(commands, 15);
  EXPECT_NE(r.output.find("  export-scores per-agent scores"), std::string::npos) << r.output;
}

}  // namespace
