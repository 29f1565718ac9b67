// The convert recipe of reference/results/README.md ("Runs of another implementation") run as it
// is written, on a look-alike of a Stable-Baselines3 run (four seed*/monitor.csv files of
// 1,000,000 env steps, CRLF line ends, the env_id Hopper-v4 in their headers): its sh block is
// taken from the README, `codelevel` replaced by this build's binary, and run in a fresh
// directory; the numbers convert, import and report --check print are asserted. The reference
// store is the shipped one (reference/results/tables, imported by the recipe's first line).
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>

#include "../harness/harness_test_util.h"
#include "common/data_path.h"

namespace codelevel::harness {
namespace {

using testing::read_file;
using testing::run_shell;
using testing::TempDir;
using testing::write_file;

// The first ```sh block after `heading` in `markdown`.
std::string sh_block_after(const std::string& markdown, const std::string& heading) {
  const auto at = markdown.find(heading);
  if (at == std::string::npos) return "";
  const auto begin = markdown.find("```sh\n", at);
  const auto end = markdown.find("```", begin + 6);
  if (begin == std::string::npos || end == std::string::npos) return "";
  return markdown.substr(begin + 6, end - begin - 6);
}

// Agent s of an SB3-like run: episodes of 1000 steps, every third one of 469 (a fall), return
// 2000 + 100 s (+1 on odd episodes), until 1,000,000 env steps have passed.
std::string sb3_monitor(int s) {
  std::string out = "#{\"t_start\": 1700000000.5, \"env_id\": \"Hopper-v4\"}\nr,l,t\r\n";
  long steps = 0;
  for (int k = 0; steps < 1000000; ++k) {
    const int l = k % 3 != 0 ? 1000 : 469;
    steps += l;
    char row[96];
    std::snprintf(row, sizeof row, "%d,%d,%.6f\r\n", 2000 + 100 * s + k % 2, l, 1.25 * (k + 1));
    out += row;
  }
  return out;
}

TEST(ReadmeConvertRecipe, RunsAsWrittenOnAMillionStepSb3Run) {
  const std::string block = sh_block_after(read_file(data_path("reference/results/README.md")),
                                           "## Runs of another implementation");
  ASSERT_NE(block, "");
  // The recipe's commands, with this build's binary and the shipped results' absolute path.
  std::string script;
  std::istringstream lines(block);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("codelevel ", 0) == 0)
      line = "'" + std::string(CODELEVEL_BINARY) + "'" + line.substr(9);
    const auto ref = line.find(" reference/results/tables");
    if (ref != std::string::npos) {
      line.replace(ref + 1, 24, data_path("reference/results/tables"));
    }
    script += line + "\n";
  }
  TempDir dir;
  for (int s = 0; s < 4; ++s) {
    std::filesystem::create_directories(dir / ("seed" + std::to_string(s)));
    write_file(dir / ("seed" + std::to_string(s) + "/monitor.csv"), sb3_monitor(s));
  }
  write_file(dir / "recipe.sh", script);
  const auto r = run_shell("cd '" + dir.path() + "' && sh recipe.sh");
  // The check of 4 agents is underpowered for a 15% tolerance: exit status 4, not 2.
  EXPECT_EQ(r.status, 4) << script << r.out;
  for (const char* expected : {
           "converted 4 file(s) as 4 agent(s), 4856 episodes, into 488 iterations of 2048 env "
           "steps each (budget 999424): theirs/",
           "cut at env step 999424: dropped 8 episode(s) (5876 env steps) that ended after it, "
           "in 4 of 4 agent(s), the last ending at env step 1000414",
           "imported theirs into theirs.db: 1 studies added, 4 runs added",
           "cut at env step 999424 of their 1000000: 8 episode(s) of 4 agent(s) ending after it "
           "dropped",
           "| PPO | 2151 [2051, 2251] (n=4) |",
           "ppo/Hopper-v2: runs of another implementation, compared with the reference's runs of "
           "this cell at the same budget",
           "ours 2151 vs reference 2438 (80 agents), difference -287 [",
       }) {
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
  }
  EXPECT_EQ(r.out.find("protocol difference"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace codelevel::harness
