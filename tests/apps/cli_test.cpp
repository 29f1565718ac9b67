// The commands as a user runs them (subprocesses of the codelevel binary): kill -9 of a sweep and
// of a train run followed by a restart, Ctrl-C, bad inputs (one-line errors, exit status 2, store
// intact), and the Slurm script.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <sstream>
#include <thread>

#include "../harness/harness_test_util.h"
#include "cli_run.h"
#include "expect_input_error.h"
#include "results/store.h"

namespace codelevel::harness {

using namespace results;
namespace {

using ::codelevel::testing::spawn_codelevel;
using ::codelevel::testing::wait_status;
using testing::codelevel;
using testing::digests;
using testing::read_file;
using testing::TempDir;
using testing::write_file;

// Polls `query` (one integer) on a store until it is >= `at_least`; false on timeout.
bool wait_until(const std::string& store, const std::string& query, long at_least,
                double timeout_s = 30) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    try {
      Store s = Store::open_existing(store, false);
      Stmt q(store_connection(s), query);
      if (q.step() && q.int64(0) >= at_least) return true;
    } catch (const std::exception&) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

long count(const std::string& store, const std::string& query) {
  Store s = Store::open_existing(store, false);
  Stmt q(store_connection(s), query);
  q.step();
  return static_cast<long>(q.int64(0));
}

std::string kill_study() { return testing::tiny_study("k", 3, 256 * 8, "\"ppo\", \"trpo\""); }

TEST(Cli, SweepSurvivesKillMinus9) {
  TempDir dir;
  write_file(dir / "k.toml", kill_study());
  const auto ref =
      codelevel("sweep --study " + dir / "k.toml" + " --store " + dir / "ref.db" + " --jobs 2 -q");
  ASSERT_EQ(ref.status, 0) << ref.out;
  const auto expected = digests(dir / "ref.db");
  ASSERT_EQ(expected.size(), 6u);

  const std::vector<std::string> args = {
      "sweep",  "--study", dir / "k.toml",       "--store", dir / "cut.db",
      "--jobs", "2",       "--checkpoint-every", "2",       "-q"};
  // Kill once a run has finished and another is part-way (checkpoint stored), then again later.
  for (int round = 0; round < 2; ++round) {
    const pid_t pid = spawn_codelevel(args, dir / "log.txt");
    const bool hit = wait_until(
        dir / "cut.db",
        "SELECT count(*) FROM runs WHERE status = 'running' AND iterations_done >= 2", 1);
    kill(pid, SIGKILL);
    EXPECT_EQ(wait_status(pid), 128 + SIGKILL);
    if (!hit) break;  // it finished before we could kill it (slow machine): still checked below
  }
  const long finished_before =
      count(dir / "cut.db", "SELECT count(*) FROM runs WHERE status = 'finished'");
  const auto status = codelevel("status --store " + dir / "cut.db");
  EXPECT_EQ(status.status, 0) << status.out;
  const auto rest = codelevel("sweep --study " + dir / "k.toml" + " --store " + dir / "cut.db" +
                              " --jobs 2 --checkpoint-every 2 -q");
  ASSERT_EQ(rest.status, 0) << rest.out;
  EXPECT_NE(rest.out.find(std::to_string(finished_before) + " already finished"), std::string::npos)
      << rest.out;
  // Nothing lost, nothing duplicated, every value as in the uninterrupted sweep.
  EXPECT_EQ(digests(dir / "cut.db"), expected);
  EXPECT_EQ(count(dir / "cut.db", "SELECT count(*) FROM runs"), 6);
  EXPECT_EQ(count(dir / "cut.db", "SELECT count(*) FROM iterations"), 6 * 8);
  EXPECT_EQ(count(dir / "cut.db", "SELECT count(*) FROM episodes"),
            count(dir / "ref.db", "SELECT count(*) FROM episodes"));
  EXPECT_EQ(count(dir / "cut.db",
                  "SELECT count(*) FROM (SELECT run_id FROM episodes GROUP BY "
                  "run_id HAVING max(idx) + 1 != count(*))"),
            0);
}

TEST(Cli, CtrlCCheckpointsAndExits130) {
  TempDir dir;
  write_file(dir / "k.toml", kill_study());
  const pid_t pid = spawn_codelevel({"sweep", "--study", dir / "k.toml", "--store", dir / "c.db",
                                     "--jobs", "2", "--checkpoint-every", "100", "-q"},
                                    dir / "log.txt");
  const bool hit =
      wait_until(dir / "c.db", "SELECT count(*) FROM runs WHERE status = 'running'", 1);
  kill(pid, SIGINT);
  const int rc = wait_status(pid);
  if (hit && rc == 130) {
    // No run is left 'running', and interrupted runs kept their progress in a checkpoint.
    EXPECT_EQ(count(dir / "c.db", "SELECT count(*) FROM runs WHERE status = 'running'"), 0);
  } else {
    EXPECT_EQ(rc, 0) << read_file(dir / "log.txt");  // finished before the signal
  }
  const auto rest =
      codelevel("sweep --study " + dir / "k.toml" + " --store " + dir / "c.db" + " -q");
  ASSERT_EQ(rest.status, 0) << rest.out;
  const auto ref =
      codelevel("sweep --study " + dir / "k.toml" + " --store " + dir / "r.db" + " -q");
  ASSERT_EQ(ref.status, 0) << ref.out;
  EXPECT_EQ(digests(dir / "c.db"), digests(dir / "r.db"));
}

// The deterministic columns of metrics.csv (timings dropped).
std::string deterministic_metrics(const std::string& path) {
  std::istringstream in(read_file(path));
  std::string line, out;
  while (std::getline(in, line)) {
    std::istringstream cols(line);
    std::string c;
    for (int i = 0; std::getline(cols, c, ','); ++i) {
      if (i < 12 || i > 15) out += c + ",";
    }
    out += "\n";
  }
  return out;
}

TEST(Cli, TrainResumeAfterKillIsBitIdentical) {
  TempDir dir;
  const std::vector<std::string> common = {"train",
                                           "--algo",
                                           "ppo",
                                           "--env",
                                           "Hopper-v2",
                                           "--seed",
                                           "7",
                                           "--steps",
                                           "3072",
                                           "--set",
                                           "steps_per_iteration=256",
                                           "--set",
                                           "num_minibatches=4",
                                           "--set",
                                           "ppo_epochs=2",
                                           "--set",
                                           "value_epochs=2",
                                           "--set",
                                           "diagnostics_every=3",
                                           "-q"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = common;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  ASSERT_EQ(wait_status(spawn_codelevel(with({"--out", dir / "full"}), dir / "full.log")), 0);
  const pid_t pid =
      spawn_codelevel(with({"--out", dir / "cut", "--checkpoint-every", "2"}), dir / "cut.log");
  for (int i = 0; i < 3000 && !std::filesystem::exists(dir / "cut/checkpoint.bin"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  wait_status(pid);
  ASSERT_TRUE(std::filesystem::exists(dir / "cut/checkpoint.bin"));
  const int rc = wait_status(spawn_codelevel(
      with({"--out", dir / "cut", "--checkpoint-every", "2", "--resume"}), dir / "resume.log"));
  ASSERT_EQ(rc, 0) << read_file(dir / "resume.log");
  EXPECT_EQ(deterministic_metrics(dir / "cut/metrics.csv"),
            deterministic_metrics(dir / "full/metrics.csv"));
  EXPECT_EQ(read_file(dir / "cut/episodes.csv"), read_file(dir / "full/episodes.csv"));
  // --resume of another configuration is refused.
  const auto other = codelevel(
      "train --algo trpo --env Hopper-v2 --steps 3072 --set "
      "steps_per_iteration=256 --out " +
      dir / "cut" + " --resume -q");
  EXPECT_EQ(other.status, 2) << other.out;
  EXPECT_NE(other.out.find("another configuration"), std::string::npos) << other.out;
}

using testing::expect_input_error;

TEST(Cli, BadInputsAreOneLineErrorsAndStoresStayIntact) {
  TempDir dir;
  expect_input_error(codelevel("sweep --study no-such-study --store " + dir / "x.db"),
                     "unknown study 'no-such-study'");
  write_file(dir / "bad.toml", "name = \"bad\"\nagents = 2\nsteps = \"many\n");
  expect_input_error(codelevel("sweep --study " + dir / "bad.toml"), "bad.toml:3");
  write_file(dir / "key.toml", testing::tiny_study("key", 1) + "budget = 3\n");
  expect_input_error(codelevel("sweep --study " + dir / "key.toml"), "unknown key 'budget'");
  write_file(dir / "t.toml", testing::tiny_study("t", 1));
  expect_input_error(
      codelevel("sweep --study " + dir / "t.toml" + " --shard 5/4 --store " + dir / "x.db"),
      "--shard");
  expect_input_error(
      codelevel("sweep --study " + dir / "t.toml" + " --shard x --store " + dir / "x.db"),
      "--shard");
  expect_input_error(
      codelevel("sweep --study " + dir / "t.toml" + " --agents 0 --store " + dir / "x.db"),
      "--agents");
  expect_input_error(
      codelevel("sweep --study " + dir / "t.toml" + " --algos ppo,nope --store " + dir / "x.db"),
      "unknown algorithm 'nope'");
  EXPECT_FALSE(std::filesystem::exists(dir / "x.db"));
  // Foreign and unreadable stores.
  write_file(dir / "foreign.db", "SQLite format 3? no, a text file pretending to be one\n");
  const std::string before = read_file(dir / "foreign.db");
  expect_input_error(
      codelevel("sweep --study " + dir / "t.toml" + " --store " + dir / "foreign.db"),
      "not a codelevel store");
  expect_input_error(codelevel("status --store " + dir / "foreign.db"), "not a codelevel store");
  expect_input_error(codelevel("merge " + dir / "foreign.db" + " --into " + dir / "m.db"),
                     "not a codelevel store");
  EXPECT_EQ(read_file(dir / "foreign.db"), before);
  EXPECT_FALSE(std::filesystem::exists(dir / "m.db"));
  expect_input_error(codelevel("status --store " + dir / "missing.db"), "does not exist");
  // A real store survives a bad second command untouched.
  ASSERT_EQ(codelevel("sweep --study " + dir / "t.toml" + " --store " + dir / "ok.db -q").status,
            0);
  const auto d = digests(dir / "ok.db");
  expect_input_error(codelevel("sweep --study " + dir / "bad.toml --store " + dir / "ok.db"),
                     "bad.toml:3");
  expect_input_error(codelevel("status --store " + dir / "ok.db --study nope"), "no study 'nope'");
  EXPECT_EQ(digests(dir / "ok.db"), d);
  if (geteuid() != 0) {  // root reads anything
    write_file(dir / "locked.db", read_file(dir / "ok.db"));
    chmod((dir / "locked.db").c_str(), 0);
    expect_input_error(codelevel("status --store " + dir / "locked.db"), "not readable");
  }
}

TEST(Cli, SlurmScriptRunsShards) {
  TempDir dir;
  write_file(dir / "t.toml", testing::tiny_study("t", 2));
  const auto r = codelevel("slurm --study " + dir / "t.toml" + " --shards 4 --dir " + dir.path() +
                           " --agents 2 --cpus-per-task 2");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("#SBATCH --array=1-4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--shard \"$K/4\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("shard-\"$K\"-of-4.db"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'--agents' '2'"), std::string::npos) << r.out;
  expect_input_error(codelevel("slurm --study " + dir / "t.toml" + " --shards 0"), "--shards");
  expect_input_error(codelevel("slurm --study " + dir / "t.toml" + " --shards 99"), "exceeds");
  // Running the script's command by hand for each K reproduces the unsharded store.
  write_file(dir / "job.sh", r.out);
  for (int k = 1; k <= 4; ++k) {
    const auto t =
        testing::run_shell("SLURM_ARRAY_TASK_ID=" + std::to_string(k) + " bash " + dir / "job.sh");
    ASSERT_EQ(t.status, 0) << t.out;
  }
  ASSERT_EQ(codelevel("merge " + dir / "shard-1-of-4.db " + dir / "shard-2-of-4.db " +
                      dir / "shard-3-of-4.db " + dir / "shard-4-of-4.db --into " + dir / "m.db")
                .status,
            0);
  ASSERT_EQ(codelevel("sweep --study " + dir / "t.toml" + " --store " + dir / "local.db -q").status,
            0);
  EXPECT_EQ(digests(dir / "m.db"), digests(dir / "local.db"));
}

// `config show` prints the canonical form, and lists the late keys that it leaves out at their
// defaults as comments, so every key stays discoverable.
TEST(Cli, ConfigShowListsLateKeysAtTheirDefaults) {
  const auto shown = codelevel("config show --algo trpo --env Walker2d-v2");
  ASSERT_EQ(shown.status, 0) << shown.out;
  EXPECT_NE(shown.out.find("# codelevel resolved configuration, hash b490572bbcadebbf\n"),
            std::string::npos)
      << shown.out;
  EXPECT_NE(shown.out.find("# late keys at their defaults (left out of the canonical form and "
                           "the hash):\n# sigma_as_variance = false\n"
                           "# value_clip_signed_max = false\n"),
            std::string::npos)
      << shown.out;
  const auto set =
      codelevel("config show --algo trpo --env Walker2d-v2 --set sigma_as_variance=true");
  ASSERT_EQ(set.status, 0) << set.out;
  EXPECT_NE(set.out.find("\nsigma_as_variance = true\n"), std::string::npos) << set.out;
  EXPECT_EQ(set.out.find("# sigma_as_variance"), std::string::npos) << set.out;
}

}  // namespace
}  // namespace codelevel::harness
