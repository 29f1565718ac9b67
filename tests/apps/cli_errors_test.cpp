// The codelevel command on bad input: a one-line error naming the input and a non-zero exit; and
// the env replay CSV format.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_run.h"

namespace {

using codelevel::testing::Result;
using codelevel::testing::run;

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

void expect_one_line_error(const std::string& args, const std::string& needle) {
  const Result r = run(args);
  EXPECT_NE(r.status, 0) << args;
  EXPECT_EQ(lines(r.output), 1) << args << "\n" << r.output;
  EXPECT_NE(r.output.find("error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(needle), std::string::npos) << args << "\n" << r.output;
}

std::string temp_file(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << content;
  return path;
}

TEST(CliErrors, UnknownCommandAndEnv) {
  expect_one_line_error("frobnicate", "'frobnicate'");
  expect_one_line_error("env replay --env Hopper-v9 --actions zero", "'Hopper-v9'");
  expect_one_line_error("env replay --env Hopper-v2", "actions");
  expect_one_line_error("env replay --env Hopper-v2 --actions zero --steps -3", "--steps");
}

TEST(CliErrors, MalformedActionFiles) {
  const std::string cols = temp_file("cols.csv", "0,0\n");
  expect_one_line_error("env replay --env Hopper-v2 --actions " + cols, "cols.csv:1: 2 columns");
  const std::string text = temp_file("text.csv", "0,0,0\n1,abc,0\n");
  expect_one_line_error("env replay --env Hopper-v2 --actions " + text, "text.csv:2: non-numeric");
  const std::string nan = temp_file("nan.csv", "0,0,0\nnan,0,0\n");
  expect_one_line_error("env replay --env Hopper-v2 --actions " + nan, "non-finite");
  expect_one_line_error("env replay --env Hopper-v2 --actions /nonexistent.csv",
                        "/nonexistent.csv");
}

// Stray arguments and impossible periods used to be ignored.
TEST(CliErrors, StrayArgumentsAndBadPeriods) {
  expect_one_line_error("env list extra", "env list takes no arguments, got 'extra'");
  expect_one_line_error("config show --algo ppo --env Hopper-v2 extra",
                        "unexpected argument 'extra' (this command takes options only");
  expect_one_line_error("report --store /tmp/never.db --study quick stray",
                        "unexpected argument 'stray'");
  // Option values are checked before the store is opened (this store does not exist).
  expect_one_line_error("report --store /tmp/never.db --study quick --confidence 1.5",
                        "--confidence must be in (0, 1), got 1.5");
  expect_one_line_error("report --store /tmp/never.db --study quick --resamples 0",
                        "--resamples must be >= 1, got 0");
  expect_one_line_error("report --store /tmp/never.db --study quick --tolerance -0.1",
                        "--tolerance must be a positive number, got -0.1");
  expect_one_line_error("import --into /tmp/never.db /tmp/dir-one /tmp/dir-two",
                        "unexpected argument '/tmp/dir-two' (this command takes 1 positional "
                        "argument");
  expect_one_line_error("sweep --study quick --store /tmp/never.db --progress-every -1",
                        "--progress-every must be a positive number of seconds");
}

TEST(CliErrors, ConfigAndTrain) {
  expect_one_line_error("config show --algo ppo3 --env Hopper-v2", "'ppo3'");
  expect_one_line_error("config show --algo ppo --env Hopper-v2 --set bogus_key=1", "'bogus_key'");
  expect_one_line_error("config show --algo ppo --env Hopper-v2 --set ppo_epochs=1.5",
                        "'ppo_epochs'");
  expect_one_line_error("train --algo ppo --env Hopper-v2 --steps 10 --out /tmp/x", "--steps");
}

// A seed is a decimal integer in [0, 2^64 - 1]: a sign used to wrap (-3 ran seed 2^64 - 3), so
// every --seed rejects it, and the largest seed is accepted.
TEST(CliErrors, SeedsTakeNoSign) {
  for (const char* seed : {"-3", "+3", "3x", "1e3", "18446744073709551616"}) {
    const std::string s = std::string(" --seed ") + seed;
    expect_one_line_error("train --algo ppo --env Hopper-v2 --out /tmp/never" + s, "--seed");
    expect_one_line_error("env replay --env Hopper-v2 --actions zero --steps 1" + s, "--seed");
    expect_one_line_error("bench physics-limit --iterations 1 --repeats 1" + s, "--seed");
    expect_one_line_error("report --store /nonexistent.db --study quick" + s, "--seed");
  }
  const Result r =
      run("env replay --env Hopper-v2 --actions zero --steps 1 --seed 18446744073709551615");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("\n1,"), std::string::npos) << r.output;  // the row of step 1
}

TEST(EnvReplay, CsvHeaderRowsAndPrecision) {
  const std::string out = ::testing::TempDir() + "/replay.csv";
  const Result r = run("env replay --env Hopper-v4 --actions sin --reset-noise 0 --out " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out);
  std::string header, row0, row1;
  std::getline(in, header);
  std::getline(in, row0);
  std::getline(in, row1);
  EXPECT_EQ(header.rfind("step,reward,forward,healthy,ctrl_cost,terminated,truncated,obs_0,", 0),
            0u);
  EXPECT_NE(header.find(",obs_10"), std::string::npos);
  EXPECT_EQ(header.find(",obs_11"), std::string::npos);
  EXPECT_EQ(row0.rfind("0,0,0,0,0,0,0,1.25,", 0), 0u) << row0;
  EXPECT_EQ(row1.rfind("1,1.01696861985", 0), 0u) << row1;  // r1 of envs.md §D, 17 digits
  int rows = 2;
  std::string line;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 25);  // reset row + 24 steps (terminates at step 24)
}

}  // namespace
