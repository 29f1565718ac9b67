// `codelevel convert` end to end: two monitor.csv files of "another implementation" become a
// results directory that `import` loads and `report` labels as foreign; `report --check
// --reference-store --reference-study` compares them with our runs of the same cell at the same
// budget (it used to call every foreign cell not comparable, its configuration hash being empty);
// bad input is one line and exit 2; and our own runs' episodes, converted, give our own iterations
// bit for bit (the reading and binning on hand values: tests/results/foreign_runs_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "../harness/harness_test_util.h"
#include "expect_input_error.h"
#include "results/csv_text.h"
#include "results/sqlite.h"
#include "results/store.h"
#include "results/store_connection.h"

namespace codelevel::harness {
namespace {

using testing::codelevel;
using testing::TempDir;
using testing::tiny_study;
using testing::write_file;

using testing::expect_input_error;

// Writes study t (ppo on Hopper-v2, 2 agents, 10 iterations of 256 steps) to dir/t.toml and sweeps
// it into dir/ours.db; returns the sweep's exit status.
int sweep_ours(const TempDir& dir) {
  write_file(dir / "t.toml", tiny_study("t", 2, 2560, "\"ppo\""));
  return codelevel("sweep --study " + dir / "t.toml" + " --store " + dir / "ours.db -q").status;
}

// A monitor file of episodes of `length` steps and returns 10, 11, 12, ... over 2560 steps.
std::string monitor(int length, double first_return) {
  std::string s = "#{\"t_start\": 0, \"env_id\": \"Hopper-v4\"}\nr,l,t\n";
  for (int e = 0; (e + 1) * length <= 2560; ++e) {
    s += std::to_string(first_return + e) + "," + std::to_string(length) + ",0\n";
  }
  return s;
}

TEST(ConvertCommand, ForeignRunsAreImportedReportedAndCheckedAgainstOurCell) {
  TempDir dir;
  ASSERT_EQ(sweep_ours(dir), 0);
  write_file(dir / "m0.csv", monitor(20, 10));
  write_file(dir / "m1.csv", monitor(32, 14));
  const auto conv = codelevel(
      "convert --format monitor --algo ppo --env Hopper-v2 --implementation sb3-ppo "
      "--run-env Hopper-v4 --steps 2560 --steps-per-iteration 256 --study theirs --out " +
      dir / "conv " + dir / "m0.csv " + dir / "m1.csv");
  ASSERT_EQ(conv.status, 0) << conv.out;
  EXPECT_NE(conv.out.find("converted 2 file(s) as 2 agent(s), 208 episodes, into 10 iterations"),
            std::string::npos)
      << conv.out;
  ASSERT_EQ(codelevel("import " + dir / "conv --into " + dir / "theirs.db").status, 0);

  const std::string study = dir / "conv/studies/theirs.toml";
  const auto md = codelevel("report --store " + dir / "theirs.db --study " + study);
  ASSERT_EQ(md.status, 0) << md.out;
  EXPECT_NE(md.out.find("holds foreign runs, not trained by codelevel: sb3-ppo on Hopper-v4"),
            std::string::npos)
      << md.out;
  EXPECT_NE(md.out.find("where this report says \"ours\" of this cell it means these runs"),
            std::string::npos)
      << md.out;
  EXPECT_NE(md.out.find("- Compute: 2 finished agents of another implementation (their training "
                        "time is not on record).\n"),
            std::string::npos)
      << md.out;

  const auto check = codelevel("report --store " + dir / "theirs.db --study " + study +
                               " --check --tolerance 0.15 --reference-store " +
                               dir / "ours.db --reference-study " +
                               dir / "t.toml --no-figures --out " + dir / "rep");
  EXPECT_NE(check.status, 2) << check.out;
  EXPECT_NE(check.out.find("ppo/Hopper-v2: runs of another implementation, compared with the "
                           "reference's runs of this cell at the same budget; their "
                           "configuration is their own, and \"ours\" below means these runs"),
            std::string::npos)
      << check.out;
  EXPECT_EQ(check.out.find("ppo/Hopper-v2: INCONCLUSIVE: not comparable"), std::string::npos)
      << check.out;
  EXPECT_NE(check.out.find("vs reference"), std::string::npos) << check.out;

  // Without --reference-study the reference store has no study 'theirs'.
  expect_input_error(codelevel("report --store " + dir / "theirs.db --study " + study +
                               " --check --tolerance 0.15 --reference-store " + dir / "ours.db"),
                     "--reference-store: ");
  expect_input_error(codelevel("report --store " + dir / "theirs.db --study " + study +
                               " --check --tolerance 0.15 --reference-store " +
                               dir / "ours.db --reference-study nope"),
                     "--reference-study: unknown study 'nope'");
  expect_input_error(codelevel("report --store " + dir / "theirs.db --study " + study +
                               " --check --tolerance 0.15 --reference-study t"),
                     "--reference-study is used with --reference-store");

  const std::string base =
      "convert --format monitor --algo ppo --env Hopper-v2 --implementation "
      "x --steps 2560 --study s --out " +
      dir / "bad ";
  expect_input_error(
      codelevel("convert --format sb3 --algo ppo --env Hopper-v2 --implementation x --steps 2560 "
                "--study s --out " +
                dir / "bad " + dir / "m0.csv"),
      "unknown --format 'sb3'");
  expect_input_error(
      codelevel("convert --format monitor --algo ppq --env Hopper-v2 --implementation x --steps "
                "2560 --study s --out " +
                dir / "bad " + dir / "m0.csv"),
      "'ppq'");
  expect_input_error(codelevel(base + dir / "nope.csv"), "nope.csv");
  expect_input_error(codelevel(base + "--paper-table table9 " + dir / "m0.csv"),
                     "--paper-table 'table9': no such paper table");
  expect_input_error(codelevel(base), "no input files");
  // A Walker2d-v2 cell for a Hopper-v4 file, an empty file, neither budget, a bad --group-by.
  expect_input_error(
      codelevel("convert --format monitor --algo ppo --env Walker2d-v2 --implementation x "
                "--steps 2560 --study s --out " +
                dir / "bad " + dir / "m0.csv"),
      "m0.csv: its header's env_id is 'Hopper-v4', another task than --env 'Walker2d-v2'");
  write_file(dir / "empty.csv", "#{\"t_start\": 0, \"env_id\": \"Hopper-v4\"}\r\nr,l,t\r\n");
  expect_input_error(codelevel(base + dir / "empty.csv"),
                     "empty.csv: no episode (an empty log is not a finished run)");
  expect_input_error(
      codelevel("convert --format monitor --algo ppo --env Hopper-v2 --implementation x --study "
                "s --out " +
                dir / "bad " + dir / "m0.csv"),
      "--steps (their budget) or --cut-at-steps (the budget compared) is required");
  expect_input_error(codelevel(base + "--group-by env " + dir / "m0.csv"),
                     "unknown --group-by 'env'");
  EXPECT_FALSE(std::filesystem::exists(dir / "bad"));
}

// Per iteration of a stored run: env_steps, mean_return, episodes.
std::vector<std::tuple<std::int64_t, double, std::int64_t>> iterations_of(const std::string& db,
                                                                          const std::string& id) {
  results::Store s = results::Store::open_existing(db, false);
  results::Stmt q(results::store_connection(s),
                  "SELECT env_steps, mean_return, episodes FROM iterations WHERE run_id = ? "
                  "ORDER BY iteration");
  q.bind(1, id);
  std::vector<std::tuple<std::int64_t, double, std::int64_t>> out;
  while (q.step()) out.emplace_back(q.int64(0), q.real(1), q.int64(2));
  return out;
}

// The binning's oracle: our own runs' episodes written as CleanRL CSV come back as our own
// iterations, bit for bit. Our rollouts start new episodes every iteration (an unfinished one is
// dropped), so an episode ends at 256 k plus the lengths of the episodes of iteration k so far,
// inside (256 k, 256 (k + 1)]; its return is written in shortest round-trip decimal.
TEST(ConvertCommand, OurOwnRunsComeBackBitForBit) {
  TempDir dir;
  ASSERT_EQ(sweep_ours(dir), 0);
  std::vector<std::string> ids, files;
  {
    results::Store s = results::Store::open_existing(dir / "ours.db", false);
    results::Stmt runs(results::store_connection(s),
                       "SELECT run_id FROM study_runs WHERE study = 't' ORDER BY replicate");
    while (runs.step()) ids.push_back(runs.text(0));
    for (std::size_t r = 0; r < ids.size(); ++r) {
      results::Stmt q(
          results::store_connection(s),
          "SELECT iteration, length, return FROM episodes WHERE run_id = ? ORDER BY idx");
      q.bind(1, ids[r]);
      std::string csv = "global_step,episodic_return,episodic_length\n";
      std::int64_t iteration = -1, within = 0;
      while (q.step()) {
        if (q.int64(0) != iteration) iteration = q.int64(0), within = 0;
        within += q.int64(1);
        csv += std::to_string(iteration * 256 + within) + "," + results::exact_number(q.real(2)) +
               "," + std::to_string(q.int64(1)) + "\n";
      }
      files.push_back(dir / ("c" + std::to_string(r) + ".csv"));
      write_file(files.back(), csv);
    }
  }
  ASSERT_EQ(ids.size(), 2u);
  const auto conv = codelevel(
      "convert --format cleanrl --algo ppo --env Hopper-v2 --implementation self --steps 2560 "
      "--steps-per-iteration 256 --study back --out " +
      dir / "back " + files[0] + " " + files[1]);
  ASSERT_EQ(conv.status, 0) << conv.out;
  ASSERT_EQ(codelevel("import " + dir / "back --into " + dir / "back.db").status, 0);
  for (std::size_t r = 0; r < ids.size(); ++r) {
    const auto ours = iterations_of(dir / "ours.db", ids[r]);
    const auto back = iterations_of(dir / "back.db", "back-" + std::to_string(r));
    ASSERT_EQ(ours.size(), 10u);
    ASSERT_EQ(back.size(), ours.size());
    for (std::size_t k = 0; k < ours.size(); ++k) {
      EXPECT_EQ(std::get<0>(back[k]), std::get<0>(ours[k])) << r << " " << k;
      EXPECT_EQ(std::get<2>(back[k]), std::get<2>(ours[k])) << r << " " << k;
      const double a = std::get<1>(ours[k]), b = std::get<1>(back[k]);
      EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << r << " " << k << ": " << a << " " << b;
    }
  }
}

}  // namespace
}  // namespace codelevel::harness
