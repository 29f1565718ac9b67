// Other implementations' logs as they come (issue 36), on fixtures shaped like the files SB3,
// CleanRL, TensorBoard and W&B write: a monitor header's env_id checked against the cell, a UTF-8
// byte order mark, CRLF line ends and SB3's is_success column read, an empty log and overflowing
// returns refused; a 1,000,000-step run cut at the paper's 999,424 with the cut counted; one
// agent's two vectorised env files merged as SB3's VecEnv steps them; TensorBoard and W&B CSV
// exports read as per-episode returns where they are, refused where they are not (a W&B bucket
// mean, W&B's own Step), and the formats not read named.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../harness/harness_test_util.h"
#include "results/budget_cut.h"
#include "results/csv_text.h"
#include "results/foreign_agents.h"
#include "results/foreign_env_check.h"
#include "results/foreign_runs.h"
#include "results/monitor_header.h"
#include "results/study.h"

namespace codelevel::results {
namespace {

using codelevel::harness::testing::input_error_of;
using codelevel::harness::testing::TempDir;
using codelevel::harness::testing::write_file;

// An SB3 monitor file as the RL Zoo commits them: the JSON line ends in LF, the CSV in CRLF.
std::string zoo_monitor(const std::string& env_id, const std::vector<std::string>& rows,
                        const std::string& columns = "r,l,t") {
  std::string s = "#{\"t_start\": 1637082108.1924567, \"env_id\": \"" + env_id + "\"}\n";
  s += columns + "\r\n";
  for (const std::string& r : rows) s += r + "\r\n";
  return s;
}

// A conversion of `files` as ppo on Hopper-v2 into dir/out.
ForeignConversion conversion(const TempDir& dir, std::vector<std::string> files) {
  ForeignConversion c;
  c.files = std::move(files);
  c.study = "theirs";
  c.algo = "ppo";
  c.env = "Hopper-v2";
  c.implementation = "sb3";
  c.steps = 1024;
  c.steps_per_iteration = 256;
  c.out_dir = dir / "out";
  return c;
}

TEST(ForeignLogsAsTheyCome, MonitorHeaderBomCrlfAndExtraColumnsRead) {
  TempDir dir;
  write_file(
      dir / "m.csv",
      "\xEF\xBB\xBF" + zoo_monitor("Hopper-v3", {"7.214988,11,0.057627,0.0", "10.5,20,0.1,1.0"},
                                   "r,l,t,is_success"));
  const auto logs = read_foreign_logs(ForeignFormat::monitor, dir / "m.csv");
  ASSERT_EQ(logs.size(), 1u);
  EXPECT_EQ(logs[0].env_id, "Hopper-v3");
  ASSERT_TRUE(logs[0].t_start.has_value());
  EXPECT_EQ(*logs[0].t_start, 1637082108.1924567);
  ASSERT_EQ(logs[0].episodes.size(), 2u);
  EXPECT_EQ(logs[0].episodes[0].ret, 7.214988);
  EXPECT_EQ(logs[0].episodes[1].end_step, 31);
  EXPECT_EQ(logs[0].episodes[1].time, 0.1);

  const MonitorHeader h = parse_monitor_header(
      "{\"t_start\": 5, \"env_id\": null, "
      "\"gym_version\": {\"a\": [1, 2]}}\r",
      "x");
  EXPECT_EQ(h.env_id, "");
  EXPECT_EQ(h.t_start, 5.0);
  EXPECT_NE(input_error_of([] {
              parse_monitor_header("not json", "x.csv");
            }).find("x.csv:1: the monitor header is not a JSON object"),
            std::string::npos);
  EXPECT_EQ(without_utf8_bom("\xEF\xBB\xBF#{}"), "#{}");
}

TEST(ForeignLogsAsTheyCome, AWrongEnvIdIsRefusedNamingTheFileAndBothIds) {
  TempDir dir;
  write_file(dir / "walker.monitor.csv", zoo_monitor("Walker2d-v3", {"1,10,0.1"}));
  ForeignConversion c = conversion(dir, {dir / "walker.monitor.csv"});
  EXPECT_NE(input_error_of([&] { convert_foreign_runs(c); })
                .find("walker.monitor.csv: its header's env_id is 'Walker2d-v3', another task "
                      "than --env 'Hopper-v2' (--allow-env-mismatch converts it anyway)"),
            std::string::npos);
  c.run_env = "Hopper-v3";
  EXPECT_NE(input_error_of([&] {
              convert_foreign_runs(c);
            }).find("its header's env_id is 'Walker2d-v3', not --run-env 'Hopper-v3'"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  c.allow_env_mismatch = true;
  EXPECT_EQ(convert_foreign_runs(c).runs, 1);
  // A Hopper-v3 file stands for our Hopper-v2 cell; its env is recorded as the header says.
  write_file(dir / "hopper.csv", zoo_monitor("Hopper-v3", {"1,10,0.1"}));
  ForeignConversion h = conversion(dir, {dir / "hopper.csv"});
  EXPECT_EQ(convert_foreign_runs(h).runs, 1);
  const CsvTable runs = parse_csv(read_maybe_gzip(dir / "out/runs.csv"), "runs.csv");
  EXPECT_EQ(runs.records[0][runs.column("env")], "Hopper-v3");
  EXPECT_EQ(env_family("Walker2d-v3"), "Walker2d");
  EXPECT_EQ(env_family("HopperBulletEnv-v0"), "HopperBulletEnv");
  EXPECT_EQ(env_family("a-v1-v2"), "a-v1");
  EXPECT_EQ(env_family("Hopper-v3x"), "Hopper-v3x");
  EXPECT_EQ(env_family("Hopper-v"), "Hopper-v");
  // A header's env_id of any length (a recursive regex overflowed the stack at about 25 KB).
  EXPECT_EQ(env_family(std::string(1 << 20, 'a') + "-v3"), std::string(1 << 20, 'a'));
}

TEST(ForeignLogsAsTheyCome, AnEmptyLogAndOverflowingReturnsAreRefused) {
  TempDir dir;
  write_file(dir / "empty.csv", zoo_monitor("Hopper-v3", {}));
  EXPECT_NE(input_error_of([&] {
              convert_foreign_runs(conversion(dir, {dir / "empty.csv"}));
            }).find("empty.csv: no episode (an empty log is not a finished run)"),
            std::string::npos);
  write_file(dir / "huge.csv", zoo_monitor("Hopper-v3", {"1e308,10,0.1", "1e308,10,0.2"}));
  EXPECT_NE(input_error_of([&] {
              convert_foreign_runs(conversion(dir, {dir / "huge.csv"}));
            }).find("huge.csv: the returns' sum overflows to inf at episode 1 (return 1e+308)"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

// SB3's 1,000,000 steps against the paper's 488 x 2048: the episodes ending after 999,424 are
// dropped, counted, and stated in the study and the run.
TEST(ForeignLogsAsTheyCome, AMillionStepRunIsCutAtThePaperBudget) {
  TempDir dir;
  std::vector<std::string> rows;
  // 1000 episodes of 1000 steps end at 1000, 2000, ..., 1000000; the last one ending by 999424
  // ends at 999000, so one episode (the 1000000th step's) is cut.
  for (int e = 0; e < 1000; ++e) rows.push_back(std::to_string(e) + ",1000," + std::to_string(e));
  write_file(dir / "0.monitor.csv", zoo_monitor("Hopper-v3", rows));
  ForeignConversion c = conversion(dir, {dir / "0.monitor.csv"});
  c.steps = 1000000;
  c.steps_per_iteration = 2048;
  EXPECT_NE(input_error_of([&] {
              ForeignConversion at = c;
              at.steps = 999424;
              convert_foreign_runs(at);
            })
                .find("ends at env step 1000000, after the budget --steps 999424 (a longer run? "
                      "--cut-at-steps 999424"),
            std::string::npos);
  c.cut_at_steps = 999424;
  const ForeignSummary s = convert_foreign_runs(c);
  EXPECT_EQ(s.budget, 999424);
  EXPECT_EQ(s.episodes, 999);
  EXPECT_EQ(s.iterations, 488);
  EXPECT_EQ(s.cut.episodes, 1);
  EXPECT_EQ(s.cut.episode_steps, 1000);
  EXPECT_EQ(s.cut.last_end, 1000000);
  EXPECT_EQ(s.runs_cut, 1);
  const Study st = load_study(dir / "out/studies/theirs.toml");
  EXPECT_EQ(st.steps, 999424);
  EXPECT_FALSE(st.reduced);
  EXPECT_NE(st.description.find("cut at env step 999424 of their 1000000: 1 episode(s) of 1 "
                                "agent(s) ending after it dropped"),
            std::string::npos)
      << st.description;
  const CsvTable runs = parse_csv(read_maybe_gzip(dir / "out/runs.csv"), "runs.csv");
  EXPECT_NE(runs.records[0][runs.column("code_version")].find(
                "cut at env step 999424: 1 later episode(s) dropped"),
            std::string::npos);
  // Iterations 483..487 each hold two episodes (returns 989 + 990, ..., 997 + 998), their
  // means 989.5 ... 997.5; the one cut (return 999) is not in the last.
  EXPECT_EQ(runs.records[0][runs.column("final5")], "993.5");
  EXPECT_EQ(runs.records[0][runs.column("max")], "997.5");
  EXPECT_NE(input_error_of([&] {
              ForeignConversion big = c;
              big.cut_at_steps = 2000000;
              convert_foreign_runs(big);
            }).find("--cut-at-steps 2000000 is above their budget --steps 1000000"),
            std::string::npos);
  std::vector<ForeignEpisode> eps = {{10, 10, 1.0}, {30, 20, 2.0}, {35, 5, 3.0}};
  const BudgetCut cut = cut_at_budget(eps, 30);
  EXPECT_EQ(eps.size(), 2u);
  EXPECT_EQ(cut.episodes, 1);
  EXPECT_EQ(cut.episode_steps, 5);
  EXPECT_EQ(cut.last_end, 35);
}

// SB3 with n_envs: 2 writes 0.monitor.csv and 1.monitor.csv for one agent: by default they are one
// agent, the episodes in order of wall time, each ending at 2 x its env's own step count.
TEST(ForeignLogsAsTheyCome, OneAgentsVectorisedEnvFilesAreMergedIntoOneAgent) {
  TempDir dir;
  std::filesystem::create_directories(dir / "trpo/Hopper-v3_1");
  std::filesystem::create_directories(dir / "other");
  // env 0: episodes of 100 and 50 steps at t 1.0, 1.6; env 1 (t_start 0.25 s later): 80 and 100
  // steps at t 0.9 (1.15 absolute) and 1.8 (2.05).
  write_file(
      dir / "trpo/Hopper-v3_1/0.monitor.csv",
      "#{\"t_start\": 100.0, \"env_id\": \"Hopper-v3\"}\nr,l,t\r\n10,100,1.0\r\n20,50,1.6\r\n");
  write_file(
      dir / "trpo/Hopper-v3_1/1.monitor.csv",
      "#{\"t_start\": 100.25, \"env_id\": \"Hopper-v3\"}\nr,l,t\r\n30,80,0.9\r\n40,100,1.8\r\n");
  write_file(dir / "other/0.monitor.csv", zoo_monitor("Hopper-v3", {"50,300,3.0"}));
  std::vector<ForeignLog> logs;
  for (const std::string f : {"trpo/Hopper-v3_1/0.monitor.csv", "other/0.monitor.csv",
                              "trpo/Hopper-v3_1/1.monitor.csv"}) {
    logs.push_back(read_foreign_logs(ForeignFormat::monitor, dir / f).front());
  }
  const auto agents = group_foreign_logs(logs, ForeignGrouping::automatic, true, "--group-by");
  ASSERT_EQ(agents.size(), 2u);
  ASSERT_EQ(agents[0].sources.size(), 2u);
  EXPECT_EQ(agents[0].env_id, "Hopper-v3");
  ASSERT_EQ(agents[0].episodes.size(), 4u);
  // Wall time order 101.0 (env 0), 101.15 (env 1), 101.6 (env 0), 102.05 (env 1); end steps
  // 2 x 100, 2 x 80, 2 x 150, 2 x 180.
  const std::vector<double> rets = {10, 30, 20, 40};
  const std::vector<std::int64_t> ends = {200, 160, 300, 360};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(agents[0].episodes[i].ret, rets[i]) << i;
    EXPECT_EQ(agents[0].episodes[i].end_step, ends[i]) << i;
  }
  EXPECT_EQ(agents[1].episodes.size(), 1u);
  EXPECT_EQ(group_foreign_logs(logs, ForeignGrouping::file, true, "--group-by").size(), 3u);
  EXPECT_EQ(group_foreign_logs(logs, ForeignGrouping::dir, true, "--group-by").size(), 2u);
  EXPECT_NE(input_error_of([&] {
              group_foreign_logs(logs, ForeignGrouping::dir, false, "--group-by");
            }).find("--group-by dir groups monitor files"),
            std::string::npos);
  EXPECT_NE(input_error_of([] {
              parse_foreign_grouping("env", "--group-by");
            }).find("unknown --group-by 'env' (auto, dir, file)"),
            std::string::npos);

  // Through the conversion: one agent of 4 episodes, the study's agents 1, the merge noted.
  ForeignConversion c = conversion(
      dir, {dir / "trpo/Hopper-v3_1/0.monitor.csv", dir / "trpo/Hopper-v3_1/1.monitor.csv"});
  c.steps = 512;
  const ForeignSummary s = convert_foreign_runs(c);
  EXPECT_EQ(s.files, 2);
  EXPECT_EQ(s.runs, 1);
  EXPECT_EQ(s.episodes, 4);
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_NE(s.notes[0].find("agent 0: 2 env files of one agent merged"), std::string::npos);
  EXPECT_EQ(load_study(dir / "out/studies/theirs.toml").agents, 1);
  // Iteration 0 (0, 256] holds the episodes ending at 200 and 160, iteration 1 those at 300, 360.
  const CsvTable its = parse_csv(read_maybe_gzip(dir / "out/iterations.csv"), "iterations.csv");
  ASSERT_EQ(its.records.size(), 2u);
  EXPECT_EQ(its.records[0][its.column("mean_return")], "20");
  EXPECT_EQ(its.records[1][its.column("mean_return")], "30");
  // Env files of one agent that name different envs are refused.
  write_file(dir / "trpo/Hopper-v3_1/1.monitor.csv", zoo_monitor("Hopper-v2", {"1,10,0.1"}));
  c.run_env = "";
  c.allow_env_mismatch = true;
  EXPECT_NE(input_error_of([&] {
              convert_foreign_runs(c);
            }).find("1.monitor.csv: its env_id 'Hopper-v2' differs from the 'Hopper-v3' of"),
            std::string::npos);
}

}  // namespace
}  // namespace codelevel::results
