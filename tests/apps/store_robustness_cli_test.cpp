// The store under hostile conditions as the command meets them: two sweeps through a symlink do
// not write one store at once, a store killed while being created is never left half-made, the
// loser of two simultaneous first sweeps is told the store is in use, readers work in a read-only
// directory, and a sweep whose store file is deleted or replaced while it runs stops with an error
// naming the store (the lock itself: tests/harness/store_robustness_test.cpp).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "../harness/harness_test_util.h"
#include "cli_run.h"
#include "results/store.h"

namespace codelevel::harness {

using namespace results;
namespace {

using ::codelevel::testing::spawn_codelevel;
using ::codelevel::testing::wait_status;
using testing::read_file;
using testing::TempDir;
using testing::write_file;

TEST(StoreRobustness, SweepsThroughASymlinkDoNotWriteOneStoreAtOnce) {
  TempDir dir;
  write_file(dir / "k.toml", testing::tiny_study("k", 2, 256 * 8, "\"ppo\""));
  ASSERT_EQ(testing::codelevel("sweep --study " + dir / "k.toml" + " --agents 1 --store " +
                               dir / "real.db -q")
                .status,
            0);
  std::filesystem::create_symlink(dir / "real.db", dir / "link.db");
  const pid_t a = spawn_codelevel(
      {"sweep", "--study", dir / "k.toml", "--store", dir / "real.db", "-q"}, dir / "a.log");
  const pid_t b = spawn_codelevel(
      {"sweep", "--study", dir / "k.toml", "--store", dir / "link.db", "-q"}, dir / "b.log");
  const int ra = wait_status(a), rb = wait_status(b);
  const std::string la = read_file(dir / "a.log"), lb = read_file(dir / "b.log");
  // One trains, the other is refused with "in use" (or, on a slow start, finds all finished).
  EXPECT_TRUE((ra == 0 && (rb == 0 || rb == 2)) || (ra == 2 && rb == 0)) << la << lb;
  if (ra == 2) {
    EXPECT_NE(la.find("in use"), std::string::npos) << la;
  }
  if (rb == 2) {
    EXPECT_NE(lb.find("in use"), std::string::npos) << lb;
  }
  EXPECT_EQ(la.find("UNIQUE"), std::string::npos) << la;
  EXPECT_EQ(lb.find("UNIQUE"), std::string::npos) << lb;
}

TEST(StoreRobustness, StoreKilledWhileBeingCreatedCanBeResumed) {
  TempDir dir;
  write_file(dir / "c.toml", testing::tiny_study("c", 1, 256, "\"ppo\""));
  for (int attempt = 0; attempt < 5; ++attempt) {
    const std::string store = dir / ("s" + std::to_string(attempt) + ".db");
    const pid_t pid = spawn_codelevel({"sweep", "--study", dir / "c.toml", "--store", store, "-q"},
                                      dir / "log.txt");
    // Kill as soon as the file appears.
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!std::filesystem::exists(store) && std::chrono::steady_clock::now() < end) {
    }
    kill(pid, SIGKILL);
    wait_status(pid);
    const auto rest =
        testing::codelevel("sweep --study " + dir / "c.toml" + " --store " + store + " -q");
    EXPECT_EQ(rest.status, 0) << "attempt " << attempt << ": " << rest.out;
  }
  // A leftover of a creator killed earlier is cleaned up by the next creation.
  write_file(dir / "x.db.creating", "partial");
  Store::open_or_create(dir / "x.db");
  EXPECT_FALSE(std::filesystem::exists(dir / "x.db.creating"));
  Store::validate_file(dir / "x.db");
}

TEST(StoreRobustness, SimultaneousFirstSweepsOneWinsTheOtherIsToldInUse) {
  TempDir dir;
  write_file(dir / "c.toml", testing::tiny_study("c", 1, 256 * 4, "\"ppo\""));
  for (int attempt = 0; attempt < 3; ++attempt) {
    const std::string store = dir / ("s" + std::to_string(attempt) + ".db");
    const std::vector<std::string> args = {"sweep",   "--study", dir / "c.toml",
                                           "--store", store,     "-q"};
    const pid_t a = spawn_codelevel(args, dir / "a.log");
    const pid_t b = spawn_codelevel(args, dir / "b.log");
    const int ra = wait_status(a), rb = wait_status(b);
    const std::string la = read_file(dir / "a.log"), lb = read_file(dir / "b.log");
    EXPECT_TRUE(ra == 0 || rb == 0) << la << lb;
    for (const auto& [rc, log] : {std::pair{ra, la}, std::pair{rb, lb}}) {
      if (rc != 0) {
        EXPECT_EQ(rc, 2) << log;
        EXPECT_NE(log.find("in use"), std::string::npos) << log;
      }
    }
    Store::validate_file(store);
  }
}

// Runs `cmd` as an unprivileged user when we are root (root may write anywhere).
std::string unprivileged(const std::string& cmd) {
  if (geteuid() != 0) return cmd;
  return "setpriv --reuid=65534 --regid=65534 --clear-groups " + cmd;
}

TEST(StoreRobustness, ReadersWorkInAReadOnlyDirectory) {
  if (geteuid() == 0 && testing::run_shell("setpriv --version").status != 0) {
    GTEST_SKIP() << "root without setpriv cannot test a read-only directory";
  }
  TempDir dir;
  chmod(dir.path().c_str(), 0755);
  std::filesystem::create_directories(dir / "ro");
  std::filesystem::create_directories(dir / "rw");
  chmod((dir / "rw").c_str(), 0777);
  write_file(dir / "t.toml", testing::tiny_study("t", 1, 512, "\"ppo\""));
  chmod((dir / "t.toml").c_str(), 0644);
  ASSERT_EQ(testing::codelevel("sweep --study " + dir / "t.toml" + " --store " + dir / "ro/r.db -q")
                .status,
            0);
  const auto digest = testing::codelevel("status --digest --store " + dir / "ro/r.db");
  ASSERT_EQ(digest.status, 0) << digest.out;
  const std::string bin = std::string("'") + CODELEVEL_BINARY + "' ";
  // First as a store is archived (no -wal, -shm or lock file), then with the empty -wal and -shm
  // a reader with write access leaves behind.
  for (const bool leftovers : {false, true}) {
    chmod((dir / "ro").c_str(), 0755);
    for (const char* f : {"r.db.lock", "r.db-wal", "r.db-shm", "r.db.creating"}) {
      std::filesystem::remove(dir / "ro/" + f);
    }
    if (leftovers) {
      ASSERT_EQ(testing::codelevel("status --store " + dir / "ro/r.db").status, 0);
    }
    chmod((dir / "ro/r.db").c_str(), 0444);
    chmod((dir / "ro").c_str(), 0555);
    const auto status =
        testing::run_shell(unprivileged(bin + "status --digest --store " + dir / "ro/r.db"));
    EXPECT_EQ(status.status, 0) << status.out;
    EXPECT_EQ(status.out, digest.out);
    const auto report = testing::run_shell(unprivileged(bin + "report --store " + dir / "ro/r.db" +
                                                        " --study " + dir / "t.toml" + " --out " +
                                                        dir / "rw/rep" + (leftovers ? "1" : "0")));
    EXPECT_EQ(report.status, 0) << report.out;
    const auto merge =
        testing::run_shell(unprivileged(bin + "merge " + dir / "ro/r.db" + " --into " +
                                        dir / "rw/m" + (leftovers ? "1" : "0") + ".db"));
    EXPECT_EQ(merge.status, 0) << merge.out;
  }
  chmod((dir / "ro").c_str(), 0755);
}

// Fault injection (not in issue 15): the store file is deleted, or replaced by another file,
// while a sweep writes it. The sweep must notice and stop with an error naming the store instead
// of training on into a file nobody will see and exiting 0.
TEST(StoreRobustness, StoreDeletedOrReplacedDuringASweepStopsIt) {
  TempDir dir;
  write_file(dir / "long.toml", testing::tiny_study("long", 2, 256 * 60, "\"ppo\""));
  for (const bool replace : {false, true}) {
    const std::string store = dir / (replace ? "replaced.db" : "deleted.db");
    const pid_t pid = spawn_codelevel(
        {"sweep", "--study", dir / "long.toml", "--store", store, "--checkpoint-every", "1", "-q"},
        dir / "log.txt");
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    bool running = false;
    while (!running && std::chrono::steady_clock::now() < end) {
      try {
        Store s = Store::open_existing(store, false);
        Stmt q(store_connection(s), "SELECT count(*) FROM runs WHERE iterations_done > 0");
        running = q.step() && q.int64(0) > 0;
      } catch (const std::exception&) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(running);
    if (replace) {
      Store::open_or_create(dir / "other.db");
      std::filesystem::rename(dir / "other.db", store);
    } else {
      std::filesystem::remove(store);
    }
    const int rc = wait_status(pid);
    const std::string log = read_file(dir / "log.txt");
    EXPECT_EQ(rc, 1) << log;
    EXPECT_NE(log.find("'" + store + "' was deleted or replaced while the sweep ran"),
              std::string::npos)
        << log;
  }
}

}  // namespace
}  // namespace codelevel::harness
