// Another implementation's episode logs (results/foreign_runs.h): monitor.csv and CleanRL CSV read
// on hand-written files, episodes binned into iterations by their end step on hand-computed
// values, bad files named with their line, and a converted directory that parses as a study (the
// import, report and check through the command: tests/apps/convert_cli_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../harness/harness_test_util.h"
#include "results/csv_text.h"
#include "results/foreign_runs.h"
#include "results/study.h"

namespace codelevel::results {
namespace {

using codelevel::harness::testing::input_error_of;
using codelevel::harness::testing::TempDir;
using codelevel::harness::testing::write_file;

// A monitor.csv: the json line, the header, then returns and lengths of four episodes.
const char* kMonitor =
    "#{\"t_start\": 1700000000.0, \"env_id\": \"Hopper-v4\"}\n"
    "r,l,t\n"
    "10.5,100,0.5\n"
    "20.25,156,1.0\n"
    "300,300,2.5\n"
    "-4,10,2.6\n";

TEST(ForeignRuns, MonitorEpisodesEndAtTheSumOfTheLengths) {
  TempDir dir;
  write_file(dir / "m.csv", kMonitor);
  const auto eps = read_foreign_episodes(ForeignFormat::monitor, dir / "m.csv");
  ASSERT_EQ(eps.size(), 4u);
  EXPECT_EQ(eps[0].end_step, 100);
  EXPECT_EQ(eps[1].end_step, 256);
  EXPECT_EQ(eps[2].end_step, 556);
  EXPECT_EQ(eps[3].end_step, 566);
  EXPECT_EQ(eps[3].length, 10);
  EXPECT_EQ(eps[1].ret, 20.25);
}

// Iteration k holds the episodes ending in (256 k, 256 (k + 1)]: 100 and 256 in iteration 0 (256
// is its last step), none in 1, 556 and 566 in 2; the last iteration ends at the budget 700.
TEST(ForeignRuns, EpisodesAreBinnedByTheirEndStep) {
  const std::vector<ForeignEpisode> eps = {
      {100, 100, 10.5}, {256, 156, 20.25}, {556, 300, 300.0}, {566, 10, -4.0}};
  std::vector<std::int64_t> iteration_of;
  const auto its = bin_foreign_episodes(eps, 700, 256, "m.csv", iteration_of);
  ASSERT_EQ(its.size(), 3u);
  EXPECT_EQ(its[0].env_steps, 256);
  EXPECT_EQ(its[0].episodes, 2);
  EXPECT_EQ(its[0].mean_return, (10.5 + 20.25) / 2);
  EXPECT_EQ(its[1].env_steps, 512);
  EXPECT_EQ(its[1].episodes, 0);
  EXPECT_EQ(its[1].mean_return, -1.0);
  EXPECT_EQ(its[2].env_steps, 700);
  EXPECT_EQ(its[2].episodes, 2);
  EXPECT_EQ(its[2].mean_return, 148.0);
  EXPECT_EQ(iteration_of, (std::vector<std::int64_t>{0, 0, 2, 2}));
  const std::string late =
      input_error_of([&] { bin_foreign_episodes(eps, 560, 256, "m.csv", iteration_of); });
  EXPECT_NE(late.find("m.csv: an episode ends at env step 566, after the budget --steps 560 (a "
                      "longer run? --cut-at-steps 560 drops the episodes after it)"),
            std::string::npos)
      << late;
}

// openrlbenchmark's run_df.csv: charts/ prefixes, rows of other metrics with empty episode
// columns, steps as floats.
TEST(ForeignRuns, CleanrlRowsWithoutAnEpisodeAreSkipped) {
  TempDir dir;
  write_file(dir / "run_df.csv",
             "global_step,charts/episodic_return,charts/episodic_length,losses/value_loss\n"
             "64,12.5,64.0,\n"
             "128,,,0.5\n"
             "300.0,40,236,\n");
  const auto eps = read_foreign_episodes(ForeignFormat::cleanrl, dir / "run_df.csv");
  ASSERT_EQ(eps.size(), 2u);
  EXPECT_EQ(eps[0].end_step, 64);
  EXPECT_EQ(eps[1].end_step, 300);
  EXPECT_EQ(eps[1].length, 236);
  EXPECT_EQ(eps[1].ret, 40.0);
}

TEST(ForeignRuns, BadFilesAreNamedWithTheirLine) {
  TempDir dir;
  auto error_of = [&](ForeignFormat f, const std::string& text) {
    write_file(dir / "x.csv", text);
    return input_error_of([&] { read_foreign_episodes(f, dir / "x.csv"); });
  };
  // Line 4 of the file: the json line and the header come first.
  EXPECT_NE(error_of(ForeignFormat::monitor, "#{}\nr,l,t\n1,10,0\nabc,10,0\n")
                .find("x.csv:4: return r 'abc' is not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of(ForeignFormat::monitor, "r,l,t\n1,0,0\n").find("x.csv:2: length l '0'"),
            std::string::npos);
  EXPECT_NE(error_of(ForeignFormat::monitor, "r,t\n1,0\n").find("no column 'l'"),
            std::string::npos);
  EXPECT_NE(error_of(ForeignFormat::cleanrl, "global_step,episodic_return\n1,2\n")
                .find("no column 'episodic_length' or 'charts/episodic_length'"),
            std::string::npos);
  EXPECT_NE(error_of(ForeignFormat::cleanrl,
                     "global_step,episodic_return,episodic_length\n500,1,10\n400,1,10\n")
                .find("x.csv:3: global_step 400 is below the 500 of an earlier episode"),
            std::string::npos);
  EXPECT_NE(
      error_of(ForeignFormat::cleanrl, "global_step,episodic_return,episodic_length\n5,inf,1\n")
          .find("not a finite number"),
      std::string::npos);
  EXPECT_NE(input_error_of([&] {
              read_foreign_episodes(ForeignFormat::monitor, dir / "none.csv");
            }).find("none.csv"),
            std::string::npos);
  EXPECT_NE(input_error_of([] {
              parse_foreign_format("sb3", "--format");
            }).find("unknown --format 'sb3' (monitor, cleanrl, tensorboard, wandb, sb3-progress"),
            std::string::npos);
}

TEST(ForeignRuns, ConversionWritesAStudyAndItsRuns) {
  TempDir dir;
  write_file(dir / "m0.csv", kMonitor);
  write_file(dir / "m1.csv", "r,l,t\n1000,1000,9\n");
  ForeignConversion c;
  c.files = {dir / "m0.csv", dir / "m1.csv"};
  c.study = "theirs";
  c.algo = "ppo";
  c.env = "Hopper-v2";
  c.implementation = "sb3-ppo";
  c.run_env = "Hopper-v4";
  c.steps = 1024;
  c.steps_per_iteration = 256;
  c.out_dir = dir / "out";
  const ForeignSummary s = convert_foreign_runs(c);
  EXPECT_EQ(s.runs, 2);
  EXPECT_EQ(s.episodes, 5);
  EXPECT_EQ(s.iterations, 4);
  const Study st = load_study(dir / "out/studies/theirs.toml");
  EXPECT_EQ(st.agents, 2);
  EXPECT_EQ(st.steps, 1024);
  EXPECT_TRUE(st.reduced);
  EXPECT_EQ(st.algos, std::vector<std::string>{"ppo"});
  const CsvTable runs = parse_csv(read_maybe_gzip(dir / "out/runs.csv"), "runs.csv");
  ASSERT_EQ(runs.records.size(), 2u);
  EXPECT_EQ(runs.records[1][runs.column("numerics_version")], "foreign:sb3-ppo");
  EXPECT_EQ(runs.records[1][runs.column("env")], "Hopper-v4");
  EXPECT_EQ(runs.records[1][runs.column("iterations_done")], "4");
  // m1's one episode (1000 steps, the time limit) ends in iteration 3, the run's final5 is 1000.
  EXPECT_EQ(runs.records[1][runs.column("final5")], "1000");
  const CsvTable eps = parse_csv(read_maybe_gzip(dir / "out/episodes.csv"), "episodes.csv");
  ASSERT_EQ(eps.records.size(), 5u);
  EXPECT_EQ(eps.records[4][eps.column("iteration")], "3");
  EXPECT_EQ(eps.records[4][eps.column("truncated")], "1");
  EXPECT_EQ(eps.records[0][eps.column("truncated")], "0");
  // A bad input writes nothing: the earlier directory stays.
  c.files.push_back(dir / "missing.csv");
  EXPECT_NE(input_error_of([&] { convert_foreign_runs(c); }).find("missing.csv"),
            std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "out/runs.csv"));
  c.files.pop_back();
  // An earlier conversion is replaced; a results directory of ours or other files are not.
  EXPECT_EQ(convert_foreign_runs(c).runs, 2);
  std::filesystem::create_directories(dir / "ours");
  std::filesystem::create_directories(dir / "other");
  write_file(dir / "ours/runs.csv", "run_id,numerics_version\nx,0b9d92bb6e86+float32\n");
  c.out_dir = dir / "ours";
  EXPECT_NE(input_error_of([&] { convert_foreign_runs(c); }).find("holds runs of ours"),
            std::string::npos);
  write_file(dir / "other/notes.txt", "mine");
  c.out_dir = dir / "other";
  EXPECT_NE(input_error_of([&] { convert_foreign_runs(c); }).find("not an earlier conversion"),
            std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "other/notes.txt"));
  c.out_dir = dir / "out";
  c.study = "a/b";
  EXPECT_NE(input_error_of([&] { convert_foreign_runs(c); }).find("--study 'a/b'"),
            std::string::npos);
  // A study whose runs' ids "<study>-<agent>" would look like ours is refused before any file.
  c.study = "0123456789abcdef-42";
  EXPECT_NE(input_error_of([&] {
              convert_foreign_runs(c);
            }).find("--study '0123456789abcdef-42': its runs' ids"),
            std::string::npos);
}

}  // namespace
}  // namespace codelevel::results
